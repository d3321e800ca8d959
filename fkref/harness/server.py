"""The engine server (``fkref serve``): a resident process that has imported fkref, its
compiled kernels and every installed engine, and forks the workers of ``check`` and
``corpus`` on request, so that a command skips the engines' imports (seconds: torch,
Robotics Toolbox) and starts its cases at once.

It never runs an engine itself: each worker is forked from its clean state and then runs
exactly as a worker of `pool.run_isolated`'s own forkserver does (the same
``worker.serve``, the same pipes, a watchdog on the caller's lifeline, the caller's
environment and temporary folder). The caller sees a process handle with a pid, an exit
status (the server reaps the worker and reports its status, so a crash is named by its
signal as before) and ``kill``.

Which commands it serves: those whose `fingerprint` matches its own, the socket's name.
The fingerprint covers the interpreter and its flags (``-W``, ``-X``, ``-O``...),
``sys.path`` resolved against the working folder (``python -m`` puts it first, and a
module there shadows an installed one), every installed distribution (its name, version
and install time; for one installed in development mode, its source files' times),
fkref's own source files, and the environment variables read when modules are imported
(``PYTHON*``, ``LD_*``, the thread and engine variables of `_IMPORT_ENV`). So after an upgrade, an edit to fkref or a change of those variables a
command no longer finds the old server and starts its engines itself (the old one exits
when idle). The rest of the environment is the caller's, set in each worker.

The socket lives in a folder only its user can enter (``FKREF_RUNTIME_DIR``, else
``$XDG_RUNTIME_DIR/fkref``, else ``/tmp/fkref-UID``), and the server also checks each
caller's uid.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib
import os
import pickle
import re
import select
import signal
import socket
import struct
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

__all__ = ["EngineServer", "ServedProcess", "ServerError", "find_server", "fingerprint", "runtime_dir", "serve"]

RUNTIME_DIR_ENV = "FKREF_RUNTIME_DIR"
IDLE_TIMEOUT_S = 30 * 60  # `fkref serve`'s default: a server nobody uses goes away
_CONNECT_TIMEOUT_S = 10.0  # a server that does not fork a worker in this long is not used
_PING_TIMEOUT_S = 2.0  # a server that does not answer in this long (stopped, ^Z) is not used
_MAX_SOCKET_PATH = 100  # AF_UNIX paths end at 107 bytes
_REQUEST_DEADLINE_S = 5.0  # a request (sent at once by `find_server`'s side) must arrive whole in this long
_MAX_MESSAGE = 1 << 20  # bytes: a request is an environment and a few numbers
_MAX_EDITABLE_FILES = 50_000  # source files looked at per distribution installed in development mode
# Variables that libraries read when they are imported (the server imported them with its
# own values): a command with other values must not be served by it.
_IMPORT_ENV = re.compile(r"(PYTHON|LD_|NUMBA_|OMP_|MKL_|OPENBLAS_|KMP_|GOTO|BLIS_|TORCH|PYTORCH_|CUDA|MUJOCO|DRAKE|"
                         r"FKREF_)")
_LENGTH = struct.Struct("!I")
_PID = struct.Struct("!q")
_STATUS = struct.Struct("!i")


class ServerError(Exception):
    """The engine server cannot start or be reached (one line)."""


def runtime_dir(create: bool = True) -> Path:
    """The folder of the servers' sockets, private to this user (created if ``create``;
    else `ServerError` when it does not exist)."""
    if os.environ.get(RUNTIME_DIR_ENV):
        path = Path(os.environ[RUNTIME_DIR_ENV])
    elif os.environ.get("XDG_RUNTIME_DIR"):
        path = Path(os.environ["XDG_RUNTIME_DIR"]) / "fkref"
    else:
        path = Path(tempfile.gettempdir()) / f"fkref-{os.getuid()}"
    try:
        if create:
            path.mkdir(mode=0o700, parents=True, exist_ok=True)
        info = path.stat()
    except OSError as exc:
        raise ServerError(f"{path}: cannot use the engine server's folder: {exc.strerror}") from None
    if info.st_uid != os.getuid() or info.st_mode & 0o077:
        raise ServerError(f"{path}: the engine server's folder must belong to this user alone (mode 700)")
    return path


def _source_files() -> list[Path]:
    package = Path(__file__).resolve().parents[1]  # fkref/, its engines and corpus included
    return sorted(package.rglob("*.py"))


def _editable_sources(dist_info: str) -> list[tuple[str, int]]:
    """The source files' times of a distribution installed in development mode (its
    ``direct_url.json`` says ``editable``): its version does not change when they do."""
    import json
    from urllib.parse import unquote, urlparse

    try:
        with open(os.path.join(dist_info, "direct_url.json"), encoding="utf-8") as f:
            direct = json.load(f)
        if not direct.get("dir_info", {}).get("editable"):
            return []
        root = unquote(urlparse(direct["url"]).path)
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return []
    found: list[tuple[str, int]] = []
    for folder, dirs, files in os.walk(root):
        # Not hidden folders (.git, .venv) or other environments (a pyvenv.cfg).
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and d not in ("__pycache__", "node_modules")
                         and not os.path.exists(os.path.join(folder, d, "pyvenv.cfg")))
        for name in sorted(files):
            if name.endswith((".py", ".so", ".pyd", ".pth")):
                with contextlib.suppress(OSError):
                    found.append((os.path.join(folder, name), os.stat(os.path.join(folder, name)).st_mtime_ns))
        if len(found) > _MAX_EDITABLE_FILES:
            break
    return found


def _installed() -> list[tuple[str, int]]:
    """Every installed distribution on ``sys.path`` as its metadata folder's name (which
    holds the version) and time (a reinstall writes a new one), and the ``.pth`` files:
    a folder listing, far cheaper than reading every distribution's metadata."""
    found = []
    for folder in sys.path:
        try:
            entries = list(os.scandir(folder or "."))
        except OSError:
            continue
        for entry in entries:
            if entry.name.endswith((".dist-info", ".egg-info", ".egg-link", ".pth")):
                with contextlib.suppress(OSError):
                    found.append((os.path.join(folder, entry.name), entry.stat().st_mtime_ns))
            if entry.name.endswith(".dist-info"):
                found += _editable_sources(os.path.join(folder, entry.name))
    return sorted(found)


