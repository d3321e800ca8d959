"""The engine server (`fkref serve`, `fkref.harness.server`): workers forked from it give
the same results as a run's own, and crash, hang, stop and refuse the same way."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from fkref import corpus
from fkref.harness import server
from fkref.harness.pool import run_isolated
from fkref.harness.worker import CaseSpec
from fkref.readers.source import read_source

EDGE = corpus.EDGE_CASES_DIR
# The full tier: each test starts a server that imports every engine (about 5 s).
pytestmark = pytest.mark.full


def _with_our_path(code: str) -> str:
    """``python -c`` code run with this process's sys.path, which the fingerprint includes."""
    return f"import sys; sys.path[:] = {sys.path!r}\n{code}"


def _start(runtime: Path, idle_timeout_s: float | None = 300.0, argv: list[str] | None = None) -> subprocess.Popen:
    """A server with this process's sys.path (the fingerprint includes it) in ``runtime``
    (the idle timeout a backstop: every test also stops its servers, `servers`)."""
    code = _with_our_path(f"from fkref.cli.main import main; sys.exit(main({argv!r}))" if argv is not None else
                          f"from fkref.harness.server import serve; serve({idle_timeout_s!r}, "
                          "log=lambda m: print(m, file=sys.stderr, flush=True))")
    return subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, env={**os.environ, server.RUNTIME_DIR_ENV: str(runtime)})


@pytest.fixture
def servers() -> Iterator[Callable[..., subprocess.Popen]]:
    """`_start`, and every server it started killed at the end of the test, passed or not."""
    started: list[subprocess.Popen] = []

    def start(*args: Any, **kwargs: Any) -> subprocess.Popen:
        started.append(_start(*args, **kwargs))
        return started[-1]

    yield start
    for process in started:
        if process.poll() is None:
            process.kill()
            process.wait(30)


def _wait_ready(process: subprocess.Popen) -> list[str]:
    lines = []
    assert process.stderr is not None
    for line in process.stderr:
        lines.append(line)
        if line.startswith("ready"):
            return lines
    raise AssertionError(f"the server never got ready: {''.join(lines)}")


@pytest.fixture(scope="module")
def engine_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[int]:
    runtime = tmp_path_factory.mktemp("runtime")
    runtime.chmod(0o700)
    old = os.environ.get(server.RUNTIME_DIR_ENV)
    os.environ[server.RUNTIME_DIR_ENV] = str(runtime)
    process = _start(runtime)
    try:
        _wait_ready(process)
        yield process.pid
    finally:
        process.kill()
        process.wait(30)
        if old is None:
            del os.environ[server.RUNTIME_DIR_ENV]
        else:
            os.environ[server.RUNTIME_DIR_ENV] = old


def _table(outcome):
    return [(r.engine, r.quantity, r.status, r.max_position_error, r.max_rotation_error, r.links) for r in outcome.results]


def test_served_workers_give_the_same_results(engine_server):
    source = read_source(EDGE / "joint_types.urdf")
    specs = [CaseSpec(source, "edge/joint_types", engine, n_poses=8) for engine in ("pinocchio", "mujoco", "kinpy")]
    served = run_isolated(specs, jobs=2)
    own = run_isolated(specs, jobs=2, use_server=False)
    assert served.engine_server == engine_server and own.engine_server is None
    assert served.complete and own.complete
    assert _table(served) == _table(own)
    assert {r.status for r in served.results} >= {"agree"}


def test_served_workers_crash_and_hang_as_a_runs_own(engine_server, test_engines):
    source = read_source(EDGE / "joint_types.urdf")
    specs = [CaseSpec(source, "edge/joint_types", "self-killing", n_poses=4),
             CaseSpec(source, "edge/joint_types", "hanging", n_poses=4),
             CaseSpec(source, "edge/joint_types", "mujoco", n_poses=4)]
    outcome = run_isolated(specs, jobs=2, timeout=3.0)
    assert outcome.engine_server == engine_server and outcome.complete
    assert [r.status for r in outcome.results] == ["crashed"] * 6 + ["agree", "agree", "unsupported"]
    assert "worker killed by signal SIGKILL" in outcome.results[0].reason
    assert "timed out after 3 s" in outcome.results[3].reason


def test_served_workers_have_the_callers_environment_and_thread_limits(engine_server, test_engines, monkeypatch):
    monkeypatch.setenv("TEST_ECHO_VALUE", "from-the-caller")  # not an import-time variable: served
    source = read_source(EDGE / "joint_types.urdf")
    specs = [CaseSpec(source, "edge/joint_types", engine, n_poses=4, quantities=("fk",))
             for engine in ("environment", "threads")]
    served = run_isolated(specs, jobs=2)
    own = run_isolated(specs, jobs=2, use_server=False)
    assert served.engine_server == engine_server
    assert [r.reason for r in served.results] == [r.reason for r in own.results]
    assert "echo=from-the-caller folder=fkref-workers-" in served.results[0].reason
    assert "numba=1" in served.results[1].reason


def test_check_says_it_used_the_server_and_no_server_opts_out(engine_server):
    argv = ["check", str(EDGE / "joint_types.urdf"), "--engines", "pinocchio", "--poses", "4", "--quantities", "fk"]
    code = _with_our_path("from fkref.cli.main import main; sys.exit(main(sys.argv[1:]))")
    served = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True, timeout=300)
    own = subprocess.run([sys.executable, "-c", code, *argv, "--no-server"], capture_output=True, text=True,
                         timeout=300)
    assert served.returncode == own.returncode == 0, served.stderr + own.stderr
    assert f"engine server (pid {engine_server}" in served.stderr
    assert "engine server" not in own.stderr
    assert served.stdout == own.stdout


