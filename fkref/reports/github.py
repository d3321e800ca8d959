"""GitHub Actions annotations: workflow commands (``::error file=...,line=...::text``)
that put what fkref found on the user's lines in a pull request's diff.

The same selection and levels as `fkref.reports.sarif` (``warning`` lint, ``error``
failures, ``notice`` explained results). Escaped as the Actions toolkit escapes them: in
the text ``%``, CR and LF; in properties also ``:`` and ``,``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

from fkref.harness.schema import Report
from fkref.reports.sarif import findings

__all__ = ["render", "in_github_actions"]

_LEVELS = {"error": "error", "warning": "warning", "note": "notice"}


def in_github_actions(environ: Mapping[str, str] = os.environ) -> bool:
    return environ.get("GITHUB_ACTIONS") == "true"


def _data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _property(text: str) -> str:
    return _data(text).replace(":", "%3A").replace(",", "%2C")


def render(report: Report, strict: bool = False) -> list[str]:
    """One workflow command per finding, in the report's order."""
    lines = []
    for found in findings(report, strict):
        properties = {"title": f"fkref {found.rule}"}
        if found.file is not None:
            properties["file"] = os.path.relpath(found.file) if os.path.isabs(found.file) else found.file
        if found.line:
            properties["line"] = str(found.line)
        if found.column:
            properties["col"] = str(found.column)
        shown = ",".join(f"{k}={_property(v)}" for k, v in properties.items())
        lines.append(f"::{_LEVELS[found.level]} {shown}::{_data(found.text)}")
    return lines
