"""Two revisions (or two files) of one robot, compared by their kinematics (``fkref diff``).

Joints are matched by name (``--map old=new`` for renames), links by name. The report:

- structure: per joint in both models, what changed (type, origin compared as
  transforms, unit axis, limits as written, default value, parent/child, mimic), before
  and after;
  links and joints found in only one model;
- effect: the same poses for both models (5 edge-case poses, then ``--poses`` uniform
  ones drawn within both models' limits: the intersection of a common joint's sampling
  ranges, whose "neutral" value is 0 clipped into it; two ranges that do not intersect
  are named, and sampled within OLD's; a joint that only one model's poses move stays
  at its default value, or at the value inside its limits nearest it), FK of both, and
  per common link the largest position [m] and rotation [rad] error and the pose where
  it is largest.
  Poses are in each model's root frame; when the roots differ, relative to the
  root-most common link, so that the poses cannot see a change of the joints above it:
  those are judged by the joint table (an origin change there is a ``motion`` one).
- loops: a joint that closes a kinematic loop (SDFormat; `fkref.Robot.loop_joints`) is
  left out of the tree, so no pose sees it: one in only one model, a joint that closes
  the loop in one model and is part of the tree in the other, and any change of one are
  ``motion`` changes.

A joint is judged as a whole: when its axis or type changed, what counts is how its
child moves relative to its parent over the poses (the FK of both models). If the
child's pose is the old one times a constant at every pose (an origin turned by pi
about a perpendicular of the axis, and the axis flipped: Franka's finger joint), the
motion is unchanged: the change is a ``placement`` one (``Change.motion`` "unchanged")
and the poses judge the constant. If no pose moves the joint, nothing judges it and it
stays a ``motion`` change.

Each change is of one of three kinds:

- ``motion``: changes FK as a function of the configuration in a way the poses may
  not show (a joint's motion type, its axis, a mimic relation, a moving joint in only
  one model, which stays neutral): always a difference;
- ``placement``: an origin or a parent/child change: the poses judge it (a fixed joint
  split in two changes both on the first half, yet every common link stays put);
- ``none``: no effect on FK (limits, a joint's default value, revolute <-> continuous,
  fixed joints and links in only one model): listed, a difference only under
  ``--strict``.

Rendered by `fkref.diff.render`; the command is `fkref.cli.diff`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from fkref.errors import ConfigurationError, UnknownNameError, format_choices

if TYPE_CHECKING:  # numpy and the model load when the command runs, not when the parser is built
    import numpy as np

    from fkref.model.elements import Joint
    from fkref.robot import Robot

__all__ = ["SCHEMA_NAME", "SCHEMA_VERSION", "DEFAULT_TOLERANCE", "DEFAULT_POSES", "Change", "InertialChange", "LinkEffect",
           "DiffResult", "diff"]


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
    motion: str = ""  # the joint judged as a whole (axis, type): "unchanged", "changed"; "": not judged


@dataclass
class InertialChange:
    """A common link's mass [kg] or centre of mass [m, in the link's frame] that differs:
    the centre of mass, a compared quantity, moves with it, whatever the poses show."""

    link: str
    field: str  # "mass" or "com"
    before: Any
    after: Any
    amount: float  # [kg] or [m]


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
    inertials: list[InertialChange] = field(default_factory=list)
    effects: list[LinkEffect] = field(default_factory=list)  # sorted, largest first
    sampled: list[str] = field(default_factory=list)  # old names of the joints the poses move
    poses: dict[str, np.ndarray] = field(default_factory=dict)  # old name -> (B,) or (B, nq)
    relative_to: str | None = None  # the common link poses are relative to, when the roots differ
    notes: list[str] = field(default_factory=list)
    # Joints that only one model's poses move, held inside their limits: side ("old", "new") -> name -> value
    held: dict[str, dict[str, float]] = field(default_factory=lambda: {"old": {}, "new": {}})

    @property
    def n_poses(self) -> int:
        return 5 + self.n_random

    def moving_only(self, side: str) -> list[str]:
        """The joints only in that model that change the mechanism: moving ones of the
        tree, and any that closes a loop (a weld too: it makes the loop rigid)."""
        robot, names = (self.old, self.only_old_joints) if side == "old" else (self.new, self.only_new_joints)
        loops = {j.name for j in robot.loop_joints}
        return [n for n in names if n in loops or (robot.joint(n).type.nq > 0 and robot.joint(n).mimic is None)]

    def loops_only(self, side: str) -> list[str]:
        robot, names = (self.old, self.only_old_joints) if side == "old" else (self.new, self.only_new_joints)
        return [n for n in names if n in {j.name for j in robot.loop_joints}]

    def reasons(self) -> list[str]:
        """Why the models differ (empty: equivalent)."""
        out = []
        moved = [e for e in self.effects if e.differs]
        if moved:
            out.append(f"{len(moved)} common link(s) move (largest: {moved[0].link})")
        motion = [c for c in self.changes if c.kind == MOTION]
        if motion:
            out.append(f"{len(motion)} change(s) of joint motion, or that no pose sees")
        if self.inertials:
            out.append(f"{len(self.inertials)} change(s) of a link's mass or centre of mass (largest: "
                       f"{self.inertials[0].link} {self.inertials[0].field})")
        for side in ("old", "new"):
            loops = self.loops_only(side)
            moving = [n for n in self.moving_only(side) if n not in loops]
            if moving:
                out.append(f"moving joint(s) only in {side.upper()}: {', '.join(moving)}")
            if loops:
                out.append(f"joint(s) closing a kinematic loop only in {side.upper()}: {', '.join(loops)} "
                           "(no pose sees them)")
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
        return 0 if self.equivalent else 1  # the command's: fkref.cli.options.EXIT_OK, EXIT_FOUND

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
    """The poses, for the joints independent in both models: edge cases, then random,
    every value inside both models' limits (`_held` for the other joints)."""
    import numpy as np

    from fkref.model.config import scalar_range
    from fkref.model.joints import LARGE_ANGLES

    old, new = result.old, result.new
    new_coords = {c.name: c for c in new.coordinates}
    n = result.n_random
    for coord in old.coordinates:
        other = result.joint_map.get(coord.name)
        if other is None or other not in new_coords:
            continue  # only in one model, or independent in only one: `_held`
        cb = new_coords[other]
        ka, kb = coord.kind, cb.kind
        if ka.window is not None and kb.window is not None:
            (la, ha), (lb, hb) = scalar_range(coord), scalar_range(cb)
            lo, hi = max(la, lb), min(ha, hb)
            if lo > hi:
                result.notes.append(f"joint {coord.name}: the ranges of OLD [{la:g}, {ha:g}] and NEW [{lb:g}, {hb:g}] "
                                    "do not intersect: no pose lies inside both; sampled within OLD's")
                lo, hi = la, ha
            neutral = min(max(0.0, lo), hi)  # 0, or the value inside both ranges nearest it
            if neutral != 0.0:
                result.notes.append(f"joint {coord.name}: 0 lies outside [{lo:g}, {hi:g}]: the neutral pose holds it "
                                    f"at {neutral:g}")
            edge = np.full(5, neutral)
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
    _held(result)


