"""A self-contained HTML report: verdict, matrix, plots as inline SVG, findings, lint
warnings, adaptations. No scripts, no external resources; every name escaped.

It renders whatever the report holds: None and NaN errors, no results, unavailable
engines, interrupted runs.
"""

from __future__ import annotations

import html as _html
import math
from collections.abc import Mapping

from fkref.engines.status import Status
from fkref.harness.quantities import NOUNS, UNITS
from fkref.harness.schema import FigureJSON, Report, ResultJSON
from fkref.harness.verdict import failure_reason, is_failure
from fkref.model.config import N_EDGE_CASES
from fkref.reports.document import NONFINITE_SUFFIX, number, unexercised_lines
from fkref.reports.figures import ENGINE_COLOUR, MISSING_COLOUR, stick_figure_svg, tree_svg
from fkref.reports.markdown import (
    QUANTITY_TITLES,
    STATUS_LABELS,
    cell_parts,
    cell_text,
    failing,
    fmt,
    incomplete_line,
    match_note,
    matrix_engines,
    one_line,
    quantity_of,
    verdict_line,
)

__all__ = ["esc", "render"]

_COLORS = {"agree": "#d8f0d8", "disagree": "#f6c8c8", "load_failed": "#eee", "unsupported": "#eee",
           "crashed": "#f09090", "invalid": "#ddd", "fkref_error": "#f0c070"}
_BINS = list(range(-17, 2))  # log10 of the error, from 1e-17 to 10

_STYLE = """
body{font-family:sans-serif;margin:2em;max-width:100%}
table{border-collapse:separate;border-spacing:0;font-size:12px}
td,th{border:1px solid #ccc;padding:2px 6px;text-align:left;white-space:nowrap}
.matrix{overflow-x:auto;max-width:100%;border:1px solid #ccc}
.matrix th:first-child{position:sticky;left:0;background:#fff;z-index:1}
.matrix thead th{background:#f4f4f4}
.matrix thead th:first-child{z-index:2}
td.fail{font-weight:bold;outline:2px solid #b00;outline-offset:-2px}
.banner{padding:.5em 1em;border-radius:4px;font-weight:bold}
.ok{background:#d8f0d8}.bad{background:#f6c8c8}.warn{background:#fde9b0}
.plots svg{margin:6px}
code{background:#f4f4f4;padding:0 2px;white-space:pre-wrap}
li{margin:.2em 0}
""".strip()


def esc(value: object) -> str:
    """Text for HTML content or a quoted attribute: ``& < > " '`` escaped, control
    characters (which HTML forbids) as spaces."""
    return _html.escape(one_line(value), quote=True)


def _code(value: object) -> str:
    return f"<code>{esc(value)}</code>"


def _finite(values: list[float | None]) -> tuple[list[float], int]:
    """The finite values, and how many were not finite (None are dropped)."""
    kept = [v for v in values if v is not None and math.isfinite(v)]
    return kept, sum(1 for v in values if v is not None and not math.isfinite(v))


def _log10(v: float) -> float:
    return math.log10(max(v, 1e-17))


_MAX_FIGURES = 60  # stick figures per page: a corpus report has a hundred and more
_WITHIN, _OUTSIDE = "#4a7bb7", "#b74a4a"  # bars within the engine's tolerance, and outside it


