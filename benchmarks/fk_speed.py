"""FK speed: fkref against every engine, on the same poses, in one run.

    python -m benchmarks.fk_speed                 # the tables of docs/performance.md
    python -m benchmarks.fk_speed --json out.json
    python -m benchmarks.fk_speed --corpus        # also time a whole `fkref corpus` run
    python -m benchmarks.fk_speed --scaling       # also fkref at B = 1 000 000 (memory, time)
    python -m benchmarks.fk_speed --threads       # also the threads policy, with a busy core
    python -m benchmarks.fk_speed --adapters --threads --corpus --json benchmarks/results.json --doc docs/performance.md

Microseconds per pose, every link frame, for panda, talos_reduced, tiago_dual and a
generated 241-link chain (fkref/corpus/models/deep_chain.urdf), at B = 1, 100 and 10 000:
- fkref: ``robot.fk(q)``, batched (returns every link's (B, 4, 4) pose; the compiled
  path runs on every core above `fkref.kinematics.threads.PARALLEL_MIN_WORK`: ``NUMBA_NUM_THREADS=1``
  for one), and ``robot.fk(q, out=buffer)``, the same into memory reused from call to call;
- the memory-write limit: ``np.copyto`` of an array of the output's size into another
  (what merely writing the output costs, measured in the same run);
- Pinocchio: ``framesForwardKinematics`` per pose from Python (poses stay in ``data``);
- MuJoCo: ``qpos`` set and ``mj_kinematics`` per pose;
- pytorch-kinematics: ``forward_kinematics`` batched, float64 and float32, CPU;
- yourdfpy: the fkref adapter (all link transforms once per pose), and for reference
  the naive way (``update_cfg`` then ``get_transform`` per link), timed once per robot
  on distinct poses (20, or 1 for the 241-link chain, where one pose takes ~50 s) and
  shown in every row.
The ratio column is engine time / fkref time at the same B (above 1: fkref is faster).
Each figure is the best of 3 repeats, each repeat at least ``--min-time`` seconds. The goal
lines under the table come from a second measurement at B = 10 000: fkref, fkref out=,
the memory-write limit and Pinocchio taking turns in 15 windows, medians compared.
"""

from __future__ import annotations

import argparse
import io
import json
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, cast

import numpy as np

import fkref
from fkref import corpus
from fkref.engines import base, registry
from fkref.engines.mujoco import MujocoModel
from fkref.engines.pinocchio import PinocchioModel
from fkref.engines.pytorch_kinematics import PytorchKinematicsModel
from fkref.engines.yourdfpy import YourdfpyModel

from . import corpus_time, fk_threads, readme

ROBOTS = ("panda", "talos_reduced", "tiago_dual", "edge/deep_chain")
BATCHES = (1, 100, 10_000)
SLOW_POSES = 20  # per-pose engines that take milliseconds are timed on this many poses


def best_time(fn: Callable[[], Any], min_time: float, repeats: int = 3, warm_up: bool = True) -> float:
    """Best seconds per call over ``repeats`` runs of at least ``min_time`` each."""
    if warm_up:
        fn()  # imports, caches, first-touch allocations, JIT compilation
    best = float("inf")
    for _ in range(repeats):
        n, start = 0, time.perf_counter()
        while True:
            fn()
            n += 1
            elapsed = time.perf_counter() - start
            if elapsed >= min_time:
                break
        best = min(best, elapsed / n)
    return best