def _held(result: DiffResult) -> None:
    """Each one-coordinate joint that the poses do not sample (in only one model, or
    independent in only one) stays at its default value; when that lies outside its
    limits, at the value inside them nearest it."""
    from fkref.model.config import scalar_range

    sampled = {"old": set(result.sampled), "new": {result.joint_map[name] for name in result.sampled}}
    for side, robot in (("old", result.old), ("new", result.new)):
        for coord in robot.coordinates:
            if coord.name in sampled[side] or coord.kind.window is None or \
                    (coord.limits.lower is None and coord.limits.upper is None):
                continue
            value = coord.default[0] if coord.default else 0.0
            lo, hi = scalar_range(coord)
            inside = min(max(value, lo), hi)
            if inside != value:
                result.held[side][coord.name] = inside
                result.notes.append(f"joint {coord.name} of {side.upper()}, which the poses do not move: held at "
                                    f"{inside:g}, inside its limits [{lo:g}, {hi:g}] ({value:g} lies outside them)")


@dataclass
class _JointMotion:
    """How a joint's child moves relative to its parent over the poses, in both models:
    T_parent_child_new(q) against T_parent_child_old(q) @ T_old_new, T_old_new (the new
    child frame in the old one) taken at the first pose."""

    old_index: tuple[int, int]  # (parent, child) in OLD's links
    new_index: tuple[int, int]
    moved: bool = False  # some pose moves the child relative to its parent, in either model
    residual: tuple[float, float] = (0.0, 0.0)  # the largest [m], [rad] beyond the constant T_old_new
    offset: tuple[float, float] | None = None  # T_old_new's translation [m] and rotation [rad]
    reference: tuple[np.ndarray, np.ndarray] | None = None  # both T_parent_child at the first pose
    T_old_new: np.ndarray | None = None


