"""A self-contained HTML report: the matrix, plots as inline SVG, the findings."""

from __future__ import annotations

import html
import math
from typing import Any

from . import markdown

_COLORS = {"agree": "#d8f0d8", "disagree": "#f6c8c8", "load_failed": "#eee", "unsupported": "#eee",
           "crashed": "#f09090", "invalid": "#ddd"}
_BINS = list(range(-17, 2))  # log10 of the error, from 1e-17 to 10


def _histogram_svg(title: str, values: list[float], width: int = 420, height: int = 150) -> str:
    """Distribution of log10(errors) (per case and link), one bar per decade."""
    counts = [0] * len(_BINS)
    for v in values:
        k = int(math.floor(math.log10(max(v, 1e-17))))
        counts[min(max(k, _BINS[0]), _BINS[-1]) - _BINS[0]] += 1
    top = max(counts) or 1
    bar = (width - 40) / len(_BINS)
    parts = [f'<svg width="{width}" height="{height + 40}" role="img"><title>{html.escape(title)}</title>',
             f'<text x="4" y="14" font-size="12">{html.escape(title)}</text>']
    for i, c in enumerate(counts):
        h = (height - 30) * c / top
        x = 30 + i * bar
        parts.append(f'<rect x="{x:.1f}" y="{height - h:.1f}" width="{bar - 2:.1f}" height="{h:.1f}" fill="#4a7bb7"/>')
        if c:
            parts.append(f'<text x="{x:.1f}" y="{height - h - 2:.1f}" font-size="9">{c}</text>')
        if i % 3 == 0:
            parts.append(f'<text x="{x:.1f}" y="{height + 14}" font-size="9">1e{_BINS[i]}</text>')
    parts.append(f'<text x="30" y="{height + 30}" font-size="10">link error (max over poses), log scale</text></svg>')
    return "".join(parts)


def _worst_links_svg(title: str, items: list[tuple[str, float]], width: int = 640) -> str:
    """Horizontal bars of log10(error) for the worst links."""
    height = 18 * len(items) + 24
    parts = [f'<svg width="{width}" height="{height}" role="img"><title>{html.escape(title)}</title>',
             f'<text x="4" y="14" font-size="12">{html.escape(title)}</text>']
    for i, (label, v) in enumerate(items):
        w = max(1.0, (math.log10(max(v, 1e-17)) + 17) / 18 * (width - 380))
        y = 22 + 18 * i
        parts.append(f'<text x="4" y="{y + 11}" font-size="10">{html.escape(label[:60])}</text>')
        parts.append(f'<rect x="330" y="{y}" width="{w:.1f}" height="13" fill="#b74a4a"/>')
        parts.append(f'<text x="{334 + w:.1f}" y="{y + 11}" font-size="10">{v:.2g}</text>')
    parts.append("</svg>")
    return "".join(parts)


def render(report: dict[str, Any]) -> str:
    results = report["results"]
    engines = [e for e in report["engines"] if "version" in report["engines"][e]]
    by_key = {(r["robot"], r["engine"]): r for r in results}
    robots = sorted({r["robot"] for r in results})
    plots = []
    for engine in engines:
        pos = [s["max_position_error"] for r in results if r["engine"] == engine for s in r["links"].values()]
        plots.append(_histogram_svg(f"{engine}: position error per link [m]", pos))
        rot = [s["max_rotation_error"] for r in results if r["engine"] == engine for s in r["links"].values()]
        plots.append(_histogram_svg(f"{engine}: rotation error per link [rad]", rot))
    worst = sorted(
        ((f"{link} ({r['robot']}, {r['engine']})", max(s["max_position_error"], s["max_rotation_error"]))
         for r in results for link, s in r["links"].items()),
        key=lambda item: -item[1],
    )[:20]
    rows = []
    for robot in robots:
        cells = []
        for engine in engines:
            r = by_key.get((robot, engine)) or by_key.get((robot, "fkref"))
            if r is None:
                cells.append("<td></td>")
                continue
            text = "invalid URDF" if r["engine"] == "fkref" else markdown.cell(r).replace("**", "")
            cells.append(f'<td style="background:{_COLORS[r["status"]]}" title="{html.escape(r["reason"])}">'
                         f"{html.escape(text)}</td>")
        rows.append(f"<tr><th>{html.escape(robot)}</th>{''.join(cells)}</tr>")
    findings_md = markdown.render(report).split("## Findings", 1)[1]
    findings = "".join(f"<p>{html.escape(line.strip())}</p>" for line in findings_md.splitlines() if line.strip())
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>fkref conformance report</title>
<style>body{{font-family:sans-serif;margin:2em}} table{{border-collapse:collapse;font-size:12px}}
td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}} .plots svg{{margin:6px}}</style></head>
<body><h1>fkref conformance report</h1>
<p>fkref {html.escape(report['fkref_version'])}, seed {report['seed']}, {report['random_poses']} random poses
per case plus 5 edge-case poses{'' if report['complete'] else ', <b>incomplete</b>'}. Engines:
{html.escape(', '.join(f"{e} {v.get('version', '(unavailable)')}" for e, v in report['engines'].items()))}.</p>
<h2>Error distributions</h2><div class="plots">{''.join(plots)}</div>
<h2>Worst links</h2><div class="plots">{_worst_links_svg('largest link errors (m or rad)', worst)}</div>
<h2>Conformance matrix</h2>
<table><tr><th>robot</th>{''.join(f'<th>{html.escape(e)}</th>' for e in engines)}</tr>{''.join(rows)}</table>
<h2>Findings</h2>{findings}
</body></html>
"""