def test_another_environment_is_not_served(engine_server, monkeypatch):
    assert server.find_server() is not None
    monkeypatch.setenv("OMP_NUM_THREADS", "7")  # read by engines at import: the server's differ
    assert server.find_server() is None
    source = read_source(EDGE / "joint_types.urdf")
    outcome = run_isolated([CaseSpec(source, "edge/joint_types", "pinocchio", n_poses=4, quantities=("fk",))])
    assert outcome.engine_server is None and outcome.results[0].status == "agree"


def test_a_second_server_for_the_same_environment_is_refused(engine_server, servers):
    runtime = Path(os.environ[server.RUNTIME_DIR_ENV])
    process = servers(runtime, argv=["serve"])
    _, err = process.communicate(timeout=300)
    assert process.returncode == 2
    assert err.strip().splitlines()[-1].startswith(f"fkref serve: an engine server already runs for this "
                                                   f"environment: pid {engine_server}")


def test_a_server_exits_when_idle_and_removes_its_socket(tmp_path, servers):
    runtime = tmp_path / "runtime"
    runtime.mkdir(mode=0o700)
    process = servers(runtime, idle_timeout_s=1.0)
    _wait_ready(process)
    assert len(list(runtime.glob("*.sock"))) == 1
    process.wait(60)
    assert process.returncode == 0
    assert list(runtime.glob("*.sock")) == []


def test_sigterm_stops_a_server(tmp_path, servers):
    runtime = tmp_path / "runtime"
    runtime.mkdir(mode=0o700)
    process = servers(runtime)
    _wait_ready(process)
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=60)
    assert "stopped (SIGTERM)" in err and list(runtime.glob("*.sock")) == []


def test_a_folder_others_can_enter_is_refused(tmp_path, monkeypatch):
    open_folder = tmp_path / "open"
    open_folder.mkdir()
    open_folder.chmod(0o755)
    monkeypatch.setenv(server.RUNTIME_DIR_ENV, str(open_folder))
    with pytest.raises(server.ServerError, match="must belong to this user alone"):
        server.runtime_dir()
    assert server.find_server() is None  # and a run starts its own workers


def test_the_fingerprint_follows_fkrefs_source(monkeypatch):
    before = server.fingerprint()
    files = server._source_files()
    assert Path(server.__file__) in files and any(f.name == "pinocchio.py" for f in files)
    monkeypatch.setattr(server, "_source_files", lambda: files[1:])
    assert server.fingerprint() != before


def test_a_server_stopped_mid_run_is_fkrefs_failure_not_the_engines(tmp_path, servers, test_engines, monkeypatch):
    runtime = tmp_path / "runtime"
    runtime.mkdir(mode=0o700)
    monkeypatch.setenv(server.RUNTIME_DIR_ENV, str(runtime))  # a server of this test's own
    process = servers(runtime)
    _wait_ready(process)
    spec = CaseSpec(read_source(EDGE / "joint_types.urdf"), "edge/joint_types", "hanging", n_poses=4,
                    quantities=("fk",))
    threading.Timer(3.0, process.kill).start()  # while the hanging engine loads
    start = time.monotonic()
    outcome = run_isolated([spec], timeout=120.0)
    assert outcome.engine_server == process.pid
    assert time.monotonic() - start < 60  # its worker died with the server, not at the timeout
    [result] = outcome.results
    assert result.status == "fkref_error", result.reason
    assert f"the engine server (pid {process.pid}, fkref serve) stopped during this case" in result.reason
    assert "the engine is not to blame" in result.reason
    # The next run has no server to find: its own workers, the engine judged as ever.
    [again] = run_isolated([CaseSpec(read_source(EDGE / "joint_types.urdf"), "edge/joint_types", "self-killing",
                                     n_poses=4, quantities=("fk",))], timeout=120.0).results
    assert again.status == "crashed"


def test_looking_for_a_server_makes_no_folder(tmp_path, monkeypatch):
    missing = tmp_path / "nowhere"
    monkeypatch.setenv(server.RUNTIME_DIR_ENV, str(missing))
    assert server.find_server() is None
    assert not missing.exists()


def test_a_malformed_request_or_a_trickling_client_never_stops_or_holds_the_server(engine_server):
    import pickle
    import struct

    path = server._socket_path(create=False)
    for payload in (b"garbage", pickle.dumps([1]), pickle.dumps({"op": "worker"})):  # the last: no descriptors
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
            sock.connect(str(path))
            sock.sendall(struct.pack("!I", len(payload)) + payload)
            sock.settimeout(10)
            assert sock.recv(16) == b""  # refused: closed without an answer
    found = server.find_server()
    assert found is not None and found.pid == engine_server  # still serving
    trickler = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    trickler.connect(str(path))
    trickler.send(struct.pack("!I", 1000)[:2])  # and then nothing more for a while
    try:
        start = time.monotonic()
        while server._ping(path) != engine_server:
            assert time.monotonic() - start < server._REQUEST_DEADLINE_S + 10, "held by a slow client"
        assert time.monotonic() - start < server._REQUEST_DEADLINE_S + 10
    finally:
        trickler.close()
