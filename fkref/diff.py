"""``fkref diff OLD NEW``: two revisions (or two files) of one robot, compared by their kinematics.

Joints are matched by name (``--map old=new`` for renames), links by name. The report:

- structure: per joint in both models, what changed (type, origin compared as
  transforms, unit axis, limits as written, default value, parent/child, mimic), before
  and after;
  links and joints found in only one model;
- effect: the same poses for both models (5 edge-case poses, then ``--poses`` uniform
  ones drawn within both models' limits: the intersection of a common joint's sampling
  ranges; a joint in only one model stays neutral), FK of both, and per common link the
  largest position [m] and rotation [rad] error and the pose where it is largest.
  Poses are in each model's root frame; when the roots differ, relative to the
  root-most common link.

Each change is of one of three kinds:

- ``motion``: changes FK as a function of the configuration in a way the poses may
  not show (a joint's motion type, its axis, a mimic relation, a moving joint in only
  one model, which stays neutral): always a difference;
- ``placement``: an origin or a parent/child change: the poses judge it (a fixed joint
  split in two changes both on the first half, yet every common link stays put);
- ``none``: no effect on FK (limits, a joint's default value, revolute <-> continuous,
  fixed joints and links in only one model): listed, a difference only under
  ``--strict``.

Exit status: 0 equivalent within ``--tolerance``, 1 they differ, 2 bad input (one line).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fkref.cli import EXIT_FOUND, EXIT_OK, EXIT_USAGE, MAX_SEED, UsageError, _int_in, position_rotation
from fkref.cli import _value_text as joint_value_text
from fkref.errors import FkrefError, format_choices

if TYPE_CHECKING:  # numpy and the model load when the command runs, not when the parser is built
    import numpy as np

    from fkref.model.elements import Joint
    from fkref.robot import Robot

__all__ = ["add_parser", "run", "diff", "DiffResult", "render_text", "render_json", "render_markdown",
           "render_html", "SCHEMA_NAME", "DEFAULT_TOLERANCE"]

SCHEMA_NAME = "fkref-diff"
SCHEMA_VERSION = 1
DEFAULT_TOLERANCE = (1e-9, 1e-9)  # [m], [rad]: both sides are float64 FK of the same maths
DEFAULT_POSES = 256
EDGE_KINDS = ("neutral", "lower limits", "upper limits", "large angle", "large angle")
MOTION, PLACEMENT, NONE = "motion", "placement", "none"


# -- the comparison -------------------------------------------------------------------
@dataclass
class Change:
    """One field of one joint that differs between the models."""

    joint: str  # the old model's name
    new_joint: str
    field: str  # type, origin, axis, limits, default, parent, child, mimic
    before: Any
    after: Any
    kind: str  # MOTION, PLACEMENT or NONE
    note: str = ""


@dataclass
class LinkEffect:
    link: str
    max_position_error: float
    max_rotation_error: float
    worst_pose: int  # index into the poses (0-4: edge cases)
    score: float  # max(pos / pos_tol, rot / rot_tol): > 1 is beyond tolerance

    @property
    def differs(self) -> bool:
        return self.score > 1.0


@dataclass
class DiffResult:
    old_name: str
    new_name: str
    old: Robot
    new: Robot
    joint_map: dict[str, str]  # old -> new, every joint in both
    tolerance: tuple[float, float]
    n_random: int
    seed: int
    strict: bool
    changes: list[Change] = field(default_factory=list)
    only_old_links: list[str] = field(default_factory=list)
    only_new_links: list[str] = field(default_factory=list)
    only_old_joints: list[str] = field(default_factory=list)
    only_new_joints: list[str] = field(default_factory=list)
    rename_hints: list[tuple[str, str]] = field(default_factory=list)
    effects: list[LinkEffect] = field(default_factory=list)  # sorted, largest first
    sampled: list[str] = field(default_factory=list)  # old names of the joints the poses move
    poses: dict[str, np.ndarray] = field(default_factory=dict)  # old name -> (B,) or (B, nq)
    relative_to: str | None = None  # the common link poses are relative to, when the roots differ
    notes: list[str] = field(default_factory=list)

    @property
    def n_poses(self) -> int:
        return 5 + self.n_random

    def moving_only(self, side: str) -> list[str]:
        robot, names = (self.old, self.only_old_joints) if side == "old" else (self.new, self.only_new_joints)
        return [n for n in names if robot.joint(n).type.nq > 0 and robot.joint(n).mimic is None]

    def reasons(self) -> list[str]:
        """Why the models differ (empty: equivalent)."""
        out = []
        moved = [e for e in self.effects if e.differs]
        if moved:
            out.append(f"{len(moved)} common link(s) move (largest: {moved[0].link})")
        motion = [c for c in self.changes if c.kind == MOTION]
        if motion:
            out.append(f"{len(motion)} change(s) of joint motion")
        for side in ("old", "new"):
            moving = self.moving_only(side)
            if moving:
                out.append(f"moving joint(s) only in {side.upper()}: {', '.join(moving)}")
        if not self.effects:
            out.append("no link in common")
        if self.strict:
            rest = [c for c in self.changes if c.kind != MOTION]
            if rest:
                out.append(f"{len(rest)} other change(s) (--strict)")
            extra = (len(self.only_old_links) + len(self.only_new_links) + len(self.only_old_joints)
                     + len(self.only_new_joints) - len(self.moving_only("old")) - len(self.moving_only("new")))
            if extra:
                out.append(f"{extra} link(s)/fixed joint(s) in only one model (--strict)")
        return out

    @property
    def equivalent(self) -> bool:
        return not self.reasons()

    @property
    def exit_status(self) -> int:
        return EXIT_OK if self.equivalent else EXIT_FOUND

    def pose_of(self, index: int) -> dict[str, Any]:
        """The pose ``index`` as joint (old name) -> value (a float, or a list of floats)."""
        import numpy as np

        out: dict[str, Any] = {}
        for name in self.sampled:
            v = self.poses[name][index]
            out[name] = float(v) if np.ndim(v) == 0 else [float(x) for x in v]
        return out

    def pose_kind(self, index: int) -> str:
        return EDGE_KINDS[index] if index < 5 else f"random #{index - 5}"


def _origin_json(j: Joint) -> dict[str, list[float]]:
    return {"xyz": [float(x) for x in j.origin.xyz], "rpy": [float(x) for x in j.origin.rpy]}


def _limits_json(j: Joint) -> dict[str, float | None]:
    lim = j.limits
    return {"lower": lim.lower, "upper": lim.upper, "effort": lim.effort, "velocity": lim.velocity}


def _default(j: Joint) -> tuple[float, ...] | None:
    """The joint's default value, its type's neutral one if it names none; None for a
    mimic joint or a fixed one (no value of their own)."""
    kind = j.type.kind
    if j.mimic is not None or kind.nq == 0:
        return None
    return tuple(float(v) for v in (kind.neutral if j.default is None else j.default))


def _mimic_json(j: Joint) -> dict[str, Any] | None:
    m = j.mimic
    return None if m is None else {"joint": m.joint, "multiplier": m.multiplier, "offset": m.offset}


def _transform_distance(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    from fkref.kinematics.metrics import position_error, rotation_error

    return float(position_error(a, b)), float(rotation_error(a, b))


def _axis_angle(a: tuple[float, float, float], b: tuple[float, float, float]) -> float:
    import numpy as np

    u, v = np.array(a, dtype=float), np.array(b, dtype=float)
    return float(math.atan2(float(np.linalg.norm(np.cross(u, v))), float(np.dot(u, v))))


def _compare_joint(a: Joint, b: Joint, joint_map: Mapping[str, str], tol: tuple[float, float]) -> list[Change]:
    pos_tol, rot_tol = tol
    out: list[Change] = []

    def add(field_: str, before: Any, after: Any, kind: str, note: str = "") -> None:
        out.append(Change(a.name, b.name, field_, before, after, kind, note))

    ka, kb = a.type.kind, b.type.kind
    if a.type != b.type:
        same_motion = ka.kernel == kb.kernel and ka.nq == kb.nq
        add("type", a.type.value, b.type.value, NONE if same_motion else MOTION,
            "the same motion; only the limits' meaning differs" if same_motion else "")
    dp, dr = _transform_distance(a.origin.matrix, b.origin.matrix)
    if dp > pos_tol or dr > rot_tol:
        add("origin", _origin_json(a), _origin_json(b), PLACEMENT, f"moves {dp:.3g} m, turns {dr:.3g} rad")
    if ka.has_axis and kb.has_axis:
        angle = _axis_angle(a.axis, b.axis)
        if angle > rot_tol:
            flip = " (the sign is flipped)" if abs(angle - math.pi) <= rot_tol else ""
            add("axis", [float(x) for x in a.axis], [float(x) for x in b.axis], MOTION,
                f"{angle:.3g} rad apart{flip}")
    if a.limits != b.limits:
        add("limits", _limits_json(a), _limits_json(b), NONE, "limits do not enter FK")
    da, db = _default(a), _default(b)
    if da is not None and db is not None and len(da) == len(db):
        if max(abs(x - y) for x, y in zip(da, db)) > max(pos_tol, rot_tol):
            add("default", list(da), list(db), NONE,
                "the value a configuration that leaves the joint out takes (MJCF's qpos0); the FK of a "
                "given configuration does not change")
    for side in ("parent", "child"):
        if getattr(a, side) != getattr(b, side):
            add(side, getattr(a, side), getattr(b, side), PLACEMENT)
    ma, mb = a.mimic, b.mimic
    if (ma is None) != (mb is None) or (
        ma is not None and mb is not None
        and (joint_map.get(ma.joint) != mb.joint or abs(ma.multiplier - mb.multiplier) > rot_tol
             or abs(ma.offset - mb.offset) > rot_tol)
    ):
        add("mimic", _mimic_json(a), _mimic_json(b), MOTION)
    return out


def _poses(result: DiffResult, rng: np.random.Generator) -> None:
    """The poses, for the joints independent in both models: edge cases, then random."""
    import numpy as np

    from fkref.model.config import scalar_range
    from fkref.model.joints import LARGE_ANGLES

    old, new = result.old, result.new
    new_coords = {c.name: c for c in new.coordinates}
    n = result.n_random
    for coord in old.coordinates:
        other = result.joint_map.get(coord.name)
        if other is None or other not in new_coords:
            continue  # only in one model, or independent in only one: neutral
        cb = new_coords[other]
        ka, kb = coord.kind, cb.kind
        if ka.window is not None and kb.window is not None:
            (la, ha), (lb, hb) = scalar_range(coord), scalar_range(cb)
            lo, hi = max(la, lb), min(ha, hb)
            if lo > hi:
                result.notes.append(f"joint {coord.name}: the limits of OLD [{la:g}, {ha:g}] and NEW [{lb:g}, {hb:g}] "
                                    "do not overlap: sampled within OLD's")
                lo, hi = la, ha
            edge = np.zeros(5)
            has_limits = any(v is not None for v in (coord.limits.lower, coord.limits.upper,
                                                     cb.limits.lower, cb.limits.upper))
            if has_limits:
                edge[1], edge[2] = lo, hi
            if ka.periodic and not ka.bounded and kb.periodic and not kb.bounded:
                edge[3:] = LARGE_ANGLES
            values = np.concatenate([edge, rng.uniform(lo, hi, n)])
        elif coord.type == cb.type:  # planar or floating in both
            values = np.concatenate([ka.edge_values(coord.limits)[:5], ka.sample(coord.limits, rng, n)])
        else:
            continue  # of different numbers of coordinates: both neutral
        result.sampled.append(coord.name)
        result.poses[coord.name] = values


def _effects(result: DiffResult) -> None:
    import numpy as np

    from fkref.harness.runner import BATCH
    from fkref.kinematics.finite import check_finite
    from fkref.kinematics.metrics import position_error, rotation_error
    from fkref.spatial import invert_transform

    old, new = result.old, result.new
    new_links = set(new.named_links)
    common = [link for link in old.named_links if link in new_links]
    if not common:
        return
    if old.root_link != new.root_link:
        result.relative_to = common[0]
    B = result.n_poses
    pos_max = np.full(len(common), -1.0)
    rot_max = np.full(len(common), -1.0)
    score_max = np.full(len(common), -1.0)
    worst = np.zeros(len(common), dtype=int)
    pos_tol, rot_tol = result.tolerance
    ia = [old.link_names.index(link) for link in common]
    ib = [new.link_names.index(link) for link in common]
    for start in range(0, B, BATCH):
        stop = min(B, start + BATCH)
        qa = {name: v[start:stop] for name, v in result.poses.items()}
        qb = {result.joint_map[name]: v for name, v in qa.items()}
        pa, pb = old.fk(qa, batch_size=stop - start), new.fk(qb, batch_size=stop - start)
        check_finite(old, pa)
        check_finite(new, pb)
        Ta, Tb = pa.array[:, ia], pb.array[:, ib]  # (b, n_common, 4, 4)
        if result.relative_to is not None:
            Ta = invert_transform(Ta[:, :1]) @ Ta
            Tb = invert_transform(Tb[:, :1]) @ Tb
        dp, dr = position_error(Ta, Tb), rotation_error(Ta, Tb)  # (b, n_common)
        score = np.maximum(dp / pos_tol, dr / rot_tol)
        arg = np.argmax(score, axis=0)
        best = score[arg, np.arange(len(common))]
        better = best > score_max
        worst[better] = start + arg[better]
        score_max = np.maximum(score_max, best)
        pos_max = np.maximum(pos_max, dp.max(axis=0))
        rot_max = np.maximum(rot_max, dr.max(axis=0))
    effects = [LinkEffect(link, float(pos_max[i]), float(rot_max[i]), int(worst[i]), float(score_max[i]))
               for i, link in enumerate(common)]
    result.effects = sorted(effects, key=lambda e: (-e.score, e.link))


def _check_map(pairs: list[tuple[str, str]], old: Robot, new: Robot) -> dict[str, str]:
    old_joints = [j.name for j in old.joints]
    new_joints = [j.name for j in new.joints]
    mapped: dict[str, str] = {}
    targets: set[str] = set()
    for a, b in pairs:
        if a not in old_joints:
            raise UsageError(f"fkref diff: --map {a}={b}: OLD has no joint {a!r} ({format_choices(a, old_joints)})")
        if b not in new_joints:
            raise UsageError(f"fkref diff: --map {a}={b}: NEW has no joint {b!r} ({format_choices(b, new_joints)})")
        if a in mapped:
            raise UsageError(f"fkref diff: --map: OLD's joint {a!r} is mapped twice")
        if b in targets:
            raise UsageError(f"fkref diff: --map: NEW's joint {b!r} is the target of two mappings")
        mapped[a] = b
        targets.add(b)
    return mapped


def diff(old: Robot, new: Robot, *, joint_map: list[tuple[str, str]] | None = None,
         tolerance: tuple[float, float] = DEFAULT_TOLERANCE, poses: int = DEFAULT_POSES, seed: int = 0,
         strict: bool = False, old_name: str = "OLD", new_name: str = "NEW") -> DiffResult:
    """Compare two models; raises `UsageError` for a bad ``joint_map``, `FkrefError` when FK overflows."""
    import numpy as np

    explicit = _check_map(list(joint_map or []), old, new)
    new_names = {j.name for j in new.joints}
    taken = set(explicit.values())
    pairs = dict(explicit)
    for j in old.joints:
        if j.name not in pairs and j.name in new_names and j.name not in taken:
            pairs[j.name] = j.name
            taken.add(j.name)
    result = DiffResult(old_name, new_name, old, new, pairs, tolerance, poses, seed, strict)
    for j in old.joints:
        if j.name in pairs:
            result.changes += _compare_joint(j, new.joint(pairs[j.name]), pairs, tolerance)
    result.only_old_joints = [j.name for j in old.joints if j.name not in pairs]
    result.only_new_joints = [j.name for j in new.joints if j.name not in taken]
    old_links, new_links = set(old.named_links), set(new.named_links)
    result.only_old_links = [link for link in old.named_links if link not in new_links]
    result.only_new_links = [link for link in new.named_links if link not in old_links]
    for a in result.only_old_joints:  # same child link, same type: probably renamed
        ja = old.joint(a)
        for b in result.only_new_joints:
            jb = new.joint(b)
            if ja.child == jb.child and ja.type == jb.type:
                result.rename_hints.append((a, b))
    _poses(result, np.random.default_rng(seed))
    _effects(result)
    return result


# -- rendering --------------------------------------------------------------------------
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
    labels = {MOTION: "changes FK", PLACEMENT: "judged by the poses", NONE: "no effect on FK"}
    for c in r.changes:
        note = f"; {c.note}" if c.note else ""
        lines.append(f"  joint {ol(_joint_label(c))}: {c.field}: {ol(_value_text(c.before))} -> "
                     f"{ol(_value_text(c.after))}  [{labels[c.kind]}{note}]")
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
                     "after": c.after, "affects_fk": c.kind, "note": c.note} for c in r.changes],
        "only_in_old": {"links": r.only_old_links, "joints": r.only_old_joints},
        "only_in_new": {"links": r.only_new_links, "joints": r.only_new_joints},
        "rename_hints": [{"old": a, "new": b} for a, b in r.rename_hints],
        "links": [{"link": e.link, "max_position_error": e.max_position_error,
                   "max_rotation_error": e.max_rotation_error, "differs": e.differs,
                   "worst_pose": {"index": e.worst_pose, "kind": r.pose_kind(e.worst_pose),
                                  "configuration": r.pose_of(e.worst_pose)}} for e in r.effects],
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
                f"| {e(c.kind)} | {e(c.note)} |" for c in r.changes]
    else:
        out.append("No change in the joints found in both.")
    out.append("")
    for what, names in (("Links only in OLD", r.only_old_links), ("Links only in NEW", r.only_new_links),
                        ("Joints only in OLD", r.only_old_joints), ("Joints only in NEW", r.only_new_joints)):
        if names:
            out += [f"**{what}** (not compared): " + ", ".join(e(n) for n in names), ""]
    out += ["## Effect on the common links", "",
            f"{r.n_poses} poses (5 edge cases + {r.n_random} random, seed {r.seed})"
            + (f", relative to {e(r.relative_to)} (the roots differ)" if r.relative_to else "") + ".", "",
            "| link | max position [m] | max rotation [rad] | worst pose |", "|---|---|---|---|"]
    out += [f"| {e(x.link)} | {x.max_position_error:.3g} | {x.max_rotation_error:.3g} | {e(_pose_text(r, x.worst_pose))} |"
            for x in r.effects]
    return "\n".join(out) + "\n"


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
                   f"<td>{esc(_value_text(c.after))}</td><td>{esc(c.kind)}</td><td>{esc(c.note)}</td></tr>"
                   for c in r.changes)
    links = "".join(f"<tr class=\"{'bad' if x.differs else ''}\"><td>{esc(x.link)}</td>"
                    f"<td>{x.max_position_error:.3g}</td><td>{x.max_rotation_error:.3g}</td>"
                    f"<td>{esc(_pose_text(r, x.worst_pose))}</td></tr>" for x in r.effects)
    only = "".join(f"<p><b>{esc(what)}</b> (not compared): {esc(', '.join(names))}</p>"
                   for what, names in (("Links only in OLD", r.only_old_links), ("Links only in NEW", r.only_new_links),
                                       ("Joints only in OLD", r.only_old_joints),
                                       ("Joints only in NEW", r.only_new_joints)) if names)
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
            f"<th>worst pose</th></tr>{links}</table></body></html>\n")


# -- the command ------------------------------------------------------------------------
_MAP = re.compile(r"([^=]+)=([^=]+)")


def _map_item(text: str) -> tuple[str, str]:
    m = _MAP.fullmatch(text)
    if not m or not m.group(1).strip() or not m.group(2).strip():
        raise argparse.ArgumentTypeError(f"{text!r}: expected OLD_JOINT=NEW_JOINT")
    return m.group(1), m.group(2)


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``diff`` on ``subparsers`` (of `fkref.cli.build_parser`)."""
    from fkref.harness.runner import MAX_POSES

    p = subparsers.add_parser("diff", help="two revisions of one robot, compared by their kinematics")
    p.add_argument("old", help="the old URDF file, or - for standard input")
    p.add_argument("new", help="the new URDF file, or - for standard input")
    p.add_argument("--map", type=_map_item, action="append", default=[], metavar="OLD=NEW",
                   help="joint OLD in the old model is joint NEW in the new one (repeatable)")
    p.add_argument("--tolerance", type=position_rotation, default=DEFAULT_TOLERANCE, metavar="POS,ROT",
                   help="equivalent within POS [m] and ROT [rad] (default 1e-9,1e-9)")
    p.add_argument("--poses", type=_int_in(1, MAX_POSES), default=DEFAULT_POSES,
                   help=f"random poses, on top of 5 edge cases (default {DEFAULT_POSES}, at most {MAX_POSES})")
    p.add_argument("--seed", type=_int_in(0, MAX_SEED), default=0, help="seed of the random poses (default 0)")
    p.add_argument("--strict", action="store_true",
                   help="any listed difference fails (limits, links and fixed joints in only one model)")
    p.add_argument("--json", type=Path, help="write the JSON report here")
    p.add_argument("--markdown", type=Path, help="write the Markdown report here")
    p.add_argument("--html", type=Path, help="write the HTML report here")
    p.set_defaults(func=run)
    return p


