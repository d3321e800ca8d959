"""A strict URDF parser, written here so that no engine's parser bug reaches the reference.

It follows the URDF specification (wiki.ros.org/urdf/XML):
- a missing ``<origin>`` is the identity, a missing ``xyz`` or ``rpy`` is zeros;
- ``rpy`` is fixed-axis roll, pitch, yaw: ``R = Rz(yaw) Ry(pitch) Rx(roll)``;
- a missing ``<axis>`` is (1, 0, 0); axes are normalized; a zero axis on a moving joint
  is an error;
- revolute and prismatic joints need ``<limit>``; its ``lower`` and ``upper`` default to 0;
- ``<mimic>``: ``multiplier`` defaults to 1, ``offset`` to 0; on a fixed joint it has
  nothing to drive and is ignored (talos' URDFs have such mimics).
Elements kinematics does not need (visual, collision, material, transmission, gazebo,
ros2_control, sensor, ...) are ignored. Numbers are decimal literals; nan and inf are
rejected. ``effort`` and ``velocity`` are kept when present but not required, since FK
does not use them.
"""

from __future__ import annotations

import math
import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING

from .errors import URDFError, URDFSyntaxError, format_choices
from .model import Joint, JointType, Limits, Link, Mimic, Origin

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["parse_urdf", "load_urdf"]

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_JOINT_TYPES = {t.value: t for t in JointType}


class _Context:
    """Where we are in the file, for messages: ``source: <joint name='j'> <axis>: ...``."""

    def __init__(self, source: str) -> None:
        self.source = source

    def error(self, where: str, problem: str) -> URDFSyntaxError:
        return URDFSyntaxError(f"{self.source}: {where}: {problem}")

    def attribute(self, element: ET.Element, key: str, where: str) -> str:
        value = element.get(key)
        if value is None or not value.strip():
            raise self.error(where, f"missing attribute {key!r}")
        return value.strip()

    def numbers(self, text: str, count: int, where: str) -> tuple[float, ...]:
        parts = text.split()
        if len(parts) != count:
            raise self.error(where, f"expected {count} numbers, got {len(parts)} in {text!r}")
        values = []
        for part in parts:
            if not _NUMBER.fullmatch(part):
                raise self.error(where, f"{part!r} is not a number")
            value = float(part)
            if not math.isfinite(value):
                raise self.error(where, f"{part!r} is not finite")
            values.append(value)
        return tuple(values)

    def optional_number(self, element: ET.Element, key: str, where: str) -> float | None:
        text = element.get(key)
        if text is None:
            return None
        return self.numbers(text, 1, f"{where} {key}={text!r}")[0]

    def origin(self, parent: ET.Element, where: str) -> Origin:
        element = parent.find("origin")
        if element is None:
            return Origin()
        where = f"{where} <origin>"
        xyz = self.numbers(element.get("xyz", "0 0 0"), 3, f"{where} xyz")
        rpy = self.numbers(element.get("rpy", "0 0 0"), 3, f"{where} rpy")
        return Origin(xyz, rpy)  # type: ignore[arg-type]


def _parse_link(ctx: _Context, element: ET.Element) -> Link:
    name = ctx.attribute(element, "name", "<link>")
    inertial = element.find("inertial")
    if inertial is None:
        return Link(name)
    where = f"<link name={name!r}> <inertial>"
    mass_element = inertial.find("mass")
    mass = None if mass_element is None else ctx.optional_number(mass_element, "value", f"{where} <mass>")
    return Link(name, ctx.origin(inertial, where), mass)


