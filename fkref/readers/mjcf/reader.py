"""fkref's own MJCF (MuJoCo XML) reader: the kinematic tree of a MuJoCo model, read
without MuJoCo, as MuJoCo's compiler and ``mj_kinematics`` define it (checked against
MuJoCo itself by tests/readers/test_mjcf.py, to 1e-12).

Semantics (MuJoCo's src/user/user_objects.cc, user_model.cc, src/xml/, and
``mj_kinematics1`` in src/engine/engine_core_smooth.c):

- Links are the bodies; the world body is the link ``world``, the root: poses are in
  the world frame. An unnamed body is named after its MuJoCo body id, ``body#3`` (ids
  count bodies depth-first in document order, the world 0, through ``<frame>`` s; an
  empty name is no name).
- Joints are the file's joints; an unnamed one is named after its MuJoCo joint id,
  ``joint#2`` (ids count joints body by body in body-id order, then in document order
  within the body, so a joint written after a child body still comes before the
  child's). Values are MuJoCo's qpos: hinge [rad] whatever the compiler's angle unit,
  slide [m], ball ``(qw, qx, qy, qz)``, free ``(x, y, z, qw, qx, qy, qz)``. A joint left
  out takes MuJoCo's qpos0 (`fkref.model.Joint.default`): ``ref`` for hinge and slide,
  the identity for ball, the body's own pose for a free joint.
- A body with joints ``j1 .. jn`` is placed at ``T_parent_body(q) = T_parent_body0 @ J1
  @ ... @ Jn``, each joint in the body frame as the joints before it moved it: ``Jk =
  Trans(p) Rot(a, q - ref) Trans(-p)`` for a hinge of unit axis ``a`` at ``pos`` p,
  ``Trans(a (q - ref))`` for a slide (its pos does not matter), ``Trans(p) Rot(quat)
  Trans(-p)`` for a ball. In fkref's terms: joint ``jk`` has origin ``U(k-1) Trans(pk)``
  (``U0 = T_parent_body0``) and leads to the auxiliary link ``jk#frame``
  (`fkref.model.Link.auxiliary`: FK computes it, comparisons leave it out), with ``Uk =
  Rot(a, -ref) Trans(-p)`` (slide: ``Trans(-a ref)``; ball: ``Trans(-p)``); after the
  last joint the fixed joint ``<body>#weld`` of origin ``Un`` leads to the body, unless
  ``Un`` is the identity (pos 0 and ref 0): then the last joint leads to the body itself.
  A body without joints hangs from its parent by the fixed joint ``<body>#weld``.
- Types: a hinge with a range (limited) is ``revolute`` (limits in radians), without
  one ``continuous``; a slide ``prismatic`` (its limits, or none); a ball ``ball`` (a
  range bounds no coordinate: no limits).
- A free joint sets the body's pose in the world directly: ``floating``, from ``world``,
  origin the identity. MuJoCo ignores the body's pos and quat then (they are its
  qpos0), and the joint's pos and axis; it allows free joints only in bodies that are
  children of the world body (inside ``<frame>`` s too), each alone in its body.
- Names fkref makes contain ``#``; a file's name equal to one fkref makes is an error
  (rename it). Body names are unique, so are joint names and frame names (MuJoCo's rule).
- ``<compiler>``: ``angle`` (degree by default: euler, axisangle, hinge ``range`` and
  ``ref``), ``eulerseq`` (lower case: about the moving axes, upper case: about the fixed
  ones, mixed allowed), ``autolimits`` (default true: a range makes a joint limited
  when its lower bound is below the upper one; one that is not is silently unlimited in
  MuJoCo, a lint warning here, ``range_ignored``), ``inertiafromgeom``, ``boundmass``
  (a mass below it, even a negative one, is raised to it; default 0), ``settotalmass``.
  ``coordinate="global"`` is an error (MuJoCo removed it), so is a free joint MuJoCo
  aligns with the body's inertial frame (``align`` / ``alignfree``, which moves the body
  frame). ``fusestatic`` and a body's ``fuse`` make MuJoCo merge joint-less bodies into
  their parents: fkref keeps every body (the others' poses are the same), numbered as
  without fusing.
- ``<default>`` classes (nested, ``class`` on elements, ``childclass`` on bodies and
  frames, the implicit "main") give joints their type, pos, axis, ref, range, limited.
  ``<frame>`` moves the bodies, joints (pos and axis) and inertials in it.
  ``<include>``, the compiler's and the classes' reading order: `fkref.readers.mjcf.xml`.
  Orientations (quat, axisangle, xyaxes, zaxis, euler; one at most): `fkref.readers.mjcf.rotations`.
  ``mocap`` bodies are fixed at their pose (MuJoCo's initial mocap pose).
- Mass: ``<inertial pos mass>`` gives the link's mass and centre of mass. A body without
  it gets its mass from its geoms in MuJoCo: fkref reads no geometry, leaves the mass
  unknown (None) and warns (lint ``mass_from_geometry``, naming the bodies that have
  geoms); the same for every body under ``inertiafromgeom="true"``; when ``settotalmass``
  rescales masses some of which come from geometry, every mass is unknown.
- Ignored: geometry, sites, cameras, lights, plugins, assets, actuators, tendons,
  sensors, contacts, ``<option>``, ``<visual>``, ``<size>``, ``<statistic>``,
  ``<extension>``, ``<custom>``, ``<deformable>``, ``<keyframe>`` (qpos0 is the
  compiler's, not a keyframe's), and ``<equality>``: equality constraints are ignored,
  fkref computes the FK of the tree. Elements that make bodies fkref does not
  implement (``<replicate>``, ``<attach>``, ``<composite>``, ``<flexcomp>``) are errors,
  never silently dropped bodies, and so are elements and attributes MuJoCo does not know.
- Errors are `MJCFError`, one line ``"<file>: <element>: <problem>"`` (the included
  file for an element from one), e.g. ``robot.xml: <body name='arm'> <joint
  name='j1'> axis='0 0 0': the axis is zero (too short to normalize)``.
"""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET
from typing import TYPE_CHECKING