def run(args: argparse.Namespace) -> int:
    """``fkref diff``: 0 equivalent, 1 different, 2 bad input (one line on stderr)."""
    try:
        return _run(args)
    except (UsageError, FkrefError) as exc:
        print(str(exc).splitlines()[0] if str(exc) else type(exc).__name__, file=sys.stderr)
        return EXIT_USAGE


def _run(args: argparse.Namespace) -> int:
    from fkref.readers.source import read_source
    from fkref.reports.document import ReportWriteError, _write_text, check_targets

    if args.old == "-" and args.new == "-":
        raise UsageError("fkref diff: OLD and NEW cannot both be standard input")
    targets = {k: v for k, v in (("json", args.json), ("markdown", args.markdown), ("html", args.html)) if v}
    try:
        check_targets(targets)
    except ReportWriteError as exc:
        raise UsageError(f"fkref diff: {exc}") from None
    old_src, new_src = read_source(args.old), read_source(args.new)
    old, new = old_src.load(), new_src.load()
    result = diff(old, new, joint_map=args.map, tolerance=(float(args.tolerance[0]), float(args.tolerance[1])), poses=args.poses, seed=args.seed,
                  strict=args.strict, old_name=old_src.name, new_name=new_src.name)
    renderers = {"json": render_json, "markdown": render_markdown, "html": render_html}
    try:
        for kind, path in targets.items():
            _write_text(path, renderers[kind](result))
            print(f"fkref: wrote {path}", file=sys.stderr)
    except ReportWriteError as exc:
        raise UsageError(f"fkref diff: {exc}") from None
    sys.stdout.write(render_text(result))
    return result.exit_status
