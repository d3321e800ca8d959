"""A corpus on any concurrent.futures executor and on a Dask cluster (fkref.harness.executors):
the same results as `run_isolated`, crashes and hangs still isolated on the executor's
workers, daemonic workers refused up front, a dead executor worker recorded, interrupts."""

from __future__ import annotations

import concurrent.futures as cf
import json
import multiprocessing as mp
import os
import signal
import sys
import threading
import time

import pytest

from fkref import corpus
from fkref.cli.main import main
from fkref.harness.executors import ExecutorError, _isolated_cases, dask_executor, run_on_executor
from fkref.harness.pool import Interrupted, run_isolated
from fkref.harness.worker import CaseSpec
from fkref.readers.source import read_source

EDGE = corpus.EDGE_CASES_DIR
ENGINES = ("pinocchio", "mujoco")


def _compared(results):
    return [(r.robot, r.engine, r.quantity, str(r.status), r.max_position_error, r.max_rotation_error)
            for r in results]


@pytest.fixture(scope="module")
def specs():
    panda = corpus.get("panda").model_source
    edge = read_source(EDGE / "joint_types.urdf")
    return ([CaseSpec(panda, "panda", e, n_poses=8) for e in ENGINES]
            + [CaseSpec(edge, "edge/joint_types", e, n_poses=8) for e in ENGINES])


@pytest.fixture(scope="module")
def reference(specs):
    outcome = run_isolated(specs, jobs=1)
    assert outcome.complete
    # Something real to compare: every engine agrees on panda's poses, with errors measured.
    panda_fk = [r for r in outcome.results if r.robot == "panda" and r.quantity == "fk"]
    assert [(r.engine, str(r.status)) for r in panda_fk] == [(e, "agree") for e in ENGINES]
    assert all(r.max_position_error is not None for r in panda_fk)
    return outcome.results


@pytest.fixture(scope="module")
def cluster():
    with dask_executor(None, 2) as executor:
        yield executor


@pytest.mark.slow(reason="a process pool")
@pytest.mark.parametrize("kind", ["threads", "processes"])
def test_a_pool_gives_the_results_of_run_isolated(specs, reference, kind):
    pool = (cf.ThreadPoolExecutor(2) if kind == "threads"
            else cf.ProcessPoolExecutor(2, mp_context=mp.get_context("spawn")))  # non-daemonic since Python 3.9
    arrived = []
    with pool:
        outcome = run_on_executor(specs, pool, on_result=lambda r, done, planned: arrived.append((done, planned)))
    assert outcome.complete and outcome.interrupted is None
    assert _compared(outcome.results) == _compared(reference)
    assert arrived == [(i, 3 * len(specs)) for i in range(1, 3 * len(specs) + 1)]


@pytest.mark.slow(reason="a Dask cluster")
def test_a_dask_cluster_gives_the_results_of_run_isolated(cluster, specs, reference):
    outcome = run_on_executor(specs, cluster)
    assert outcome.complete
    assert _compared(outcome.results) == _compared(reference)


@pytest.mark.slow(reason="a Dask cluster")
def test_a_crashing_engine_on_the_cluster_is_recorded_and_the_rest_completes(cluster, test_engines):
    import distributed

    client = distributed.default_client()  # the one dask_executor opened
    worker_pids = client.run(os.getpid)
    # The engines exist only in this process's registry: the specs carry them to the workers.
    source = read_source(EDGE / "joint_types.urdf")
    specs = [CaseSpec(source, "edge/joint_types", e, n_poses=4) for e in ("self-killing", "hanging", "mujoco")]
    arrived = []
    outcome = run_on_executor(specs, cluster, timeout=3.0, on_result=lambda r, done, planned: arrived.append(r.engine))
    assert outcome.complete
    # In the specs' order, though the hanging case finished last.
    assert [(r.engine, r.quantity, r.status) for r in outcome.results] == [
        ("self-killing", "fk", "crashed"), ("self-killing", "jacobian", "crashed"), ("self-killing", "com", "crashed"),
        ("hanging", "fk", "crashed"), ("hanging", "jacobian", "crashed"), ("hanging", "com", "crashed"),
        ("mujoco", "fk", "agree"), ("mujoco", "jacobian", "agree"), ("mujoco", "com", "unsupported"),
    ]
    assert arrived[-3:] == ["hanging"] * 3
    assert "SIGKILL" in outcome.results[0].reason
    assert "timed out after 3 s" in outcome.results[3].reason
    # The Dask workers themselves survived: the crash was in the case's own worker process.
    assert client.run(os.getpid) == worker_pids


def test_daemonic_dask_workers_are_refused_up_front(specs):
    import dask
    import distributed

    calls = []
    with dask.config.set({"distributed.worker.daemon": True}), \
            distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                     dashboard_address=":0") as local, distributed.Client(local) as client:
        executor = client.get_executor()
        with pytest.raises(ExecutorError, match=r'dask.config.set\({"distributed.worker.daemon": False}\)') as info:
            run_on_executor(specs, executor, on_result=lambda *a: calls.append(a))
        assert "\n" not in str(info.value) and calls == []
        # A case sent to such a worker anyway is refused there, never run without isolation.
        with pytest.raises(ExecutorError, match="daemonic.*distributed.worker.daemon: false"):
            executor.submit(_isolated_cases, specs[:1], 60.0).result()


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"  # a zombie computes nothing
    except FileNotFoundError:
        return False


