"""Corpus throughput: the same cases run three ways in one run, in cases per second.

    python -m benchmarks.corpus_throughput               # the table of docs/performance.md
    python -m benchmarks.corpus_throughput --json out.json
    python -m benchmarks.corpus_throughput --doc docs/performance.md

The cases are a fixed slice of the built-in corpus, built by ``fkref corpus``'s own
`fkref.cli.corpus.corpus_cases` (its option defaults, engine selection, tolerances): the first
``--robots`` robots of the registry (12; their floating-base variants too) x every
installed engine that reads their format, 256 poses, FK + Jacobians + centre of mass.
They run:
- ``run_isolated(jobs=1)`` and ``run_isolated(jobs=2)``: ``fkref corpus --jobs 1/2``;
- ``run_on_executor`` on a Dask LocalCluster of 2 single-thread worker processes
  (``dask_executor(None, 2)``).
Start-up is measured apart and left out of the rows: the forkserver `run_isolated`
starts (once per process, shared by both of its rows), the cluster's start, and each
Dask worker's first cases (its own forkserver), all warmed up on one small case per
engine first. The engines every worker imports itself (once per worker and run, or once
per task of `fkref.harness.executors.CHUNK` cases on Dask) are in the rows.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import fkref
from fkref import corpus
from fkref.cli.corpus import corpus_cases
from fkref.cli.main import build_parser
from fkref.cli.run import check_options
from fkref.harness.executors import dask_executor, run_on_executor
from fkref.harness.pool import RunOutcome, run_isolated
from fkref.harness.worker import CaseSpec

from . import readme

ROBOTS = 12
WARM_UP_ROBOT = "edge/joint_types"  # small, read by every URDF engine


def corpus_specs(n_robots: int, poses: int = 256) -> list[CaseSpec]:
    """The cases ``fkref corpus`` would run on the first ``n_robots`` robots (its own
    `fkref.cli.corpus.corpus_cases`; those fkref itself rejects run no engine)."""
    args = build_parser().parse_args(["corpus", "--poses", str(poses)])
    options = check_options(args)  # every installed engine, as the corpus's default
    return corpus_cases(options, corpus.registry()[:n_robots])[0]


def warm_up_specs(specs: list[CaseSpec]) -> list[CaseSpec]:
    """One small case per engine of ``specs``."""
    source = corpus.get(WARM_UP_ROBOT).model_source
    return [CaseSpec(source, WARM_UP_ROBOT, e, n_poses=1) for e in dict.fromkeys(s.engine for s in specs)]


def timed(run: Callable[[], RunOutcome]) -> tuple[RunOutcome, float]:
    start = time.perf_counter()
    outcome = run()
    return outcome, time.perf_counter() - start


def statuses(outcome: RunOutcome) -> list[tuple[str, str, str, str]]:
    return [(r.robot, r.engine, r.quantity, str(r.status)) for r in outcome.results]


def table(rows: list[dict[str, Any]]) -> str:
    lines = ["| way | cases | results | seconds | cases per second |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['way']} | {r['cases']} | {r['results']} | {r['seconds']:.1f} | "
                     f"{r['cases_per_second']:.2f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", type=int, default=ROBOTS, help=f"the first N robots of the registry ({ROBOTS})")
    parser.add_argument("--poses", type=int, default=256, help="random poses per case (default 256)")
    parser.add_argument("--json", type=Path, help="write the figures here")
    readme.add_doc_option(parser)
    args = parser.parse_args(argv)
    specs = corpus_specs(args.robots, args.poses)
    warm = warm_up_specs(specs)
    print(f"  {len(specs)} cases: {args.robots} robots x {len(warm)} engines", file=sys.stderr, flush=True)
    startup: dict[str, float] = {}
    outcomes: dict[str, tuple[RunOutcome, float]] = {}

    _, startup["forkserver_s"] = timed(lambda: run_isolated(warm, jobs=2))
    for jobs in (1, 2):
        outcomes[f"run_isolated, --jobs {jobs}"] = timed(lambda: run_isolated(specs, jobs=jobs))
        print(f"  --jobs {jobs}: {outcomes[f'run_isolated, --jobs {jobs}'][1]:.1f} s", file=sys.stderr, flush=True)
    start = time.perf_counter()
    with dask_executor(None, 2) as executor:
        startup["dask_cluster_start_s"] = time.perf_counter() - start
        _, startup["dask_workers_first_cases_s"] = timed(lambda: run_on_executor(warm, executor))
        way = "run_on_executor, Dask LocalCluster (2 workers x 1 thread)"
        outcomes[way] = timed(lambda: run_on_executor(specs, executor))
        print(f"  Dask: {outcomes[way][1]:.1f} s", file=sys.stderr, flush=True)

    rows = [{"way": way, "cases": len(specs), "results": len(o.results), "seconds": s,
             "cases_per_second": len(specs) / s, "complete": o.complete} for way, (o, s) in outcomes.items()]
    result: dict[str, Any] = {
        "machine": {"cpu_count": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version(),
                    "dask": __import__("dask").__version__},
        "fkref": fkref.__version__,
        "engines": list(dict.fromkeys(s.engine for s in specs)),
        "robots": args.robots, "poses": args.poses, "rows": rows, "startup": startup,
    }
    text = (f"The first {args.robots} robots x {len(warm)} installed engines, {len(specs)} cases (FK, Jacobians, "
            f"centre of mass; {args.poses} poses), on {os.cpu_count()} cores:\n\n" + table(rows)
            + f"\n\nStart-up, not in the rows: run_isolated's forkserver and first cases "
            f"{startup['forkserver_s']:.1f} s (once per process, shared by both run_isolated rows); "
            f"the Dask cluster {startup['dask_cluster_start_s']:.1f} s, then its workers' first cases "
            f"{startup['dask_workers_first_cases_s']:.1f} s.")
    readme.publish("corpus_throughput", text, args.doc)
    baseline_way, (baseline, _) = next(iter(outcomes.items()))
    for way, (outcome, _) in outcomes.items():
        if not outcome.complete:
            print(f"{way}: incomplete ({outcome.interrupted})")
        elif statuses(outcome) != statuses(baseline):
            differ = [f"{a[0]} {a[1]} {a[2]}: {a[3]} vs {b[3]}"
                      for a, b in zip(statuses(baseline), statuses(outcome)) if a != b]
            print(f"Statuses differ between {baseline_way} and {way}: " + "; ".join(differ[:10]))
    if all(statuses(o) == statuses(baseline) for o, _ in outcomes.values()):
        print("The three ways give the same status for every result.")
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":  # the Dask workers are spawned: they import this module, not run it
    sys.exit(main())
