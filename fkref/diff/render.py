"""A `DiffResult` as text (the terminal), JSON, Markdown (a pull-request comment) and HTML.

In the Markdown, meant for a pull-request comment, the links that do not move are out
of the way: a count, and their table in a collapsed ``<details>`` block."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

from fkref.diff.compare import MOTION, NONE, PLACEMENT, SCHEMA_NAME, SCHEMA_VERSION, Change, DiffResult, LinkEffect
from fkref.model.config import value_text as joint_value_text

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["verdict_text", "render_text", "to_json", "render_json", "render_markdown", "render_html"]


def _num(x: float | None) -> str:
    return "-" if x is None else f"{x:.6g}"


def _value_text(value: Any) -> str:
    if value is None:
        return "none"
    if isinstance(value, dict):
        if set(value) == {"xyz", "rpy"}:
            return "xyz (" + ", ".join(_num(v) for v in value["xyz"]) + ") rpy (" + \
                ", ".join(_num(v) for v in value["rpy"]) + ")"
        return ", ".join(f"{k} {_num(v) if not isinstance(v, str) else v}" for k, v in value.items())
    if isinstance(value, list):
        return "(" + ", ".join(_num(v) for v in value) + ")"
    return str(value)


def _pose_text(result: DiffResult, index: int) -> str:
    pose = result.pose_of(index)
    if not pose:
        return f"{result.pose_kind(index)} (every joint neutral)"
    parts = [f"{k}={joint_value_text(v)}" for k, v in pose.items()]  # as `fkref fk` reads them
    return f"{result.pose_kind(index)}: " + " ".join(parts)


def _joint_label(c: Change) -> str:
    return c.joint if c.joint == c.new_joint else f"{c.joint} -> {c.new_joint}"


_LABELS = {MOTION: "changes FK", PLACEMENT: "judged by the poses", NONE: "no effect on FK"}


def _effect_label(c: Change) -> str:
    """What the change does to FK, in words: a joint judged as a whole says its motion."""
    if c.motion == "unchanged":
        return f"motion unchanged; {_LABELS[c.kind]}"
    return _LABELS[c.kind]


def verdict_text(result: DiffResult) -> str:
    pos_tol, rot_tol = result.tolerance
    if result.equivalent:
        return (f"equivalent: {len(result.effects)} common links agree within {pos_tol:g} m, {rot_tol:g} rad "
                f"on {result.n_poses} poses")
    return "the models differ: " + "; ".join(result.reasons())


def render_text(result: DiffResult) -> str:
    from fkref.reports.markdown import one_line as ol

    r = result
    lines = [f"fkref diff {ol(r.old_name)} {ol(r.new_name)}: robot {ol(r.old.name)!r} ({len(r.old.links)} links, "
             f"{len(r.old.joints)} joints) vs {ol(r.new.name)!r} ({len(r.new.links)} links, {len(r.new.joints)} joints)"]
    renamed = [(a, b) for a, b in r.joint_map.items() if a != b]
    if renamed:
        lines.append("Joints mapped: " + ", ".join(f"{ol(a)} -> {ol(b)}" for a, b in renamed))
    lines.append("")
    lines.append("Changes:" if r.changes else "Changes: none in the joints found in both")
    for c in r.changes:
        note = f"; {c.note}" if c.note else ""
        lines.append(f"  joint {ol(_joint_label(c))}: {c.field}: {ol(_value_text(c.before))} -> "
                     f"{ol(_value_text(c.after))}  [{_effect_label(c)}{note}]")
    for inertial in r.inertials:
        unit = "kg" if inertial.field == "mass" else "m"
        lines.append(f"  link {ol(inertial.link)}: {'mass' if inertial.field == 'mass' else 'centre of mass'}: "
                     f"{ol(_value_text(inertial.before))} -> {ol(_value_text(inertial.after))} {unit}  "
                     "[moves the centre of mass]")
    for what, names in (("links only in OLD", r.only_old_links), ("links only in NEW", r.only_new_links),
                        ("joints only in OLD", r.only_old_joints), ("joints only in NEW", r.only_new_joints)):
        if names:
            lines.append(f"  {what} (not compared): " + ", ".join(ol(n) for n in names))
    for a, b in r.rename_hints:
        lines.append(f"  {ol(a)} -> {ol(b)} looks like a rename: try --map {ol(a)}={ol(b)}")
    lines.append("")
    frame = (f"relative to the common link {ol(r.relative_to)!r} (the roots differ: {ol(r.old.root_link)!r} and "
             f"{ol(r.new.root_link)!r})" if r.relative_to is not None else f"in the root frame {ol(r.old.root_link)!r}")
    lines.append(f"Effect on the {len(r.effects)} common links, {r.n_poses} poses (5 edge cases + {r.n_random} random, "
                 f"seed {r.seed}), {frame}:")
    moved = [e for e in r.effects if e.differs]
    for e in moved:
        lines.append(f"  {ol(e.link):<28} {e.max_position_error:10.3g} m {e.max_rotation_error:10.3g} rad   "
                     f"worst at {ol(_pose_text(r, e.worst_pose))}")
    same = len(r.effects) - len(moved)
    if same:
        lines.append(f"  {same} link(s) within tolerance" + (" (every common link)" if not moved else ""))
    for note in r.notes:
        lines.append(f"  note: {ol(note)}")
    lines.append("")
    lines.append(f"Verdict: {ol(verdict_text(r))}.")
    return "\n".join(lines) + "\n"


def to_json(result: DiffResult) -> dict[str, Any]:
    r = result

    def model(robot: Robot, path: str) -> dict[str, Any]:
        return {"path": path, "robot": robot.name, "root": robot.root_link, "links": len(robot.links),
                "joints": len(robot.joints)}

    return {
        "schema": SCHEMA_NAME, "schema_version": SCHEMA_VERSION,
        "old": model(r.old, r.old_name), "new": model(r.new, r.new_name),
        "joint_map": dict(r.joint_map),
        "tolerance": {"position": r.tolerance[0], "rotation": r.tolerance[1]},
        "poses": {"edge_cases": 5, "random": r.n_random, "seed": r.seed, "sampled_joints": list(r.sampled)},
        "relative_to": r.relative_to,
        "strict": r.strict,
        "changes": [{"joint": c.joint, "new_joint": c.new_joint, "field": c.field, "before": c.before,
                     "after": c.after, "affects_fk": c.kind, "motion": c.motion or None, "note": c.note}
                    for c in r.changes],
        "inertials": [{"link": c.link, "field": c.field, "before": c.before, "after": c.after,
                       "amount": c.amount if c.amount != float("inf") else None} for c in r.inertials],
        "only_in_old": {"links": r.only_old_links, "joints": r.only_old_joints},
        "only_in_new": {"links": r.only_new_links, "joints": r.only_new_joints},
        "rename_hints": [{"old": a, "new": b} for a, b in r.rename_hints],
        "links": [{"link": e.link, "max_position_error": e.max_position_error,
                   "max_rotation_error": e.max_rotation_error, "differs": e.differs,
                   "worst_pose": {"index": e.worst_pose, "kind": r.pose_kind(e.worst_pose),
                                  "configuration": r.pose_of(e.worst_pose)}} for e in r.effects],
        "held": {side: dict(values) for side, values in r.held.items()},
        "notes": list(r.notes),
        "verdict": {"equivalent": r.equivalent, "exit_status": r.exit_status, "reasons": r.reasons(),
                    "text": verdict_text(r)},
    }


def render_json(result: DiffResult) -> str:
    from fkref.reports.document import sanitize

    return json.dumps(sanitize(to_json(result), rounded=False), indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def render_markdown(result: DiffResult) -> str:
    from fkref.reports.markdown import escape as e

    r = result
    out = [f"# fkref diff: {e(r.old_name)} vs {e(r.new_name)}", "",
           f"**Verdict:** {e(verdict_text(r))}.", "", "## Changes", ""]
    if r.changes:
        out += ["| joint | field | before | after | effect on FK | note |", "|---|---|---|---|---|---|"]
        out += [f"| {e(_joint_label(c))} | {e(c.field)} | {e(_value_text(c.before))} | {e(_value_text(c.after))} "
                f"| {e(_effect_label(c))} | {e(c.note)} |" for c in r.changes]
    else:
        out.append("No change in the joints found in both.")
    if r.inertials:
        out += ["", "| link | mass or centre of mass | before | after |", "|---|---|---|---|"]
        out += [f"| {e(c.link)} | {e(c.field)} | {e(_value_text(c.before))} | {e(_value_text(c.after))} |"
                for c in r.inertials]
    out.append("")
    for what, names in (("Links only in OLD", r.only_old_links), ("Links only in NEW", r.only_new_links),
                        ("Joints only in OLD", r.only_old_joints), ("Joints only in NEW", r.only_new_joints)):
        if names:
            out += [f"**{what}** (not compared): " + ", ".join(e(n) for n in names), ""]
    pos_tol, rot_tol = r.tolerance
    moved = [x for x in r.effects if x.differs]
    still = [x for x in r.effects if not x.differs]
    out += ["## Effect on the common links", "",
            f"{r.n_poses} poses (5 edge cases + {r.n_random} random, seed {r.seed})"
            + (f", relative to {e(r.relative_to)} (the roots differ)" if r.relative_to else "") + ": "
            + f"{len(moved)} of {len(r.effects)} common links move beyond {pos_tol:g} m, {rot_tol:g} rad; "
            + f"{len(still)} stay within it.", ""]
    header = ["| link | max position [m] | max rotation [rad] | worst pose |", "|---|---|---|---|"]

    def rows(effects: list[LinkEffect]) -> list[str]:
        return [f"| {e(x.link)} | {x.max_position_error:.3g} | {x.max_rotation_error:.3g} | "
                f"{e(_pose_text(r, x.worst_pose))} |" for x in effects]

    if moved:
        out += header + rows(moved) + [""]
    if still:  # out of the way in a pull-request comment: collapsed, without a worst pose to show
        out += [f"<details><summary>{len(still)} link{'s' if len(still) > 1 else ''} within tolerance</summary>", "",
                "| link | max position [m] | max rotation [rad] |", "|---|---|---|",
                *(f"| {e(x.link)} | {x.max_position_error:.3g} | {x.max_rotation_error:.3g} |" for x in still),
                "", "</details>", ""]
    if r.notes:
        out += ["## Notes", "", *(f"- {e(note)}" for note in r.notes), ""]
    return "\n".join(out).rstrip("\n") + "\n"


def _tree(result: DiffResult) -> str:
    """The NEW model's kinematic tree, coloured by what changed: red, a link that moves;
    orange, a link whose joint changed but that does not move; grey, a link only in NEW."""
    from fkref.reports.figures import CHANGED_COLOUR, ENGINE_COLOUR, MISSING_COLOUR, tree_svg

    r = result
    child = {j.name: j.child for j in r.new.joints}
    colours = {child[c.new_joint]: CHANGED_COLOUR for c in r.changes if c.new_joint in child}
    colours.update({link: MISSING_COLOUR for link in r.only_new_links})
    colours.update({e.link: ENGINE_COLOUR for e in r.effects if e.differs})
    return tree_svg(f"{r.new_name}: the kinematic tree", list(r.new.named_parents.items()),
                    colours, "red: the link moves; orange: its joint changed, the link does not move; grey: only in "
                    "NEW; blue: unchanged")


def render_html(result: DiffResult) -> str:
    from fkref.reports.html import esc

    r = result
    ok = r.equivalent
    rows = "".join(f"<tr><td>{esc(_joint_label(c))}</td><td>{esc(c.field)}</td><td>{esc(_value_text(c.before))}</td>"
                   f"<td>{esc(_value_text(c.after))}</td><td>{esc(_effect_label(c))}</td><td>{esc(c.note)}</td></tr>"
                   for c in r.changes)
    links = "".join(f"<tr class=\"{'bad' if x.differs else ''}\"><td>{esc(x.link)}</td>"
                    f"<td>{x.max_position_error:.3g}</td><td>{x.max_rotation_error:.3g}</td>"
                    f"<td>{esc(_pose_text(r, x.worst_pose))}</td></tr>" for x in r.effects)
    only = "".join(f"<p><b>{esc(what)}</b> (not compared): {esc(', '.join(names))}</p>"
                   for what, names in (("Links only in OLD", r.only_old_links), ("Links only in NEW", r.only_new_links),
                                       ("Joints only in OLD", r.only_old_joints),
                                       ("Joints only in NEW", r.only_new_joints)) if names)
    notes = ("<h2>Notes</h2><ul>" + "".join(f"<li>{esc(note)}</li>" for note in r.notes) + "</ul>") if r.notes else ""
    style = ("body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;font-size:12px}"
             "td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}.banner{padding:.5em 1em;font-weight:bold}"
             ".ok{background:#d8f0d8}.bad{background:#f6c8c8}")
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>fkref diff {esc(r.old_name)} vs "
            f"{esc(r.new_name)}</title><style>{style}</style></head><body>"
            f"<h1>fkref diff: {esc(r.old_name)} vs {esc(r.new_name)}</h1>"
            f"<p class=\"banner {'ok' if ok else 'bad'}\">{esc(verdict_text(r))}</p>"
            f"<h2>Changes</h2><table><tr><th>joint</th><th>field</th><th>before</th><th>after</th>"
            f"<th>effect on FK</th><th>note</th></tr>{rows}</table>{only}"
            f"<h2>The kinematic tree</h2>{_tree(r)}"
            f"<h2>Effect on the common links</h2><p>{r.n_poses} poses (5 edge cases + {r.n_random} random, "
            f"seed {r.seed})</p><table><tr><th>link</th><th>max position [m]</th><th>max rotation [rad]</th>"
            f"<th>worst pose</th></tr>{links}</table>{notes}</body></html>\n")
