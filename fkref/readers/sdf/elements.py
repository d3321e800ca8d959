"""SDFormat elements as `fkref.readers.sdf.reader` collects them, and their conversion to fkref's model:
a joint's origin, axis, limits and mimic, a link's mass. The frames they name are
already resolved (`fkref.readers.sdf.frames`); names are looked up through ``lookup``.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from fkref.model.elements import Joint, JointType, Limits, Link, Mimic, Origin
from fkref.readers.sdf.frames import FrameGraph, FrameNode, matrix_to_rpy
from fkref.readers.sdf.xml import SDFFile

__all__ = ["Scope", "Pending", "SDFJoint", "SDFLink", "Lookup", "TYPES", "UNSUPPORTED", "joint_model",
           "inertial_link", "origin"]

TYPES = {
    "revolute": JointType.REVOLUTE,
    "continuous": JointType.CONTINUOUS,
    "prismatic": JointType.PRISMATIC,
    "fixed": JointType.FIXED,
    "ball": JointType.BALL,
}
UNSUPPORTED = ("revolute2", "universal", "screw", "gearbox", "piston")
_NO_AXIS_TYPES = {t for t in TYPES.values() if not t.has_axis}


@dataclass
class Scope:
    """One model: the top one (prefix "") or a nested or included one (prefix "arm::")."""

    prefix: str
    frame: str  # its model frame's node name
    file: SDFFile
    where: str
    canonical: str | None
    links: list[str] = field(default_factory=list)  # its own links, scoped, document order
    models: list[Scope] = field(default_factory=list)
    kinds: dict[str, str] = field(default_factory=dict)  # local name -> kind, for uniqueness

    def node_key(self, local: str, kind: str) -> str:
        """The frame node's name. Before 1.7 a link and a joint may share a name (frame
        names need not be unique): only links then get the plain scoped name."""
        plain = self.prefix + local
        if self.file.version < (1, 7) and kind != "link":
            return f"{plain}\x00{kind}"  # XML text cannot hold NUL: no name can clash with it
        return plain


@dataclass
class Pending:
    """An element whose ``relative_to`` (and more) is resolved once every frame is known."""

    node: FrameNode
    scope: Scope  # where its names are looked up
    relative_to: str
    element: ET.Element
    attached_to: str = ""  # <frame @attached_to>
    placement: str = ""  # a model's placement frame, looked up in the model itself
    placement_scope: Scope | None = None


@dataclass
class SDFJoint:
    name: str
    where: str
    type: JointType
    element: ET.Element
    scope: Scope
    node: FrameNode
    parent: str = ""  # frame names as resolved (scoped)
    child: str = ""


@dataclass
class SDFLink:
    name: str
    where: str
    element: ET.Element
    scope: Scope


# lookup(scope, name, where, what) -> the frame node's name, or an SDFError listing the frames
Lookup = Callable[["Scope", str, str, str], str]


def joint_model(graph: FrameGraph, lookup: Lookup, sdf_joint: SDFJoint, parent: str, child: str) -> Joint:
    """The fkref joint from the parent link to the joint frame's child side (before any
    auxiliary link): origin ``X_P_J``, the axis in the joint frame."""
    file, where, element = sdf_joint.scope.file, sdf_joint.where, sdf_joint.element
    J = sdf_joint.node.name
    X_P_J = graph.relative(child, parent) @ graph.relative(J, child)
    joint_type = sdf_joint.type
    axis: tuple[float, float, float] = (1.0, 0.0, 0.0)
    written: tuple[float, float, float] | None = None
    limits, mimic = Limits(), None
    axis_element = file.first(element, "axis", where)
    if joint_type not in _NO_AXIS_TYPES:
        if axis_element is None:
            raise file.error(where, f"a {joint_type.value} joint needs an <axis> (the specification gives no "
                                    "default direction)")
        axis, written = _axis(graph, lookup, sdf_joint, axis_element)
        limits = _limits(sdf_joint, axis_element)
        mimic = _mimic(sdf_joint, axis_element)
    return Joint(
        name=sdf_joint.name, type=joint_type, parent=parent, child=child, origin=origin(X_P_J, file, where),
        axis=axis, axis_written=written, limits=limits, mimic=mimic,
    )


def _axis(graph: FrameGraph, lookup: Lookup, sdf_joint: SDFJoint,
          axis_element: ET.Element) -> tuple[tuple[float, float, float], tuple[float, float, float] | None]:
    """The unit axis in the joint frame, and (for `Joint.axis_written`) the ``<xyz>`` as
    written, turned into the joint frame (None without ``<xyz>``)."""
    file, scope, J = sdf_joint.scope.file, sdf_joint.scope, sdf_joint.node.name
    where = f"{sdf_joint.where} <axis>"
    xyz_element = file.first(axis_element, "xyz", where)
    xyz = np.array([0.0, 0.0, 1.0])  # the specification's default
    text = "0 0 1"
    expressed_in = ""
    written = xyz_element is not None
    if xyz_element is not None:
        text = xyz_element.text or ""
        xyz = np.array(file.numbers(text, 3, f"{where} <xyz>"))
        expressed_in = xyz_element.get("expressed_in", "")
        if expressed_in:
            file.require(7, f"{where} <xyz>", "@expressed_in")
    flag = file.first(axis_element, "use_parent_model_frame", where)
    if flag is not None and file.version >= (1, 7):
        raise file.error(f"{where} <use_parent_model_frame>", "is SDFormat 1.5 and 1.6's; from 1.7 write "
                                                              "<xyz expressed_in='__model__'>")
    in_model_frame = file.version == (1, 4)  # 1.4's axis is in the model frame
    if flag is not None:
        in_model_frame = file.boolean(flag, f"{where} <use_parent_model_frame>")
    frame = None
    if expressed_in:
        frame = lookup(scope, expressed_in, f"{where} <xyz expressed_in={expressed_in!r}>", "@expressed_in")
    elif in_model_frame:
        frame = scope.frame
    scale = float(np.max(np.abs(xyz)))
    if scale == 0.0:
        raise file.error(f"{where} <xyz>", f"{text.strip()!r} is zero (a {sdf_joint.type.value} joint needs a "
                                            "direction)")
    scaled = xyz / scale  # scaled first: the squares of components beyond 1e154 overflow
    if frame is not None:
        scaled = graph.relative(frame, J)[:3, :3] @ scaled
    unit = scaled / np.linalg.norm(scaled)
    if not np.all(np.isfinite(unit)):  # pragma: no cover - finite numbers and a rotation
        raise file.error(f"{where} <xyz>", f"{text.strip()!r} has no direction")
    turned = scaled * scale  # as written, in the joint frame
    shown = (float(turned[0]), float(turned[1]), float(turned[2])) if written else None
    return (float(unit[0]), float(unit[1]), float(unit[2])), shown


def _limits(sdf_joint: SDFJoint, axis_element: ET.Element) -> Limits:
    file = sdf_joint.scope.file
    where = f"{sdf_joint.where} <axis>"
    limit = file.first(axis_element, "limit", where)
    if limit is None:
        return Limits()
    where = f"{where} <limit>"
    effort = file.optional_number(limit, "effort", where, allow_infinite=True)
    velocity = file.optional_number(limit, "velocity", where, allow_infinite=True)
    effort = effort if effort is not None and math.isfinite(effort) else None
    velocity = velocity if velocity is not None and math.isfinite(velocity) else None
    if not sdf_joint.type.kind.bounded:  # continuous: no lower or upper
        return Limits(None, None, effort, velocity)
    bounds = [file.optional_number(limit, key, where, allow_infinite=True) for key in ("lower", "upper")]
    lower, upper = (b if b is not None and math.isfinite(b) else None for b in bounds)
    if lower is not None and upper is not None and lower > upper:
        file.warn("lower_above_upper", limit, where, f"lower {lower} is greater than upper {upper}",
                  "fkref keeps both as written")
    return Limits(lower, upper, effort, velocity)


def _mimic(sdf_joint: SDFJoint, axis_element: ET.Element) -> Mimic | None:
    file = sdf_joint.scope.file
    where = f"{sdf_joint.where} <axis>"
    element = file.first(axis_element, "mimic", where)
    if element is None:
        return None
    file.require(11, f"{where} <mimic>", "<mimic>")
    leader = element.get("joint", "")
    where = f"{where} <mimic joint={leader!r}>"
    if not leader.strip():
        raise file.error(where, "missing attribute 'joint'")
    if element.get("axis", "axis") != "axis":
        raise file.error(where, f"axis={element.get('axis')!r}: fkref's joints have one axis ('axis')")
    multiplier = file.optional_number(element, "multiplier", where)
    offset = file.optional_number(element, "offset", where)
    reference = file.optional_number(element, "reference", where)
    m = 1.0 if multiplier is None else multiplier
    # follower = m (leader - reference) + offset
    b = (0.0 if offset is None else offset) - m * (0.0 if reference is None else reference)
    if not math.isfinite(b):
        raise file.error(where, "multiplier * reference overflows float64")
    return Mimic(sdf_joint.scope.prefix + leader, m, b)


def inertial_link(graph: FrameGraph, lookup: Lookup, link: SDFLink) -> Link:
    """The link with its mass and centre of mass (SDFormat's defaults: 1 kg at the origin)."""
    file, where = link.scope.file, link.where
    inertial = file.first(link.element, "inertial", where)
    if inertial is None:
        return Link(link.name, Origin(), 1.0)  # SDFormat's default inertial: 1 kg at the origin
    where = f"{where} <inertial>"
    auto = inertial.get("auto")
    if auto is not None and auto.strip(" \t\r\n").lower() in ("true", "1"):
        raise file.error(where, "auto='true' (an inertia computed from the collisions) is not supported")
    X, relative_to, _ = file.pose(inertial, where)
    if relative_to:
        frame = lookup(link.scope, relative_to, f"{where} <pose relative_to={relative_to!r}>", "@relative_to")
        X = graph.relative(frame, link.name) @ X
    mass = file.optional_number(inertial, "mass", where)
    return Link(link.name, origin(X, file, where), 1.0 if mass is None else mass)


def origin(X: np.ndarray, file: SDFFile, where: str) -> Origin:
    """A pose as fkref's `Origin` (xyz and rpy); an overflowed one is an error naming ``where``."""
    if not np.all(np.isfinite(X)):
        raise file.error(where, "its pose, composed from the file's poses, overflows float64")
    xyz = (float(X[0, 3]), float(X[1, 3]), float(X[2, 3]))
    return Origin(xyz, matrix_to_rpy(X[:3, :3]))