def _histogram_svg(title: str, values: list[float | None], tolerance: float | None, empty: str,
                   width: int = 420, height: int = 150) -> str:
    """Distribution of log10(errors) (per case and link), one bar per decade, the
    decades above the engine's ``tolerance`` in red and the tolerance drawn as a line;
    NaN and inf counted apart; ``empty`` says why there is nothing to draw."""
    finite, nonfinite = _finite(values)
    counts = [0] * len(_BINS)
    for v in finite:
        k = int(math.floor(_log10(v)))
        counts[min(max(k, _BINS[0]), _BINS[-1]) - _BINS[0]] += 1
    top = max(counts) or 1
    bar = (width - 40) / len(_BINS)
    parts = [f'<svg width="{width}" height="{height + 40}" role="img"><title>{esc(title)}</title>',
             f'<text x="4" y="14" font-size="12">{esc(title)}</text>']
    if not finite and not nonfinite:
        parts.append(f'<text x="30" y="{height / 2:.0f}" font-size="11">{esc(empty)}</text></svg>')
        return "".join(parts)
    for i, c in enumerate(counts):
        h = (height - 30) * c / top
        x = 30 + i * bar
        above = tolerance is not None and 10.0 ** (_BINS[i] + 1) > tolerance
        if c:
            parts.append(f'<rect x="{x:.1f}" y="{height - h:.1f}" width="{bar - 2:.1f}" height="{h:.1f}" '
                         f'fill="{_OUTSIDE if above else _WITHIN}"/>')
            parts.append(f'<text x="{x:.1f}" y="{height - h - 2:.1f}" font-size="9">{c}</text>')
        if i % 3 == 0:
            parts.append(f'<text x="{x:.1f}" y="{height + 14}" font-size="9">1e{_BINS[i]}</text>')
    if tolerance is not None and tolerance > 0:
        x = 30 + (_log10(tolerance) - _BINS[0]) * bar
        parts.append(f'<line x1="{x:.1f}" y1="20" x2="{x:.1f}" y2="{height}" stroke="#333" stroke-dasharray="3,2"/>'
                     f'<text x="{x + 2:.1f}" y="28" font-size="9">tolerance {esc(fmt(tolerance, ".0e"))}</text>')
    caption = "link error (max over poses), log scale; red: decades above the tolerance"
    if nonfinite:
        caption += f"; {nonfinite} not finite (NaN or inf)"
    parts.append(f'<text x="30" y="{height + 30}" font-size="10">{esc(caption)}</text></svg>')
    return "".join(parts)


def _worst_links_svg(title: str, unit: str, items: list[tuple[str, float, bool]], width: int = 640) -> str:
    """Horizontal bars of log10(error) [``unit``] for the worst links (NaN and inf at
    full length), red where the link disagrees (outside its engine's tolerance)."""
    height = 18 * len(items) + 40
    parts = [f'<svg width="{width}" height="{height}" role="img"><title>{esc(title)}</title>',
             f'<text x="4" y="14" font-size="12">{esc(title)} [{esc(unit)}]</text>']
    for i, (label, v, outside) in enumerate(items):
        full = width - 380
        w = full if not math.isfinite(v) else max(1.0, min(full, (_log10(v) + 17) / 18 * full))
        y = 22 + 18 * i
        shown = label if len(label) <= 60 else label[:59] + "\u2026"
        parts.append(f'<text x="4" y="{y + 11}" font-size="10"><title>{esc(label)}</title>{esc(shown)}</text>')
        parts.append(f'<rect x="330" y="{y}" width="{w:.1f}" height="13" fill="{_OUTSIDE if outside else _WITHIN}"/>')
        parts.append(f'<text x="{334 + w:.1f}" y="{y + 11}" font-size="10">{esc(fmt(v, ".2g"))}</text>')
    if not items:
        parts.append(f'<text x="4" y="{height - 20}" font-size="10">no link errors recorded</text>')
    parts.append(f'<text x="4" y="{height - 4}" font-size="10">log scale from 1e-17 {esc(unit)}; red: outside the '
                 "engine's tolerance (the link disagrees), blue: within it</text></svg>")
    return "".join(parts)


def _worst(fk_results: list[ResultJSON], error: str) -> list[tuple[str, float, bool]]:
    """The 20 largest link errors, ``error`` "position" or "rotation" (NaN first): label,
    value, and whether the link disagrees."""
    items: list[tuple[str, float, bool]] = []
    for r in fk_results:
        disagreeing = set(r.get("disagreeing_links") or [])
        for link, position, rotation in _link_errors(r):
            value = position if error == "position" else rotation
            if value is not None:
                items.append((f"{link} ({r['robot']}, {r['engine']})", value, link in disagreeing))
    items.sort(key=lambda item: (-(math.inf if math.isnan(item[1]) else item[1]), item[0]))
    return items[:20]