def _parse_limits(ctx: _Context, element: ET.Element, joint_type: JointType, where: str) -> Limits:
    limit = element.find("limit")
    if joint_type in (JointType.FIXED, JointType.FLOATING, JointType.PLANAR):
        return Limits()
    if limit is None:
        if joint_type is JointType.CONTINUOUS:
            return Limits()
        raise ctx.error(where, f"a {joint_type.value} joint needs a <limit> element")
    where = f"{where} <limit>"
    effort = ctx.optional_number(limit, "effort", where)
    velocity = ctx.optional_number(limit, "velocity", where)
    if joint_type is JointType.CONTINUOUS:  # the specification: no lower or upper
        return Limits(None, None, effort, velocity)
    lower = ctx.optional_number(limit, "lower", where)
    upper = ctx.optional_number(limit, "upper", where)
    lower = 0.0 if lower is None else lower
    upper = 0.0 if upper is None else upper
    if lower > upper:
        raise ctx.error(where, f"lower {lower} is greater than upper {upper}")
    return Limits(lower, upper, effort, velocity)


def _parse_joint(ctx: _Context, element: ET.Element) -> Joint:
    name = ctx.attribute(element, "name", "<joint>")
    where = f"<joint name={name!r}>"
    type_name = ctx.attribute(element, "type", where)
    joint_type = _JOINT_TYPES.get(type_name)
    if joint_type is None:
        raise ctx.error(where, f"unknown joint type {type_name!r} ({format_choices(type_name, _JOINT_TYPES)})")
    links = {}
    for role in ("parent", "child"):
        sub = element.find(role)
        if sub is None:
            raise ctx.error(where, f"missing <{role}> element")
        links[role] = ctx.attribute(sub, "link", f"{where} <{role}>")
    axis = (1.0, 0.0, 0.0)
    axis_element = element.find("axis")
    if axis_element is not None and joint_type.has_axis:
        raw = ctx.numbers(ctx.attribute(axis_element, "xyz", f"{where} <axis>"), 3, f"{where} <axis> xyz")
        norm = math.sqrt(sum(v * v for v in raw))
        if norm < 1e-12 or not math.isfinite(norm):
            raise ctx.error(f"{where} <axis>", f"axis {raw} has zero length (a {joint_type.value} joint needs a direction)")
        axis = (raw[0] / norm, raw[1] / norm, raw[2] / norm)
    mimic = None
    mimic_element = element.find("mimic")
    if mimic_element is not None:
        mwhere = f"{where} <mimic>"
        master = ctx.attribute(mimic_element, "joint", mwhere)
        multiplier = ctx.optional_number(mimic_element, "multiplier", mwhere)
        offset = ctx.optional_number(mimic_element, "offset", mwhere)
        mimic = Mimic(master, 1.0 if multiplier is None else multiplier, 0.0 if offset is None else offset)
    return Joint(
        name=name,
        type=joint_type,
        parent=links["parent"],
        child=links["child"],
        origin=ctx.origin(element, where),
        axis=axis,
        limits=_parse_limits(ctx, element, joint_type, where),
        mimic=mimic,
    )


def parse_urdf(text: str | bytes, source: str = "<string>") -> "Robot":
    """Parse URDF text into a `Robot`; ``source`` names the text in error messages.

    Raises `URDFError` (a `FkrefError`) for anything that is not a valid URDF tree.
    """
    from .robot import Robot  # the robot module builds on this one

    ctx = _Context(source)
    try:
        root = ET.fromstring(text)
    except (ET.ParseError, ValueError, UnicodeError, TypeError) as exc:
        raise URDFSyntaxError(f"{source}: not well-formed XML: {exc}") from None
    if root.tag != "robot":
        raise ctx.error(f"<{root.tag}>", "the root element must be <robot>")
    robot_name = ctx.attribute(root, "name", "<robot>")
    links = tuple(_parse_link(ctx, e) for e in root.findall("link"))
    joints = tuple(_parse_joint(ctx, e) for e in root.findall("joint"))
    return Robot(robot_name, links, joints, source=source)


def load_urdf(path: str | os.PathLike[str]) -> "Robot":
    """Read and parse a URDF file. Raises `URDFError` naming the file on any problem."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise URDFError(f"{path}: cannot read: {exc.strerror or exc}") from None
    return parse_urdf(data, source=str(path))
