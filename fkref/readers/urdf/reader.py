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
ros2_control, sensor, ...) are ignored. Numbers are ASCII decimal literals (``float``
would also take ``1_0``, ``nan``, ``inf``, hex-like and non-ASCII digits such as
``'\u0663'``: all rejected). Bytes are decoded as `fkref.readers.source` says.
Violations that leave FK defined are warnings, not errors (`fkref.readers.lint`): lower above
upper (kept as written), ``<limit>`` without ``effort`` or ``velocity`` (kept when
present; FK does not use them), a repeated element (the first is used, as urdfdom's
FirstChildElement does), text before the XML declaration, a mimic on a fixed joint,
leftover xacro. An error on a text that looks like xacro says so.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable
from typing import TYPE_CHECKING

from fkref.errors import FkrefError, URDFError, URDFSyntaxError, format_choices
from fkref.model.elements import Joint, JointType, Limits, Link, Mimic, Origin
from fkref.readers.lint import XACRO_HINT, XACRO_NAMESPACES, LintCollector, value_marker, xacro_marker
from fkref.readers.numbers import NUMBER, NumberError, parse_numbers
from fkref.readers.xml import ElementLocator, decode_xml

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["parse_urdf", "URDF_JOINT_TYPES"]

# [0-9], not \d: \d and float() also take Arabic-Indic or fullwidth digits.
# The specification's six joint types, in `JointType`'s order. Not every `JointType`:
# ball comes from MJCF and SDFormat, and a URDF that names it is as wrong as any other.
URDF_JOINT_TYPES = (
    JointType.REVOLUTE, JointType.CONTINUOUS, JointType.PRISMATIC, JointType.FIXED, JointType.FLOATING, JointType.PLANAR,
)
_JOINT_TYPES = {t.value: t for t in URDF_JOINT_TYPES}


class _Context:
    """Where we are in the file, for messages: ``source: <joint name='j'> <axis>: ...``,
    and the warnings collected so far."""

    def __init__(self, source: str, root: ET.Element, text: str) -> None:
        self.source = source
        self.locator = ElementLocator(source, text, root)
        self.lint = LintCollector(source, self.locator.at)
        self.inertial_linted: set[str] = set()  # links whose <inertial> has a warning

    def error(self, where: str, problem: str) -> URDFSyntaxError:
        return URDFSyntaxError(f"{self.source}: {where}: {problem}")

    def warn(self, code: str, element: ET.Element, where: str, problem: str, action: str) -> None:
        self.lint.warn(code, where, problem, action, self.locator.position(element))

    def first(self, parent: ET.Element, tag: str, where: str) -> ET.Element | None:
        """The first ``<tag>`` child; a second one is a warning, as urdfdom uses the first."""
        found = parent.findall(tag)
        if len(found) > 1:
            self.warn("duplicate_element", found[1], where, f"{len(found)} <{tag}> elements where the specification allows one",
                      "fkref uses the first")
        return found[0] if found else None

    def attribute(self, element: ET.Element, key: str, where: str) -> str:
        value = element.get(key)
        if value is None or not value.strip():
            raise self.error(where, f"missing attribute {key!r}")
        return value.strip()

    def numbers(self, text: str, count: int, where: str) -> tuple[float, ...]:
        try:
            return parse_numbers(text, count)
        except NumberError as exc:
            problem = f"{exc} in {text!r}" if str(exc).startswith("expected") else str(exc)
            raise self.error(where, problem) from None

    def optional_number(self, element: ET.Element, key: str, where: str) -> float | None:
        text = element.get(key)
        if text is None:
            return None
        return self.numbers(text, 1, f"{where} {key}={text!r}")[0]

    def origin(self, parent: ET.Element, where: str) -> Origin:
        element = self.first(parent, "origin", where)
        if element is None:
            return Origin()
        where = f"{where} <origin>"
        xyz = self.numbers(element.get("xyz", "0 0 0"), 3, f"{where} xyz")
        rpy = self.numbers(element.get("rpy", "0 0 0"), 3, f"{where} rpy")
        return Origin(xyz, rpy)  # type: ignore[arg-type]


_MJMINVAL = 1e-15  # MuJoCo's mjMINVAL: the least mass and principal inertia of a moving body
_MJEPS = 1e-14  # MuJoCo's mjEPS: a full inertia tensor's eigenvalues must be above it


