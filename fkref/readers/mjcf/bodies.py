"""The MJCF reader's body layer: the ``<worldbody>`` sections read into bodies and
joints as MuJoCo's compiler makes them (poses with frames applied, orientations
resolved, joint attributes with their classes', limits and angles in radians), in
MuJoCo's id order, with its compiler's checks. `fkref.readers.mjcf.reader` makes the fkref model of them.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

from fkref.errors import format_choices
from fkref.readers.mjcf.rotations import (
    EULER_AXES,
    Quat,
    Vec3,
    axisangle_to_quat,
    euler_to_quat,
    quat_mul,
    quat_normalize,
    rot_vec_quat,
    xyaxes_to_quat,
    zaxis_to_quat,
)
from fkref.readers.mjcf.xml import Compiler, Context, DefaultClass, find_class, label

__all__ = ["WORLD", "Pose", "JointSpec", "BodySpec", "BodyReader"]

WORLD = "world"  # MuJoCo's world body, the root link
_IGNORED_IN_BODY = frozenset({"site", "camera", "light", "plugin"})
_UNSUPPORTED = {  # elements that make bodies
    "replicate": "it makes copies of the bodies in it",
    "attach": "it attaches the bodies of another model",
    "composite": "it makes bodies",
    "flexcomp": "it makes bodies",
}
_JOINT_KINDS = ("hinge", "slide", "ball", "free")
_IDENTITY: Quat = (1.0, 0.0, 0.0, 0.0)
_ZERO: Vec3 = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Pose:
    """A compile-time pose: ``pos`` and unit ``quat``, MuJoCo's pair."""

    pos: Vec3 = _ZERO
    quat: Quat = _IDENTITY

    def __matmul__(self, child: Pose) -> Pose:  # mjuu_frameaccum
        moved = rot_vec_quat(child.pos, self.quat)
        return Pose((self.pos[0] + moved[0], self.pos[1] + moved[1], self.pos[2] + moved[2]),
                     quat_mul(self.quat, child.quat))

    def point(self, p: Vec3) -> Vec3:
        moved = rot_vec_quat(p, self.quat)
        return (self.pos[0] + moved[0], self.pos[1] + moved[1], self.pos[2] + moved[2])


@dataclass(frozen=True)
class _JointValues:
    """A ``<joint>``'s kinematic attributes, its class's filled in (MuJoCo's defaults else)."""

    kind: str
    limited: str
    pos: Vec3
    axis: Vec3 | None  # None: not written (MuJoCo's 0 0 1)
    ref: float
    range: tuple[float, float]


@dataclass
class JointSpec:
    name: str
    kind: str  # one of _JOINT_KINDS
    pos: Vec3
    axis: Vec3
    axis_written: Vec3 | None
    ref: float  # [rad] for a hinge, [m] for a slide
    limits: tuple[float, float] | None
    where: str
    element: ET.Element
    align: str = "auto"  # a free joint's alignment with the inertial frame


@dataclass
class BodySpec:
    id: int
    name: str  # the link's name: the file's, or body#<id>
    parent: int  # the parent body's id; -1 for the world
    pose: Pose  # in the parent body's frame, frames applied
    where: str
    element: ET.Element | None
    mocap: bool = False
    joints: list[JointSpec] = field(default_factory=list)
    inertial: tuple[float, Vec3] | None = None  # mass, centre of mass in the body frame
    has_geom: bool = False


