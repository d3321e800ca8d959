"""The engine server's fingerprint and request handling (`fkref.harness.server`), without a
server: a served result must be the unserved one, so whatever changes what an import does
changes the fingerprint; a bad request is refused, bounded in size and time."""

from __future__ import annotations

import os
import pickle
import socket
import struct
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from fkref.harness import server

_PRINT = "from fkref.harness.server import fingerprint; print(fingerprint())"
_ROOT = str(Path(server.__file__).resolve().parents[2])


def _fingerprint_in(cwd: Path, *flags: str) -> str:
    env = {**os.environ, "PYTHONPATH": _ROOT}
    return subprocess.run([sys.executable, *flags, "-c", _PRINT], cwd=cwd, env=env, capture_output=True, text=True,
                          check=True).stdout.strip()


@pytest.mark.slow(reason="five Python subprocesses")
def test_the_interpreters_flags_and_the_working_folder_change_the_fingerprint(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    plain = _fingerprint_in(tmp_path / "a")
    assert _fingerprint_in(tmp_path / "a") == plain  # the same process, the same fingerprint
    # -W error makes an engine's import warning an exception; -O drops asserts; -X dev...
    for flags in (("-W", "error"), ("-O",), ("-X", "dev")):
        assert _fingerprint_in(tmp_path / "a", *flags) != plain, flags
    # python -c puts the working folder first on sys.path: its modules shadow installed ones.
    assert _fingerprint_in(tmp_path / "b") != plain


def test_a_distribution_installed_in_development_mode_is_fingerprinted_by_its_source(tmp_path, monkeypatch):
    site, source = tmp_path / "site", tmp_path / "engine_src"
    (site / "engine-1.0.dist-info").mkdir(parents=True)
    (source / "engine").mkdir(parents=True)
    module = source / "engine" / "__init__.py"
    module.write_text("X = 1\n")
    (site / "engine-1.0.dist-info" / "direct_url.json").write_text(
        '{"dir_info": {"editable": true}, "url": "file://' + str(source) + '"}')
    monkeypatch.syspath_prepend(str(site))
    before = server.fingerprint()
    assert any(path == str(module) for path, _ in server._installed())
    os.utime(module, ns=(time.time_ns(), time.time_ns() + 10**9))  # an edit, the version unchanged
    assert server.fingerprint() != before


def test_a_socket_path_that_is_a_folder_is_one_line_not_an_internal_error(tmp_path, monkeypatch):
    runtime = tmp_path / "runtime"
    runtime.mkdir(mode=0o700)
    monkeypatch.setenv(server.RUNTIME_DIR_ENV, str(runtime))
    (runtime / f"{server.fingerprint()}.sock").mkdir()
    with pytest.raises(server.ServerError, match=r"is not a socket \(a folder is in its place\)"):
        server.serve(idle_timeout_s=1.0, log=lambda m: None)
    assert server.find_server() is None


def _pair() -> tuple[socket.socket, socket.socket]:
    return socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)


@pytest.mark.parametrize("payload", [
    b"not a pickle", pickle.dumps([1, 2]), pickle.dumps("op"), b"\x80\x04\x95",  # cut short
    pickle.dumps(None), b"cbuiltins\nNoSuchThing\n.",  # an unknown global
], ids=["garbage", "list", "str", "truncated", "none", "unknown_global"])
def test_a_malformed_message_is_refused_as_one_error(payload):
    a, b = _pair()
    with a, b:
        a.sendall(struct.pack("!I", len(payload)) + payload)
        a.shutdown(socket.SHUT_WR)
        with pytest.raises(Exception) as caught:
            server._recv_message(b, deadline=time.monotonic() + 2)
        assert not isinstance(caught.value, (KeyboardInterrupt, SystemExit))


def test_a_message_longer_than_the_bound_is_refused_before_it_is_read():
    a, b = _pair()
    with a, b:
        a.sendall(struct.pack("!I", 2**32 - 1))
        with pytest.raises(ValueError, match="at most"):
            server._recv_message(b, deadline=time.monotonic() + 2)


def test_a_client_that_trickles_bytes_is_cut_off_at_the_deadline():
    a, b = _pair()
    message = struct.pack("!I", 100) + b"x" * 100
    stop = threading.Event()

    def trickle() -> None:
        for byte in message:
            if stop.wait(0.3):
                return
            try:
                a.send(bytes([byte]))
            except OSError:
                return

    thread = threading.Thread(target=trickle, daemon=True)
    thread.start()
    start = time.monotonic()
    try:
        with pytest.raises(TimeoutError):
            server._recv_message(b, deadline=time.monotonic() + 1.0)
        assert time.monotonic() - start < 2.0  # each byte in time, the whole not: cut off at the deadline
    finally:
        stop.set()
        thread.join(5)
        a.close()
        b.close()
