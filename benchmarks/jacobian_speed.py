"""Jacobian and centre-of-mass speed: fkref against Pinocchio, on the same poses, in one run.

    python -m benchmarks.jacobian_speed                  # the table of docs/performance.md
    python -m benchmarks.jacobian_speed --json out.json
    python -m benchmarks.jacobian_speed --json benchmarks/jacobian_results.json --doc docs/performance.md

Microseconds per pose for panda and talos_reduced:
- every link's Jacobian at its origin, in world_aligned axes (Pinocchio's
  LOCAL_WORLD_ALIGNED): fkref's ``robot.jacobians(q)`` batched at B = 10 000 (computed in
  blocks of ``--block`` poses, as the harness does, so that the output fits in memory:
  talos_reduced's 60 links x 6 x 32 at B = 10 000 would be 0.9 GB); Pinocchio per pose
  from Python: ``computeJointJacobians``, ``updateFramePlacements``, then
  ``getFrameJacobian`` for every link's BODY frame;
- the centre of mass and its Jacobian: fkref's ``center_of_mass_and_jacobian`` batched
  (one call); Pinocchio's ``centerOfMass`` and ``jacobianCenterOfMass`` per pose.
fkref runs on every core (numba's threads, as ``robot.fk``), and again on one thread
(the "1 thread" column), Pinocchio on one. The ratio is Pinocchio time / fkref time
(above 1: fkref is faster), for every core and for one thread. Each figure is the best
of 3 repeats of at least ``--min-time`` seconds (`benchmarks.fk_speed.best_time`).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import platform
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any, cast

from fkref import corpus
from fkref.engines.pinocchio import PinocchioModel

from . import readme
from .fk_speed import best_time

ROBOTS = ("panda", "talos_reduced")
BATCH = 10_000
PINOCCHIO_POSES = 200  # per-pose loops are timed on this many distinct poses


@contextlib.contextmanager
def one_thread() -> Iterator[None]:
    """numba's compiled kernels on one thread (its count is per calling thread)."""
    import numba

    before = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        yield
    finally:
        numba.set_num_threads(before)


def bench(name: str, block: int, min_time: float) -> list[dict[str, Any]]:
    import pinocchio as pin

    from fkref.engines import registry

    entry = corpus.get(name)
    robot = entry.load()
    q = robot.random_configuration(rng=0, batch_size=BATCH)
    loaded = cast(PinocchioModel, registry.get_engine("pinocchio").load(robot, entry.model_source))
    model, data = loaded.model, loaded.data
    values, _ = robot.joint_values(robot.random_configuration(rng=1, batch_size=PINOCCHIO_POSES), PINOCCHIO_POSES)
    qs = list(loaded.to_engine(values, PINOCCHIO_POSES))
    frames = list(loaded.frame_ids.values())
    aligned = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED

    def fkref_jacobians() -> None:
        for start in range(0, BATCH, block):
            stop = min(BATCH, start + block)
            robot.jacobians({k: v[start:stop] for k, v in q.items()}, "world_aligned", batch_size=stop - start)

    def pinocchio_jacobians() -> None:
        for qq in qs:
            pin.computeJointJacobians(model, data, qq)
            pin.updateFramePlacements(model, data)
            for fid in frames:
                pin.getFrameJacobian(model, data, fid, aligned)

    def fkref_com() -> None:
        robot.center_of_mass_and_jacobian(q, batch_size=BATCH)

    def pinocchio_com() -> None:
        for qq in qs:
            pin.centerOfMass(model, data, qq)
            pin.jacobianCenterOfMass(model, data, qq)

    rows = []
    for what, ours, theirs in (("jacobians, every link", fkref_jacobians, pinocchio_jacobians),
                               ("centre of mass + its Jacobian", fkref_com, pinocchio_com)):
        t_ours = best_time(ours, min_time) / BATCH * 1e6
        with one_thread():
            t_one = best_time(ours, min_time) / BATCH * 1e6
        t_theirs = best_time(theirs, min_time) / PINOCCHIO_POSES * 1e6
        rows.append({"robot": name, "links": len(robot.link_names), "nv": robot.nv, "quantity": what,
                     "fkref_us": t_ours, "fkref_one_thread_us": t_one, "pinocchio_us": t_theirs,
                     "ratio": t_theirs / t_ours, "ratio_one_thread": t_theirs / t_one})
    return rows


def table(rows: list[dict[str, Any]], block: int) -> str:
    lines = [f"| robot (links, nv) | quantity | fkref [us/pose], B = {BATCH:,} | fkref, 1 thread "
             "| Pinocchio per pose [us] | ratio | ratio, 1 thread |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['robot']} ({r['links']}, {r['nv']}) | {r['quantity']} | {r['fkref_us']:.2f} "
                     f"| {r['fkref_one_thread_us']:.2f} | {r['pinocchio_us']:.2f} | {r['ratio']:.1f}x "
                     f"| {r['ratio_one_thread']:.1f}x |")
    lines.append("")
    lines.append(f"(Jacobians: fkref in blocks of {block} poses.)")
    return "\n".join(lines)


def goals(rows: list[dict[str, Any]]) -> str:
    """Issue 15's goal against this run: every link's Jacobians at least 3x Pinocchio."""
    return "\n".join(
        f"- {r['robot']}: every link's Jacobian {r['ratio']:.1f}x Pinocchio ({r['ratio_one_thread']:.1f}x on one "
        f"thread); goal 3x: {'met' if r['ratio'] >= 3 else 'not met'}"
        for r in rows if r["quantity"].startswith("jacobians"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.jacobian_speed", description=__doc__.splitlines()[0])
    parser.add_argument("--robots", nargs="*", default=list(ROBOTS))
    parser.add_argument("--block", type=int, default=256, help="poses per robot.jacobians call (default 256)")
    parser.add_argument("--min-time", type=float, default=0.5)
    parser.add_argument("--json", type=Path)
    readme.add_doc_option(parser)
    args = parser.parse_args(argv)
    rows = [row for name in args.robots for row in bench(name, args.block, args.min_time)]
    text = table(rows, args.block) + "\n\n" + goals(rows)
    readme.publish("jacobian_speed", text, args.doc)
    if args.json:
        args.json.write_text(json.dumps({"machine": platform.platform(), "python": sys.version.split()[0],
                                         "block": args.block, "rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
