"""Runs cases in worker processes, so one engine crashing or hanging never stops a run.

Each robot x engine case runs in a worker process (at most ``jobs`` at a time), forked
from a clean server process that imported fkref once (multiprocessing's "forkserver"):
cheap to start, and safe even when the calling process has already run an engine's
thread pool (forking a process after OpenMP ran can hang the child). Each worker
imports its engines itself, in parallel with the other workers.

- A worker that dies (segfault, abort, ``os._exit``) is recorded as ``crashed`` with its
  signal or exit code; one that outlives ``timeout`` is killed and recorded the same way.
  The worker also arms its own alarm (``timeout`` plus a grace period, the default
  action of SIGALRM kills it), so the timeout holds even if the parent is stopped.
- Workers die with their parent: a watchdog thread reads EOF on a pipe only the parent
  writes, and a parent-death signal (Linux ``prctl``) covers the server, so ``kill -9``
  of fkref leaves no worker computing.
- Each worker gets ``cores // jobs`` threads for the compiled FK and for torch, so jobs
  and threads never multiply past the machine's cores.
- Workers run in a private temporary folder: engines that write log files into the
  working directory (MuJoCo's ``MUJOCO_LOG.TXT``) leave nothing in the user's.
- SIGINT and SIGTERM (inside `interrupts_raise`) stop the run, kill the workers, and
  return what was finished, marked incomplete with the signal's name.
- When an engine server runs for this environment (``fkref serve``, `fkref.harness.server`),
  the workers are forked from it instead, its engines already imported; everything else
  above holds the same.
The model is sent to every worker as the bytes read once by the parent (`ModelSource`),
so standard input and process substitution work, and every worker reads the same text.
"""

from __future__ import annotations

import contextlib
import ctypes
import multiprocessing as mp
import os
import signal
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace
from multiprocessing.connection import Connection, wait
from typing import TYPE_CHECKING, Any

from fkref.engines.status import Status
from fkref.harness.quantities import QUANTITIES
from fkref.harness.runner import CaseResult, _one_line, run_case
from fkref.kinematics.threads import usable_cores
from fkref.readers.source import ModelSource

if TYPE_CHECKING:
    import numpy as np

    from fkref.engines.tolerances import Tolerance

__all__ = ["CaseSpec", "RunOutcome", "Interrupted", "interrupts_raise", "run_isolated", "threads_per_worker"]

_ALARM_GRACE_S = 30  # the worker's own alarm fires this long after the parent's timeout


@dataclass(frozen=True)
class CaseSpec:
    """What a worker needs to run one case: everything picklable, the model as bytes."""

    source: ModelSource
    case_name: str
    engine: str
    floating_base: bool = False
    n_poses: int = 256
    seed: int = 0
    tolerance: Tolerance | None = None
    use_findings: bool = True  # the registry's recorded findings apply (corpus), or none (check)
    quantities: tuple[str, ...] = QUANTITIES  # one result each
    engine_entry: tuple[str, str] | None = None  # (module, class) from registry.ENGINES, set by run_isolated
    # The user's own poses (check --trajectory), compared after the edge and random ones.
    extra_poses: dict[str, np.ndarray] | None = None


@dataclass(frozen=True)
class RunOutcome:
    results: list[CaseResult]  # in the specs' order, one per quantity; fewer when interrupted
    complete: bool
    interrupted: str | None = None  # "SIGINT" or "SIGTERM"
    engine_server: int | None = None  # the pid of the engine server that forked the workers, if one did


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived (see `interrupts_raise`); like KeyboardInterrupt, not an Exception."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum
        self.name = signal.Signals(signum).name