def _tree_of(r: ResultJSON, figure: FigureJSON) -> str:
    """The result's kinematic tree, its disagreeing links red, those the engine lacks grey."""
    bad = set(r.get("disagreeing_links") or [])
    colours = {item["link"]: MISSING_COLOUR if item["engine"] is None else ENGINE_COLOUR
               for item in figure["links"] if item["link"] in bad}
    return tree_svg(f"{r['robot']}, {r['engine']}: the kinematic tree",
                    [(item["link"], item["parent"]) for item in figure["links"]], colours,
                    "red: the link disagrees; grey: the engine has no such link; blue: it agrees")


def _worst_link(r: ResultJSON) -> str:
    worst = r.get("worst")
    return str(worst["link"]) if worst else "?"


def _why_empty(report: Report, engine: str) -> str:
    """Why an engine's histogram has nothing in it."""
    info = (report.get("engines") or {}).get(engine, {})
    if "unavailable" in info:
        return f"nothing to draw: {engine} is not available ({one_line(info['unavailable'])[:60]})"
    return f"nothing to draw: {engine} compared no link (it loaded no model, or supports none)"


def _link_errors(r: ResultJSON) -> list[tuple[str, float | None, float | None]]:
    links = r.get("links") or {}
    return [(str(link), number(s, "max_position_error"), number(s, "max_rotation_error"))
            for link, s in links.items() if isinstance(s, Mapping)]


_SEVERITY = {"agree": 0, "unsupported": 1, "load_failed": 2, "invalid": 2, "disagree": 3, "fkref_error": 4, "crashed": 5}


def _shown(r: ResultJSON) -> bool:
    """Whether a result is worth a line: not a quantity the engine simply does not compute."""
    return not (r["status"] == Status.UNSUPPORTED and quantity_of(r) != "fk" and not r.get("finding"))


def _cell(rs: list[ResultJSON] | None, strict: bool) -> str:
    if not rs:
        return "<td></td>"
    parts = [(title, r) for title, r in cell_parts(rs) if not title or _shown(r)] or cell_parts(rs)[:1]
    # One line per part (quantity, status, errors, note): narrow columns, so eleven
    # engines fit a screen beside the robot names.
    lines, titles = [], []
    for title, r in parts:
        label, errors, note = cell_text(r)
        head = f"<b>{esc(title)}</b> " if title else ""
        lines.append(head + "<br>".join(esc(p) for p in [label, *errors.split(", "), note] if p))
        why = failure_reason(r, strict) if is_failure(r, strict) else (r.get("reason") or STATUS_LABELS.get(str(r["status"]), ""))
        titles.append(f"{title}: {why}" if title else why)
    fails = any(is_failure(r, strict) for _, r in parts)
    worst = max((r for _, r in parts), key=lambda r: _SEVERITY.get(str(r["status"]), 5))
    color = _COLORS.get(str(worst["status"]), "#fff")
    cls = ' class="fail"' if fails else ""
    return f'<td{cls} style="background:{color}" title="{esc("; ".join(titles))}">{"<br>".join(lines)}</td>'