class BodyReader:
    """Reads the ``<worldbody>`` sections into `BodySpec` s, body by body in id order."""

    def __init__(self, ctx: Context, compiler: Compiler, classes: dict[str, DefaultClass]) -> None:
        self.ctx = ctx
        self.compiler = compiler
        self.classes = classes
        self.bodies: list[BodySpec] = []
        self.joint_count = 0
        self.body_names: dict[str, str] = {WORLD: "MuJoCo's world body"}
        self.joint_names: dict[str, str] = {}
        self.frame_names: set[str] = set()

    # -- values ---------------------------------------------------------------------------
    def orientation(self, element: ET.Element, where: str) -> Quat:
        """The element's rotation from whichever of its orientation attributes it has."""
        ctx, compiler = self.ctx, self.compiler
        given = [key for key in ("quat", "axisangle", "xyaxes", "zaxis", "euler") if element.get(key) is not None]
        if len(given) > 1:
            raise ctx.error(element, where, f"{' and '.join(given)}: more than one orientation (MuJoCo allows one)")
        if not given:
            return _IDENTITY
        key = given[0]
        text = element.get(key)
        count = {"quat": 4, "axisangle": 4, "xyaxes": 6, "zaxis": 3, "euler": 3}[key]
        values = ctx.parse_numbers(element, text or "", count, f"{where} {key}={text!r}")
        at = f"{where} {key}={text!r}"
        if key == "quat":
            q = quat_normalize(values)
            if q is None:
                raise ctx.error(element, at, "a zero quaternion is no rotation")
            return q
        if key == "axisangle":
            q = axisangle_to_quat(values[:3], compiler.angle(values[3]))  # type: ignore[arg-type]
            if q is None:
                raise ctx.error(element, at, "the axis is zero (too short to normalize)")
            return q
        if key == "zaxis":
            q = zaxis_to_quat(values)  # type: ignore[arg-type]
            if q is None:
                raise ctx.error(element, at, "the axis is zero (too short to normalize)")
            return q
        if key == "xyaxes":
            result = xyaxes_to_quat(values)
            if isinstance(result, str):
                raise ctx.error(element, at, result)
            return result
        sequence = compiler.eulerseq
        if any(letter not in EULER_AXES for letter in sequence):
            raise ctx.error(element, at, f"the compiler's eulerseq {sequence!r} has letters other than x, y, z, X, Y, Z")
        return euler_to_quat(tuple(compiler.angle(v) for v in values), sequence)  # type: ignore[arg-type]

    def pose(self, element: ET.Element, where: str) -> Pose:
        pos = self.ctx.numbers(element, "pos", 3, where)
        return Pose(_ZERO if pos is None else pos, self.orientation(element, where))  # type: ignore[arg-type]

    def joint_values(self, element: ET.Element, where: str) -> _JointValues:
        """The kinematic attributes of a ``<joint>`` (or of a default's), checked."""
        ctx = self.ctx
        pos, axis, ref, range_ = (ctx.numbers(element, key, count, where)
                                  for key, count in (("pos", 3), ("axis", 3), ("ref", 1), ("range", 2)))
        return _JointValues(
            kind=ctx.keyword(element, "type", _JOINT_KINDS, where) or "hinge",
            limited=ctx.keyword(element, "limited", ("false", "true", "auto"), where) or "auto",
            pos=_ZERO if pos is None else (pos[0], pos[1], pos[2]),
            axis=None if axis is None else (axis[0], axis[1], axis[2]),
            ref=0.0 if ref is None else ref[0],
            range=(0.0, 0.0) if range_ is None else (range_[0], range_[1]),
        )

    def check_default_joint(self, element: ET.Element, where: str) -> None:
        self.joint_values(element, where)

    # -- the tree ---------------------------------------------------------------------------
    def read(self, root: ET.Element) -> list[BodySpec]:
        world = BodySpec(0, WORLD, -1, Pose(), "<worldbody>", None)
        self.bodies.append(world)
        children: list[tuple[ET.Element, Pose, DefaultClass]] = []
        for section in root:
            if section.tag != "worldbody":
                continue
            self.ctx.check_attributes(section, "worldbody", "<worldbody>")
            self.content(section, world, Pose(), self.classes["main"], "<worldbody>", children)
        # Depth-first in document order, without recursion (chains may be thousands deep).
        stack = [(element, world, frame, default) for element, frame, default in reversed(children)]
        while stack:
            element, parent, frame, default = stack.pop()
            body, children = self.body(element, parent, frame, default)
            stack += [(child, body, child_frame, child_default) for child, child_frame, child_default in reversed(children)]
        return self.bodies

    def body(self, element: ET.Element, parent: BodySpec, frame: Pose, inherited: DefaultClass
             ) -> tuple[BodySpec, list[tuple[ET.Element, Pose, DefaultClass]]]:
        """Read one body (its id is the next one), and the child bodies it holds."""
        ctx = self.ctx
        body_id = len(self.bodies)
        name = element.get("name") or f"body#{body_id}"
        where = label(element, name)
        ctx.check_attributes(element, "body", where)
        if element.get("name"):
            if name in self.body_names:
                raise ctx.error(element, where, f"repeated body name {name!r} ({self.body_names[name]} has it)")
            self.body_names[name] = f"body {body_id}"
        default = find_class(ctx, element, "childclass", self.classes, where, inherited)
        spec = BodySpec(body_id, name, parent.id, frame @ self.pose(element, where), where, element)
        spec.mocap = bool(ctx.boolean(element, "mocap", where))
        self.bodies.append(spec)
        children: list[tuple[ET.Element, Pose, DefaultClass]] = []
        self.content(element, spec, Pose(), default, where, children)
        self.check_body(spec, parent, bool(children))
        return spec, children

    def content(self, element: ET.Element, body: BodySpec, frame: Pose, default: DefaultClass, where: str,
                children: list[tuple[ET.Element, Pose, DefaultClass]]) -> None:
        """Read what ``element`` (a body, a frame or the world body) holds into ``body``;
        child bodies go to ``children``, to be read once this body is complete."""
        ctx = self.ctx
        world = body.id == 0
        inertials = 0
        for child in element:
            tag = child.tag
            at = f"{where} {label(child)}"
            if tag in _UNSUPPORTED:
                raise ctx.error(child, at, f"<{tag}> is not supported by fkref's MJCF reader ({_UNSUPPORTED[tag]})")
            if tag == "body":
                children.append((child, frame, default))
            elif tag == "frame":
                ctx.check_attributes(child, "frame", at)
                name = child.get("name")
                if name:
                    if name in self.frame_names:
                        raise ctx.error(child, at, f"repeated frame name {name!r}")
                    self.frame_names.add(name)
                child_default = find_class(ctx, child, "childclass", self.classes, at, default)
                self.content(child, body, frame @ self.pose(child, at), child_default, at, children)
            elif tag == "joint" or tag == "freejoint":
                if world:
                    raise ctx.error(child, at, "the world body cannot have joints")
                self.joint(child, body, frame, default, where)
            elif tag == "inertial":
                if world:
                    raise ctx.error(child, at, "the world body cannot have an <inertial>")
                inertials += 1
                if inertials > 1:
                    raise ctx.error(child, at, "a second <inertial> (MuJoCo allows one)")
                body.inertial = self.inertial(child, frame, at)
            elif tag == "geom" or tag in _IGNORED_IN_BODY:
                find_class(ctx, child, "class", self.classes, at, default)  # MuJoCo rejects unknown classes
                body.has_geom |= tag == "geom" and not world
            else:
                raise ctx.error(child, at, f"unknown element <{tag}> in a body "
                                f"({format_choices(tag, ['body', 'frame', 'joint', 'freejoint', 'inertial', 'geom'])})")

    def inertial(self, element: ET.Element, frame: Pose, where: str) -> tuple[float, Vec3]:
        ctx = self.ctx
        ctx.check_attributes(element, "inertial", where)
        for key, count in (("diaginertia", 3), ("fullinertia", 6), ("quat", 4), ("axisangle", 4), ("xyaxes", 6),
                           ("zaxis", 3), ("euler", 3)):
            ctx.numbers(element, key, count, where)  # only checked: kinematics needs no inertia
        pos = ctx.numbers(element, "pos", 3, where)
        mass = ctx.numbers(element, "mass", 1, where)
        if pos is None or mass is None:
            missing = "pos" if pos is None else "mass"
            raise ctx.error(element, where, f"missing attribute {missing!r} (MuJoCo requires it)")
        value = max(mass[0], self.compiler.boundmass)
        if value < 0:
            raise ctx.error(element, f"{where} mass={element.get('mass')!r}", "a mass cannot be negative")
        return value, frame.point((pos[0], pos[1], pos[2]))

    def joint(self, element: ET.Element, body: BodySpec, frame: Pose, inherited: DefaultClass, body_where: str) -> None:
        ctx, compiler = self.ctx, self.compiler
        joint_id = self.joint_count
        self.joint_count += 1
        name = element.get("name") or f"joint#{joint_id}"
        where = f"{body_where} {label(element, name)}"
        if element.get("name"):
            if name in self.joint_names:
                raise ctx.error(element, where, f"repeated joint name {name!r} (a joint of {self.joint_names[name]} "
                                "has it)")
            self.joint_names[name] = body.name
        if element.tag == "freejoint":
            ctx.check_attributes(element, "freejoint", where)
            align = ctx.keyword(element, "align", ("false", "true", "auto"), where) or "auto"
            body.joints.append(JointSpec(name, "free", _ZERO, (0.0, 0.0, 1.0), None, 0.0, None, where, element, align))
            return
        ctx.check_attributes(element, "joint", where)
        default = find_class(ctx, element, "class", self.classes, where, inherited)
        merged = ET.Element("joint", {**default.joint, **element.attrib})
        ctx.files[id(merged)] = ctx.files.get(id(element), ctx.source)
        v = self.joint_values(merged, where)
        if v.kind == "free":
            body.joints.append(JointSpec(name, "free", _ZERO, (0.0, 0.0, 1.0), None, 0.0, None, where, element))
            return
        written_range = where if merged.get("range") is None else f"{where} range={merged.get('range')!r}"
        lower, upper = v.range
        if v.limited == "auto":
            has_range = not (lower == 0 and upper == 0)
            if has_range and not compiler.autolimits:
                raise ctx.error(element, written_range, "a range without limited='true' or 'false', with the "
                                "compiler's autolimits='false' (MuJoCo rejects it)")
            is_limited = lower < upper
            if has_range and not is_limited:
                ctx.warn("range_ignored", element, where, f"range {merged.get('range')!r}: lower is not below upper",
                         "MuJoCo's autolimits leaves the joint unlimited, so does fkref")
        else:
            is_limited = v.limited == "true"
        limits = None
        if is_limited:
            if v.kind != "ball" and merged.get("range") is None:
                raise ctx.error(element, where, "limited='true' without a range (MuJoCo rejects it)")
            if v.kind != "ball" and lower >= upper:
                raise ctx.error(element, written_range, "limited, and lower is not below upper (MuJoCo rejects it)")
            if v.kind == "ball" and lower != 0:
                raise ctx.error(element, written_range, "a ball joint's range starts at 0")
            if v.kind in ("hinge", "ball"):
                lower, upper = compiler.angle(lower), compiler.angle(upper)
            limits = (lower, upper)
        axis: Vec3 = (0.0, 0.0, 1.0)
        if v.kind in ("hinge", "slide"):
            raw = rot_vec_quat(v.axis or (0.0, 0.0, 1.0), frame.quat)
            unit = quat_normalize((0.0, *raw))  # the vector's own norm, as mjuu_normvec
            if unit is None:
                raise ctx.error(element, f"{where} axis={merged.get('axis')!r}",
                                "the axis is zero (too short to normalize)")
            axis = (unit[1], unit[2], unit[3])
        ref = compiler.angle(v.ref) if v.kind == "hinge" else v.ref if v.kind == "slide" else 0.0
        body.joints.append(JointSpec(name, v.kind, frame.point(v.pos), axis, v.axis, ref, limits, where, element))

    def check_body(self, body: BodySpec, parent: BodySpec, has_children: bool) -> None:
        """MuJoCo's compiler's rules on a body's joints."""
        ctx, joints = self.ctx, body.joints
        free = [j for j in joints if j.kind == "free"]
        if free and len(joints) > 1:
            raise ctx.error(free[0].element, free[0].where, "a free joint must be its body's only joint")
        if free and parent.id != 0:
            raise ctx.error(free[0].element, free[0].where,
                            "a free joint can only be used in a child of the world body (MuJoCo's rule)")
        if free and not has_children and (free[0].align == "true" or free[0].align == "auto" and self.compiler.alignfree):
            raise ctx.error(free[0].element, free[0].where, "a free joint MuJoCo aligns with the body's inertial frame "
                            "(align / the compiler's alignfree) moves the body frame: not supported by fkref")
        dofs = sum({"free": 6, "ball": 3}.get(j.kind, 1) for j in joints)
        if dofs > 6:
            raise ctx.error(body.element, body.where, f"{dofs} degrees of freedom in one body (MuJoCo allows 6)")
        ball = next((j for j in joints if j.kind == "ball"), None)
        if ball is not None and any(j.kind in ("ball", "hinge") for j in joints[joints.index(ball) + 1:]):
            raise ctx.error(body.element, body.where, "a rotation after a ball joint in one body (MuJoCo rejects it)")
        if body.mocap and (joints or parent.id != 0):
            raise ctx.error(body.element, body.where, "a mocap body must be a child of the world body without joints")