@contextlib.contextmanager
def interrupts_raise() -> Iterator[None]:
    """Within the block, SIGINT and SIGTERM raise `Interrupted` (restored afterwards)."""

    def handler(signum: int, frame: Any) -> None:
        raise Interrupted(signum)

    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def threads_per_worker(jobs: int) -> int:
    """Threads each worker may use so that ``jobs`` workers fill the cores, no more."""
    return max(1, usable_cores() // max(1, jobs))


def _per_quantity(spec: CaseSpec, status: Status, reason: str, seconds: float) -> list[CaseResult]:
    """The same status for every quantity of a case that never reported."""
    return [CaseResult(spec.case_name, spec.engine, status, reason=reason, quantity=quantity,
                       format=spec.source.format, floating_base=spec.floating_base, total_time_s=seconds)
            for quantity in spec.quantities]


def _fkref_error(spec: CaseSpec, reason: str, seconds: float = 0.0) -> list[CaseResult]:
    return _per_quantity(spec, Status.FKREF_ERROR, reason, seconds)


def _run_one(spec: CaseSpec) -> tuple[str, Any]:
    from fkref.engines import registry
    from fkref.engines.findings import finding_for

    if spec.engine_entry is not None:  # the caller's registry, which may name extra engines
        registry.ENGINES[spec.engine] = spec.engine_entry
    try:
        robot = spec.source.load()
        if spec.floating_base:
            robot = robot.with_floating_base()
        findings = {q: finding_for(spec.engine, spec.case_name, q) for q in spec.quantities} if spec.use_findings else {}
        results = run_case(robot, spec.source, spec.case_name, spec.engine, spec.n_poses, spec.seed,
                           spec.tolerance, findings=findings, quantities=spec.quantities,
                           extra_poses=spec.extra_poses)
        return ("ok", [result.to_json() for result in results])
    except Exception as exc:  # noqa: BLE001 - run_case keeps the engine's failures: what escapes is fkref's
        return ("fkref_error", f"fkref failed in the worker: {_one_line(exc)}")


def _die_with_parent(lifeline: Connection) -> None:
    """Exit when the parent is gone: a watchdog thread waits on a pipe whose only writer
    is the parent, so it reads EOF the moment the parent dies (even before anyone reaps
    it; a pid check would see the zombie as alive). The forkserver cannot serve instead:
    every worker holds its keep-alive pipe, so it outlives the parent as long as they do.
    A parent-death signal covers the server itself being killed."""
    try:
        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):  # not Linux: the watchdog alone
        pass

    def watchdog() -> None:
        try:
            while True:
                lifeline.recv_bytes()
        except (EOFError, OSError):
            os._exit(1)

    threading.Thread(target=watchdog, name="fkref-watchdog", daemon=True).start()


def _limit_threads(threads: int) -> None:
    # Engines imported later read these at import (torch's intra-op pool, OpenMP).
    for variable in ("OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[variable] = str(threads)
    try:
        import numba

        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))  # type: ignore[attr-defined]
    except ImportError:
        pass
    import sys

    if "torch" in sys.modules:  # already imported (it reads the variables above only at import)
        sys.modules["torch"].set_num_threads(threads)


def _serve(conn: Connection, lifeline: Connection, threads: int, workdir: str, alarm_s: int,
           environ: dict[str, str]) -> None:
    """A worker: run the cases it is sent, one at a time, until told to stop (None), in
    ``environ``, the caller's environment when it started the worker (the forkserver's
    own is the one it had when it started)."""
    _die_with_parent(lifeline)
    os.environ.clear()
    os.environ.update(environ)
    # Engines' C++ parsers print warnings on stderr ("Unknown tag ...") and banners on
    # stdout (pybullet's build time); results go back through the pipe, so the worker's
    # standard streams are dropped, whichever terminal its server was started from.
    devnull = os.open(os.devnull, os.O_RDWR)
    for stream in (0, 1, 2):
        os.dup2(devnull, stream)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGALRM, signal.SIG_DFL)  # the default action ends the process
    os.chdir(workdir)
    _limit_threads(threads)
    while True:
        try:
            spec = conn.recv()
        except (EOFError, OSError):  # the parent is gone
            return
        if spec is None:
            return
        signal.alarm(alarm_s)
        outcome = _run_one(spec)
        signal.alarm(0)
        try:
            conn.send(outcome)
        except (BrokenPipeError, OSError):
            return


def _context(engines: Sequence[str]) -> Any:
    """The forkserver context, its server preloaded with fkref, its compiled kernels
    (`fkref.harness.warm`) and the adapters of this run. Not the engines: each worker
    imports those it runs when it first runs them, so that with several workers the
    imports (seconds each: torch, Robotics Toolbox) happen in parallel instead of one
    after another before any case starts. The server starts with the first run of a
    process; later runs share it."""
    from fkref.engines import registry

    preload = [__name__, "fkref.harness.warm"]
    preload += [registry.ENGINES.get(name, ("", ""))[0] for name in dict.fromkeys(engines)]
    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload([m for m in preload if m])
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


