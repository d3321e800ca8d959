"""Runs cases in worker processes, so one engine crashing or hanging never stops a run.

Each robot x engine case runs in its own forked worker (at most ``jobs`` at a time).
A worker that dies (segfault, abort, ``os._exit``) is recorded as ``crashed`` with its
signal or exit code; one that outlives ``timeout`` is killed and recorded the same way.
Ctrl-C stops the run, kills the workers, and returns what was finished, marked
incomplete.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any

from .runner import CaseResult, run_case


@dataclass(frozen=True)
class CaseSpec:
    """What a worker needs to run one case: everything picklable, the URDF by path."""

    robot_path: str
    case_name: str
    engine: str
    floating_base: bool = False
    n_poses: int = 256
    seed: int = 0
    tolerance: Any = None


def _work(spec: CaseSpec, conn: Connection) -> None:
    from ..urdf import load_urdf

    # Engines' C++ parsers print warnings on stderr ("Unknown tag ..."); the result goes
    # back through the pipe, so the worker's stderr is dropped.
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 2)
    try:
        robot = load_urdf(spec.robot_path)
        if spec.floating_base:
            robot = robot.with_floating_base()
        with open(spec.robot_path, encoding="utf-8") as f:
            urdf = f.read()
        result = run_case(robot, urdf, spec.case_name, spec.engine, spec.n_poses, spec.seed, spec.tolerance)
        conn.send(("ok", result.to_json()))
    except BaseException as exc:  # noqa: BLE001 - everything a worker meets goes back as data
        last = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
        where = f" at {last[0].filename}:{last[0].lineno}" if last else ""
        conn.send(("error", f"{type(exc).__name__}: {' '.join(str(exc).split())[:200]}{where}"))
    finally:
        conn.close()


def _preload_engines(names: set[str]) -> None:
    """Import the engines once in the parent, so forked workers start with them loaded."""
    import adapters

    for name in sorted(names):
        try:
            adapters.get_engine(name)
        except adapters.EngineUnavailable:
            pass  # the worker reports it


def _death_reason(exitcode: int | None) -> str:
    if exitcode is None:
        return "worker vanished"
    if exitcode < 0:
        try:
            return f"worker killed by signal {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"worker killed by signal {-exitcode}"
    return f"worker exited with status {exitcode} before reporting"


def _crashed(spec: CaseSpec, reason: str, seconds: float) -> CaseResult:
    return CaseResult(spec.case_name, spec.engine, "crashed", reason=reason,
                      floating_base=spec.floating_base, total_time_s=seconds)


def run_isolated(
    specs: Sequence[CaseSpec],
    jobs: int = 1,
    timeout: float = 600.0,
    on_result: Callable[[CaseResult, int, int], None] | None = None,
) -> tuple[list[CaseResult], bool]:
    """Run every case in a worker; return the results (in ``specs`` order) and whether
    the run completed (False after Ctrl-C)."""
    ctx = mp.get_context("fork")
    _preload_engines({spec.engine for spec in specs})  # else every worker imports torch anew
    pending = list(enumerate(specs))
    running: dict[Connection, tuple[int, CaseSpec, Any, float]] = {}
    results: dict[int, CaseResult] = {}
    complete = True
    try:
        while pending or running:
            while pending and len(running) < max(1, jobs):
                index, spec = pending.pop(0)
                parent, child = ctx.Pipe(duplex=False)
                process = ctx.Process(target=_work, args=(spec, child), daemon=True)
                process.start()
                child.close()
                running[parent] = (index, spec, process, time.monotonic())
            ready = wait(list(running), timeout=0.2)
            now = time.monotonic()
            for conn in list(running):
                index, spec, process, started = running[conn]
                result = None
                if conn in ready:
                    try:
                        kind, payload = conn.recv()
                        result = (CaseResult.from_json(payload) if kind == "ok"
                                  else _crashed(spec, f"raised {payload}", now - started))
                    except EOFError:  # died without a word: segfault, abort, os._exit
                        process.join(5)
                        result = _crashed(spec, _death_reason(process.exitcode), now - started)
                elif now - started > timeout:
                    process.kill()
                    result = _crashed(spec, f"timed out after {timeout:g} s (killed)", now - started)
                if result is not None:
                    process.join(5)
                    conn.close()
                    del running[conn]
                    results[index] = result
                    if on_result is not None:
                        on_result(result, len(results), len(specs))
    except KeyboardInterrupt:
        complete = False
        for conn, (_, _, process, _) in running.items():
            process.kill()
            conn.close()
    return [results[i] for i in sorted(results)], complete
