"""Pictures, as inline SVG (no scripts): the robot as a stick figure at an engine's
worst pose (a result's ``figure``: each link's origin a node, each joint a segment from
its parent's, the reference and the engine overlaid in three orthographic views), so a
wrong axis or a misplaced link is seen at a glance; and the kinematic tree, coloured by
what disagrees (reports) or what changed (``fkref diff``)."""

from __future__ import annotations

import html as _html
from collections.abc import Sequence

from fkref.harness.schema import FigureJSON

__all__ = ["stick_figure_svg", "tree_svg", "REFERENCE_COLOUR", "ENGINE_COLOUR", "MISSING_COLOUR", "CHANGED_COLOUR"]

REFERENCE_COLOUR, ENGINE_COLOUR = "#4a7bb7", "#b74a4a"
MISSING_COLOUR, CHANGED_COLOUR = "#999999", "#d08a1e"  # a link one side lacks; a joint that changed
# (title, horizontal axis, vertical axis): looking down z, along -y, along x.
_VIEWS = (("top (x, y)", 0, 1), ("front (x, z)", 0, 2), ("side (y, z)", 1, 2))
_PANEL, _MARGIN = 210, 14


def _esc(value: object) -> str:
    return _html.escape(str(value), quote=True)


def stick_figure_svg(title: str, figure: FigureJSON, disagreeing: Sequence[str] = ()) -> str:
    """Three views of the reference (blue) and the engine (red, dashed); links in
    ``disagreeing`` are circled. One scale for all views, so lengths compare."""
    links = figure["links"]
    points = [p for item in links for p in (item["reference"], item["engine"]) if p is not None]
    if not points:
        return ""
    by_name = {item["link"]: item for item in links}
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    span = max(max(h - lo_k for lo_k, h in zip(lo, hi)), 1e-6)
    scale = (_PANEL - 2 * _MARGIN) / span
    centre = [(lo_k + h) / 2 for lo_k, h in zip(lo, hi)]
    width, height = 3 * _PANEL + 20, _PANEL + 58
    bad = set(disagreeing)
    parts = [f'<svg width="{width}" height="{height}" role="img"><title>{_esc(title)}</title>',
             f'<text x="4" y="14" font-size="12">{_esc(title)}</text>']
    for v, (name, a, b) in enumerate(_VIEWS):
        x0, y0 = 4 + v * (_PANEL + 6), 22

        def xy(p: Sequence[float], a: int = a, b: int = b, x0: float = x0, y0: float = y0) -> tuple[float, float]:
            return (x0 + _PANEL / 2 + (p[a] - centre[a]) * scale, y0 + _PANEL / 2 - (p[b] - centre[b]) * scale)

        parts.append(f'<rect x="{x0}" y="{y0}" width="{_PANEL}" height="{_PANEL}" fill="none" stroke="#ccc"/>'
                     f'<text x="{x0 + 4}" y="{y0 + 12}" font-size="10">{_esc(name)}</text>')
        for key, colour, dash in (("reference", REFERENCE_COLOUR, ""), ("engine", ENGINE_COLOUR, ' stroke-dasharray="4,3"')):
            for item in links:
                p = item[key]  # type: ignore[literal-required]
                parent = by_name.get(item["parent"] or "")
                q = parent[key] if parent is not None else None  # type: ignore[literal-required]
                if p is None:
                    continue
                px, py = xy(p)
                if q is not None:
                    qx, qy = xy(q)
                    parts.append(f'<line x1="{qx:.1f}" y1="{qy:.1f}" x2="{px:.1f}" y2="{py:.1f}" stroke="{colour}" '
                                 f'stroke-width="1.5"{dash}/>')
                parts.append(f'<circle cx="{px:.1f}" cy="{py:.1f}" r="2" fill="{colour}">'
                             f'<title>{_esc(item["link"])} ({key})</title></circle>')
                if key == "engine" and item["link"] in bad:
                    parts.append(f'<circle cx="{px:.1f}" cy="{py:.1f}" r="5" fill="none" stroke="{colour}"/>')
    parts.append(f'<text x="4" y="{height - 18}" font-size="10">blue: the reference; red, dashed: the engine; '
                 f'circled: links that disagree; one scale, {_esc(f"{span:.3g}")} m across</text>')
    missing = [item["link"] for item in links if item["engine"] is None]
    if missing:
        parts.append(f'<text x="4" y="{height - 5}" font-size="10">not drawn for the engine (it has no such link): '
                     f'{_esc(", ".join(missing[:8]))}{" ..." if len(missing) > 8 else ""}</text>')
    parts.append("</svg>")
    return "".join(parts)


def tree_svg(title: str, edges: Sequence[tuple[str, str | None]], colours: dict[str, str],
             legend: str) -> str:
    """The kinematic tree, root at the top: each link a node (``edges``: link and its
    parent, None at a root), each joint a segment, coloured by ``colours`` (link ->
    colour, default the reference's blue). Nodes are labelled when there are few;
    every node names itself on hover."""
    children: dict[str | None, list[str]] = {}
    for link, parent in edges:
        children.setdefault(parent, []).append(link)
    known = {link for link, _ in edges}
    roots = [link for link, parent in edges if parent is None or parent not in known]
    x: dict[str, float] = {}
    depth: dict[str, int] = {}
    next_leaf = [0]

    def place(link: str, d: int) -> None:  # depth first: leaves left to right, parents over their children
        depth[link] = d
        kids = children.get(link, [])
        for kid in kids:
            place(kid, d + 1)
        if kids:
            x[link] = sum(x[k] for k in kids) / len(kids)
        else:
            x[link] = next_leaf[0]
            next_leaf[0] += 1

    for root in roots:
        place(root, 0)
    if not x:
        return ""
    leaves, levels = max(next_leaf[0], 1), max(depth.values()) + 1
    labelled = len(x) <= 40
    step = max(6.0, min(60.0, 1200.0 / leaves))
    width = max(460, int(leaves * step + 40 + (80 if labelled else 0)))  # room for the title and legend
    row = 34 if labelled else 18
    height = levels * row + 50
    parts = [f'<svg width="{width}" height="{height}" role="img"><title>{_esc(title)}</title>',
             f'<text x="4" y="14" font-size="12">{_esc(title)}</text>']

    def at(link: str) -> tuple[float, float]:
        return 20 + x[link] * step + step / 2, 30 + depth[link] * row

    for link, parent in edges:
        if parent in x and link in x:
            (px, py), (cx, cy) = at(parent), at(link)
            parts.append(f'<line x1="{px:.1f}" y1="{py:.1f}" x2="{cx:.1f}" y2="{cy:.1f}" '
                         f'stroke="{colours.get(link, REFERENCE_COLOUR)}" stroke-width="1.2"/>')
    for link in x:
        cx, cy = at(link)
        colour = colours.get(link, REFERENCE_COLOUR)
        parts.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="3" fill="{colour}"><title>{_esc(link)}</title></circle>')
        if labelled:
            parts.append(f'<text x="{cx + 4:.1f}" y="{cy + 3:.1f}" font-size="9" transform="rotate(20 {cx:.1f} '
                         f'{cy:.1f})">{_esc(link)}</text>')
    parts.append(f'<text x="4" y="{height - 6}" font-size="10">{_esc(legend)}</text></svg>')
    return "".join(parts)
