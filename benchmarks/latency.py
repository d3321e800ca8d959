"""How long the commands a user waits on take, wall clock, each run as a fresh process.

    python -m benchmarks.latency
    python -m benchmarks.latency --readme README.md

- ``fkref engines`` (versions from package metadata: no engine is imported);
- ``fkref check panda.urdf --poses 64`` with the default engines (every installed one)
  and with ``--engines pinocchio,mujoco``;
- what importing each engine costs a fresh interpreter (``python -c "import ..."``),
  the floor under a check that starts its engines cold: the workers import them.
Each figure is the median of ``--repeats`` runs (numba's kernels already in its disk cache).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

from fkref import robots

from . import readme

# The module each adapter imports when it loads (what its engine costs to start).
ENGINE_MODULES = {
    "drake": "pydrake.multibody.parsing", "idyntree": "idyntree.swig", "ikpy": "ikpy.chain", "kinpy": "kinpy",
    "mujoco": "mujoco", "pinocchio": "pinocchio", "pybullet": "pybullet", "pytorch-kinematics": "pytorch_kinematics",
    "pytransform3d": "pytransform3d.urdf", "roboticstoolbox": "roboticstoolbox", "yourdfpy": "yourdfpy",
}
GOALS = {"fkref engines": 1.0, "fkref check panda.urdf --poses 64": 3.0}  # issue 15, seconds


def wall(argv: list[str], repeats: int) -> float:
    """Median wall seconds of ``argv`` run ``repeats`` times (its exit status ignored:
    a check that finds a disagreement exits 1 and took as long)."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def measure(repeats: int) -> list[tuple[str, float]]:
    panda = str(robots.get("panda").path)
    fkref = [sys.executable, "-m", "fkref"]
    rows = [
        ("fkref engines", wall([*fkref, "engines"], repeats)),
        ("fkref check panda.urdf --poses 64", wall([*fkref, "check", panda, "--poses", "64"], repeats)),
        ("fkref check panda.urdf --poses 64 --engines pinocchio,mujoco",
         wall([*fkref, "check", panda, "--poses", "64", "--engines", "pinocchio,mujoco"], repeats)),
    ]
    for engine, module in ENGINE_MODULES.items():
        rows.append((f"import {module} ({engine})", wall([sys.executable, "-c", f"import {module}"], repeats)))
    return rows


def table(rows: list[tuple[str, float]]) -> str:
    lines = ["| command | wall [s] | goal |", "|---|---|---|"]
    for what, seconds in rows:
        goal = GOALS.get(what)
        verdict = "" if goal is None else f"under {goal:g} s: {'met' if seconds < goal else 'not met'}"
        lines.append(f"| `{what}` | {seconds:.2f} | {verdict} |")
    imports = sum(s for what, s in rows if what.startswith("import "))
    lines.append("")
    lines.append(f"The engines' imports add up to {imports:.1f} s of fresh interpreters (each includes Python's "
                 "own start, about 0.02 s); a check's workers share them out over the cores.")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3, help="runs per figure, the median shown (default 3)")
    parser.add_argument("--readme", type=Path, help="write the table into this README's benchmark block")
    args = parser.parse_args(argv)
    text = table(measure(args.repeats))
    readme.publish("latency", text, args.readme)
    return 0


if __name__ == "__main__":
    sys.exit(main())