def _weighs(link: Link, has_inertial: bool) -> bool:
    """Whether MuJoCo takes the link's mass and inertia (both at least mjMINVAL). Without
    <inertial> it weighs nothing; an <inertial> without a mass or six inertia numbers is
    given the benefit of the doubt (engines name what is missing)."""
    if not has_inertial:
        return False
    if link.mass is None or link.inertia is None:
        return True
    if link.mass < _MJMINVAL:
        return False
    return _principal_moments(link.inertia)[0] >= _MJMINVAL


def _principal_moments(inertia: tuple[float, float, float, float, float, float]) -> tuple[float, float, float]:
    """The principal moments of (ixx, ixy, ixz, iyy, iyz, izz) [kg m^2], ascending."""
    import numpy as np

    ixx, ixy, ixz, iyy, iyz, izz = inertia
    a, b, c = np.linalg.eigvalsh(np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]))
    return float(a), float(b), float(c)


def _lint_moving_massless(ctx: _Context, elements: list[ET.Element], links: tuple[Link, ...],
                          joints: tuple[Joint, ...]) -> None:
    """A link a joint moves whose written <inertial> weighs less than MuJoCo accepts, as
    does every link welded to it by fixed joints (MuJoCo's CheckBodyMassInertia, after
    fusing static bodies). A link without <inertial> is a kinematic frame (with
    <collision>, MuJoCo weighs its geometry): not linted, but carries nothing."""
    weighs = {link.name: _weighs(link, element.find("inertial") is not None) for link, element in zip(links, elements)}
    welded: dict[str, list[str]] = {}
    for joint in joints:
        if joint.type is JointType.FIXED:
            welded.setdefault(joint.parent, []).append(joint.child)

    def carried(name: str) -> bool:
        stack, seen = [name], set()
        while stack:
            current = stack.pop()
            if current in seen:
                continue
            seen.add(current)
            if weighs.get(current, True):  # an unknown link: the tree's checks say so
                return True
            stack += welded.get(current, [])
        return False

    inertials = {link.name: element.find("inertial") for link, element in zip(links, elements)}
    for joint in joints:
        inertial = inertials.get(joint.child)
        if joint.type is JointType.FIXED or inertial is None or joint.child in ctx.inertial_linted or carried(joint.child):
            continue
        ctx.warn("moving_link_massless", inertial, f"<link name={joint.child!r}> <inertial> (joint {joint.name!r})",
                 f"a link a joint moves, whose mass or a principal inertia is below {_MJMINVAL:g}, as are those of "
                 "the links fixed to it: MuJoCo refuses such a model", "FK does not use them")


def _lint_meshes(ctx: _Context, element: ET.Element, name: str, resolve: Callable[[str], str | None]) -> None:
    """A ``<mesh>`` whose file is not there (`fkref.readers.meshes`): FK does not need
    it, engines that load geometry do."""
    for part in ("visual", "collision"):
        for mesh in element.findall(f"{part}/geometry/mesh"):
            filename = (mesh.get("filename") or "").strip()
            why = resolve(filename) if filename else "no filename"
            if why is not None:
                ctx.warn("mesh_missing", mesh, f"<link name={name!r}> <{part}> <mesh filename={filename!r}>",
                         f"the mesh does not resolve: {why}", "FK does not use it")


def _parse_link(ctx: _Context, element: ET.Element, meshes: Callable[[str], str | None] | None) -> Link:
    name = ctx.attribute(element, "name", "<link>")
    if meshes is not None:
        _lint_meshes(ctx, element, name, meshes)
    inertial = ctx.first(element, "inertial", f"<link name={name!r}>")
    if inertial is None:
        return Link(name)
    where = f"<link name={name!r}> <inertial>"
    mass_element = ctx.first(inertial, "mass", where)
    mass = None if mass_element is None else ctx.optional_number(mass_element, "value", f"{where} <mass>")
    inertia, rigid = _lint_inertial(ctx, inertial, where, mass)
    if not rigid:
        ctx.inertial_linted.add(name)  # no rigid body's: that warning says enough
    return Link(name, ctx.origin(inertial, where), mass, inertia=inertia)


def _lint_axis(ctx: _Context, element: ET.Element, where: str, raw: tuple[float, float, float], norm: float) -> None:
    """An axis engines read differently from the specification: not unit length (to
    1e-9), or a unit axis with noise beside it (components below 1e-6 next to one near 1)."""
    shown = " ".join(f"{c:g}" for c in raw)
    if abs(norm - 1.0) > 1e-9:
        ctx.warn("axis_not_unit", element, where, f"axis {shown} has length {norm:.9g}, not 1",
                 "fkref normalizes it, as the specification's direction")
    small = [c for c in raw if 0 < abs(c) < 1e-6 * norm]
    if small and sum(1 for c in raw if abs(c) >= 1e-6 * norm) == 1:
        ctx.warn("axis_noisy", element, where, f"axis {shown} is along one of x, y, z but for {len(small)} tiny "
                 f"component{'s' if len(small) > 1 else ''} (exporter noise?)", "fkref uses it as written")