def _finding_item(r: ResultJSON, strict: bool) -> str:
    status = str(r["status"])
    what = "" if r.get("engine") == "fkref" else f" ({esc(NOUNS.get(quantity_of(r), quantity_of(r)))})"
    head = f"<b>{esc(r['engine'])}</b> on {_code(r['robot'])}{what}: {esc(STATUS_LABELS.get(status, status))}"
    note = match_note(r)
    if note:
        head += " " + esc(note)
    if r.get("reason"):
        head += ": " + esc(r["reason"])
    sub = []
    finding = r.get("finding")
    if isinstance(finding, Mapping):
        text = "Finding: " + esc(finding.get("summary", ""))
        if finding.get("seen_with"):
            text += f" (seen with {esc(finding['seen_with'])})"
        text += "; " + esc(finding.get("match", ""))
        if finding.get("detail"):
            text += ": " + esc(finding["detail"])
        sub.append(text)
    elif r.get("known_finding"):
        sub.append("Finding: " + esc(r["known_finding"]))
    if is_failure(r, strict):
        sub.append("<b>Fails the run</b>: " + esc(failure_reason(r, strict)))
    if r.get("disagreeing_links"):
        noun = {"jacobian": "Jacobians", "com": "Entries"}.get(quantity_of(r), "Links")
        sub.append(f"{noun}: " + ", ".join(_code(link) for link in r["disagreeing_links"]))
    if r.get("missing_links"):
        sub.append("Missing links: " + "; ".join(f"{_code(k)}: {esc(v)}" for k, v in r["missing_links"].items()))
    rep = r.get("reproducer")
    if isinstance(rep, Mapping):
        config = rep.get("configuration") or {}
        shown = []
        for k, v in config.items():
            if str(k).endswith(NONFINITE_SUFFIX) and str(k)[: -len(NONFINITE_SUFFIX)] in config:
                continue
            if isinstance(v, (list, tuple)):
                value = ",".join("null" if x is None else fmt(float(x), "") for x in v)
            else:
                value = fmt(number(config, k), "") if v is None or isinstance(v, (int, float)) else str(v)
            shown.append(f"{_code(k)}={esc(value)}")
        unit_p, unit_r = UNITS.get(quantity_of(r), ("m", "rad"))
        sub.append(
            f"Minimal reproducer: {', '.join(shown) or 'the neutral configuration'} (other joints neutral): "
            f"{_code(rep.get('link', ''))} off by {esc(fmt(number(rep, 'position_error'), '.3g'))} {unit_p}"
            + (f", {esc(fmt(number(rep, 'rotation_error'), '.3g'))} {unit_r}" if unit_r else "")
        )
        if rep.get("command"):
            sub.append("Reproduce: " + _code(rep["command"]))
    items = "".join(f"<li>{s}</li>" for s in sub)
    return f"<li>{head}" + (f"<ul>{items}</ul>" if items else "") + "</li>"


