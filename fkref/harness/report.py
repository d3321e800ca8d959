"""The JSON conformance report (versioned schema), and loading one back."""

from __future__ import annotations

import datetime as _dt
import json
from pathlib import Path
from typing import Any

from .runner import CaseResult

SCHEMA_NAME = "fkref-conformance-report"
SCHEMA_VERSION = 1
SCHEMA_PATH = Path(__file__).with_name("report_schema.json")


def build_report(
    results: list[CaseResult],
    *,
    engines: dict[str, dict[str, str]],
    tolerances: dict[str, dict[str, Any]],
    seed: int,
    poses: int,
    complete: bool,
    command: str,
    wall_time_s: float,
) -> dict[str, Any]:
    from .. import __version__

    counts: dict[str, int] = {}
    for r in results:
        counts[r.status] = counts.get(r.status, 0) + 1
    return {
        "schema": SCHEMA_NAME,
        "schema_version": SCHEMA_VERSION,
        "fkref_version": __version__,
        "created": _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0).isoformat(),
        "command": command,
        "complete": complete,
        "seed": seed,
        "random_poses": poses,
        "engines": engines,
        "tolerances": tolerances,
        "summary": {"cases": len(results), "by_status": counts, "wall_time_s": wall_time_s},
        "results": [r.to_json() for r in results],
    }


def _rounded(value: Any) -> Any:
    """Errors and timings to 4 significant digits: plenty for reports and baselines,
    and half the file."""
    if isinstance(value, float):
        return float(f"{value:.4g}")
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_rounded(v) for v in value]
    return value


def write_json(report: dict[str, Any], path: Path) -> None:
    """One result per line, so a diff of two reports shows which cases changed."""
    path.parent.mkdir(parents=True, exist_ok=True)
    head = {k: v for k, v in _rounded(report).items() if k != "results"}
    lines = [json.dumps(r, separators=(",", ":")) for r in _rounded(report["results"])]
    text = json.dumps(head, indent=1)[:-2] + ',\n "results": [\n' + ",\n".join(lines) + "\n ]\n}\n"
    path.write_text(text, encoding="utf-8")


class ReportError(Exception):
    """A file that is not an fkref report of a schema version we read."""


def load_report(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ReportError(f"{path}: cannot read report: {exc}") from None
    if not isinstance(data, dict) or data.get("schema") != SCHEMA_NAME:
        raise ReportError(f"{path}: not an fkref report (no \"schema\": {SCHEMA_NAME!r})")
    if data.get("schema_version") != SCHEMA_VERSION:
        raise ReportError(f"{path}: report schema version {data.get('schema_version')!r}, this fkref reads {SCHEMA_VERSION}")
    return data
