"""The JSON conformance report (versioned schema): built from a run's results, and
rendered as JSON. Writing report files is `fkref.reports.write`, reading one back
(``--baseline``) `fkref.reports.load`, each other format its own renderer.

Reports are meant to be diffed and committed: two runs with the same seed and engines
give byte-identical ``report.json`` (and ``report.md``) apart from the ``created`` line.
Timings, which differ on every run, go to a file of their own (``timings.json``).

report.json is strict JSON: a non-finite number at key ``k`` is written as ``null``
with a sibling ``k_nonfinite`` of ``"nan"``, ``"inf"`` or ``"-inf"`` (in a list: ``null``).
`number` reads such a value back as a float.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import numbers
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, cast

from fkref.harness.schema import Report, ResultJSON, WarningJSON
from fkref.harness.verdict import is_failure

__all__ = [
    "SCHEMA_NAME", "SCHEMA_VERSION", "SCHEMA_PATH", "NONFINITE_SUFFIX", "TIMINGS_SCHEMA_NAME", "DEFAULT_FILE_NAMES", "TIMING_KEYS",
    "REPORT_KINDS", "build_report", "render_json", "render_timings", "sanitize", "number", "warnings_for",
]

SCHEMA_NAME = "fkref-conformance-report"
SCHEMA_VERSION = 4
SCHEMA_PATH = Path(__file__).with_name("report_schema.json")
TIMINGS_SCHEMA_NAME = "fkref-timings"
NONFINITE_SUFFIX = "_nonfinite"

# Per-result and summary keys that differ on every run: timings.json only.
TIMING_KEYS = ("load_time_s", "engine_time_s", "total_time_s")
SUMMARY_TIMING_KEYS = ("wall_time_s", "jobs")  # jobs: the machine's cores by default, so not in report.json

REPORT_KINDS = ("json", "markdown", "html", "junit", "sarif", "timings")
DEFAULT_FILE_NAMES = {"json": "report.json", "markdown": "report.md", "html": "report.html",
                      "junit": "junit.xml", "sarif": "report.sarif", "timings": "timings.json"}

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
    unexercised: Mapping[str, Mapping[str, Any]] | None = None,
    model_files: Mapping[str, str] | None = None,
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
        "unexercised": {str(name): dict(u) for name, u in sorted((unexercised or {}).items())},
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
    if model_files:
        report["model_files"] = {str(name): str(model_files[name]) for name in sorted(model_files)}
    return cast(Report, report)


def _warning(w: Any) -> dict[str, Any]:
    """A lint warning as ``{"code", "message"}`` and, when known, ``file``, ``line``,
    ``column``: from a mapping or a `fkref.readers.lint.LintWarning`."""
    if not isinstance(w, Mapping):
        where = getattr(w, "location", None)
        w = {"code": w.code, "message": w.message,
             **({} if where is None else {"file": where.file, "line": where.line, "column": where.column})}
    out: dict[str, Any] = {"code": str(w["code"]), "message": str(w["message"])}
    if w.get("file") is not None:
        out["file"] = str(w["file"])
    for key in ("line", "column"):
        if isinstance(w.get(key), int):
            out[key] = int(w[key])
    return out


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


def unexercised_lines(report: Report) -> list[tuple[str, str]]:
    """(robot, sentence) for each robot with joints no pose moved (`fkref.harness.coverage`)."""
    from fkref.harness.coverage import Unexercised

    return [(name, Unexercised.from_json(u).sentence()) for name, u in sorted((report.get("unexercised") or {}).items())
            if u.get("joints")]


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