def bench_robot(name: str, batches: tuple[int, ...], min_time: float) -> list[dict[str, Any]]:
    import mujoco
    import pinocchio as pin
    import torch
    import yourdfpy

    model_entry = corpus.get(name)
    robot = model_entry.load()
    urdf = model_entry.urdf
    source = model_entry.model_source
    # Each engine's own model, driven directly (the adapter's classes: their fields).
    pin_model = cast(PinocchioModel, registry.get_engine("pinocchio").load(robot, source))
    mj_model = cast(MujocoModel, registry.get_engine("mujoco").load(robot, source))
    pk_model = cast(PytorchKinematicsModel, registry.get_engine("pytorch-kinematics").load(robot, source))
    yd_model = cast(YourdfpyModel, registry.get_engine("yourdfpy").load(robot, source))
    chain32 = __import__("pytorch_kinematics").build_chain_from_urdf(urdf.encode()).to(dtype=torch.float32)
    naive = yourdfpy.URDF.load(io.BytesIO(urdf.encode()), load_meshes=False, build_collision_scene_graph=False)
    # The naive yourdfpy way, once per robot, on distinct poses (the same pose repeated
    # would hit trimesh's cache): per pose it does not depend on B, and on the 241-link
    # chain it costs ~50 s per pose (a path walk per link), so one pose there.
    n_naive = 1 if len(robot.link_names) > 200 else SLOW_POSES
    naive_q, _ = robot.joint_values(robot.random_configuration(rng=1, batch_size=n_naive))
    cfgs = [np.array([naive_q[j][b, 0] for j in yd_model.actuated]) for b in range(n_naive)]

    def naive_loop() -> None:
        for cfg in cfgs:
            naive.update_cfg(cfg)
            for link in robot.link_names:
                naive.get_transform(link)

    naive_per_pose = best_time(naive_loop, 0.0, repeats=1, warm_up=False) / n_naive
    rows = []
    for B in batches:
        q = robot.random_configuration(rng=0, batch_size=B)
        values, _ = robot.joint_values(q)
        times: dict[str, float] = {}
        times["fkref"] = best_time(lambda: robot.fk(q), min_time) / B
        buffer = np.empty((B, len(robot.link_names), 4, 4))
        times["fkref out="] = best_time(lambda: robot.fk(q, out=buffer), min_time) / B
        source_array = np.ones_like(buffer)
        times["memory-write limit"] = best_time(lambda: np.copyto(buffer, source_array), min_time) / B

        q_pin = pin_model.to_engine(values, B)
        m, d = pin_model.model, pin_model.data

        def pin_loop() -> None:
            for b in range(B):
                pin.framesForwardKinematics(m, d, q_pin[b])

        times["pinocchio"] = best_time(pin_loop, min_time) / B

        qpos = mj_model.to_engine(values, B)
        mm, md = mj_model.model, mj_model.data

        def mj_loop() -> None:
            for b in range(B):
                md.qpos[:] = qpos[b]
                mujoco.mj_kinematics(mm, md)

        times["mujoco"] = best_time(mj_loop, min_time) / B

        th = np.zeros((B, len(pk_model.joint_order)))
        for i, joint in enumerate(pk_model.joint_order):
            th[:, i] = values[joint][:, 0]
        th64, th32 = torch.from_numpy(th), torch.from_numpy(th).to(torch.float32)
        with torch.no_grad():
            times["pytorch-kinematics float64"] = best_time(lambda: pk_model.chain.forward_kinematics(th64), min_time) / B
            times["pytorch-kinematics float32"] = best_time(lambda: chain32.forward_kinematics(th32), min_time) / B

        n_slow = min(B, SLOW_POSES)
        slow_values = {k: v[:n_slow] for k, v in values.items()}
        times["yourdfpy adapter"] = best_time(lambda: yd_model.link_poses(slow_values, n_slow), min_time) / n_slow
        times["yourdfpy per link"] = naive_per_pose
        rows.append({"robot": name, "links": len(robot.link_names), "dof": robot.nq, "batch": B,
                     "us_per_pose": {k: v * 1e6 for k, v in times.items()}})
        if name in GOAL_ROBOTS and B == GOAL_BATCH:  # the goals' ratios, with the four taking turns
            goal_ways = {"fkref": lambda: robot.fk(q), "fkref out=": lambda: robot.fk(q, out=buffer),
                         "memory-write limit": lambda: np.copyto(buffer, source_array), "pinocchio": pin_loop}
            goal_times = fk_threads.interleaved(goal_ways, seconds=max(3.0, 15 * min_time))
            rows[-1]["goal_us_per_pose"] = {k: v / B * 1e6 for k, v in goal_times.items()}
        print(f"  {name} B={B}: " + ", ".join(f"{k} {v * 1e6:.3g}" for k, v in times.items()), file=sys.stderr, flush=True)
    return rows


