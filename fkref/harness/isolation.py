"""Runs cases in worker processes, so one engine crashing or hanging never stops a run.

Each robot x engine case runs in its own worker process (at most ``jobs`` at a time),
forked from a clean server process that imported the engines once (multiprocessing's
"forkserver"): cheap to start, and safe even when the calling process has already run
an engine's thread pool (forking a process after OpenMP ran can hang the child).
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
    engine_entry: tuple[str, str] | None = None  # (module, class) from adapters.ENGINES, set by run_isolated


def _run_one(spec: CaseSpec) -> tuple[str, Any]:
    import adapters

    from ..urdf import load_urdf

    if spec.engine_entry is not None:  # the caller's registry, which may name extra engines
        adapters.ENGINES[spec.engine] = spec.engine_entry
    try:
        robot = load_urdf(spec.robot_path)
        if spec.floating_base:
            robot = robot.with_floating_base()
        with open(spec.robot_path, encoding="utf-8") as f:
            urdf = f.read()
        result = run_case(robot, urdf, spec.case_name, spec.engine, spec.n_poses, spec.seed, spec.tolerance)
        return ("ok", result.to_json())
    except Exception as exc:  # noqa: BLE001 - everything a case meets goes back as data
        last = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
        where = f" at {last[0].filename}:{last[0].lineno}" if last else ""
        return ("error", f"{type(exc).__name__}: {' '.join(str(exc).split())[:200]}{where}")


def _serve(conn: Connection) -> None:
    """A worker: run the cases it is sent, one at a time, until told to stop (None)."""
    # Engines' C++ parsers print warnings on stderr ("Unknown tag ..."); results go back
    # through the pipe, so the worker's stderr is dropped.
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 2)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    try:  # the workers already use every core: one thread each for the reference FK
        import numba

        numba.set_num_threads(1)
    except ImportError:
        pass
    while True:
        spec = conn.recv()
        if spec is None:
            return
        conn.send(_run_one(spec))


def _context() -> Any:
    """The forkserver context, its server preloaded with fkref and every known engine."""
    import adapters

    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload([__name__] + [module for module, _ in adapters.ENGINES.values()])
    return ctx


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


@dataclass
class _Worker:
    process: Any
    conn: Connection
    case: tuple[int, CaseSpec] | None = None
    started: float = 0.0


def run_isolated(
    specs: Sequence[CaseSpec],
    jobs: int = 1,
    timeout: float = 600.0,
    on_result: Callable[[CaseResult, int, int], None] | None = None,
) -> tuple[list[CaseResult], bool]:
    """Run every case in a worker; return the results (in ``specs`` order) and whether
    the run completed (False after Ctrl-C).

    Workers are reused from case to case (engines warm up once per worker); one that
    dies or hangs is recorded against its case and replaced.
    """
    import dataclasses

    import adapters

    ctx = _context()
    pending = [
        (i, dataclasses.replace(spec, engine_entry=adapters.ENGINES.get(spec.engine))) for i, spec in enumerate(specs)
    ]
    results: dict[int, CaseResult] = {}
    workers: list[_Worker] = []

    def spawn() -> _Worker:
        parent, child = ctx.Pipe(duplex=True)
        process = ctx.Process(target=_serve, args=(child,), daemon=True)
        process.start()
        child.close()
        return _Worker(process, parent)

    def finish(worker: _Worker, result: CaseResult) -> None:
        assert worker.case is not None
        results[worker.case[0]] = result
        worker.case = None
        if on_result is not None:
            on_result(result, len(results), len(specs))

    complete = True
    try:
        workers = [spawn() for _ in range(min(max(1, jobs), len(pending)))]
        while pending or any(w.case for w in workers):
            for worker in workers:
                if worker.case is None and pending:
                    worker.case = pending.pop(0)
                    worker.started = time.monotonic()
                    worker.conn.send(worker.case[1])
            busy = [w for w in workers if w.case is not None]
            ready = wait([w.conn for w in busy], timeout=0.2)
            now = time.monotonic()
            for i, worker in enumerate(workers):
                if worker.case is None:
                    continue
                spec = worker.case[1]
                if worker.conn in ready:
                    try:
                        kind, payload = worker.conn.recv()
                    except EOFError:  # died without a word: segfault, abort, os._exit
                        worker.process.join(5)
                        finish(worker, _crashed(spec, _death_reason(worker.process.exitcode), now - worker.started))
                        worker.conn.close()
                        workers[i] = spawn()
                        continue
                    finish(worker, CaseResult.from_json(payload) if kind == "ok"
                           else _crashed(spec, f"raised {payload}", now - worker.started))
                elif now - worker.started > timeout:
                    worker.process.kill()
                    worker.process.join(5)
                    finish(worker, _crashed(spec, f"timed out after {timeout:g} s (killed)", now - worker.started))
                    worker.conn.close()
                    workers[i] = spawn()
    except KeyboardInterrupt:
        complete = False
    finally:
        for worker in workers:
            if worker.case is None and worker.process.is_alive():
                try:
                    worker.conn.send(None)
                except OSError:
                    pass
            else:
                worker.process.kill()
        for worker in workers:
            worker.process.join(5)
            worker.conn.close()
    return [results[i] for i in sorted(results)], complete
