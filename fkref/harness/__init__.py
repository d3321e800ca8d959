"""Running cases: the steps of one (`runner`), what a case compares (`quantities`), the
worker and its wire protocol (`worker`), the pool of workers (`pool`), the engine
server (`server`, `warm`), executors (`executors`), the corpus's cases (`cases`),
verdicts (`verdict`), reproducers, notes, and the report's types (`schema`)."""
