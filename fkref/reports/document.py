"""The JSON conformance report (versioned schema), writing every report file, and
loading a report back (``--baseline``).

Reports are meant to be diffed and committed: two runs with the same seed and engines
give byte-identical ``report.json`` (and ``report.md``) apart from the ``created`` line.
Timings, which differ on every run, go to a file of their own (``timings.json``).

report.json is strict JSON: a non-finite number at key ``k`` is written as ``null``
with a sibling ``k_nonfinite`` of ``"nan"``, ``"inf"`` or ``"-inf"`` (in a list: ``null``).
`number` reads such a value back as a float.

Every file is written through a temporary file in the same folder and `os.replace`, so
a failed write (disk full, no permission) leaves the previous file, or none, never a
truncated one; an existing target that is not a regular file (``/dev/stdout``, a FIFO)
is written directly. Failures raise `ReportWriteError`, one line.
"""

from __future__ import annotations

import datetime as _dt
import errno
import json
import math
import numbers
import os
import stat
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, cast

from fkref.harness.schema import Report, ResultJSON, WarningJSON
from fkref.harness.verdict import is_failure

__all__ = [
    "SCHEMA_NAME", "SCHEMA_VERSION", "SCHEMA_PATH", "NONFINITE_SUFFIX", "TIMINGS_SCHEMA_NAME", "DEFAULT_FILE_NAMES", "TIMING_KEYS",
    "REPORT_KINDS", "build_report", "render_json", "render_timings", "sanitize", "number", "warnings_for",
    "write_json", "write_timings", "write_reports", "check_targets", "check_out_dir", "targets_for",
    "ReportError", "ReportWriteError", "load_report",
]

SCHEMA_NAME = "fkref-conformance-report"
SCHEMA_VERSION = 4
SCHEMA_PATH = Path(__file__).with_name("report_schema.json")
TIMINGS_SCHEMA_NAME = "fkref-timings"
NONFINITE_SUFFIX = "_nonfinite"

# Per-result and summary keys that differ on every run: timings.json only.
TIMING_KEYS = ("load_time_s", "engine_time_s", "total_time_s")
SUMMARY_TIMING_KEYS = ("wall_time_s", "jobs")  # jobs: the machine's cores by default, so not in report.json

REPORT_KINDS = ("json", "markdown", "html", "junit", "timings")
DEFAULT_FILE_NAMES = {"json": "report.json", "markdown": "report.md", "html": "report.html",
                      "junit": "junit.xml", "timings": "timings.json"}

# Dicts keyed by names whose order could vary between runs: written sorted.
_SORTED_RESULT_KEYS = ("links", "missing_links")


# -- building ---------------------------------------------------------------------------
def build_report(
    results: Sequence[Any],
    *,
    engines: Mapping[str, Mapping[str, str]],
    tolerances: Mapping[str, Mapping[str, Any]],
    seed: int,
    poses: int,
    complete: bool,
    command: str,
    wall_time_s: float,
    jobs: int | None = None,
    interrupted: str | None = None,
    strict: bool = False,
    warnings: Mapping[str, Sequence[Any]] | None = None,
    planned: int | None = None,
) -> Report:
    """The report dict (schema version 4). ``results`` are `CaseResult` or their JSON
    dicts, in a deterministic order (the specs' order); ``planned`` is the number of
    cases planned (defaults to ``len(results)``)."""
    from fkref.version import __version__

    entries: list[dict[str, Any]] = [dict(r) if isinstance(r, Mapping) else r.to_json() for r in results]
    for r in entries:
        for key in _SORTED_RESULT_KEYS:
            if isinstance(r.get(key), Mapping):
                r[key] = {k: r[key][k] for k in sorted(r[key])}
    counts: dict[str, int] = {}
    for r in entries:
        counts[str(r["status"])] = counts.get(str(r["status"]), 0) + 1
    lint = {str(name): [_warning(w) for w in ws] for name, ws in sorted((warnings or {}).items())}
    report: dict[str, Any] = {
        "schema": SCHEMA_NAME,
        "schema_version": SCHEMA_VERSION,
        "fkref_version": __version__,
        "created": _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0).isoformat(),
        "command": command,
        "complete": bool(complete),
        "interrupted": interrupted,
        "strict": bool(strict),
        "seed": seed,
        "random_poses": poses,
        "engines": {name: dict(info) for name, info in engines.items()},
        "tolerances": {name: dict(t) for name, t in tolerances.items()},
        "warnings": lint,
        "summary": {
            "cases": len(entries),
            "planned": len(entries) if planned is None else planned,
            "by_status": dict(sorted(counts.items())),
            "failures": sum(is_failure(cast(ResultJSON, r), strict) for r in entries),
            "wall_time_s": wall_time_s,
            **({} if jobs is None else {"jobs": jobs}),
        },
        "results": entries,
    }
    return cast(Report, report)