@pytest.mark.slow(reason="an executor's worker killed")
def test_a_task_whose_executor_worker_dies_is_recorded_as_crashed(tmp_path, monkeypatch, test_engines):
    if not os.path.exists("/proc/self/stat"):
        pytest.skip("finds the pool's worker through /proc")
    pidfile = tmp_path / "spinning.pid"
    monkeypatch.setenv("FKREF_TEST_PIDFILE", str(pidfile))  # inherited by the pool's worker and its case worker
    source = read_source(EDGE / "joint_types.urdf")
    specs = [CaseSpec(source, "edge/joint_types", e, n_poses=4, quantities=("fk",)) for e in ("spinning", "mujoco")]

    def parent(pid: int) -> int:
        with open(f"/proc/{pid}/stat") as f:
            return int(f.read().rsplit(")", 1)[1].split()[1])

    spinning: list[int] = []

    def kill_the_pool_worker() -> None:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not (pidfile.exists() and pidfile.read_text()):
            time.sleep(0.05)
        spinning.append(int(pidfile.read_text()))
        os.kill(parent(parent(spinning[0])), signal.SIGKILL)  # case worker -> forkserver -> the pool's worker

    killer = threading.Thread(target=kill_the_pool_worker, daemon=True)
    killer.start()
    with cf.ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        outcome = run_on_executor(specs, pool, timeout=60.0)
    killer.join(5)
    assert outcome.complete
    # A broken process pool fails every task it still held: each recorded, none lost.
    assert [(r.engine, r.status) for r in outcome.results] == [("spinning", "crashed"), ("mujoco", "crashed")]
    assert all(r.reason.startswith("executor task failed: BrokenProcessPool: ") for r in outcome.results)
    # The spinning case worker died with the pool's worker, as it dies with fkref.
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and _alive(spinning[0]):
        time.sleep(0.1)
    assert not _alive(spinning[0])


class _Recording(cf.ThreadPoolExecutor):
    """A thread pool that keeps the futures it hands out."""

    def __init__(self) -> None:
        super().__init__(1)
        self.futures: list[cf.Future] = []

    def submit(self, fn, /, *args, **kwargs):
        future = super().submit(fn, *args, **kwargs)
        self.futures.append(future)
        return future


@pytest.mark.parametrize("interrupt, name", [(KeyboardInterrupt(), "SIGINT"), (Interrupted(signal.SIGTERM), "SIGTERM")])
def test_an_interrupt_cancels_what_has_not_started_and_returns_what_finished(interrupt, name):
    source = read_source(EDGE / "joint_types.urdf")
    specs = [CaseSpec(source, "edge/joint_types", e, n_poses=4, quantities=("fk",))
             for e in ("pinocchio", "mujoco", "yourdfpy")]

    def stop(result, done, planned):
        raise interrupt

    with _Recording() as pool:
        outcome = run_on_executor(specs, pool, on_result=stop)
    assert not outcome.complete and outcome.interrupted == name
    assert [(r.engine, r.status) for r in outcome.results] == [("pinocchio", "agree")]
    assert pool.futures[-1].cancelled()  # the probe, then one task per engine: the last never started


def test_without_dask_the_error_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # as if not installed
    with pytest.raises(ExecutorError, match=r"pip install 'dask\[distributed\]'"), dask_executor(None, 1):
        pass


@pytest.mark.slow(reason="a Dask cluster")
def test_corpus_on_a_local_dask_cluster_gives_the_report_of_a_local_run(tmp_path):
    """`fkref corpus --dask local`: the same results as without it, and its exit status."""
    args = ["corpus", "edge/joint_types", "--engines", "pinocchio,mujoco", "--poses", "4"]
    assert main([*args, "--jobs", "1", "--json", str(tmp_path / "local.json")]) == 0
    assert main([*args, "--jobs", "2", "--dask", "local", "--json", str(tmp_path / "dask.json")]) == 0
    def results(name):
        report = json.loads((tmp_path / name).read_text())
        return [(r["robot"], r["engine"], r["quantity"], r["status"], r.get("max_position_error"))
                for r in report["results"]]

    assert results("dask.json") == results("local.json")
    assert {(engine, quantity) for _, engine, quantity, _, _ in results("local.json")} == {
        (e, q) for e in ("pinocchio", "mujoco") for q in ("fk", "jacobian", "com")}


def test_corpus_with_an_unreachable_scheduler_is_a_usage_error(capsys, monkeypatch):
    monkeypatch.setenv("DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT", "1s")
    import dask

    dask.config.refresh()
    try:
        code = main(["corpus", "edge/joint_types", "--engines", "pinocchio", "--poses", "2",
                     "--dask", "tcp://127.0.0.1:9"])
    finally:
        monkeypatch.delenv("DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT")
        dask.config.refresh()
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("fkref: cannot reach the Dask scheduler at tcp://127.0.0.1:9: ")