def fingerprint() -> str:
    """What a server must share with a command to serve it (see the module's docstring)."""
    digest = hashlib.sha256()
    # The flags change what imports do (-W error turns an engine's import warning into
    # an exception); each sys.path entry as the folder it names from here ('' is the
    # working folder, whose modules shadow installed ones).
    digest.update(repr((sys.executable, sys.version, sys.flags, sys.warnoptions, sorted(sys._xoptions.items()),
                        [os.path.abspath(p) if isinstance(p, str) else p for p in sys.path])).encode())
    digest.update(repr(_installed()).encode())
    digest.update(repr(sorted((k, v) for k, v in os.environ.items() if _IMPORT_ENV.match(k))).encode())
    for file in _source_files():
        digest.update(str(file).encode())
        digest.update(file.read_bytes())
    return digest.hexdigest()[:20]


def _socket_path(create: bool = True) -> Path:
    path = runtime_dir(create) / f"{fingerprint()}.sock"
    if len(os.fsencode(path)) > _MAX_SOCKET_PATH:
        raise ServerError(f"{path}: too long for a socket's path (at most {_MAX_SOCKET_PATH} bytes): "
                          f"set {RUNTIME_DIR_ENV} to a shorter folder")
    return path


def _recv_exactly(sock: socket.socket, n: int, deadline: float | None = None) -> bytes:
    """``n`` bytes, fewer if the peer closes; with a ``deadline`` (`time.monotonic`) the
    whole read must end by then (a client that trickles bytes cannot hold the server)."""
    data = b""
    while len(data) < n:
        if deadline is not None:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError("the message did not arrive in time")
            sock.settimeout(remaining)
        chunk = sock.recv(n - len(data))
        if not chunk:
            break
        data += chunk
    return data