def render(report: Report) -> str:
    results = list(report.get("results", []))
    strict = bool(report.get("strict", False))
    engines = matrix_engines(report)
    by_key: dict[tuple[str, str], list[ResultJSON]] = {}
    for r in results:
        by_key.setdefault((str(r["robot"]), str(r["engine"])), []).append(r)
    robots = sorted({str(r["robot"]) for r in results})

    plots = []
    fk_results = [r for r in results if quantity_of(r) == "fk"]
    tolerances = report.get("tolerances") or {}
    for engine in engines:
        mine = [r for r in fk_results if r["engine"] == engine]
        tol = tolerances.get(engine) or {}
        empty = _why_empty(report, engine)
        plots.append(_histogram_svg(f"{engine}: position error per link [m]",
                                    [p for r in mine for _, p, _ in _link_errors(r)], number(tol, "position"), empty))
        plots.append(_histogram_svg(f"{engine}: rotation error per link [rad]",
                                    [q for r in mine for _, _, q in _link_errors(r)], number(tol, "rotation"), empty))
    drawn = [(r, figure) for r in fk_results if r["status"] == Status.DISAGREE and (figure := r.get("figure"))]
    figures = [stick_figure_svg(f"{r['robot']}, {r['engine']}: the worst pose (link {_worst_link(r)})",
                                figure, r.get("disagreeing_links") or []) + _tree_of(r, figure)
               for r, figure in drawn[:_MAX_FIGURES]]
    n_figures = len(drawn)
    figures_html = (f'<div class="plots">{"".join(figures)}</div>'
                    + (f"<p>The first {_MAX_FIGURES} of {n_figures}; report.json holds every one.</p>"
                       if n_figures > _MAX_FIGURES else "")) if figures else "<p>None: no link pose disagrees.</p>"
    worst_plots = (_worst_links_svg("largest link position errors", "m", _worst(fk_results, "position"))
                   + _worst_links_svg("largest link rotation errors", "rad", _worst(fk_results, "rotation")))

    rows = []
    for robot in robots:
        invalid = by_key.get((robot, "fkref"))
        cells = "".join(_cell(invalid if invalid is not None else by_key.get((robot, e)), strict) for e in engines)
        rows.append(f"<tr><th>{esc(robot)}</th>{cells}</tr>")
    header = "".join(f"<th>{esc(e)}</th>" for e in engines)
    if results:
        matrix = (f'<div class="matrix"><table><thead><tr><th>robot</th>{header}</tr></thead>'
                  f'<tbody>{"".join(rows)}</tbody></table></div>')
    else:
        matrix = "<p>No case ran.</p>"

    order = {q: i for i, q in enumerate(QUANTITY_TITLES)}
    notable = sorted((r for r in results if _shown(r) and (r["status"] != Status.AGREE or r.get("finding")
                                                           or is_failure(r, strict))),
                     key=lambda r: (str(r["engine"]), str(r["robot"]), order.get(quantity_of(r), 9)))
    if notable:
        findings = "<ul>" + "".join(_finding_item(r, strict) for r in notable) + "</ul>"
    else:
        findings = "<p>None: every engine agrees with the reference on every robot.</p>" if results else "<p>None.</p>"

    warnings = report.get("warnings") or {}
    if any(warnings.values()):
        lint = "<p>Specification violations that leave FK defined.</p><ul>" + "".join(
            f"<li>{_code(name)}<ul>"
            + "".join(f"<li>{_code(w.get('code', ''))}: {esc(w.get('message', ''))}</li>" for w in warnings[name])
            + "</ul></li>"
            for name in sorted(warnings) if warnings[name]
        ) + "</ul>"
    else:
        lint = "<p>None.</p>"
    not_checked = report.get("not_checked") or {}
    if not_checked:  # check over folders: every file found and not checked, named
        lint += ("<h2>Files not checked</h2><p>Every file of a model suffix found in the folders and not checked, "
                 "with why (a file that cannot be read fails the run).</p><ul>" + "".join(
                     f"<li>{_code(path)}: {esc(str(e.get('status', '')))}: {esc(str(e.get('reason', '')))}</li>"
                     for path, e in not_checked.items()) + "</ul>")
    still = unexercised_lines(report)
    if still:  # only when there are any: most runs move every joint
        lint += ("<h2>Never exercised</h2><p>Joints that no sampled pose moved: agreement says nothing of their "
                 "motion.</p><ul>" + "".join(f"<li>{_code(name)}: {esc(text)}</li>" for name, text in still) + "</ul>")

    adapted = sorted({(str(r["engine"]), str(a.get("description", ""))) for r in results for a in r.get("adaptations") or []})
    adaptations = ("<ul>" + "".join(f"<li>{esc(e)}: {esc(t)}</li>" for e, t in adapted) + "</ul>") if adapted else "<p>None.</p>"

    n_failing = len(failing(report))
    banners = [f'<p class="banner {"bad" if n_failing else "ok"}">Verdict: {esc(verdict_line(report))}.</p>']
    incomplete = incomplete_line(report)
    if incomplete:
        banners.append(f'<p class="banner warn">{esc(incomplete)}</p>')

    engine_texts = ", ".join(
        f"{esc(e)} {esc(v['version'])}" if "version" in v else f"{esc(e)} (unavailable: {esc(v.get('unavailable', ''))})"
        for e, v in (report.get("engines") or {}).items()
    ) or "none"
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>fkref conformance report</title>
<style>{_STYLE}</style></head>
<body><h1>fkref conformance report</h1>
{"".join(banners)}
<p>Generated by {_code(report.get('command', ''))} with fkref {esc(report.get('fkref_version', '?'))},
seed {esc(report.get('seed'))}, {esc(report.get('random_poses'))} random poses per case plus {N_EDGE_CASES} edge-case
poses{", --strict" if strict else ""}. Created {esc(report.get('created', ''))}.</p>
<p>Engines: {engine_texts}.</p>
<h2>Conformance matrix</h2>
<p>Each cell, per quantity: <b>FK</b>, the largest position and rotation error over every link and pose;
<b>J</b>, the largest Jacobian error over every link, frame and pose (the worst column's linear and angular velocity,
per unit rate); <b>COM</b>, the centre of mass's (and its Jacobian's). A quantity the engine does not compute is left
out; (known): a recorded finding explains the result; outlined cells fail the run.</p>
{matrix}
<h2>Findings</h2>{findings}
<h2>At the worst pose (FK)</h2>
<p>Each engine that disagrees on a robot's link poses, drawn at the pose where it is worst: the reference and the
engine overlaid, seen from above, the front and the side.</p>
{figures_html}
<h2>Lint warnings</h2>{lint}
<h2>Error distributions (FK)</h2><div class="plots">{''.join(plots)}</div>
<h2>Worst links (FK)</h2><div class="plots">{worst_plots}</div>
<h2>Adaptations applied</h2>{adaptations}
</body></html>
"""
