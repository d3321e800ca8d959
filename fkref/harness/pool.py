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
import multiprocessing as mp
import os
import signal
import tempfile
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace
from multiprocessing.connection import Connection, wait
from typing import TYPE_CHECKING, Any

from fkref.engines.status import Status
from fkref.harness.runner import CaseResult
from fkref.harness.worker import READY, CaseSpec, fkref_error, per_quantity, serve
from fkref.kinematics.threads import usable_cores

if TYPE_CHECKING:

    pass

__all__ = ["RunOutcome", "crashed", "Interrupted", "interrupts_raise", "run_isolated", "threads_per_worker"]

_ALARM_GRACE_S = 30  # the worker's own alarm fires this long after the parent's timeout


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


# Why a worker may not start: multiprocessing's forkserver imports the calling script
# again, so it must guard its work and be a file.
_START_HINT = ("the engine is not to blame. A Python script that runs fkref must be a file (not standard input) "
               "and guard its work with `if __name__ == \"__main__\":`")


def _death_reason(exitcode: int | None) -> str:
    if exitcode is None:
        return "worker vanished"
    if exitcode < 0:
        try:
            return f"worker killed by signal {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"worker killed by signal {-exitcode}"
    return f"worker exited with status {exitcode} before reporting"


def crashed(spec: CaseSpec, reason: str, seconds: float) -> list[CaseResult]:
    return per_quantity(spec, Status.CRASHED, reason, seconds)


@dataclass
class _Worker:
    process: Any
    conn: Connection
    lifeline: Connection  # the parent's end: the worker exits when it closes (see _die_with_parent)
    case: tuple[int, CaseSpec] | None = None
    started: float = 0.0
    ready: bool = False  # it sent worker.READY: it started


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
            process = ctx.Process(target=serve, args=(child, life_r, threads, workdir, alarm_s, environ), daemon=True)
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

    def respawn(i: int, workdir: str) -> None:
        """Close worker ``i``'s pipes and start another in its place."""
        workers[i].conn.close()
        workers[i].lifeline.close()
        workers[i] = spawn(workdir)

    complete, interrupted = True, None
    with tempfile.TemporaryDirectory(prefix="fkref-workers-") as workdir:
        try:
            workers = [spawn(workdir) for _ in range(min(max(1, jobs), len(pending)))]
            while pending or any(w.case for w in workers):
                for i, worker in enumerate(workers):
                    if worker.case is None and pending:
                        try:
                            worker.conn.send(pending[0][1])
                        except OSError:  # an idle worker gone (its engine server stopped): not the case's doing
                            respawn(i, workdir)
                            continue
                        worker.case = pending.pop(0)
                        worker.started = time.monotonic()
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
                            if not worker.ready:  # it never started: fkref's failure (or the calling script's)
                                finish(worker, fkref_error(spec, f"a worker process could not start "
                                                                 f"({_death_reason(worker.process.exitcode)}); "
                                                                 f"{_START_HINT}", now - worker.started))
                            elif getattr(worker.process, "server_gone", False):  # fkref's failure, not the engine's
                                served = None  # this run's own workers from now on
                                finish(worker, fkref_error(spec, f"the engine server (pid {served_pid}, fkref serve) "
                                                                 "stopped during this case, and its worker with it; "
                                                                 "the engine is not to blame (run it again)",
                                                           now - worker.started))
                            else:
                                finish(worker, crashed(spec, _death_reason(worker.process.exitcode),
                                                       now - worker.started))
                            respawn(i, workdir)
                            continue
                        if (kind, payload) == READY:
                            worker.ready = True
                            continue
                        finish(worker, [CaseResult.from_json(r) for r in payload] if kind == "ok"
                               else fkref_error(spec, payload, now - worker.started))
                    elif now - worker.started > timeout:
                        worker.process.kill()
                        worker.process.join(5)
                        finish(worker, crashed(spec, f"timed out after {timeout:g} s (killed)", now - worker.started)
                               if worker.ready else fkref_error(spec, f"a worker process did not start in {timeout:g} s "
                                                                      f"(killed); {_START_HINT}", now - worker.started))
                        respawn(i, workdir)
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