def _send_message(sock: socket.socket, message: dict[str, Any], fds: list[int] = []) -> None:  # noqa: B006 - read only
    payload = pickle.dumps(message)
    socket.send_fds(sock, [_LENGTH.pack(len(payload)) + payload], fds)


def _recv_message(sock: socket.socket, max_fds: int = 0,
                  deadline: float | None = None) -> tuple[dict[str, Any], list[int]]:
    """One message: its length, then a pickled dict (`ValueError` if it is anything
    else, or longer than `_MAX_MESSAGE`); the descriptors sent with it are closed on any
    error."""
    if deadline is not None:
        sock.settimeout(max(deadline - time.monotonic(), 1e-3))
    data, fds, _, _ = socket.recv_fds(sock, 65536, max_fds)
    try:
        if len(data) < _LENGTH.size:
            data += _recv_exactly(sock, _LENGTH.size - len(data), deadline)
        if len(data) < _LENGTH.size:
            raise EOFError("the message ended early")
        (length,) = _LENGTH.unpack(data[:_LENGTH.size])
        if length > _MAX_MESSAGE:
            raise ValueError(f"a message of {length} bytes (at most {_MAX_MESSAGE})")
        payload = data[_LENGTH.size:]
        payload += _recv_exactly(sock, length - len(payload), deadline)
        if len(payload) != length:
            raise EOFError("the message ended early")
        message = pickle.loads(payload)  # the socket's folder and the peer's uid are this user's
        if not isinstance(message, dict):
            raise ValueError(f"a message that is a {type(message).__name__}, not a dict")
    except BaseException:
        for fd in fds:
            os.close(fd)
        raise
    return message, list(fds)


class ServedProcess:
    """A worker forked by the engine server: the handful of `multiprocessing.Process`
    methods that `pool.run_isolated` uses. Its exit status comes from the server,
    which reaps it; the pidfd (Linux) makes ``kill`` safe from pid reuse."""

    def __init__(self, pid: int, pidfd: int | None, status: socket.socket) -> None:
        self.pid = pid
        self._pidfd = pidfd
        self._status: socket.socket | None = status
        self._exitcode: int | None = None
        self.server_gone = False  # the server stopped before reporting this worker's end

    def _poll(self, timeout: float | None) -> None:
        if self._status is None:
            return
        ready, _, _ = select.select([self._status], [], [], timeout)
        if not ready:
            return
        data = _recv_exactly(self._status, _STATUS.size)
        if len(data) == _STATUS.size:
            (self._exitcode,) = _STATUS.unpack(data)
        else:  # the server is gone without a word; its workers die with it (a parent-death signal)
            self.server_gone = True
        self._status.close()
        self._status = None
        if self._pidfd is not None:
            os.close(self._pidfd)
            self._pidfd = None

    @property
    def exitcode(self) -> int | None:
        self._poll(0)
        return self._exitcode

    def is_alive(self) -> bool:
        self._poll(0)
        return self._status is not None

    def join(self, timeout: float | None = None) -> None:
        self._poll(timeout)

    def kill(self) -> None:
        if not self.is_alive():
            return
        with contextlib.suppress(ProcessLookupError):
            if self._pidfd is not None:
                signal.pidfd_send_signal(self._pidfd, signal.SIGKILL)
            else:
                os.kill(self.pid, signal.SIGKILL)


@dataclass(frozen=True)
class EngineServer:
    """A running server that matches this process (`find_server`)."""

    path: Path
    pid: int

    def start_worker(self, conn: Connection, lifeline: Connection, threads: int, workdir: str,
                     alarm_s: int, environ: dict[str, str]) -> ServedProcess:
        """Fork a worker running ``worker.serve(conn, lifeline, ...)``; the two
        connections' ends are passed to it, and the caller closes its copies."""
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            sock.settimeout(_CONNECT_TIMEOUT_S)
            sock.connect(str(self.path))
            _send_message(sock, {"op": "worker", "threads": threads, "workdir": workdir, "alarm_s": alarm_s,
                                 "environ": environ}, [conn.fileno(), lifeline.fileno()])
            data, fds, _, _ = socket.recv_fds(sock, _PID.size, 1)
            data += _recv_exactly(sock, _PID.size - len(data))
            if len(data) != _PID.size:
                raise ServerError(f"the engine server at {self.path} did not start a worker")
            sock.settimeout(None)
        except BaseException:
            sock.close()
            raise
        (pid,) = _PID.unpack(data)
        return ServedProcess(pid, fds[0] if fds else None, sock)


