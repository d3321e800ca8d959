"""MJCF through Drake's MuJoCo parser, as written: fkref's unnamed bodies and joints
(``body#ID``, ``joint#ID``) matched to Drake's names, free joints to the floating joints
Finalize gives free bodies."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from typing import Any

from fkref.engines.base import Adaptation, LoadFailed
from fkref.engines.drake.common import WORLD, DrakeModel, Plan, drake_messages, finalize, finish, from_path, parse
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["MJCF_AS_WRITTEN", "load_mjcf"]

MJCF_AS_WRITTEN = Adaptation(
    "mjcf_names_matched", "MJCF loaded as written; fkref's body#ID / joint#ID and free joints matched to Drake's names"
)
_MAX_INCLUDE_DEPTH = 64


def _floating_joint(plant: Any, body: Any) -> Any:
    """The joint Drake's Finalize gave a free body (a ``QuaternionFloatingJoint`` named
    after the body, not after the file's free joint)."""
    for index in plant.GetJointIndices(body.model_instance()):
        joint = plant.get_joint(index)
        if joint.child_body().index() == body.index():
            return joint
    raise LoadFailed(f"Drake gave body {body.name()!r} no joint")


def _mjcf_tree(source: ModelSource, base_dir: str) -> ET.Element | None:
    """The MJCF document with its ``<include>``s replaced as Drake's parser does it
    (lexically, every file relative to the main file's directory), to name bodies and
    joints as Drake does; None when Drake's parser would fail on it anyway."""
    def expand(element: ET.Element, depth: int) -> None:
        if depth > _MAX_INCLUDE_DEPTH:
            raise ValueError("includes nested too deep")
        out: list[ET.Element] = []
        for child in list(element):
            if child.tag == "include":
                included = ET.parse(os.path.join(base_dir, child.get("file", ""))).getroot()
                holder = ET.Element("include")
                holder[:] = list(included)
                expand(holder, depth + 1)
                out += list(holder)
            else:
                expand(child, depth)
                out.append(child)
        element[:] = out

    try:
        root = ET.fromstring(source.text)
        expand(root, 0)
    except (ET.ParseError, OSError, ValueError):
        return None
    return root


def _mjcf_names(robot: Robot, root: ET.Element) -> tuple[dict[str, str | None], dict[str, str | None]]:
    """Drake's names of fkref's MJCF bodies (``robot.named_links`` but the world) and of
    its joints, None for those Drake drops; raises ValueError when fkref's names do not
    follow MuJoCo's ids as expected (then only names written in the file are matched).

    MuJoCo's ids (fkref's ``body#ID``, ``joint#ID``) count bodies depth-first in document
    order through ``<frame>``s, joints body by body. Drake's parser (ParseBody) reads only
    the ``<body>`` and ``<joint>`` children of a body (a ``<frame>`` is ignored, with what
    it holds), names an unnamed body ``body{N}`` (N: the plant's bodies so far, the world
    and its own dummy bodies included), a body's k-th dummy body (one per joint but the
    last) ``{body}{k}``, and an unnamed joint ``{parent}-{child}`` (Drake's body names)."""
    bodies: list[ET.Element] = []  # MuJoCo's id order
    joints: list[ET.Element] = []

    def body_joints(element: ET.Element) -> list[ET.Element]:  # its joints, through frames
        found = []
        for child in element:
            if child.tag in ("joint", "freejoint"):
                found.append(child)
            elif child.tag == "frame":
                found += body_joints(child)
        return found

    def mujoco(element: ET.Element) -> None:
        for child in element:
            if child.tag == "body":
                bodies.append(child)
                mujoco(child)
            elif child.tag == "frame":
                mujoco(child)

    drake_body: dict[int, str] = {}
    drake_joint: dict[int, str] = {}
    count = 1  # the world body

    def drake(element: ET.Element, parent: str) -> None:
        nonlocal count
        for child in element:
            if child.tag != "body":
                continue
            name = child.get("name", f"body{count}")
            count += 1
            drake_body[id(child)] = name
            own = [j for j in child if j.tag == "joint"]
            last = parent
            for k, joint in enumerate(own):
                moved = f"{name}{k}" if k < len(own) - 1 else name
                count += k < len(own) - 1
                drake_joint[id(joint)] = joint.get("name", f"{last}-{moved}")
                last = moved
            drake(child, name)

    for world in root.findall("worldbody"):
        mujoco(world)
        drake(world, WORLD)
    for body in bodies:
        joints += body_joints(body)
    links, joint_names = robot.named_links[1:], robot.joint_names
    if len(links) != len(bodies) or len(joint_names) != len(joints):
        raise ValueError("fkref's bodies and joints are not MuJoCo's")
    for i, (element, name) in enumerate([*zip(bodies, links), *zip(joints, joint_names)]):
        written, prefix = element.get("name") or None, "body" if i < len(bodies) else "joint"
        ordinal = i + 1 if i < len(bodies) else i - len(bodies)
        if name != (written or f"{prefix}#{ordinal}"):
            raise ValueError(f"fkref's {name!r} is not MuJoCo's {prefix} {ordinal}")
    return ({link: drake_body.get(id(b)) for link, b in zip(links, bodies)},
            {name: (None if j.tag == "freejoint" else drake_joint.get(id(j), None)) for name, j in zip(joint_names, joints)})