_INERTIA_KEYS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")


def _lint_inertial(ctx: _Context, inertial: ET.Element, where: str, mass: float | None
                   ) -> tuple[tuple[float, float, float, float, float, float] | None, bool]:
    """The physics of an <inertial>, which FK does not use but engines do: a negative
    mass, an inertia that is no rigid body's (not positive semi-definite, or principal
    moments that break A + B >= C, which MuJoCo refuses), a massless link with inertia.
    Returns the inertia as written (None: none, or not six numbers) and whether the
    <inertial> could be a rigid body's (neither of the first two warnings)."""
    rigid = mass is None or mass >= 0
    if not rigid:
        mass_element = inertial.find("mass")
        ctx.warn("mass_negative", inertial if mass_element is None else mass_element, f"{where} <mass>",
                 f"mass {mass:g} kg is negative", "fkref uses it as written for the centre of mass")
    element = ctx.first(inertial, "inertia", where)
    if element is None:
        return None, rigid
    values = {k: _quiet_number(element.get(k)) for k in _INERTIA_KEYS}
    if any(v is None for v in values.values()):
        return None, rigid  # missing or not a number: engines say so; FK does not need it
    ixx, ixy, ixz, iyy, iyz, izz = (float(values[k]) for k in _INERTIA_KEYS)  # type: ignore[arg-type]
    a, b, c = _principal_moments((ixx, ixy, ixz, iyy, iyz, izz))
    scale = max(1e-300, abs(a), abs(c))
    rigid = rigid and a >= -1e-12 * scale and a + b >= c * (1 - 1e-9)
    if a < -1e-12 * scale:
        ctx.warn("inertia_invalid", element, f"{where} <inertia>",
                 f"not positive semi-definite (principal moments {a:.3g}, {b:.3g}, {c:.3g} kg m^2): no rigid body's",
                 "FK does not use it; engines may refuse the model")
    elif a + b < c * (1 - 1e-9):
        ctx.warn("inertia_invalid", element, f"{where} <inertia>",
                 f"principal moments {a:.3g} + {b:.3g} < {c:.3g} kg m^2 break the triangle inequality A + B >= C "
                 "(no rigid body's; MuJoCo refuses it)", "FK does not use it; engines may refuse the model")
    elif (ixy, ixz, iyz) != (0.0, 0.0, 0.0) and a <= _MJEPS:
        rigid = False  # for MuJoCo, which refuses it: one warning says so
        ctx.warn("inertia_full_tiny", element, f"{where} <inertia>",
                 f"off-diagonal terms (MuJoCo's fullinertia) with a smallest principal moment of {a:.3g} kg m^2, "
                 f"not above {_MJEPS:g}: MuJoCo refuses it ('inertia must have positive eigenvalues')",
                 "FK does not use it")
    if mass == 0.0 and c > 0:
        ctx.warn("inertia_without_mass", element, f"{where} <inertia>",
                 f"mass 0 with a non-zero inertia (largest moment {c:.3g} kg m^2)",
                 "fkref weighs the link 0 kg; Drake weighs it 1 kg")
    return (ixx, ixy, ixz, iyy, iyz, izz), rigid


def _quiet_number(text: str | None) -> float | None:
    text = (text or "").strip()
    return float(text) if NUMBER.fullmatch(text) and math.isfinite(float(text)) else None


