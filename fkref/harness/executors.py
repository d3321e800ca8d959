"""Runs a corpus on any `concurrent.futures` executor: a thread pool, a process pool, or
a Dask cluster (``Client.get_executor()``), so thousands of models x engine versions
scale out on a cluster a team already runs rather than on a pool of fkref's own.

A corpus is independent cases, so a task is a few cases of one engine (`CHUNK`). The
task does not run them itself: it calls `run_isolated` on them inside the executor's
worker, so an engine that segfaults or hangs is recorded as ``crashed`` (and killed
after ``timeout``) on every node exactly as on one machine, the executor's worker
survives it, and the task's worker imports its engine once for all its cases.

- A task whose future raises (the executor's worker itself died: ``BrokenProcessPool``,
  Dask's ``KilledWorker``, a cancelled future...) is recorded as ``crashed`` for each
  quantity of its cases; the run goes on.
- Daemonic worker processes (Dask's nanny workers by default) may not start children, so
  the isolation cannot run there: one probe task finds out up front and `ExecutorError`
  says what to change. Cases never run without isolation.
- An interrupt (KeyboardInterrupt, or `Interrupted` inside `interrupts_raise`) cancels the
  tasks that have not started and returns what finished, marked incomplete. Tasks already
  running finish in the executor (Dask drops their results); the executor is the
  caller's to shut down.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import multiprocessing as mp
from collections.abc import Callable, Iterator, Sequence
from dataclasses import replace
from typing import Any

from fkref.errors import FkrefError
from fkref.harness.pool import Interrupted, RunOutcome, crashed, run_isolated
from fkref.harness.runner import CaseResult, exception_line
from fkref.harness.worker import CaseSpec

__all__ = ["ExecutorError", "run_on_executor", "dask_executor"]

_DASK_DAEMON_FIX = ('call dask.config.set({"distributed.worker.daemon": False}) before the cluster starts, or set '
                    "distributed.worker.daemon: false in its config (DASK_DISTRIBUTED__WORKER__DAEMON=False in the "
                    "environment of `dask worker`)")


class ExecutorError(FkrefError):
    """The executor cannot run isolated cases (its workers are daemonic), Dask is
    missing, or its scheduler cannot be reached: one line, saying what to do."""


def _daemonic() -> bool:
    """Whether this process may not start children (multiprocessing's own test)."""
    return bool(mp.current_process().daemon)


def _in_dask_worker() -> bool:
    try:
        from distributed import get_worker

        get_worker()
        return True
    except (ImportError, ValueError):  # ValueError: not in a Dask worker
        return False


def _daemonic_message(dask: bool) -> str:
    what = "the Dask workers" if dask else "the executor's workers"
    fix = _DASK_DAEMON_FIX if dask else "use non-daemonic workers (a thread pool, a process pool)"
    return f"fkref: {what} are daemonic processes, which cannot start the process each case is isolated in; {fix}"


CHUNK = 8  # cases per task: one worker runs them one after another, its engine imported once


def _isolated_cases(specs: Sequence[CaseSpec], timeout: float) -> list[dict[str, Any]]:
    """One task: its cases, one engine's, in one worker of this node's own (reused from
    case to case, so the engine is imported once a task), as plain data (JSON-able
    dicts travel through every executor's serialization). One thread per case worker:
    the executor spreads the cases over the cores already."""
    if _daemonic():  # a heterogeneous cluster may have such workers beyond the probe's
        raise ExecutorError(_daemonic_message(_in_dask_worker()))
    outcome = run_isolated(specs, jobs=1, timeout=timeout, threads=1)
    if not outcome.complete:  # the node was told to stop (SIGTERM): the caller records the task's cases
        raise RuntimeError(f"interrupted on the executor's worker ({outcome.interrupted})")
    return [result.to_json() for result in outcome.results]


def _tasks(specs: Sequence[CaseSpec], chunk: int) -> list[list[int]]:
    """The specs' indices in tasks of at most ``chunk`` cases of one engine each."""
    by_engine: dict[str, list[int]] = {}
    for i, spec in enumerate(specs):
        by_engine.setdefault(spec.engine, []).append(i)
    return [group[k:k + chunk] for group in by_engine.values() for k in range(0, len(group), chunk)]


def run_on_executor(
    specs: Sequence[CaseSpec],
    executor: cf.Executor,
    timeout: float = 600.0,
    on_result: Callable[[CaseResult, int, int], None] | None = None,
    chunk: int = CHUNK,
) -> RunOutcome:
    """`run_isolated`'s contract on ``executor``: the results in ``specs`` order, one per
    quantity of each, whether the run completed, and the signal that interrupted it
    (SIGINT as KeyboardInterrupt too); ``on_result`` gets each result as it arrives, the
    number of results so far and the number planned. Cases go to the executor in tasks
    of up to ``chunk`` cases of one engine. Raises `ExecutorError` before any case runs
    if the executor's workers cannot start processes."""
    from fkref.engines import registry

    planned = sum(len(spec.quantities) for spec in specs)
    results: dict[int, list[CaseResult]] = {}
    futures: dict[cf.Future[list[dict[str, Any]]], list[int]] = {}
    done = 0
    complete, interrupted = True, None
    try:
        if specs and executor.submit(_daemonic).result():
            raise ExecutorError(_daemonic_message(type(executor).__module__.startswith("distributed")))
        # The caller's registry travels with each case: a node may not have registered
        # the caller's own engines (tests/crashing_engine.py).
        sent = [replace(spec, engine_entry=spec.engine_entry or registry.ENGINES.get(spec.engine)) for spec in specs]
        for task in _tasks(sent, max(1, chunk)):
            futures[executor.submit(_isolated_cases, [sent[i] for i in task], timeout)] = task
        for future in cf.as_completed(futures):
            task = futures[future]
            try:
                flat = [CaseResult.from_json(r) for r in future.result()]
                per_case = [len(specs[i].quantities) for i in task]
                if len(flat) != sum(per_case):  # never matched up by position with a result missing
                    raise RuntimeError(f"the task returned {len(flat)} of {sum(per_case)} results")
                starts = [sum(per_case[:k]) for k in range(len(task))]
                task_results = {i: flat[start:start + n] for i, start, n in zip(task, starts, per_case)}
            except Exception as exc:  # noqa: BLE001 - the executor's worker failed, not the cases: recorded
                # The task's own time never came back: zero, not the time it queued.
                task_results = {i: crashed(specs[i], f"executor task failed: {exception_line(exc)}", 0.0) for i in task}
            for i in task:
                results[i] = task_results[i]
                for result in task_results[i]:
                    done += 1
                    if on_result is not None:
                        on_result(result, done, planned)
    except KeyboardInterrupt:
        complete, interrupted = False, "SIGINT"
    except Interrupted as exc:
        complete, interrupted = False, exc.name
    finally:
        for future in futures:  # after an interrupt (or on_result raising): those not started; on Dask, all
            future.cancel()
    return RunOutcome([r for i in sorted(results) for r in results[i]], complete, interrupted)


@contextlib.contextmanager
def dask_executor(address: str | None = None, workers: int = 2) -> Iterator[cf.Executor]:
    """An executor on a Dask cluster: the scheduler at ``address``, or (None) a local
    cluster of ``workers`` single-thread worker processes, started non-daemonic so the
    cases can be isolated in them. Closes what it opened."""
    try:
        import dask
        import distributed
    except ImportError as exc:
        raise ExecutorError(f"fkref: running on Dask needs dask.distributed ({exc}); "
                            "pip install 'dask[distributed]'") from None
    with contextlib.ExitStack() as stack:
        if address is None:
            # Held for the cluster's whole life: a nanny reads it at every (re)start of its worker.
            stack.enter_context(dask.config.set({"distributed.worker.daemon": False}))
            # A free port for the scheduler's HTTP server (it runs even without a dashboard):
            # the default, 8787, is taken by any other cluster running.
            cluster = stack.enter_context(distributed.LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0"))
            client = stack.enter_context(distributed.Client(cluster))
        else:
            try:
                client = stack.enter_context(distributed.Client(address))
            except OSError as exc:  # distributed's connect timeout is an OSError
                raise ExecutorError(f"fkref: cannot reach the Dask scheduler at {address}: {exception_line(exc)}") from None
        yield client.get_executor()