def bench_scaling(name: str, batches: tuple[int, ...], min_time: float) -> list[dict[str, Any]]:
    """fkref alone at large B: time per pose, and peak memory per pose and link."""
    import tracemalloc

    robot = corpus.get(name).load()
    rows = []
    for B in batches:
        q = robot.random_configuration(rng=0, batch_size=B)
        seconds = best_time(lambda: robot.fk(q), min_time, repeats=2) / B
        tracemalloc.start()
        robot.fk(q)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        rows.append({"robot": name, "batch": B, "us_per_pose": seconds * 1e6,
                     "peak_bytes_per_pose_link": peak / (B * len(robot.link_names))})
        print(f"  {name} B={B}: fkref {seconds * 1e6:.3g} us/pose, {peak / (B * len(robot.link_names)):.0f} B/(pose link)",
              file=sys.stderr, flush=True)
    return rows


def bench_adapters(name: str, batch: int, min_time: float) -> dict[str, Any]:
    """Every installed engine through its fkref adapter (`EngineModel.link_poses`: the
    configuration translated, the engine's FK, every link's pose read back), per pose,
    beside fkref's own batched FK, on the same poses. Engines that cost milliseconds per
    pose are timed on `SLOW_POSES` of them."""
    robot = corpus.get(name).load()
    source = corpus.get(name).model_source
    q = robot.random_configuration(rng=0, batch_size=batch)
    values, _ = robot.joint_values(q)
    times: dict[str, float | str] = {"fkref": best_time(lambda: robot.fk(q), min_time) * 1e6 / batch}
    for engine_name, engine in registry.available_engines().items():
        if isinstance(engine, str):
            continue
        try:
            model = engine.load(robot, source)
        except base.EngineError as exc:
            times[engine_name] = f"{type(exc).__name__}"
            continue
        first = time.perf_counter()
        model.link_poses({k: v[:1] for k, v in values.items()}, 1)
        n = batch if time.perf_counter() - first < 1e-3 else min(batch, SLOW_POSES)
        part = {k: v[:n] for k, v in values.items()}
        times[engine_name] = best_time(lambda: model.link_poses(part, n), min_time, repeats=2) * 1e6 / n
        print(f"  {name} adapter {engine_name}: {times[engine_name]:.3g} us/pose", file=sys.stderr, flush=True)
    return {"robot": name, "links": len(robot.link_names), "dof": robot.nq, "batch": batch, "us_per_pose": times}


def bench_corpus(jobs: int) -> dict[str, Any]:
    """Time `fkref corpus` (every robot, every installed engine, every quantity, 256
    poses), split engine/harness, and each engine's time inside its calls."""
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "fkref", "corpus", "--jobs", str(jobs), "--out", tmp],
                       check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wall = time.perf_counter() - start
        cases = json.loads((Path(tmp) / "timings.json").read_text())["cases"]
    return corpus_time.summarize({"cases": cases}, jobs, wall)


def table(rows: list[dict[str, Any]]) -> str:
    engines = [k for k in rows[0]["us_per_pose"] if k != "fkref"]
    head = "| model | B | fkref | " + " | ".join(engines) + " |"
    lines = [head, "|---|---|---|" + "---|" * len(engines)]
    for r in rows:
        t = r["us_per_pose"]
        cells = [f"{t[e]:.3g} ({t[e] / t['fkref']:.2g}x)" for e in engines]
        lines.append(f"| {r['robot']} ({r['dof']} dof, {r['links']} links) | {r['batch']:,} | {t['fkref']:.3g} | "
                     + " | ".join(cells) + " |")
    return "\n".join(lines)


