"""Where a corpus run's time goes, from the timings.json it wrote (``fkref corpus --out
DIR``): cases, wall time, time inside engine calls against the harness's, per engine.

    python -m benchmarks.corpus_time reports/timings.json
    python -m benchmarks.corpus_time reports/timings.json --doc docs/performance.md

``python -m benchmarks.fk_speed --corpus`` runs a corpus and prints the same summary.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from . import readme


def summarize(timings: dict[str, Any], jobs: int, wall_s: float | None = None) -> dict[str, Any]:
    """The figures of one run: ``timings`` is its timings.json; ``wall_s`` the wall time
    measured outside it (else the run's own)."""
    cases = timings["cases"]
    wall = wall_s if wall_s is not None else float(timings["wall_time_s"])
    engine = sum(r.get("engine_time_s") or 0.0 for r in cases)
    total = sum(r.get("total_time_s") or 0.0 for r in cases)
    per_engine: dict[str, float] = {}
    for r in cases:
        per_engine[r["engine"]] = per_engine.get(r["engine"], 0.0) + (r.get("engine_time_s") or 0.0)
    return {"jobs": jobs, "cases": len({(r["robot"], r["engine"]) for r in cases}), "results": len(cases),
            "wall_s": wall, "case_time_s": total, "engine_time_s": engine,
            "harness_share_of_case_time": (total - engine) / total if total else 0.0,
            "harness_share_of_wall_x_jobs": (wall * jobs - engine) / (wall * jobs),
            "engine_time_by_engine_s": dict(sorted(per_engine.items()))}


def line(c: dict[str, Any]) -> str:
    """The summary as docs/performance.md prints it."""
    return (f"fkref corpus --jobs {c['jobs']}: {c['cases']} cases ({c['results']} results: FK, Jacobians, "
            f"centre of mass) in {c['wall_s']:.1f} s wall; "
            f"inside engine calls {c['engine_time_s']:.1f} s of {c['case_time_s']:.1f} s case time "
            f"(harness {100 * c['harness_share_of_case_time']:.0f}% of case time, "
            f"{100 * c['harness_share_of_wall_x_jobs']:.0f}% of wall x jobs); inside each engine: "
            + ", ".join(f"{e} {s:.1f} s" for e, s in c["engine_time_by_engine_s"].items() if e != "fkref"))


def _jobs(command: str) -> int:  # timings.json before it recorded its jobs
    words = command.split()
    return int(words[words.index("--jobs") + 1]) if "--jobs" in words[:-1] else 1


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("timings", type=Path, help="a corpus run's timings.json")
    readme.add_doc_option(parser, "the summary")
    args = parser.parse_args(argv)
    timings = json.loads(args.timings.read_text())
    text = line(summarize(timings, timings.get("jobs") or _jobs(timings.get("command", ""))))
    readme.publish("corpus_time", text, args.doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
