"""Writing report files safely, every format through its renderer.

Every file is written through a temporary file in the same folder and `os.replace`, so
a failed write (disk full, no permission) leaves the previous file, or none, never a
truncated one; an existing target that is not a regular file (``/dev/stdout``, a FIFO)
is written directly. Failures raise `ReportWriteError`, one line. Targets are checked
before a run (`check_targets`), so a path that cannot be written fails before any case.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path

from fkref.harness.schema import Report
from fkref.reports import html, junit, markdown, sarif
from fkref.reports.document import DEFAULT_FILE_NAMES, REPORT_KINDS, render_json, render_timings

__all__ = ["ReportWriteError", "oserror_text", "is_input", "write_text", "write_json", "write_timings", "write_reports", "check_targets",
           "check_out_dir", "targets_for"]


class ReportWriteError(Exception):
    """A report file that cannot be written (or will not be): one line,
    ``cannot write <path>: <why>``. ``written`` lists the files that were written
    before (or despite) the failure; ``errors`` every failure's line."""

    def __init__(self, message: str, *, written: Sequence[Path] = (), errors: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.written = list(written)
        self.errors = list(errors) or [message]


def oserror_text(exc: OSError) -> str:
    return exc.strerror or str(exc) or type(exc).__name__


def _cannot(path: Path, why: str) -> ReportWriteError:
    return ReportWriteError(f"cannot write {path}: {why}")


def _umask() -> int:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _encode(text: str) -> bytes:
    """UTF-8; what cannot be encoded (lone surrogates from non-UTF-8 file names) is
    written as a backslash escape (``\\udcff``, which JSON reads back as the same)."""
    return text.encode("utf-8", errors="backslashreplace")


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        view = view[n:]


def _stat(path: Path) -> os.stat_result | None:
    try:
        return os.stat(path)
    except FileNotFoundError:
        return None
    except NotADirectoryError:
        return None  # a parent is a file: found by mkdir below, with its own message


def _write_file(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path``: atomically for a regular file (a temporary file in the
    same folder, then `os.replace`), directly for a device or FIFO. Raises OSError."""
    st = _stat(path)
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), str(path))
    if st is not None and not stat.S_ISREG(st.st_mode):
        fd = os.open(path, os.O_WRONLY | getattr(os, "O_BINARY", 0))
        try:
            _write_all(fd, data)
        finally:
            os.close(fd)
        return
    # A symlink to a regular file: replace the file it points to, keep the link.
    real = Path(os.path.realpath(path)) if st is not None else path
    try:
        real.parent.mkdir(parents=True, exist_ok=True)
    except FileExistsError:  # some parent is a file
        raise NotADirectoryError(errno.ENOTDIR, os.strerror(errno.ENOTDIR)) from None
    mode = stat.S_IMODE(st.st_mode) if st is not None else 0o666 & ~_umask()
    fd, tmp = tempfile.mkstemp(dir=real.parent, prefix=f".{real.name}.", suffix=".tmp")
    try:
        try:
            _write_all(fd, data)
            os.fchmod(fd, mode)
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, real)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def write_text(path: Path, text: str) -> None:
    try:
        _write_file(Path(path), _encode(text))
    except OSError as exc:
        raise _cannot(path, oserror_text(exc)) from None


def write_json(report: Report, path: Path) -> None:
    """Write report.json (see `render_json`); raises `ReportWriteError`."""
    write_text(path, render_json(report))


def write_timings(report: Report, path: Path) -> None:
    """Write timings.json (see `render_timings`); raises `ReportWriteError`."""
    write_text(path, render_timings(report))


def _render(kind: str, report: Report, strict: bool) -> str:

    if kind == "json":
        return render_json(report)
    if kind == "timings":
        return render_timings(report)
    if kind == "markdown":
        return markdown.render(report)
    if kind == "html":
        return html.render(report)
    if kind == "junit":
        return junit.render(report, strict)
    if kind == "sarif":
        return sarif.render(report, strict)
    raise ValueError(f"unknown report kind {kind!r} (one of {', '.join(REPORT_KINDS)})")


def write_reports(report: Report, targets: Mapping[str, Path | None], strict: bool) -> list[Path]:
    """Write every report of ``targets`` (kind -> path; kinds in `REPORT_KINDS`, None
    skipped); return the paths written. Every target is attempted; if any fails, raises
    `ReportWriteError` with the first failure's line (``written`` and ``errors`` on it)."""
    unknown = sorted(set(targets) - set(REPORT_KINDS))
    if unknown:
        raise ValueError(f"unknown report kinds {unknown} (known: {', '.join(REPORT_KINDS)})")
    written: list[Path] = []
    errors: list[str] = []
    for kind in REPORT_KINDS:
        path = targets.get(kind)
        if path is None:
            continue
        path = Path(path)
        text = _render(kind, report, strict)
        try:
            write_text(path, text)
        except ReportWriteError as exc:
            errors.append(str(exc))
            continue
        written.append(path)
    if errors:
        raise ReportWriteError(errors[0], written=written, errors=errors)
    return written


# -- checks before a run ----------------------------------------------------------------
def targets_for(out: Path | None, explicit: Mapping[str, Path | None]) -> dict[str, Path | None]:
    """Targets for ``--out DIR`` (its `DEFAULT_FILE_NAMES`), overridden by ``explicit``
    (``--json`` etc.; None for not given)."""
    targets: dict[str, Path | None] = {kind: explicit.get(kind) for kind in REPORT_KINDS}
    if out is not None:
        targets = {k: v if v is not None else Path(out) / DEFAULT_FILE_NAMES[k] for k, v in targets.items()}
    return targets


def _probe_folder(folder: Path, target: Path, create_dir: bool) -> None:
    """Create and delete a temporary file (or folder, when ``target``'s folder is still
    to be made) in ``folder``: permission bits say nothing when running as root."""
    try:
        if create_dir:
            os.rmdir(tempfile.mkdtemp(dir=folder, prefix=".fkref-check."))
        else:
            fd, tmp = tempfile.mkstemp(dir=folder, prefix=".fkref-check.", suffix=".tmp")
            os.close(fd)
            os.unlink(tmp)
    except OSError as exc:
        raise _cannot(target, f"cannot create a file in {folder}: {oserror_text(exc)}") from None


def _check_one(path: Path) -> None:
    st = _stat(path)
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise _cannot(path, "it is a directory")
        if not stat.S_ISREG(st.st_mode):
            return  # a device or FIFO, written directly
        folder = Path(os.path.realpath(path)).parent
        _probe_folder(folder, path, create_dir=False)
        return
    # Missing: the nearest existing ancestor must be a folder we can create in.
    ancestor = path.parent
    while True:
        try:
            st = os.stat(ancestor)
        except FileNotFoundError:
            if ancestor.parent == ancestor:
                raise _cannot(path, f"{ancestor} does not exist") from None
            ancestor = ancestor.parent
            continue
        except NotADirectoryError:
            ancestor = ancestor.parent
            continue
        except OSError as exc:
            raise _cannot(path, f"{ancestor}: {oserror_text(exc)}") from None
        break
    if not stat.S_ISDIR(st.st_mode):
        raise _cannot(path, f"{ancestor} is not a directory")
    _probe_folder(ancestor, path, create_dir=ancestor != path.parent)


def is_input(path: Path, inputs: Mapping[str, Path | str | None]) -> str | None:
    """What ``path`` is among a run's ``inputs`` (description -> file; None and ``-``,
    standard input, are no file), compared as files (a symbolic or hard link to an input
    is that input), or None."""
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return None  # /dev/null, /dev/stdout: writing one destroys nothing
    except OSError:
        return None  # missing: it is no input
    for what, given in inputs.items():
        if given is None or str(given) == "-":
            continue
        try:
            if os.path.samefile(path, given):
                return what
        except OSError:
            continue
    return None


def check_targets(targets: Mapping[str, Path | None],
                  inputs: Mapping[str, Path | str | None] | None = None) -> None:
    """Before any case runs: raise `ReportWriteError` (one line) for a target that could
    not be written: an existing directory, a parent that is not a directory, a folder
    where no file can be created, two reports sent to the same file, or one of the run's
    ``inputs`` (description -> file: the model, a folder's models, a clip, a baseline),
    which a report must never overwrite. Creates nothing (missing folders are made when
    writing)."""
    seen: dict[str, str] = {}
    for kind, path in targets.items():
        if path is None:
            continue
        path = Path(path)
        what = is_input(path, inputs or {})
        if what is not None:
            raise _cannot(path, f"it is {what}, an input of this run")
        _check_one(path)
        st = _stat(path)
        if st is not None and not stat.S_ISREG(st.st_mode):
            continue  # /dev/null or /dev/stdout may well take several reports
        key = os.path.realpath(path)
        if key in seen:
            raise _cannot(path, f"it is also the {seen[key]} report's target")
        seen[key] = kind


def check_out_dir(path: Path) -> None:
    """``--out DIR``: raise `ReportWriteError` if DIR exists and is not a directory, or
    cannot be created, or no file can be created in it. A missing DIR is not created
    here but when the reports are written (a run that stops early leaves nothing)."""
    path = Path(path)
    st = _stat(path)
    if st is not None and not stat.S_ISDIR(st.st_mode):
        raise _cannot(path, "it exists and is not a directory")
    _check_one(path / DEFAULT_FILE_NAMES["json"])


# -- loading ----------------------------------------------------------------------------