def _crashed(spec: CaseSpec, reason: str, seconds: float) -> list[CaseResult]:
    return _per_quantity(spec, Status.CRASHED, reason, seconds)


@dataclass
class _Worker:
    process: Any
    conn: Connection
    lifeline: Connection  # the parent's end: the worker exits when it closes (see _die_with_parent)
    case: tuple[int, CaseSpec] | None = None
    started: float = 0.0


def run_isolated(
    specs: Sequence[CaseSpec],
    jobs: int = 1,
    timeout: float = 600.0,
    on_result: Callable[[CaseResult, int, int], None] | None = None,
    threads: int | None = None,
    use_server: bool = True,
) -> RunOutcome:
    """Run every case in a worker; return the results (in ``specs`` order, one per
    quantity of each), whether the run completed, and the signal that interrupted it
    (SIGINT as KeyboardInterrupt too). ``on_result`` gets each result, the number of
    results so far and the number planned. ``threads``: each worker's (default: the
    cores shared among the jobs, `threads_per_worker`).

    Workers are reused from case to case (engines warm up once per worker); one that
    dies or hangs is recorded against its case and replaced. ``use_server``: fork them
    from a running engine server that matches this process (`server.find_server`),
    else (or when it cannot be reached) from this run's own forkserver.
    """
    from fkref.engines import registry
    from fkref.harness import server as engine_server

    ctx = _context([spec.engine for spec in specs])
    served = engine_server.find_server() if use_server and specs else None
    served_pid: int | None = None
    pending = [(i, replace(spec, engine_entry=spec.engine_entry or registry.ENGINES.get(spec.engine)))
               for i, spec in enumerate(specs)]
    results: dict[int, list[CaseResult]] = {}
    planned = sum(len(spec.quantities) for spec in specs)
    done = 0
    workers: list[_Worker] = []
    threads = threads_per_worker(jobs) if threads is None else max(1, threads)
    alarm_s = int(timeout) + _ALARM_GRACE_S

    def spawn(workdir: str) -> _Worker:
        nonlocal served, served_pid
        parent, child = ctx.Pipe(duplex=True)
        life_r, life_w = ctx.Pipe(duplex=False)
        environ = dict(os.environ)
        process: Any = None
        if served is not None:
            try:
                process = served.start_worker(child, life_r, threads, workdir, alarm_s, environ)
                served_pid = served.pid
            except (OSError, engine_server.ServerError):  # gone since: this run's own workers from now on
                served = None
        if process is None:
            process = ctx.Process(target=_serve, args=(child, life_r, threads, workdir, alarm_s, environ), daemon=True)
            process.start()
        child.close()
        life_r.close()
        return _Worker(process, parent, life_w)

    def finish(worker: _Worker, case_results: list[CaseResult]) -> None:
        nonlocal done
        assert worker.case is not None
        results[worker.case[0]] = case_results
        worker.case = None
        for result in case_results:
            done += 1
            if on_result is not None:
                on_result(result, done, planned)

    complete, interrupted = True, None
    with tempfile.TemporaryDirectory(prefix="fkref-workers-") as workdir:
        try:
            workers = [spawn(workdir) for _ in range(min(max(1, jobs), len(pending)))]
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
                        except (EOFError, OSError):  # died without a word: segfault, abort, os._exit
                            worker.process.join(5)
                            finish(worker, _crashed(spec, _death_reason(worker.process.exitcode), now - worker.started))
                            worker.conn.close()
                            worker.lifeline.close()
                            workers[i] = spawn(workdir)
                            continue
                        finish(worker, [CaseResult.from_json(r) for r in payload] if kind == "ok"
                               else _fkref_error(spec, payload, now - worker.started))
                    elif now - worker.started > timeout:
                        worker.process.kill()
                        worker.process.join(5)
                        finish(worker, _crashed(spec, f"timed out after {timeout:g} s (killed)", now - worker.started))
                        worker.conn.close()
                        worker.lifeline.close()
                        workers[i] = spawn(workdir)
        except KeyboardInterrupt:
            complete, interrupted = False, "SIGINT"
        except Interrupted as exc:
            complete, interrupted = False, exc.name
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
                if worker.process.is_alive():
                    worker.process.kill()
                    worker.process.join(5)
                worker.conn.close()
                worker.lifeline.close()
    return RunOutcome([r for i in sorted(results) for r in results[i]], complete, interrupted,
                      engine_server=served_pid)