def _judged(result: DiffResult) -> dict[str, _JointMotion]:
    """The joints to judge as a whole (old name -> its record): a motion change of axis or
    type, the same parent and child links in both models, in both trees."""
    loops = {j.name for j in result.old.loop_joints}, {j.name for j in result.new.loop_joints}
    out: dict[str, _JointMotion] = {}
    for c in result.changes:
        if c.kind != MOTION or c.field not in ("axis", "type") or c.joint in loops[0] or c.new_joint in loops[1] \
                or c.joint in out:
            continue
        a, b = result.old.joint(c.joint), result.new.joint(c.new_joint)
        names_a, names_b = result.old.link_names, result.new.link_names
        if (a.parent, a.child) != (b.parent, b.child) or not {a.parent, a.child} <= set(names_a) & set(names_b):
            continue
        out[c.joint] = _JointMotion((names_a.index(a.parent), names_a.index(a.child)),
                                    (names_b.index(b.parent), names_b.index(b.child)))
    return out


def _follow(motion: _JointMotion, Ta: np.ndarray, Tb: np.ndarray, tol: tuple[float, float]) -> None:
    """Update ``motion`` with a batch of both models' link poses, (b, L, 4, 4)."""
    import numpy as np

    from fkref.kinematics.metrics import position_error, rotation_error
    from fkref.spatial import invert_transform

    Ra = invert_transform(Ta[:, motion.old_index[0]]) @ Ta[:, motion.old_index[1]]  # T_parent_child, (b, 4, 4)
    Rb = invert_transform(Tb[:, motion.new_index[0]]) @ Tb[:, motion.new_index[1]]
    if motion.T_old_new is None:
        motion.reference = (Ra[0], Rb[0])
        motion.T_old_new = invert_transform(Ra[0]) @ Rb[0]
        motion.offset = _transform_distance(np.eye(4), motion.T_old_new)
    assert motion.reference is not None
    pos_tol, rot_tol = tol
    for R, ref in ((Ra, motion.reference[0]), (Rb, motion.reference[1])):
        ref_b = np.broadcast_to(ref, R.shape)
        if (position_error(R, ref_b) > pos_tol).any() or (rotation_error(R, ref_b) > rot_tol).any():
            motion.moved = True
    expected = Ra @ motion.T_old_new
    motion.residual = (max(motion.residual[0], float(position_error(expected, Rb).max())),
                       max(motion.residual[1], float(rotation_error(expected, Rb).max())))