def _ping(path: Path) -> int | None:
    """The pid of the server listening at ``path``, or None."""
    if not path.exists():
        return None
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
            sock.settimeout(_PING_TIMEOUT_S)
            sock.connect(str(path))
            _send_message(sock, {"op": "ping"})
            reply, _ = _recv_message(sock)
        return int(reply["pid"])
    except (OSError, EOFError, ValueError, KeyError, pickle.UnpicklingError, struct.error):
        return None


def find_server() -> EngineServer | None:
    """The engine server that serves this process (same `fingerprint`), if one runs."""
    try:
        path = _socket_path(create=False)  # looking makes no folder
    except (ServerError, OSError):
        return None
    pid = _ping(path)
    return None if pid is None else EngineServer(path, pid)


def _preload(log: Callable[[str], None]) -> None:
    """Import what the workers would: fkref's kernels (one-thread only, `warm`), the
    harness, every installed engine's adapter and engine. Nothing is run: a process
    forked from one whose engines ran threads (OpenMP) can hang."""
    start = time.perf_counter()
    from fkref.engines import base, registry
    from fkref.harness import warm, worker  # noqa: F401 - imported for the workers

    imported, failed = [], []
    for name in registry.ENGINES:
        try:
            engine = registry.get_engine(name)
            if engine.why_unavailable():
                continue
            for module in engine.engine_imports():
                importlib.import_module(module)
            imported.append(name)
        except Exception as exc:  # noqa: BLE001 - the worker imports it again and records what fails
            failed.append(f"{name} ({base.one_line(exc)})")
    log(f"imported {len(imported)} engines in {time.perf_counter() - start:.1f} s: {', '.join(imported) or 'none'}"
        + (f"; failed: {'; '.join(failed)}" if failed else ""))


def _child(fds: list[int], request: dict[str, Any], close: list[socket.socket]) -> None:
    """In the forked worker: become the caller's worker, then exit (never return)."""
    code = 1
    try:
        signal.set_wakeup_fd(-1)
        for signum in (signal.SIGCHLD, signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, signal.SIG_DFL)
        for sock in close:
            sock.close()
        from fkref.harness.worker import serve

        serve(Connection(fds[0]), Connection(fds[1], writable=False), int(request["threads"]),
               str(request["workdir"]), int(request["alarm_s"]), dict(request["environ"]))
        code = 0
    finally:
        os._exit(code)


def _peer_uid(sock: socket.socket) -> int:
    creds = sock.getsockopt(socket.SOL_SOCKET, socket.SO_PEERCRED, struct.calcsize("3i"))
    return int(struct.unpack("3i", creds)[1])