def _warning(w: Any) -> dict[str, str]:
    """A lint warning as ``{"code", "message"}``: from a mapping or an object with
    ``code`` and ``message`` attributes (`fkref.readers.lint`'s warnings)."""
    if isinstance(w, Mapping):
        return {"code": str(w["code"]), "message": str(w["message"])}
    return {"code": str(w.code), "message": str(w.message)}


# -- reading values back ----------------------------------------------------------------
_FLAG_VALUES = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


def number(d: Mapping[str, Any] | None, key: str) -> float | None:
    """``d[key]`` as a float: None when absent or null, NaN/inf from a ``_nonfinite``
    flag (a loaded report) or as is (a report in memory)."""
    if not d:
        return None
    value = d.get(key)
    if value is None:
        flag = d.get(key + NONFINITE_SUFFIX)
        return _FLAG_VALUES.get(flag) if isinstance(flag, str) else None
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return None
    return float(value)


def warnings_for(report: Report, case: str) -> list[WarningJSON]:
    """The lint warnings of a case: those recorded under its name, else its robot's."""
    from fkref.harness.runner import FLOATING_BASE_SUFFIX

    warnings = report.get("warnings") or {}
    if case in warnings:
        return list(warnings[case])
    base = case[: -len(FLOATING_BASE_SUFFIX)] if case.endswith(FLOATING_BASE_SUFFIX) else case
    return list(warnings.get(base, []))


# -- JSON -------------------------------------------------------------------------------
def _nonfinite_flag(x: float) -> str:
    return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")


def _round(x: float) -> float:
    """4 significant digits: plenty for reports and baselines, and half the file."""
    if not math.isfinite(x):
        return x
    rounded = float(f"{x:.4g}")
    return rounded if math.isfinite(rounded) else x  # 1.79769e308 must not round to inf


def sanitize(value: Any, *, rounded: bool = True) -> Any:
    """A JSON-safe copy: floats rounded, non-finite floats replaced by null and a
    ``<key>_nonfinite`` sibling (in a list: null), tuples as lists, keys as strings."""
    if isinstance(value, bool) or value is None:
        return value
    if isinstance(value, str):
        return str.__str__(value)  # a str enum (`fkref.engines.status.Status`) as its plain value
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        x = float(value)
        if not math.isfinite(x):
            return None
        return _round(x) if rounded else x
    if isinstance(value, Mapping):
        out: dict[str, Any] = {}
        for k, v in value.items():
            key = str(k)
            clean = sanitize(v, rounded=rounded)
            out[key] = clean
            if clean is None and isinstance(v, numbers.Real) and not isinstance(v, bool):
                out[key + NONFINITE_SUFFIX] = _nonfinite_flag(float(v))
        return out
    if isinstance(value, (list, tuple)):
        return [sanitize(v, rounded=rounded) for v in value]
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        return sanitize(value.tolist(), rounded=rounded)
    raise TypeError(f"cannot write a {type(value).__name__} into a report")


def _dumps_line(value: Any) -> str:
    return json.dumps(value, separators=(",", ":"), ensure_ascii=False, allow_nan=False)


def _dumps_document(head: Mapping[str, Any], list_key: str, items: list[Any]) -> str:
    """``head`` indented, then ``list_key`` with one item per line, so a diff of two
    reports shows which cases changed."""
    text = json.dumps({**head, list_key: []}, indent=1, ensure_ascii=False, allow_nan=False)
    if not items:
        return text + "\n"
    assert text.endswith(f'"{list_key}": []\n}}')
    body = ",\n".join(_dumps_line(item) for item in items)
    return text[: -len("[]\n}")] + "[\n" + body + "\n ]\n}\n"


def _without_timings(report: Report) -> dict[str, Any]:
    head: dict[str, Any] = {k: v for k, v in report.items() if k != "results"}
    if isinstance(head.get("summary"), Mapping):
        head["summary"] = {k: v for k, v in head["summary"].items() if k not in SUMMARY_TIMING_KEYS}
    results = [{k: v for k, v in r.items() if k not in TIMING_KEYS} for r in report.get("results", [])]
    return {**head, "results": results}


def render_json(report: Report) -> str:
    """report.json: no timings, no NaN/inf literals, one result per line."""
    clean = sanitize(_without_timings(report))
    head = {k: v for k, v in clean.items() if k != "results"}
    return _dumps_document(head, "results", clean["results"])


def render_timings(report: Report) -> str:
    """timings.json: the wall time of the run, then one line per case."""
    summary = report.get("summary") or {}
    head = {
        "schema": TIMINGS_SCHEMA_NAME,
        "created": report.get("created"),
        "command": report.get("command"),
        **{k: summary.get(k) for k in SUMMARY_TIMING_KEYS if k in summary},
    }
    cases = [{"robot": r.get("robot"), "engine": r.get("engine"), "quantity": r.get("quantity", "fk"), **{k: r.get(k) for k in TIMING_KEYS}}
             for r in report.get("results", [])]
    return _dumps_document(sanitize(head), "cases", sanitize(cases))