def _effects(result: DiffResult) -> dict[str, _JointMotion]:
    """Each common link's largest difference over the poses; returns the joints judged
    as a whole (`_judged`), followed over the same poses."""
    import numpy as np

    from fkref.harness.runner import BATCH
    from fkref.kinematics.finite import check_finite
    from fkref.kinematics.metrics import position_error, rotation_error
    from fkref.spatial import invert_transform

    old, new = result.old, result.new
    motions = _judged(result)
    new_links = set(new.named_links)
    common = [link for link in old.named_links if link in new_links]
    if not common and not motions:
        return motions
    if common and old.root_link != new.root_link:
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
        qa.update({name: np.full(stop - start, v) for name, v in result.held["old"].items()})
        qb.update({name: np.full(stop - start, v) for name, v in result.held["new"].items()})
        pa, pb = old.fk(qa, batch_size=stop - start), new.fk(qb, batch_size=stop - start)
        check_finite(old, pa)
        check_finite(new, pb)
        for motion in motions.values():
            _follow(motion, pa.array, pb.array, result.tolerance)
        if not common:
            continue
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
    return motions


def _judge_joints(result: DiffResult, motions: dict[str, _JointMotion]) -> None:
    """A joint's axis or type change, judged by how the joint moves its child (`_JointMotion`)."""
    pos_tol, rot_tol = result.tolerance
    for c in result.changes:
        motion = motions.get(c.joint)
        if motion is None or c.kind != MOTION or c.field not in ("axis", "type"):
            continue
        joint = result.old.joint(c.joint)
        if not motion.moved:
            c.note = "; ".join(filter(None, [c.note, "no pose moves the joint, so its motion is not judged"]))
            continue
        (dp, dr), (op, orot) = motion.residual, motion.offset or (0.0, 0.0)
        if dp <= pos_tol and dr <= rot_tol:
            c.kind, c.motion = PLACEMENT, "unchanged"
            frame = (f"its frame moved {op:.3g} m and turned {orot:.3g} rad at every pose, which the poses judge"
                     if op > pos_tol or orot > rot_tol else "at the same pose relative to it at every pose")
            c.note = "; ".join(filter(None, [c.note, f"judged as a whole over {result.n_poses} poses, the joint "
                                             f"moves its child {joint.child!r} the same way relative to "
                                             f"{joint.parent!r} ({frame})"]))
        else:
            c.motion = "changed"
            c.note = "; ".join(filter(None, [c.note, f"judged as a whole, the child {joint.child!r} moves otherwise "
                                             f"relative to {joint.parent!r} (by up to {dp:.3g} m, {dr:.3g} rad "
                                             "beyond its placement at the first pose)"]))


def _check_map(pairs: list[tuple[str, str]], old: Robot, new: Robot) -> dict[str, str]:
    old_joints = [j.name for j in old.joints]
    new_joints = [j.name for j in new.joints]
    mapped: dict[str, str] = {}
    targets: set[str] = set()
    for a, b in pairs:
        if a not in old_joints:
            raise UnknownNameError(f"fkref diff: --map {a}={b}: OLD has no joint {a!r} ({format_choices(a, old_joints)})")
        if b not in new_joints:
            raise UnknownNameError(f"fkref diff: --map {a}={b}: NEW has no joint {b!r} ({format_choices(b, new_joints)})")
        if a in mapped:
            raise ConfigurationError(f"fkref diff: --map: OLD's joint {a!r} is mapped twice")
        if b in targets:
            raise ConfigurationError(f"fkref diff: --map: NEW's joint {b!r} is the target of two mappings")
        mapped[a] = b
        targets.add(b)
    return mapped