def serve(idle_timeout_s: float | None = IDLE_TIMEOUT_S, log: Callable[[str], None] = print) -> str | None:
    """Run the engine server until it has been idle (no worker, no request) for
    ``idle_timeout_s`` (None: never), its socket is removed or taken over, or SIGINT or
    SIGTERM arrives; return that signal's name, or None."""
    path = _socket_path()
    pid = _ping(path)
    if pid is not None:
        raise ServerError(f"an engine server already runs for this environment: pid {pid}, socket {path}")
    if path.is_symlink() or (path.exists() and not path.is_socket()):
        raise ServerError(f"{path}: is not a socket (a {'folder' if path.is_dir() else 'file'} is in its place): "
                          f"remove it, or set {RUNTIME_DIR_ENV} to another folder")
    _preload(log)  # Ctrl-C still interrupts it (an import that hangs)
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    with contextlib.suppress(FileNotFoundError):
        path.unlink()  # a dead server's (the ping above found nobody listening)
    try:
        listener.bind(str(path))
        listener.listen(64)
        inode = path.stat().st_ino
    except OSError as exc:
        listener.close()
        raise ServerError(f"{path}: cannot listen there: {exc.strerror}") from None
    stop: list[str] = []

    def on_signal(signum: int, frame: Any) -> None:
        stop.append(signal.Signals(signum).name)

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    wake_r, wake_w = socket.socketpair()
    wake_r.setblocking(False)
    wake_w.setblocking(False)
    signal.signal(signal.SIGCHLD, lambda signum, frame: None)  # wakes select through the wakeup fd
    old_wakeup = signal.set_wakeup_fd(wake_w.fileno())
    children: dict[int, socket.socket] = {}
    last_activity = time.monotonic()
    log(f"ready (pid {os.getpid()}), socket {path}; "
        + (f"exits after {idle_timeout_s / 60:g} min idle" if idle_timeout_s else "no idle timeout"))

    def reap() -> None:
        nonlocal last_activity
        while True:  # every finished child, also one whose caller went away before its pid was sent
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                return
            if pid == 0:
                return
            last_activity = time.monotonic()
            sock = children.pop(pid, None)
            if sock is not None:
                with contextlib.suppress(OSError):
                    sock.sendall(_STATUS.pack(os.waitstatus_to_exitcode(status)))
                sock.close()

    def handle(sock: socket.socket) -> None:
        sock.settimeout(_CONNECT_TIMEOUT_S)
        fds: list[int] = []
        try:
            if _peer_uid(sock) != os.getuid():
                sock.close()
                return
            request, fds = _recv_message(sock, max_fds=2, deadline=time.monotonic() + _REQUEST_DEADLINE_S)
            if request.get("op") == "ping":
                _send_message(sock, {"pid": os.getpid()})
            elif request.get("op") == "worker" and len(fds) == 2:
                pid = os.fork()
                if pid == 0:
                    _child(fds, request, [listener, wake_r, wake_w, sock, *children.values()])
                pidfd = os.pidfd_open(pid) if hasattr(os, "pidfd_open") else None
                try:
                    socket.send_fds(sock, [_PID.pack(pid)], [] if pidfd is None else [pidfd])
                finally:
                    if pidfd is not None:
                        os.close(pidfd)
                children[pid] = sock
                return
        except Exception as exc:  # noqa: BLE001 - one bad request (any unpickling error) never stops the server
            log(f"a request refused: {type(exc).__name__}: {exc}"[:200])
        finally:
            for fd in fds:
                os.close(fd)
        sock.close()

    try:
        while not stop:
            reap()
            idle_for = time.monotonic() - last_activity
            if idle_timeout_s and not children and idle_for >= idle_timeout_s:
                log(f"idle for {idle_for / 60:.0f} min: stopping")
                break
            try:
                if path.stat().st_ino != inode:
                    log(f"{path} was replaced: stopping")
                    break
            except FileNotFoundError:
                log(f"{path} was removed: stopping")
                break
            ready, _, _ = select.select([listener, wake_r], [], [], 5.0)
            with contextlib.suppress(BlockingIOError):
                while wake_r.recv(4096):
                    pass
            if listener in ready:
                try:
                    sock, _ = listener.accept()
                except OSError:  # out of file descriptors, or the caller gave up: the next one may do
                    continue
                last_activity = time.monotonic()
                handle(sock)
    finally:
        with contextlib.suppress(OSError):
            if path.stat().st_ino == inode:
                path.unlink()
        listener.close()
        signal.set_wakeup_fd(old_wakeup)
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        for signum, handler in old.items():
            signal.signal(signum, handler)
        wake_r.close()
        wake_w.close()
        for sock in children.values():  # their workers die with this process (a parent-death signal)
            sock.close()
    if stop:
        log(f"stopped ({stop[0]})")
    return stop[0] if stop else None
