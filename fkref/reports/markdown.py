"""The Markdown report: the verdict, a conformance matrix (robots x engines), the
findings, lint warnings and adaptations.

Every name (robots, links, joints, engines, reasons) is user data and is escaped: plain
text with `escape`, inline code with `code`; a table row keeps its column count whatever
the names hold. No timings, so two identical runs give the same file but for the
``Created`` line.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import Any

from fkref.engines.status import Match, Status
from fkref.harness.quantities import NOUNS, SHORT_TITLES, UNITS
from fkref.harness.schema import Report, ResultJSON
from fkref.harness.verdict import failure_reason, is_failure
from fkref.model.config import N_EDGE_CASES
from fkref.reports.document import NONFINITE_SUFFIX, number, unexercised_lines

__all__ = ["STATUS_LABELS", "QUANTITY_TITLES", "one_line", "escape", "code", "fmt", "failing", "quantity_of", "cell_text",
           "cell_parts", "cell", "match_note", "verdict_line", "incomplete_line", "matrix_engines", "render"]

# Line breaks, other control characters and bidirectional overrides: a space.
_CONTROL = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]")
_ENTITIES = {"&": "&amp;", "<": "&lt;", ">": "&gt;"}
_PUNCTUATION = set("\\`*[]|~$")

STATUS_LABELS = {
    Status.AGREE.value: "agree",
    Status.DISAGREE.value: "disagree",
    Status.LOAD_FAILED.value: "load failed",
    Status.UNSUPPORTED.value: "unsupported",
    Status.CRASHED.value: "crashed",
    Status.INVALID.value: "invalid",
    Status.FKREF_ERROR.value: "fkref error",
}
_EMPHASIZED = {Status.DISAGREE.value, Status.CRASHED.value, Status.FKREF_ERROR.value}


def one_line(text: object) -> str:
    """``text`` with line breaks and control characters as spaces."""
    return _CONTROL.sub(" ", str(text))


def escape(text: object) -> str:
    """Plain Markdown text, safe anywhere in a line (table cells too): Markdown
    punctuation backslash-escaped, ``& < >`` as entities, line breaks as spaces."""
    s = one_line(text)
    out = []
    for i, ch in enumerate(s):
        if ch in _ENTITIES:
            out.append(_ENTITIES[ch])
        elif ch in _PUNCTUATION:
            out.append("\\" + ch)
        elif ch == "_" and not (0 < i < len(s) - 1 and s[i - 1].isalnum() and s[i + 1].isalnum()):
            out.append("\\_")  # an underscore inside a word never starts emphasis
        else:
            out.append(ch)
    return "".join(out)


def code(text: object, in_table: bool = False) -> str:
    """Inline code showing ``text`` literally: a fence longer than any run of backticks
    inside, padded when needed; pipes escaped in a table cell."""
    s = one_line(text)
    if not s:
        return "(empty)"
    longest = max((len(m) for m in re.findall("`+", s)), default=0)
    fence = "`" * (longest + 1)
    if s[0] in "` " or s[-1] in "` ":
        s = f" {s} "
    if in_table:
        s = s.replace("|", "\\|")
    return f"{fence}{s}{fence}"


def fmt(x: float | None, spec: str = ".1e") -> str:
    """A number: ``-`` when there is none, ``nan``/``inf``/``-inf`` when not finite."""
    if x is None:
        return "-"
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return format(x, spec)


def _match(r: ResultJSON) -> str | None:
    finding = r.get("finding")
    return str(finding.get("match")) if isinstance(finding, Mapping) and finding.get("match") else None


def match_note(r: ResultJSON) -> str:
    """How the result relates to its recorded finding, for a cell: ``(known)`` only when
    the finding explains it."""
    match = _match(r)
    if match == Match.EXPLAINED:
        return "(known)"
    if match == Match.UNEXPLAINED:
        return "(not explained by its finding)"
    if match == Match.RESOLVED:
        return "(resolved)"
    if match == Match.RESOLVED_IN_NEWER:
        return "(resolved in a newer version)"
    return ""


# Short names of the quantities in matrix cells (their order is the reports' order).
QUANTITY_TITLES = SHORT_TITLES


def quantity_of(r: ResultJSON) -> str:
    return str(r.get("quantity") or "fk")


def cell_text(r: ResultJSON) -> tuple[str, str, str]:
    """One quantity's part of a matrix cell as plain text: (status label or "", the
    errors or "", the finding note or ""). The label is empty for ``agree``. Jacobian
    errors are per unit rate; the centre of mass has no rotation."""
    status = str(r["status"])
    if r.get("engine") == "fkref":
        label = "invalid URDF" if status == Status.INVALID else STATUS_LABELS.get(status, status)
        return label, "", ""
    errors = ""
    if status in (Status.AGREE, Status.DISAGREE):
        unit_p, unit_r = UNITS.get(quantity_of(r), ("m", "rad"))
        errors = f"{fmt(number(r, 'max_position_error'))} {unit_p}"
        if unit_r:
            errors += f", {fmt(number(r, 'max_rotation_error'))} {unit_r}"
    label = "" if status == Status.AGREE else STATUS_LABELS.get(status, status)
    return label, errors, match_note(r)


def cell_parts(results: list[ResultJSON]) -> list[tuple[str, ResultJSON]]:
    """A cell's results with the quantity's short name; one part, unnamed, when every
    quantity has the same status and reason (a model that does not load, an invalid one)."""
    if not results:
        return []
    first = results[0]
    same = all(r["status"] == first["status"] and r.get("reason") == first.get("reason") for r in results)
    if len(results) == 1 or (same and str(first["status"]) not in (Status.AGREE, Status.DISAGREE)):
        return [("" if len(results) > 1 or quantity_of(first) == "fk" else QUANTITY_TITLES[quantity_of(first)], first)]
    return [(QUANTITY_TITLES.get(quantity_of(r), quantity_of(r)), r) for r in results]


def _cell_one(r: ResultJSON) -> str:
    label, errors, note = cell_text(r)
    if label and str(r["status"]) in _EMPHASIZED:
        label = f"**{escape(label)}**"
    else:
        label = escape(label)
    return " ".join(part for part in (label, escape(errors), escape(note)) if part)


def cell(results: ResultJSON | list[ResultJSON]) -> str:
    """One matrix cell in Markdown: per quantity, the status, the worst errors when the
    engine ran, and how the result relates to its finding; a quantity the engine does
    not compute is left out."""
    rs = [results] if isinstance(results, Mapping) else list(results)
    shown = [(title, r) for title, r in cell_parts(rs)
             if not (title and r["status"] == Status.UNSUPPORTED and quantity_of(r) != "fk")]
    return "<br>".join((f"{title}: " if title else "") + _cell_one(r) for title, r in shown)


def failing(report: Report) -> list[ResultJSON]:
    strict = bool(report.get("strict", False))
    return [r for r in report.get("results", []) if is_failure(r, strict)]


def verdict_line(report: Report) -> str:
    """``N cases fail the run`` or ``no case fails the run`` (`verdict.is_failure`)."""
    n = len(failing(report))
    strict = " (--strict: known findings fail too)" if report.get("strict") else ""
    if n == 0:
        return f"no case fails the run{strict}"
    return f"{n} case{'s' if n != 1 else ''} fail{'' if n != 1 else 's'} the run{strict}"


def incomplete_line(report: Report) -> str:
    """``Incomplete: the run was interrupted (SIGINT); N of M cases ran.``, or "" for a
    complete run."""
    if report.get("complete", True):
        return ""
    summary = report.get("summary") or {}
    ran = summary.get("cases", len(report.get("results", [])))
    planned = summary.get("planned", ran)
    signal = report.get("interrupted")
    how = f" ({one_line(signal)})" if signal else ""
    return f"Incomplete: the run was interrupted{how}; {ran} of {planned} cases ran."


def matrix_engines(report: Report) -> list[str]:
    """The matrix's columns: every engine of ``report["engines"]`` that is available or
    has results, then any other engine with results (but ``fkref`` itself)."""
    engines = report.get("engines") or {}
    with_results = {str(r["engine"]) for r in report.get("results", [])}
    columns = [e for e, info in engines.items() if "version" in info or e in with_results]
    return columns + sorted(with_results - set(columns) - {"fkref"})


def _value(v: Any) -> str:
    if isinstance(v, (list, tuple)):
        return ",".join(_value(x) for x in v)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return "null" if v is None else str(v)
    return fmt(float(v), "")


def _configuration(config: Mapping[str, Any]) -> str:
    """``joint=value, ...``; null values with a ``_nonfinite`` flag (a loaded report) as nan/inf."""
    parts = []
    for k, v in config.items():
        if k.endswith(NONFINITE_SUFFIX) and k[: -len(NONFINITE_SUFFIX)] in config:
            continue
        text = _value(v) if v is not None else fmt(number(config, k), "")
        parts.append(f"{code(k)}={escape(text)}")
    return ", ".join(parts)


def _finding_lines(r: ResultJSON, strict: bool) -> list[str]:
    status = str(r["status"])
    what = "" if r.get("engine") == "fkref" else f" ({escape(NOUNS.get(quantity_of(r), quantity_of(r)))})"
    head = f"- **{escape(r['engine'])}** on {code(r['robot'])}{what}: {escape(STATUS_LABELS.get(status, status))}"
    note = match_note(r)
    if note:
        head += " " + escape(note)
    lines = [head + (f": {escape(r['reason'])}" if r.get("reason") else "")]
    finding = r.get("finding")
    if isinstance(finding, Mapping):
        text = f"Finding: {escape(finding.get('summary', ''))}"
        if finding.get("seen_with"):
            text += f" (seen with {escape(finding['seen_with'])})"
        text += f"; {escape(finding.get('match', ''))}"
        if finding.get("detail"):
            text += f": {escape(finding['detail'])}"
        lines.append("  - " + text)
    elif r.get("known_finding"):
        lines.append(f"  - Finding: {escape(r['known_finding'])}")
    if is_failure(r, strict):
        lines.append(f"  - Fails the run: {escape(failure_reason(r, strict))}")
    if r.get("disagreeing_links"):
        noun = {"jacobian": "Jacobians", "com": "Entries"}.get(quantity_of(r), "Links")
        lines.append(f"  - {noun}: " + ", ".join(code(link) for link in r["disagreeing_links"]))
    if r.get("missing_links"):
        lines.append("  - Missing links: " + "; ".join(f"{code(k)}: {escape(v)}" for k, v in r["missing_links"].items()))
    rep = r.get("reproducer")
    if isinstance(rep, Mapping):
        config = _configuration(rep.get("configuration") or {}) or "the neutral configuration"
        unit_p, unit_r = UNITS.get(quantity_of(r), ("m", "rad"))
        lines.append(
            f"  - Minimal reproducer: {config} (other joints neutral): {code(rep.get('link', ''))} off by "
            f"{fmt(number(rep, 'position_error'), '.3g')} {unit_p}"
            + (f", {fmt(number(rep, 'rotation_error'), '.3g')} {unit_r}" if unit_r else "")
        )
        if rep.get("command"):
            lines.append(f"  - Reproduce: {code(rep['command'])}")
    return lines


def render(report: Report) -> str:
    results = report.get("results", [])
    strict = bool(report.get("strict", False))
    engines = matrix_engines(report)
    robots = sorted({str(r["robot"]) for r in results})
    by_key: dict[tuple[str, str], list[ResultJSON]] = {}
    for r in results:
        by_key.setdefault((str(r["robot"]), str(r["engine"])), []).append(r)
    lines = ["# fkref conformance report", "", f"**Verdict: {escape(verdict_line(report))}.**", ""]
    incomplete = incomplete_line(report)
    if incomplete:
        lines += [f"**{escape(incomplete)}**", ""]
    lines += [
        f"Generated by {code(report.get('command', 'fkref corpus'))} with fkref {escape(report.get('fkref_version', '?'))}, "
        f"seed {escape(report.get('seed'))}, {escape(report.get('random_poses'))} random poses per case plus "
        f"{N_EDGE_CASES} edge-case poses.",
        "",
        f"Created {escape(report.get('created', ''))}.",
        "",
    ]
    engine_texts = [
        f"{escape(e)} {escape(v['version'])}" if "version" in v else f"{escape(e)} (unavailable: {escape(v.get('unavailable', ''))})"
        for e, v in (report.get("engines") or {}).items()
    ]
    lines += ["Engines: " + (", ".join(engine_texts) or "none") + ".", ""]
    tol_texts = []
    for e, t in (report.get("tolerances") or {}).items():
        rel = number(t, "position_relative")
        tol_texts.append(
            f"{escape(e)}: {fmt(number(t, 'position'), 'g')} m" + (f" + {fmt(rel, 'g')} m/m" if rel else "")
            + f", {fmt(number(t, 'rotation'), 'g')} rad ({escape(t.get('reason', ''))})"
        )
    if tol_texts:
        lines += ["Tolerances: " + "; ".join(tol_texts) + ".", ""]
    lines += [
        "Each cell, per quantity: FK, the largest position and rotation error over every link and pose; "
        "J, the largest Jacobian error over every link, frame and pose (the worst column's linear and angular "
        "velocity, per unit rate); COM, the centre of mass's (and its Jacobian's) largest error. "
        "A quantity the engine does not compute is left out; (known): a recorded finding explains the result.",
        "",
    ]
    if results:
        lines += [
            "| robot | " + " | ".join(escape(e) for e in engines) + " |",
            "|---|" + "---|" * len(engines),
        ]
        for robot in robots:
            invalid = by_key.get((robot, "fkref"))
            cells = [cell(invalid) if invalid is not None else (cell(by_key[(robot, e)]) if (robot, e) in by_key else "")
                     for e in engines]
            lines.append(f"| {escape(robot)} | " + " | ".join(cells) + " |")
    else:
        lines.append("No case ran.")
    lines += ["", "## Findings", ""]
    notable = [r for r in results if r["status"] != Status.AGREE or r.get("finding") or is_failure(r, strict)]
    if not notable:
        lines.append("None: every engine agrees with the reference on every robot." if results else "None.")
    order = {q: i for i, q in enumerate(QUANTITY_TITLES)}
    notable = [r for r in notable if not (r["status"] == Status.UNSUPPORTED and quantity_of(r) != "fk"
                                          and not r.get("finding"))]
    for r in sorted(notable, key=lambda r: (str(r["engine"]), str(r["robot"]), order.get(quantity_of(r), 9))):
        lines += _finding_lines(r, strict)
    lines += ["", "## Lint warnings", ""]
    warnings = report.get("warnings") or {}
    if any(warnings.values()):
        lines += ["Specification violations that leave FK defined.", ""]
        for name in sorted(warnings):
            if warnings[name]:
                lines.append(f"- {code(name)}:")
                lines += [f"  - {code(w.get('code', ''))}: {escape(w.get('message', ''))}" for w in warnings[name]]
    else:
        lines.append("None.")
    not_checked = report.get("not_checked") or {}
    if not_checked:
        lines += ["", "## Files not checked", "", "Every file of a model suffix found in the folders and not checked, "
                  "with why (a file that cannot be read fails the run).", ""]
        lines += [f"- {code(path)}: {escape(str(e.get('status', '')))}: {escape(str(e.get('reason', '')))}"
                  for path, e in not_checked.items()]
    still = unexercised_lines(report)
    if still:
        lines += ["", "## Never exercised", "", "Joints that no sampled pose moved: agreement says nothing of their "
                  "motion.", ""]
        lines += [f"- {code(name)}: {escape(text)}" for name, text in still]
    adapted = sorted({(str(r["engine"]), str(a.get("description", ""))) for r in results for a in r.get("adaptations") or []})
    lines += ["", "## Adaptations applied", ""]
    lines += [f"- {escape(engine)}: {escape(text)}" for engine, text in adapted] or ["None."]
    return "\n".join(lines) + "\n"