import numpy as np

from fkref.errors import FkrefError, MJCFError, format_choices
from fkref.model.elements import Joint, JointType, Limits, Link, Origin
from fkref.readers.mjcf.bodies import WORLD, BodyReader, BodySpec, JointSpec, Pose
from fkref.readers.mjcf.rotations import Vec3, matrix_to_rpy, quat_to_matrix
from fkref.readers.mjcf.xml import (
    Compiler,
    Context,
    expand_includes,
    label,
    parse_xml,
    read_compiler,
    read_defaults,
)

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["parse_mjcf", "mjcf_features", "WORLD"]

_MODEL_NAME = "MuJoCo Model"  # MuJoCo's name for a <mujoco> without model
_TOP_LEVEL = frozenset({
    "compiler", "option", "size", "statistic", "visual", "default", "extension", "asset", "worldbody",
    "deformable", "contact", "tendon", "equality", "actuator", "sensor", "custom", "keyframe",
})
_ZERO: Vec3 = (0.0, 0.0, 0.0)


# -- the fkref model ----------------------------------------------------------------------
def _transform(pose: Pose) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = quat_to_matrix(pose.quat)
    T[:3, 3] = pose.pos
    return T


def _translation(v: Vec3 | np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = v
    return T


def _rotation(axis: Vec3, angle: float) -> np.ndarray:
    from fkref.spatial import axis_angle_to_matrix

    T = np.eye(4)
    T[:3, :3] = axis_angle_to_matrix(np.array(axis), np.array(angle))
    return T


def _origin(T: np.ndarray) -> Origin:
    xyz = tuple(float(v) for v in T[:3, 3])
    return Origin(xyz, matrix_to_rpy(T[:3, :3]))  # type: ignore[arg-type]


def _joint_type(spec: JointSpec) -> JointType:
    if spec.kind == "hinge":
        return JointType.REVOLUTE if spec.limits is not None else JointType.CONTINUOUS
    return {"slide": JointType.PRISMATIC, "ball": JointType.BALL, "free": JointType.FLOATING}[spec.kind]


def _chain(body: BodySpec, parent: str) -> tuple[list[Link], list[Joint]]:
    """The fkref joints (and auxiliary links) that place ``body`` under ``parent``."""
    if body.joints and body.joints[0].kind == "free":
        j = body.joints[0]
        default = (*body.pose.pos, *body.pose.quat)  # MuJoCo's qpos0: the body's own pose
        return [], [Joint(j.name, JointType.FLOATING, WORLD, body.name, Origin(), (0.0, 0.0, 1.0), default=default)]
    links: list[Link] = []
    joints: list[Joint] = []
    before = _transform(body.pose)  # what precedes the next joint's anchor
    link = parent
    for k, j in enumerate(body.joints):
        anchor = j.pos if j.kind in ("hinge", "ball") else _ZERO  # a slide's anchor does not matter
        if j.kind == "hinge":
            undo = _rotation(j.axis, -j.ref) @ _translation(-np.array(anchor))
        elif j.kind == "slide":
            undo = _translation(-j.ref * np.array(j.axis))
        else:
            undo = _translation(-np.array(anchor))
        identity = j.ref == 0.0 and anchor == _ZERO
        last = k == len(body.joints) - 1
        child = body.name if last and identity else f"{j.name}#frame"
        if child != body.name:
            links.append(Link(child, auxiliary=True))
        limits = Limits() if j.limits is None or j.kind == "ball" else Limits(*j.limits)  # a ball's: no coordinate
        qpos0 = (j.ref,) if j.kind in ("hinge", "slide") and j.ref != 0.0 else None
        joints.append(Joint(j.name, _joint_type(j), link, child, _origin(before @ _translation(anchor)), j.axis,
                            limits, axis_written=j.axis_written, default=qpos0))
        before, link = undo, child
    if link != body.name:
        joints.append(Joint(f"{body.name}#weld", JointType.FIXED, link, body.name, _origin(before)))
    return links, joints


def _mass(ctx: Context, compiler: Compiler, bodies: list[BodySpec]) -> dict[int, tuple[float, Vec3] | None]:
    """Each body's (mass, centre of mass), or None where MuJoCo's comes from geometry."""
    masses: dict[int, tuple[float, Vec3] | None] = {}
    from_geometry = []
    for body in bodies[1:]:
        if compiler.inertiafromgeom == "true" or body.inertial is None and compiler.inertiafromgeom == "auto":
            masses[body.id] = None
            if body.has_geom:
                from_geometry.append(body)
        else:
            masses[body.id] = body.inertial
    problem = ("its mass comes from its geoms (the compiler's inertiafromgeom='true')"
               if compiler.inertiafromgeom == "true" else "no <inertial>: MuJoCo computes its mass from its geoms")
    for body in from_geometry:
        assert body.element is not None
        ctx.warn("mass_from_geometry", body.element, body.where, problem, "fkref reads no geometry: mass unknown")
    if compiler.settotalmass > 0:  # mj_setTotalmass: every mass scaled
        if from_geometry:
            return dict.fromkeys(masses)
        total = sum(m[0] for m in masses.values() if m is not None)
        scale = max(1e-15, compiler.settotalmass / max(1e-15, total))
        masses = {i: None if m is None else (m[0] * scale, m[1]) for i, m in masses.items()}
    return masses


def _check_names(ctx: Context, bodies: list[BodySpec], links: list[Link], joints: list[Joint]) -> None:
    """A file's name that equals one fkref makes (module docstring) is an error."""
    named_bodies = {b.name: b for b in bodies[1:] if b.element is not None and b.element.get("name")}
    named_joints = {j.name: j for b in bodies for j in b.joints if j.element.get("name")}
    made_links = [(link.name, "the frame after the joint of that name") for link in links if link.auxiliary]
    made_links += [(b.name, f"unnamed body {b.id}") for b in bodies[1:] if b.element is not None
                   and not b.element.get("name")]
    made_joints = [(j.name, f"an unnamed joint of body {b.name!r}")
                   for b in bodies for j in b.joints if not j.element.get("name")]
    made_joints += [(j.name, "the fixed joint into that body") for j in joints if j.type is JointType.FIXED]
    for made, named in ((made_links, named_bodies), (made_joints, named_joints)):
        for name, what in made:
            if name in named:
                owner = named[name]
                raise ctx.error(owner.element, owner.where, f"the name {name!r} is the one fkref gives {what} "
                                "(fkref's names contain '#'): rename it")


def _build(ctx: Context, root: ET.Element, compiler: Compiler, bodies: list[BodySpec]) -> Robot:
    from fkref.robot import Robot  # the robot module builds on this one

    masses = _mass(ctx, compiler, bodies)
    links = [Link(WORLD)]
    joints: list[Joint] = []
    for body in bodies[1:]:
        inertial = masses[body.id]
        links.append(Link(body.name) if inertial is None else Link(body.name, Origin(inertial[1]), inertial[0]))
        chain_links, chain_joints = _chain(body, bodies[body.parent].name)
        links += chain_links
        joints += chain_joints
    _check_names(ctx, bodies, links, joints)
    name = root.get("model") or _MODEL_NAME
    try:
        return Robot(name, tuple(links), tuple(joints), source=ctx.source, root=WORLD, warnings=ctx.lint.warnings(),
                     format="mjcf", world_root=True)
    except FkrefError as exc:  # pragma: no cover - the reader checks names and structure first
        raise MJCFError(str(exc)) from None


def _parse(data: str | bytes, source: str, base_dir: str | os.PathLike[str] | None) -> Robot:
    ctx = Context(source)
    root = parse_xml(data, source, ctx)
    if root.tag != "mujoco":
        raise ctx.error(root, f"<{root.tag}>", "the root element must be <mujoco>")
    ctx.check_attributes(root, "mujoco", "<mujoco>")
    expand_includes(ctx, root, base_dir)
    ctx.order = {id(e): i for i, e in enumerate(root.iter())}
    for element in root:
        if element.tag not in _TOP_LEVEL:
            raise ctx.error(element, f"<mujoco> {label(element)}",
                            f"unknown element ({format_choices(str(element.tag), sorted(_TOP_LEVEL))})")
    compiler = read_compiler(ctx, root)
    reader = BodyReader(ctx, compiler, {})
    reader.classes.update(read_defaults(ctx, root, reader.check_default_joint))
    bodies = reader.read(root)
    return _build(ctx, root, compiler, bodies)


def parse_mjcf(text: str | bytes, source: str = "<string>", base_dir: str | os.PathLike[str] | None = None) -> Robot:
    """Parse MJCF text into a `Robot` (the module docstring says how); ``source`` names
    it in messages, ``base_dir`` is the directory ``<include file>`` is relative to
    (None: the working directory).

    Bytes are decoded per `fkref.readers.source`. Raises `MJCFError` (a `FkrefError`) for
    anything fkref cannot read as MuJoCo would; what MuJoCo accepts but fkref cannot
    fully know (masses from geometry) is in ``robot.warnings``.
    """
    if not isinstance(text, (str, bytes)):
        raise MJCFError(f"{source}: expected MJCF text (str or bytes), got {type(text).__name__}")
    try:
        return _parse(text, source, base_dir)
    except RecursionError:  # absurdly deep nesting
        raise MJCFError(f"{source}: bodies nested too deeply to read") from None


def mjcf_features(robot: Robot) -> dict[str, list[str]]:
    """What an MJCF model read by `parse_mjcf` holds that engines read differently, by
    kind: joints with a ``ref`` ("ref"), hinges at a ``pos`` off the body origin ("pos"),
    a body's second and later joints ("several"), unnamed bodies and joints, and the
    bodies joined to the world ("trees"). Read off the model's conventions: a joint at
    pos or with ref leads into an auxiliary link, then the fixed joint ``<body>#weld``
    undoes the pos; a body's later joints hang from an auxiliary link."""
    auxiliary = {link.name for link in robot.links if link.auxiliary}
    after = {j.parent: j for j in robot.joints}
    moving = [j for j in robot.joints if j.type is not JointType.FIXED]
    return {
        "ref": [j.name for j in moving if j.default is not None and j.type is not JointType.FLOATING],
        "pos": [j.name for j in moving if j.type in (JointType.REVOLUTE, JointType.CONTINUOUS)
                and j.child in auxiliary and j.child in after and after[j.child].type is JointType.FIXED
                and any(abs(v) > 0 for v in after[j.child].origin.xyz)],
        "several": [j.name for j in moving if j.parent in auxiliary],  # a body's second joint and later
        "unnamed_bodies": [link for link in robot.named_links if re.fullmatch(r"body#[0-9]+", link)],
        "unnamed_joints": [name for name in robot.joint_names if re.fullmatch(r"joint#[0-9]+", name)],
        "trees": [j.child for j in robot.joints if j.parent == "world"],
    }
