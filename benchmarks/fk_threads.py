"""The compiled FK's threads policy, quiet and with one core busy.

    python -m benchmarks.fk_threads

`fkref.kinematics.threads.parallel_worth_it` runs a call on one thread below
`fkref.kinematics.threads.PARALLEL_MIN_WORK` (poses x joint steps) and on numba's threads above.
The goal (issue 15): at every batch size, a busy core never makes a call more than 1.5x
slower than the single-threaded path. For each robot and B this times ``robot.fk(q,
out=buffer)`` three ways, with the policy forced to one thread, forced to every thread,
and as chosen, first on a quiet machine and then with another process spinning on one
core (a ``while True`` loop, started here). Each figure is the median, over 15 short
windows, of the mean time per call in a window (not the best call: a thread the
scheduler leaves waiting shows in a window's mean); the three ways take turns window by
window, so a change in the machine's load falls on all three.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from functools import partial
from typing import Any

import numpy as np

from fkref import corpus
from fkref.kinematics import threads

ROBOTS = ("panda", "talos_reduced")
BATCHES = (1, 10, 100, 1_000, 10_000)
WAYS = {"one thread": 1 << 62, "every thread": 0, "policy": threads.PARALLEL_MIN_WORK}  # the threshold of each
GOAL = 1.5  # policy with a busy core / one thread with a busy core


def interleaved(fns: dict[str, Callable[[], Any]], seconds: float, rounds: int = 15) -> dict[str, float]:
    """Median over ``rounds`` of each function's mean seconds per call in a window of
    ``seconds / rounds``, the functions taking turns window by window (so that a change
    in the machine's load falls on all of them, not on whichever ran then)."""
    windows: dict[str, list[float]] = {name: [] for name in fns}
    for fn in fns.values():
        fn()  # warm up: compile, first touch
    for _ in range(rounds):
        for name, fn in fns.items():
            n, start = 0, time.perf_counter()
            while True:
                fn()
                n += 1
                elapsed = time.perf_counter() - start
                if elapsed >= seconds / rounds:
                    break
            windows[name].append(elapsed / n)
    return {name: statistics.median(ts) for name, ts in windows.items()}


@contextmanager
def busy_core() -> Iterator[None]:
    """Another process spinning on a core for the duration."""
    spinner = subprocess.Popen([sys.executable, "-c", "while True: pass"])
    time.sleep(0.3)  # let it reach the scheduler's steady state
    try:
        yield
    finally:
        spinner.kill()
        spinner.wait()


def measure(names: tuple[str, ...], batches: tuple[int, ...], seconds: float) -> list[dict[str, Any]]:
    setups = []
    for name in names:
        robot = corpus.get(name).load()
        for B in batches:
            q = robot.random_configuration(rng=0, batch_size=B)
            buffer = np.empty((B, len(robot.link_names), 4, 4))
            setups.append((name, len(robot.link_names), B, robot, q, buffer))
    rows: dict[tuple[str, int], dict[str, Any]] = {(name, B): {"robot": name, "links": links, "batch": B}
                                                   for name, links, B, *_ in setups}
    saved = threads.PARALLEL_MIN_WORK
    try:
        for condition, context in (("quiet", _nothing), ("busy", busy_core)):
            with context():
                for name, _, B, robot, q, buffer in setups:
                    def call(threshold: int, robot: Any = robot, q: Any = q, buffer: Any = buffer) -> None:
                        threads.PARALLEL_MIN_WORK = threshold
                        robot.fk(q, out=buffer)

                    times = interleaved({way: partial(call, threshold) for way, threshold in WAYS.items()}, seconds)
                    for way, t in times.items():
                        rows[(name, B)][f"{condition}: {way}"] = t / B * 1e6
                    print(f"  {condition} {name} B={B}: " + ", ".join(
                        f"{w} {rows[(name, B)][f'{condition}: {w}']:.3g}" for w in WAYS), file=sys.stderr, flush=True)
    finally:
        threads.PARALLEL_MIN_WORK = saved
    for row in rows.values():
        row["busy ratio"] = row["busy: policy"] / row["busy: one thread"]
    return list(rows.values())


@contextmanager
def _nothing() -> Iterator[None]:
    yield


def table(rows: list[dict[str, Any]]) -> str:
    cols = [f"{c}: {w}" for c in ("quiet", "busy") for w in WAYS]
    lines = ["| model | B | " + " | ".join(cols) + " | busy: policy / one thread |",
             "|---|---|" + "---|" * (len(cols) + 1)]
    for r in rows:
        lines.append(f"| {r['robot']} ({r['links']} links) | {r['batch']:,} | "
                     + " | ".join(f"{r[c]:.3g}" for c in cols) + f" | {r['busy ratio']:.2f}x |")
    worst = max(rows, key=lambda r: r["busy ratio"])
    lines.append("")
    lines.append(f"Worst busy ratio {worst['busy ratio']:.2f}x ({worst['robot']}, B = {worst['batch']:,}); "
                 f"goal at most {GOAL}x: {'met' if worst['busy ratio'] <= GOAL else 'not met'}.")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robots", nargs="*", default=list(ROBOTS))
    parser.add_argument("--batches", nargs="*", type=int, default=list(BATCHES))
    parser.add_argument("--seconds", type=float, default=1.0, help="seconds per figure, all windows (default 1)")
    args = parser.parse_args(argv)
    print("Microseconds per pose, robot.fk(q, out=buffer)\n")
    print(table(measure(tuple(args.robots), tuple(args.batches), args.seconds)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
