"""How long the commands a user waits on take, wall clock, each run as a fresh process.

    python -m benchmarks.latency
    python -m benchmarks.latency --doc docs/performance.md

- ``fkref engines`` (versions from package metadata: no engine is imported);
- ``fkref check panda.urdf --poses 64`` with the default engines (every installed one),
  with ``--engines pinocchio,mujoco``, and with an engine server running (``fkref
  serve``, started here in a private folder, before the measurement, and stopped after);
- what importing each engine costs a fresh interpreter (``python -c "import ..."``, the
  modules its adapter's `Engine.engine_imports` names), the floor under a check that
  starts its engines cold: the workers import them.
Each figure is the median of ``--repeats`` runs (numba's kernels already in its disk cache).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator

from fkref import corpus

from . import readme

CHECK = "fkref check panda.urdf --poses 64"
SERVED = f"{CHECK}, engine server running"
GOALS = {"fkref engines": 1.0, CHECK: 3.0, SERVED: 3.0}  # issue 15, seconds


def wall(argv: list[str], repeats: int, env: dict[str, str] | None = None) -> float:
    """Median wall seconds of ``argv`` run ``repeats`` times (its exit status ignored:
    a check that finds a disagreement exits 1 and took as long)."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False, env=env)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


@contextlib.contextmanager
def engine_server(fkref: list[str]) -> Iterator[dict[str, str]]:
    """A running ``fkref serve`` in a private folder: the environment that finds it."""
    with tempfile.TemporaryDirectory(prefix="fkref-latency-") as runtime:
        os.chmod(runtime, 0o700)
        env = {**os.environ, "FKREF_RUNTIME_DIR": runtime}
        process = subprocess.Popen([*fkref, "serve", "--idle-timeout", "10"], stderr=subprocess.PIPE, text=True,
                                   stdout=subprocess.DEVNULL, env=env)
        try:
            assert process.stderr is not None
            for line in process.stderr:
                if "ready" in line:
                    break
            else:
                raise SystemExit(f"fkref serve did not start (exit status {process.wait()})")
            yield env
        finally:
            process.terminate()
            process.wait(60)


def measure(repeats: int) -> list[tuple[str, float]]:
    from fkref.engines import registry

    panda = str(corpus.get("panda").path)
    fkref = [sys.executable, "-m", "fkref"]
    check = [*fkref, "check", panda, "--poses", "64"]
    rows = [
        ("fkref engines", wall([*fkref, "engines"], repeats)),
        (CHECK, wall(check, repeats)),
        (f"{CHECK} --engines pinocchio,mujoco", wall([*check, "--engines", "pinocchio,mujoco"], repeats)),
    ]
    with engine_server(fkref) as env:
        rows.append((SERVED, wall(check, repeats, env)))
    for name, engine in registry.available_engines().items():
        if isinstance(engine, str):
            continue
        modules = engine.engine_imports()
        rows.append((f"import {', '.join(modules)} ({name})",
                     wall([sys.executable, "-c", f"import {', '.join(modules)}"], repeats)))
    return rows


def table(rows: list[tuple[str, float]]) -> str:
    lines = ["| command | wall [s] | goal |", "|---|---|---|"]
    for what, seconds in rows:
        goal = GOALS.get(what)
        verdict = "" if goal is None else f"under {goal:g} s: {'met' if seconds < goal else 'not met'}"
        shown = f"`{CHECK}`, with `fkref serve` running" if what == SERVED else f"`{what}`"
        lines.append(f"| {shown} | {seconds:.2f} | {verdict} |")
    imports = sum(s for what, s in rows if what.startswith("import "))
    lines.append("")
    lines.append(f"The engines' imports add up to {imports:.1f} s of fresh interpreters (each includes Python's "
                 "own start, about 0.02 s); a check's workers share them out over the cores.")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3, help="runs per figure, the median shown (default 3)")
    readme.add_doc_option(parser)
    args = parser.parse_args(argv)
    text = table(measure(args.repeats))
    readme.publish("latency", text, args.doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