def _parse_limits(ctx: _Context, limit: ET.Element | None, joint_type: JointType, where: str) -> Limits:
    kind = joint_type.kind  # which types read <limit>, and which are bounded by it
    if not kind.reads_limit:
        return Limits()
    if limit is None:
        if not kind.bounded:
            return Limits()
        raise ctx.error(where, f"a {joint_type.value} joint needs a <limit> element")
    where = f"{where} <limit>"
    for key in ("effort", "velocity"):  # the specification requires both; FK uses neither
        if limit.get(key) is None:
            ctx.warn(f"missing_{key}", limit, where, f"no {key!r} attribute, which the specification requires",
                     "FK does not use it")
    effort = ctx.optional_number(limit, "effort", where)
    velocity = ctx.optional_number(limit, "velocity", where)
    if not kind.bounded:  # continuous, by the specification: no lower or upper
        return Limits(None, None, effort, velocity)
    lower = ctx.optional_number(limit, "lower", where)
    upper = ctx.optional_number(limit, "upper", where)
    lower = 0.0 if lower is None else lower
    upper = 0.0 if upper is None else upper
    if lower > upper:  # FK is defined at any value; what to sample is the harness' business
        ctx.warn("lower_above_upper", limit, where, f"lower {lower} is greater than upper {upper}",
                 "fkref keeps both as written")
    elif lower == upper:
        ctx.warn("range_single_point", limit, where, f"lower = upper = {lower:g}: the joint cannot move",
                 "fkref keeps it; a check compares it at that one value (the verdict says so)")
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
        sub = ctx.first(element, role, where)
        if sub is None:
            raise ctx.error(where, f"missing <{role}> element")
        links[role] = ctx.attribute(sub, "link", f"{where} <{role}>")
    axis = (1.0, 0.0, 0.0)
    raw = None  # Joint.axis_written: engines differ on missing and non-unit axes
    axis_element = ctx.first(element, "axis", where)
    if axis_element is not None and joint_type.has_axis:
        raw = ctx.numbers(ctx.attribute(axis_element, "xyz", f"{where} <axis>"), 3, f"{where} <axis> xyz")
        norm = math.sqrt(sum(v * v for v in raw))
        if norm < 1e-12 or not math.isfinite(norm):
            raise ctx.error(f"{where} <axis>", f"axis {raw} has zero length (a {joint_type.value} joint needs a direction)")
        axis = (raw[0] / norm, raw[1] / norm, raw[2] / norm)
        _lint_axis(ctx, axis_element, f"{where} <axis>", raw, norm)  # type: ignore[arg-type]
    elif axis_element is not None:  # a fixed joint's: meaningless, yet some loaders turn its frame by it
        raw = _quiet_numbers(axis_element.get("xyz"))  # kept only as a number triple; never an error
    mimic = None
    mimic_element = ctx.first(element, "mimic", where)
    if mimic_element is not None:
        mwhere = f"{where} <mimic>"
        master = ctx.attribute(mimic_element, "joint", mwhere)
        multiplier = ctx.optional_number(mimic_element, "multiplier", mwhere)
        offset = ctx.optional_number(mimic_element, "offset", mwhere)
        mimic = Mimic(master, 1.0 if multiplier is None else multiplier, 0.0 if offset is None else offset)
        if joint_type.nq == 0:  # nothing to copy (fixed): fkref.model.tree skips it
            ctx.warn("mimic_on_fixed", mimic_element, f"{where} <mimic joint={master!r}>",
                     "a fixed joint has no value to copy", "fkref ignores the mimic")
    limit_element = ctx.first(element, "limit", where)
    limits_written = None
    if joint_type is JointType.CONTINUOUS and limit_element is not None and (
            limit_element.get("lower") is not None or limit_element.get("upper") is not None):
        limits_written = (ctx.optional_number(limit_element, "lower", f"{where} <limit>"),
                          ctx.optional_number(limit_element, "upper", f"{where} <limit>"))
        ctx.warn("continuous_limits", limit_element, f"{where} <limit>",
                 "lower and upper on a continuous joint, which the specification ignores for continuous joints "
                 "(some engines clip to them)", "fkref ignores them")
    return Joint(
        name=name,
        type=joint_type,
        parent=links["parent"],
        child=links["child"],
        origin=ctx.origin(element, where),
        axis=axis,
        axis_written=raw,  # type: ignore[arg-type]
        limits=_parse_limits(ctx, limit_element, joint_type, where),
        mimic=mimic,
        limits_written=limits_written,
    )


def _quiet_numbers(text: str | None) -> tuple[float, float, float] | None:
    """Three finite numbers, or None: for an attribute fkref does not use."""
    values = [_quiet_number(p) for p in (text or "").split()]
    if len(values) != 3 or any(v is None for v in values):
        return None
    return values[0], values[1], values[2]  # type: ignore[return-value]


def _tag(element: ET.Element) -> str:
    """The tag as written, with the xacro namespace shown as its usual ``xacro:`` prefix."""
    tag = element.tag if isinstance(element.tag, str) else str(element.tag)
    if tag.startswith("{"):
        uri, _, local = tag[1:].partition("}")
        return f"xacro:{local}" if uri in XACRO_NAMESPACES else local
    return tag