def diff(old: Robot, new: Robot, *, joint_map: list[tuple[str, str]] | None = None,
         tolerance: tuple[float, float] = DEFAULT_TOLERANCE, poses: int = DEFAULT_POSES, seed: int = 0,
         strict: bool = False, old_name: str = "OLD", new_name: str = "NEW") -> DiffResult:
    """Compare two models; raises `UnknownNameError` or `ConfigurationError` for a bad ``joint_map``, `FkrefError` when FK overflows."""
    import numpy as np

    explicit = _check_map(list(joint_map or []), old, new)
    old_joints = {j.name: j for j in (*old.joints, *old.loop_joints)}
    new_joints = {j.name: j for j in (*new.joints, *new.loop_joints)}
    taken = set(explicit.values())
    pairs = dict(explicit)
    for name in old_joints:
        if name not in pairs and name in new_joints and name not in taken:
            pairs[name] = name
            taken.add(name)
    result = DiffResult(old_name, new_name, old, new, pairs, tolerance, poses, seed, strict)
    old_loops, new_loops = {j.name for j in old.loop_joints}, {j.name for j in new.loop_joints}
    for name, j in old_joints.items():
        if name not in pairs:
            continue
        changes = _compare_joint(j, new_joints[pairs[name]], pairs, tolerance)
        if (name in old_loops) != (pairs[name] in new_loops):
            changes.append(Change(name, pairs[name], "loop", name in old_loops, pairs[name] in new_loops, MOTION,
                                  "closes a kinematic loop in one model and is part of the tree in the other"))
        elif name in old_loops:  # a loop-closing joint in both: no pose sees any change of it
            for c in changes:
                c.kind, c.note = MOTION, "; ".join(filter(None, [c.note, "of a joint that closes a loop: no pose "
                                                                          "sees it"]))
        result.changes += changes
    result.only_old_joints = [name for name in old_joints if name not in pairs]
    result.only_new_joints = [name for name in new_joints if name not in taken]
    old_links, new_links = set(old.named_links), set(new.named_links)
    result.only_old_links = [link for link in old.named_links if link not in new_links]
    result.only_new_links = [link for link in new.named_links if link not in old_links]
    for a in result.only_old_joints:  # same child link, same type: probably renamed
        ja = old_joints[a]
        for b in result.only_new_joints:
            jb = new_joints[b]
            if ja.child == jb.child and ja.type == jb.type:
                result.rename_hints.append((a, b))
    _inertials(result)
    _poses(result, np.random.default_rng(seed))
    _judge_joints(result, _effects(result))
    if result.relative_to is not None:
        _judge_above(result)
    return result


def _inertials(result: DiffResult) -> None:
    """The common links whose mass or centre of mass differs beyond the tolerance."""
    pos_tol, _ = result.tolerance
    new_links = {link.name: link for link in result.new.links}
    found = []
    for a in result.old.links:
        b = new_links.get(a.name)
        if b is None or a.auxiliary:
            continue
        if (a.mass is None) != (b.mass is None) or (a.mass is not None and b.mass is not None
                                                    and abs(a.mass - b.mass) > pos_tol * max(1.0, abs(a.mass))):
            amount = math.inf if a.mass is None or b.mass is None else abs(a.mass - b.mass)
            found.append(InertialChange(a.name, "mass", a.mass, b.mass, amount))
        ca = [float(v) for v in a.inertial_origin.xyz] if a.inertial_origin is not None else None
        cb = [float(v) for v in b.inertial_origin.xyz] if b.inertial_origin is not None else None
        if ca != cb:
            amount = math.inf if ca is None or cb is None else math.dist(ca, cb)
            if amount > pos_tol:
                found.append(InertialChange(a.name, "com", ca, cb, amount))
    result.inertials = sorted(found, key=lambda c: (-c.amount if math.isfinite(c.amount) else -math.inf, c.link))


def _judge_above(result: DiffResult) -> None:
    """With the poses relative to the common link ``result.relative_to``, a change of
    placement of a joint between a root and that link is one the poses cannot see: the
    joint table judges it (a moved mounting joint under a renamed root is a difference)."""
    above = set()
    for robot, side in ((result.old, "old"), (result.new, "new")):
        parent = {j.child: j for j in robot.joints}
        joint = parent.get(str(result.relative_to))
        while joint is not None:
            above.add((side, joint.name))
            joint = parent.get(joint.parent)
    for c in result.changes:
        if c.kind == PLACEMENT and c.field in ("origin", "axis", "type") and (("old", c.joint) in above
                                                                           or ("new", c.new_joint) in above):
            c.kind = MOTION
            c.note += (f"; above the common link {result.relative_to!r}, which the poses are compared relative to "
                       "(the roots differ): no pose sees it")