def load_mjcf(robot: Robot, source: ModelSource) -> DrakeModel:
    """MJCF through Drake's MuJoCo parser, as written: fkref's values are MuJoCo's qpos,
    which are Drake's positions but for ball joints (roll-pitch-yaw in Drake)."""
    from pydrake.multibody.plant import MultibodyPlant

    base_dir = os.path.dirname(os.path.abspath(str(source.path))) if from_path(source, ".xml") else os.getcwd()
    root = _mjcf_tree(source, base_dir)
    try:
        bodies, joints = _mjcf_names(robot, root) if root is not None else ({}, {})
    except ValueError:
        bodies, joints = {}, {}
    plan = Plan(adaptations=[MJCF_AS_WRITTEN])
    plant = MultibodyPlant(time_step=0.0)
    with drake_messages() as messages:
        instances = parse(plant, source, "xml")
        if len(instances) != 1:
            raise LoadFailed(f"Drake's parser made {len(instances)} model instances, expected 1")
        finalize(plant, messages)
    instance = instances[0]
    dropped = next((m for m in messages if "'frame'" in m), "")
    for link in robot.named_links:
        if link == WORLD:
            plan.instance_of[link] = plant.world_body()
            continue
        name = bodies.get(link, link if "#" not in link else None)
        if name is not None and plant.HasBodyNamed(name, instance):
            plan.instance_of[link] = plant.GetBodyByName(name, instance)
        else:
            plan.missing_links[link] = ("Drake's parser drops the bodies inside a <frame> (it warns: the tag is "
                                        "unsupported)" if dropped else "no Drake body of that name")
    for name in robot.joint_names:
        joint = robot.joint(name)
        if joint.type is JointType.FLOATING:  # Drake's own floating joint of the free body
            if joint.child in plan.instance_of:
                plan.joint_of[name] = _floating_joint(plant, plan.instance_of[joint.child])
                continue
        else:
            drake_name = joints.get(name, name if "#" not in name else None)
            if drake_name is not None and plant.HasJointNamed(drake_name, instance):
                plan.joint_of[name] = plant.GetJointByName(drake_name, instance)
                continue
        if not dropped:
            raise LoadFailed(f"Drake model has no joint {name!r}")
        plan.missing_joints[name] = "Drake's parser drops what is inside a <frame>"
    if any(w.code == "mass_from_geometry" for w in robot.warnings):
        plan.not_computed["com"] = ("bodies without <inertial> take their mass from their geoms (Drake and MuJoCo), "
                                    "which fkref does not read")
    return finish(robot, plant, plan, messages)
