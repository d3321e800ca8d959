"""SARIF 2.1.0, for code scanning (GitHub's, and other SARIF viewers): what is wrong with
the user's file, at the user's lines.

One SARIF result per lint warning (rule ``lint/<code>``, at its element's file, line and
column), per engine result that fails the run or is explained by a known engine
behaviour (rule ``engine/<status>``, at the model's file), per file that could not be
read, and one for an interrupted run. Levels: a failure is ``error``; lint is
``warning`` (``error`` under ``--strict``); an explained result ``note``. Paths under the
working directory are written relative to it (``%SRCROOT%``), others as ``file://`` URIs.
"""

from __future__ import annotations

import json
import os
import urllib.parse
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from fkref.harness.schema import Report, ResultJSON
from fkref.harness.verdict import failure_reason, is_failure
from fkref.readers.lint import CODES
from fkref.reports.markdown import incomplete_line

__all__ = ["Found", "findings", "render", "locations"]

SCHEMA_URI = "https://json.schemastore.org/sarif-2.1.0.json"
_ENGINE_RULES = {  # by `fkref.engines.status.Status`
    "disagree": "an engine's numbers differ from the reference's beyond its tolerance",
    "load_failed": "an engine refuses or cannot load the model",
    "crashed": "an engine crashed on the model, or its worker died or hung",
    "invalid": "fkref rejects the model, or FK overflows on it",
    "fkref_error": "fkref itself failed (fkref's bug, not the engine's)",
}


def _uri(path: str) -> tuple[str, bool]:
    """The path as a SARIF artifact URI, and whether it is relative to ``%SRCROOT%``."""
    absolute = os.path.abspath(path)
    relative = os.path.relpath(absolute)
    if not relative.startswith(".."):
        return urllib.parse.quote(Path(relative).as_posix()), True
    return Path(absolute).as_uri(), False


def locations(file: str | None, line: int | None = None, column: int | None = None) -> list[dict[str, Any]]:
    """A SARIF ``locations`` list (empty without a file)."""
    if not file or file.startswith("<"):  # <stdin>, <string>: no file to point at
        return []
    uri, relative = _uri(file)
    artifact: dict[str, Any] = {"uri": uri, **({"uriBaseId": "%SRCROOT%"} if relative else {})}
    physical: dict[str, Any] = {"artifactLocation": artifact}
    if line:
        physical["region"] = {"startLine": line, **({"startColumn": column} if column else {})}
    return [{"physicalLocation": physical}]


@dataclass(frozen=True)
class Found:
    """One thing to show: its rule (``lint/<code>``, ``engine/<status>``, ...), level
    (``error``, ``warning``, ``note``), text, and where (the user's file, line, column)."""

    rule: str
    level: str
    text: str
    file: str | None = None
    line: int | None = None
    column: int | None = None


def findings(report: Report, strict: bool = False) -> list[Found]:
    """What a report shows on the user's files, in its order (module docstring)."""
    files: Mapping[str, str] = report.get("model_files", {})
    found = []
    for name, warnings in sorted((report.get("warnings") or {}).items()):
        for w in warnings:
            found.append(Found(f"lint/{w['code']}", "error" if strict else "warning", str(w["message"]),
                               w.get("file") or files.get(name), w.get("line"), w.get("column")))
    for r in report.get("results", []):
        file = files.get(str(r["robot"]))  # the model's file: the engine's verdict is on all of it
        text = _result_text(r)
        if is_failure(r, strict):
            found.append(Found(f"engine/{r['status']}", "error", f"{text}: {failure_reason(r, strict)}", file))
        elif (finding := r.get("finding")) and finding.get("rule"):
            found.append(Found(f"engine/{r['status']}", "note", f"{text}: explained by {finding.get('detail', '')}",
                               file))
    for path, entry in (report.get("not_checked") or {}).items():
        if entry.get("status") == "unreadable":
            found.append(Found("file/unreadable", "error", f"{path}: cannot be read: {entry.get('reason', '')}", path))
    if not report.get("complete", True):
        found.append(Found("run/incomplete", "error", incomplete_line(report)))
    return found


def _result_text(r: ResultJSON) -> str:
    quantity = str(r.get("quantity") or "fk")
    reason = f": {r['reason']}" if r.get("reason") else ""
    return f"{r['robot']}: {r['engine']} {quantity} {r['status']}{reason}"


def _rule(rule_id: str) -> dict[str, Any]:
    kind, _, name = rule_id.partition("/")
    text = {"lint": CODES.get(name, ""), "engine": _ENGINE_RULES.get(name, "")}.get(kind) or {
        "file/unreadable": "a model file fkref cannot read", "run/incomplete": "the run was interrupted"}.get(rule_id, "")
    return {"id": rule_id, "name": name or kind, "shortDescription": {"text": text or rule_id}}


def _result(found: Found, rule_index: int) -> dict[str, Any]:
    where = locations(found.file, found.line, found.column)
    return {"ruleId": found.rule, "ruleIndex": rule_index, "level": found.level, "message": {"text": found.text},
            **({"locations": where} if where else {})}


def render(report: Report, strict: bool = False) -> str:
    """The SARIF log (one run); ``strict`` (or the report's own): lint and known
    findings are errors."""
    from fkref.version import __version__

    strict = bool(strict or report.get("strict", False))
    found = findings(report, strict)
    rule_ids = sorted({f.rule for f in found})
    index = {rule: i for i, rule in enumerate(rule_ids)}
    log = {
        "$schema": SCHEMA_URI,
        "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {"name": "fkref", "version": __version__, "rules": [_rule(r) for r in rule_ids]}},
            "invocations": [{"executionSuccessful": bool(report.get("complete", True)),
                             "commandLine": str(report.get("command", ""))}],
            "results": [_result(f, index[f.rule]) for f in found],
        }],
    }
    return json.dumps(log, indent=1, ensure_ascii=False) + "\n"
