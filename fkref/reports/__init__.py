"""Reports of a run: the JSON document (`document`), writing files safely (`write`),
loading one back (`load`), one renderer per format (`markdown`, `html`, `junit`,
`sarif`, with `figures`), GitHub Actions annotations (`github`), and baselines
(`baseline`)."""
