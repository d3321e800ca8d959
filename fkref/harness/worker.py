"""A worker process and its wire protocol, the one module both sides import: the pool
that starts workers (`fkref.harness.pool`) and the engine server that forks them
(`fkref.harness.server`).

The parent sends a `CaseSpec` at a time (None: stop); the worker answers
``("ok", [CaseResult JSON, ...])`` or ``("fkref_error", reason)``. A worker exits when
its parent does (`_die_with_parent`), runs in the caller's environment and folder, with
``threads`` threads, its standard streams dropped, and its own alarm.
"""

from __future__ import annotations

import ctypes
import os
import signal
import threading
from dataclasses import dataclass
from multiprocessing.connection import Connection
from typing import TYPE_CHECKING, Any

from fkref.engines.status import Status
from fkref.harness.quantities import QUANTITIES
from fkref.harness.runner import CaseResult, exception_line, run_case
from fkref.readers.source import ModelSource

if TYPE_CHECKING:
    import numpy as np

    from fkref.engines.tolerances import Tolerance

__all__ = ["CaseSpec", "per_quantity", "fkref_error", "serve"]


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


def per_quantity(spec: CaseSpec, status: Status, reason: str, seconds: float) -> list[CaseResult]:
    """The same status for every quantity of a case that never reported."""
    return [CaseResult(spec.case_name, spec.engine, status, reason=reason, quantity=quantity,
                       format=spec.source.format, floating_base=spec.floating_base, total_time_s=seconds)
            for quantity in spec.quantities]


# The first message of every worker, before any case: one that dies before sending it
# never started, which is fkref's failure (or the caller's script's), not the engine's.
READY = ("ready", None)


def fkref_error(spec: CaseSpec, reason: str, seconds: float = 0.0) -> list[CaseResult]:
    return per_quantity(spec, Status.FKREF_ERROR, reason, seconds)


def _run_one(spec: CaseSpec) -> tuple[str, Any]:
    from fkref.engines import registry
    from fkref.engines.registry import finding_for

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
        return ("fkref_error", f"fkref failed in the worker: {exception_line(exc)}")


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


def serve(conn: Connection, lifeline: Connection, threads: int, workdir: str, alarm_s: int,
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
    try:
        conn.send(READY)  # the worker started: a death from now on is its case's
    except (BrokenPipeError, OSError):
        return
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