def adapter_table(rows: list[dict[str, Any]]) -> str:
    engines = [k for k in rows[0]["us_per_pose"] if k != "fkref"]
    lines = ["| model | fkref | " + " | ".join(engines) + " |", "|---|---|" + "---|" * len(engines)]
    for r in rows:
        t = r["us_per_pose"]
        cells = [f"{t[e]:.3g} ({t[e] / t['fkref']:.2g}x)" if isinstance(t.get(e), float) else str(t.get(e, "-"))
                 for e in engines]
        lines.append(f"| {r['robot']} ({r['dof']} dof, {r['links']} links) | {t['fkref']:.3g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


GOAL_ROBOTS = ("panda", "talos_reduced")  # issue 15's goals are stated on these, at B = 10 000
GOAL_BATCH = 10_000


def goals(rows: list[dict[str, Any]]) -> str:
    """Issue 15's FK goals against this run: at least 3x Pinocchio per pose, and within
    1.5x of the memory-write limit, at B = 10 000 on panda and talos_reduced. The ratios
    are of medians over windows in which the four take turns (`fk_threads.interleaved`):
    the table's best-of-three times, each taken at its own moment, move with the
    machine's load (the limit by 2x from one run to the next on this machine)."""
    lines = []
    for r in rows:
        if r["robot"] not in GOAL_ROBOTS or r["batch"] != GOAL_BATCH:
            continue
        t = r["goal_us_per_pose"]
        speedup = t["pinocchio"] / t["fkref"]
        speedup_out = t["pinocchio"] / t["fkref out="]
        limit = t["fkref out="] / t["memory-write limit"]
        lines.append(f"- {r['robot']}, B = {GOAL_BATCH:,}: {speedup:.1f}x Pinocchio ({speedup_out:.1f}x with `out=`; "
                     f"goal 3x: {'met' if max(speedup, speedup_out) >= 3 else 'not met'}); `out=` at "
                     f"{limit:.2f}x the memory-write limit (goal at most 1.5x: {'met' if limit <= 1.5 else 'not met'})")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", nargs="*", default=list(ROBOTS))
    parser.add_argument("--batches", nargs="*", type=int, default=list(BATCHES))
    parser.add_argument("--min-time", type=float, default=0.2, help="seconds per repeat (default 0.2)")
    parser.add_argument("--corpus", action="store_true", help="also time a whole fkref corpus run")
    parser.add_argument("--adapters", action="store_true",
                        help="also time every installed engine through its adapter, at B = 100")
    parser.add_argument("--scaling", action="store_true", help="also time fkref on panda at B = 10 000 and 1 000 000")
    parser.add_argument("--jobs", type=int, default=2, help="workers for the corpus run (default 2)")
    parser.add_argument("--threads", action="store_true",
                        help="also the threads policy, quiet and with a busy core (benchmarks/fk_threads.py)")
    parser.add_argument("--json", type=Path, help="write the figures here")
    readme.add_doc_option(parser, "the tables")
    args = parser.parse_args(argv)
    blocks: dict[str, str] = {}
    rows = []
    for name in args.robots:
        rows += bench_robot(name, tuple(args.batches), args.min_time)
    result: dict[str, Any] = {
        "machine": {"cpu_count": __import__("os").cpu_count(), "platform": platform.platform(),
                    "python": platform.python_version(), "numpy": np.__version__},
        "fkref": fkref.__version__,
        "engines": {n: e.version() for n, e in registry.available_engines().items() if not isinstance(e, str)},
        "rows": rows,
    }
    print("Microseconds per pose (ratio: engine / fkref)\n")
    blocks["fk_speed"] = table(rows) + "\n\n" + goals(rows)
    print(blocks["fk_speed"])
    if args.scaling:
        result["scaling"] = scaling = bench_scaling("panda", (10_000, 1_000_000), args.min_time)
        print("\nfkref alone, panda: " + "; ".join(
            f"B = {r['batch']:,}: {r['us_per_pose']:.3g} us/pose, peak {r['peak_bytes_per_pose_link']:.0f} bytes per pose and link"
            for r in scaling))
    if args.adapters:
        result["adapters"] = rows_a = [bench_adapters(name, 100, args.min_time) for name in args.robots]
        print("\nEvery engine through its adapter, microseconds per pose (ratio: engine / fkref), B = 100:\n")
        blocks["fk_adapters"] = adapter_table(rows_a)
        print(blocks["fk_adapters"])
    if args.threads:
        result["threads"] = rows_t = fk_threads.measure(fk_threads.ROBOTS, fk_threads.BATCHES, 1.0)
        print("\nThe threads policy, microseconds per pose (benchmarks/fk_threads.py):\n")
        blocks["fk_threads"] = fk_threads.table(rows_t)
        print(blocks["fk_threads"])
    if args.corpus:
        result["corpus"] = c = bench_corpus(args.jobs)
        blocks["corpus_time"] = corpus_time.line(c)
        print("\n" + blocks["corpus_time"])
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    if args.doc:
        for name, text in blocks.items():
            readme.write_block(args.doc, name, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
