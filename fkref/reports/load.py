"""Reading a report back (``fkref corpus --baseline``): validated against its schema,
its non-finite flags turned back into numbers."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any, cast

from fkref.harness.schema import Report
from fkref.reports.document import NONFINITE_SUFFIX, SCHEMA_NAME, SCHEMA_PATH, SCHEMA_VERSION
from fkref.reports.write import oserror_text

__all__ = ["ReportError", "load_report"]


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
        raise ReportError(f"{path}: cannot read report: {oserror_text(exc)}") from None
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
