"""JUnit XML: one test case per robot x engine, for CI systems.

A case fails when `verdict.is_failure` says so (message: `verdict.failure_reason`);
other non-agreeing cases are skipped. An interrupted run has ``<properties>`` saying so
and one more test case, ``fkref.run`` / ``run-complete``, in error, so CI fails it.
Lint warnings go to each case's ``<system-out>``. Every attribute and text is stripped
of what XML 1.0 cannot hold (control characters, lone surrogates, U+FFFE, U+FFFF).
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from typing import Any

from fkref.engines.status import Status
from fkref.harness.schema import Report, ResultJSON, WarningJSON
from fkref.harness.verdict import failure_reason, is_failure
from fkref.reports.document import number, unexercised_lines, warnings_for
from fkref.reports.markdown import cell_text, incomplete_line

__all__ = ["is_failure", "xml_text", "render"]  # is_failure: re-exported from verdict, for compatibility

_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def xml_text(value: object) -> str:
    """``value`` as text XML 1.0 can hold: forbidden characters removed."""
    return _NOT_XML.sub("", str(value))


def _element(parent: ET.Element, tag: str, text: str | None = None, **attrs: Any) -> ET.Element:
    el = ET.SubElement(parent, tag, {k: xml_text(v) for k, v in attrs.items()})
    if text is not None:
        el.text = xml_text(text)
    return el


def _seconds(x: float | None) -> str | None:
    return None if x is None or not math.isfinite(x) else f"{x:.3f}"


def _details(r: ResultJSON) -> str:
    label, errors, note = cell_text(r)
    lines = [" ".join(p for p in (label or str(r["status"]), errors, note) if p)]
    if r.get("reason"):
        lines.append(str(r["reason"]))
    if r.get("disagreeing_links"):
        lines.append(("entries: " if r.get("quantity", "fk") != "fk" else "links: ")
                     + ", ".join(map(str, r["disagreeing_links"])))
    rep = r.get("reproducer")
    if isinstance(rep, Mapping) and rep.get("command"):
        lines.append("reproduce: " + str(rep["command"]))
    return "\n".join(lines)


def _lint_line(w: WarningJSON) -> str:
    where = ":".join(str(w[k]) for k in ("file", "line", "column") if k in w)
    return f"{where + ': ' if where else ''}{w.get('code', '')}: {w.get('message', '')}"


def render(report: Report, strict: bool = False) -> str:
    """The JUnit XML document; ``strict`` (or the report's own ``strict``): known
    findings fail too."""
    strict = bool(strict or report.get("strict", False))
    results = report.get("results", [])
    suite = ET.Element("testsuite", name="fkref-conformance")
    complete = bool(report.get("complete", True))
    props = {"fkref_version": report.get("fkref_version", ""), "seed": report.get("seed", ""),
             "strict": str(strict).lower(), "complete": str(complete).lower()}
    if not complete:
        props["interrupted"] = report.get("interrupted") or "unknown"
    properties = _element(suite, "properties")
    for name, value in props.items():
        _element(properties, "property", name=name, value=value)
    failures = skipped = errors = 0
    still = unexercised_lines(report)
    files = report.get("model_files", {})
    not_applicable = []  # an engine that computes no such quantity: nothing to test, not a skip
    for r in results:
        quantity = str(r.get("quantity") or "fk")
        if r["status"] == Status.UNSUPPORTED and str(r.get("reason", "")).startswith(f"{r['engine']} computes no"):
            not_applicable.append(f"{r['robot']}: {r.get('reason', '')}")
            continue
        # One test per robot, engine and quantity; FK keeps the robot's name alone.
        attrs = {"classname": f"fkref.{r['engine']}", "name": r["robot"] if quantity == "fk" else f"{r['robot']} ({quantity})"}
        if str(r["robot"]) in files:  # the model's file, where CI points (GitLab, Jenkins read it)
            attrs["file"] = files[str(r["robot"])]
        seconds = _seconds(number(r, "total_time_s"))
        if seconds is not None:
            attrs["time"] = seconds
        case = _element(suite, "testcase", **attrs)
        if is_failure(r, strict):
            failures += 1
            # What failed, in the title CI shows: engine, quantity, status and why.
            title = f"{r['engine']} {quantity}: {failure_reason(r, strict)}"
            if r.get("reason") and str(r["reason"]) not in title:
                title += f": {r['reason']}"
            _element(case, "failure", _details(r), message=title, type=r["status"])
        elif r["status"] != Status.AGREE:
            skipped += 1
            finding = r.get("finding")
            why = r.get("known_finding") or (finding["summary"] if finding else "") or r.get("reason") or ""
            _element(case, "skipped", message=f"{r['status']}" + (f" ({why})" if why else ""))
        lint = warnings_for(report, str(r["robot"]))
        out = [f"never exercised: {text}" for name, text in still if name == r["robot"]]
        if lint:
            out.insert(0, "lint warnings (specification violations that leave FK defined):\n"
                       + "\n".join(_lint_line(w) for w in lint))
        if out:
            _element(case, "system-out", "\n".join(out))
    tests = len(results) - len(not_applicable)
    suite_out = []  # one <system-out> for the suite, as the JUnit schema allows
    if not_applicable:
        suite_out.append("not applicable (the engine computes no such quantity):\n" + "\n".join(not_applicable))
    not_checked = report.get("not_checked") or {}
    for path, entry in not_checked.items():
        if entry.get("status") == "unreadable":  # fails the run (exit 2): a test in error, where CI shows it
            tests += 1
            errors += 1
            case = _element(suite, "testcase", classname="fkref.files", name=path, file=path)
            _element(case, "error", entry.get("reason", ""), message=f"cannot be read: {entry.get('reason', '')}",
                     type="unreadable")
    left_out = [f"{path}: {entry.get('reason', '')}" for path, entry in not_checked.items()
                if entry.get("status") != "unreadable"]
    if left_out:
        suite_out.append("files found and not checked:\n" + "\n".join(left_out))
    if suite_out:
        _element(suite, "system-out", "\n".join(suite_out))
    if not complete:
        tests += 1
        errors += 1
        case = _element(suite, "testcase", classname="fkref.run", name="run-complete")
        message = incomplete_line(report)
        _element(case, "error", message, message=message, type="interrupted")
    suite.set("tests", str(tests))
    suite.set("failures", str(failures))
    suite.set("errors", str(errors))
    suite.set("skipped", str(skipped))
    wall = _seconds(number(report.get("summary"), "wall_time_s"))
    if wall is not None:
        suite.set("time", wall)
    return ET.tostring(suite, encoding="unicode", xml_declaration=True) + "\n"