def _check_xacro(ctx: _Context, root: ET.Element, text: str) -> None:
    """One warning for xacro left in a file that parsed: the first place, and a count."""
    places: list[tuple[ET.Element, str]] = []
    for element in root.iter():  # document order
        tag = _tag(element)
        if tag.startswith("xacro:"):
            places.append((element, f"<{tag}> element"))
        for key, value in element.attrib.items():
            namespaced = key.startswith("{") and key[1:].partition("}")[0] in XACRO_NAMESPACES
            if namespaced or value_marker(value):
                shown = f"xacro:{key.partition('}')[2]}" if namespaced else key
                places.append((element, f"{shown}={value!r}"))
        for part in (element.text, element.tail):
            marker = value_marker(part or "")
            if marker:
                places.append((element, f"text {marker!r}"))
    if places:
        element, what = places[0]
        where = _owner(root, element)
        count = len(places)
    else:
        # E.g. <xacro:if> with the prefix bound to some other namespace URI: only the
        # raw text still says "xacro".
        marker = xacro_marker(text)
        if marker is None:
            return
        element, what, where, count = root, repr(marker), "<robot>", 1
    more = f"; {count - 1} more place{'s' if count > 2 else ''}" if count > 1 else ""
    ctx.warn("xacro_leftover", element, where, f"{what}: this looks like xacro: expand it with `xacro` first",
             f"fkref reads it as written{more}")


def _owner(root: ET.Element, target: ET.Element) -> str:
    """``<link name='base'> <mesh>``: the element's top-level ancestor and the element."""
    def label(e: ET.Element) -> str:
        name = e.get("name")
        return f"<{_tag(e)} name={name!r}>" if name is not None else f"<{_tag(e)}>"

    if target is root:
        return label(root)
    for top in root:
        if top is target:
            return label(top)
        if any(e is target for e in top.iter()):
            return f"{label(top)} {label(target)}"
    return label(target)  # pragma: no cover - target is in the tree


def _parse(data: str | bytes, source: str, meshes: Callable[[str], str | None] | None) -> Robot:
    from fkref.robot import Robot  # the robot module builds on this one

    decoded = decode_xml(data, source)
    try:
        root = ET.fromstring(decoded.text)
    except (ET.ParseError, ValueError, UnicodeError, TypeError) as exc:
        raise URDFSyntaxError(f"{source}: not well-formed XML: {exc}") from None
    ctx = _Context(source, root, decoded.text)
    if decoded.dropped:
        ctx.lint.warn("text_before_declaration", "<?xml ...?>",
                      f"{decoded.dropped} before the XML declaration, which must open the file",
                      "fkref drops what precedes it")
    if root.tag != "robot":
        raise ctx.error(f"<{root.tag}>", "the root element must be <robot>")
    robot_name = ctx.attribute(root, "name", "<robot>")
    link_elements = root.findall("link")
    links = tuple(_parse_link(ctx, e, meshes) for e in link_elements)
    joints = tuple(_parse_joint(ctx, e) for e in root.findall("joint"))
    _lint_moving_massless(ctx, link_elements, links, joints)
    _check_xacro(ctx, root, decoded.text)
    return Robot(robot_name, links, joints, source=source, warnings=ctx.lint.warnings())


def parse_urdf(text: str | bytes, source: str = "<string>", *, meshes: Callable[[str], str | None] | None = None
               ) -> Robot:
    """Parse URDF text into a `Robot`; ``source`` names the text in error messages;
    ``meshes`` (`fkref.readers.meshes.mesh_resolver`) says why a mesh file is not there
    (None: meshes are not checked, e.g. text with no file behind it).

    Bytes are decoded per `fkref.readers.source` (byte order mark, declared encoding, UTF-8).
    Raises `URDFError` (a `FkrefError`) for anything that is not a valid URDF tree; what
    violates the specification yet leaves FK defined is in ``robot.warnings``.
    """
    if not isinstance(text, (str, bytes)):
        raise URDFSyntaxError(f"{source}: expected URDF text (str or bytes), got {type(text).__name__}")
    try:
        return _parse(text, source, meshes)
    except FkrefError as exc:
        # Unexpanded xacro fails in many ways (unbound prefix, '${x}' is not a number,
        # missing links): say what the real problem is, in the same one line.
        if xacro_marker(_sniffable(text, source)) is not None:
            raise type(exc)(f"{exc}{XACRO_HINT}") from None
        raise


def _sniffable(data: str | bytes, source: str) -> str:
    """Text to look for xacro in, even when it did not decode."""
    try:
        return decode_xml(data, source).text
    except URDFError:
        return data.decode("latin-1") if isinstance(data, bytes) else data