# -- writing ----------------------------------------------------------------------------
class ReportWriteError(Exception):
    """A report file that cannot be written (or will not be): one line,
    ``cannot write <path>: <why>``. ``written`` lists the files that were written
    before (or despite) the failure; ``errors`` every failure's line."""

    def __init__(self, message: str, *, written: Sequence[Path] = (), errors: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.written = list(written)
        self.errors = list(errors) or [message]


def _why(exc: OSError) -> str:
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


def _write_text(path: Path, text: str) -> None:
    try:
        _write_file(Path(path), _encode(text))
    except OSError as exc:
        raise _cannot(path, _why(exc)) from None


def write_json(report: Report, path: Path) -> None:
    """Write report.json (see `render_json`); raises `ReportWriteError`."""
    _write_text(path, render_json(report))


def write_timings(report: Report, path: Path) -> None:
    """Write timings.json (see `render_timings`); raises `ReportWriteError`."""
    _write_text(path, render_timings(report))


def _render(kind: str, report: Report, strict: bool) -> str:
    from fkref.reports import html, junit, markdown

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
            _write_text(path, text)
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
        raise _cannot(target, f"cannot create a file in {folder}: {_why(exc)}") from None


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
            raise _cannot(path, f"{ancestor}: {_why(exc)}") from None
        break
    if not stat.S_ISDIR(st.st_mode):
        raise _cannot(path, f"{ancestor} is not a directory")
    _probe_folder(ancestor, path, create_dir=ancestor != path.parent)


def check_targets(targets: Mapping[str, Path | None]) -> None:
    """Before any case runs: raise `ReportWriteError` (one line) for a target that could
    not be written: an existing directory, a parent that is not a directory, a folder
    where no file can be created, or two reports sent to the same file. Creates nothing
    (missing folders are made when writing)."""
    seen: dict[str, str] = {}
    for kind, path in targets.items():
        if path is None:
            continue
        path = Path(path)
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
class ReportError(Exception):
    """A file that is not an fkref report of a schema version we read (one line)."""


_SCHEMA: dict[str, Any] | None = None


def _schema() -> dict[str, Any]:
    global _SCHEMA
    if _SCHEMA is None:
        _SCHEMA = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    return _SCHEMA


def _short(text: str, limit: int = 160) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _where(parts: Sequence[Any]) -> str:
    return "/".join(str(p) for p in parts) or "the top level"


def _find_nonfinite(value: Any, where: list[Any]) -> list[Any] | None:
    if isinstance(value, float) and not math.isfinite(value):
        return where
    if isinstance(value, dict):
        items: Any = value.items()
    elif isinstance(value, list):
        items = enumerate(value)
    else:
        return None
    for k, v in items:
        found = _find_nonfinite(v, where + [k])
        if found is not None:
            return found
    return None


def load_report(path: Path) -> Report:
    """Read and validate a report.json against report_schema.json; raises `ReportError`
    with one line naming the file and the problem."""
    import jsonschema

    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise ReportError(f"{path}: cannot read report: {_why(exc)}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ReportError(f"{path}: cannot read report: not UTF-8 (byte {exc.start})") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        ends_early = exc.pos >= len(text.rstrip()) or (text.lstrip().startswith("{") and not text.rstrip().endswith("}"))
        truncated = " (truncated?)" if ends_early else ""
        raise ReportError(
            f"{path}: cannot read report: invalid JSON{truncated}: {exc.msg} at line {exc.lineno} column {exc.colno}"
        ) from None
    except RecursionError:
        raise ReportError(f"{path}: cannot read report: invalid JSON: nested too deeply") from None
    if not isinstance(data, dict):
        raise ReportError(f"{path}: not an fkref report (a JSON {type(data).__name__}, not an object)")
    if data.get("schema") != SCHEMA_NAME:
        raise ReportError(f"{path}: not an fkref report (\"schema\" is {_short(repr(data.get('schema')), 60)}, "
                          f"not {SCHEMA_NAME!r})")
    version = data.get("schema_version")
    if isinstance(version, int) and not isinstance(version, bool) and version != SCHEMA_VERSION:
        advice = "regenerate the baseline" if version < SCHEMA_VERSION else "upgrade fkref"
        raise ReportError(f"{path}: schema version {version}; this fkref reads {SCHEMA_VERSION}: {advice}")
    bad = _find_nonfinite(data, [])
    if bad is not None:
        raise ReportError(f"{path}: not a valid fkref report: at {_where(bad)}: NaN or Infinity is not JSON "
                          f"(fkref writes null and a {NONFINITE_SUFFIX} flag)")
    validator_cls = jsonschema.validators.validator_for(_schema())
    error = jsonschema.exceptions.best_match(validator_cls(_schema()).iter_errors(data))
    if error is not None:
        raise ReportError(f"{path}: not a valid fkref report: at {_where(error.absolute_path)}: {_short(error.message)}")
    return cast(Report, data)
