"""MJCF through ``loadMJCF`` (``BulletMJCFImporter``): what it makes of a file replayed
from its source (`_mjcf_plan`), so that fkref's names find PyBullet's links and joints."""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fkref.engines.base import Adaptation, LoadFailed, Unsupported, names, one_line
from fkref.engines.pybullet.common import (
    BASE_FROM_INERTIAL,
    FILE_CRASH_PROBED,
    FIXED,
    LINK_FRAMES_FROM_COM,
    PybulletModel,
    check_joints,
    check_size,
    finish,
    joint_infos,
    load_file,
    pose,
)
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["MJCF_FREE_BASE", "MJCF_REF_OFFSET", "MJCF_UNNAMED", "MJCF_WORLD", "load_mjcf"]

MJCF_REF_OFFSET = Adaptation(
    "mjcf_ref_offset",
    "PyBullet's MJCF importer never reads a joint's ref (its coordinate is 0 where the file poses the body): "
    "it is set to qpos - ref",
)
MJCF_WORLD = Adaptation(
    "mjcf_world_is_pybullet_world",
    "the MJCF world body is PyBullet's world frame (its MJCF importer's root transform is the identity)",
)
MJCF_UNNAMED = Adaptation(
    "mjcf_unnamed_by_creation_order",
    "unnamed bodies and joints found by PyBullet's own names (link<model>_<n>, its creation count, replayed)",
)
MJCF_FREE_BASE = Adaptation(
    "mjcf_free_joint_as_base",
    "a top-level free joint set through resetBasePositionAndOrientation (PyBullet makes the body its floating base; "
    "centre of mass placed so that the body frame takes the pose)",
)


# -- MJCF: what BulletMJCFImporter builds of a file ------------------------------------


@dataclass
class _MjcfPlan:
    """What PyBullet's MJCF importer makes of a file, replayed from its source
    (``parseRootLevel``, ``parseBody``, ``createBody``), and what fkref names it."""

    models: list[str] = field(default_factory=list)  # per PyBullet body: "body" or "geom" (world geometry)
    top_bodies: list[str] = field(default_factory=list)  # fkref names of the top-level bodies
    links: dict[str, str] = field(default_factory=dict)  # fkref body -> PyBullet link name
    joint_links: dict[str, str] = field(default_factory=dict)  # fkref joint -> PyBullet link made for it
    joint_names: dict[str, str] = field(default_factory=dict)  # fkref joint -> its own name in the file
    world_root: bool = False  # the top-level body has a joint: PyBullet's base is a massless link at the world
    free_joint: str | None = None  # fkref name of the top-level body's free joint
    lacking: list[str] = field(default_factory=list)  # what the file uses that the importer drops
    unnamed: bool = False  # some body or joint has no name
    limited_without_range: list[str] = field(default_factory=list)  # its abort (`_crash_probe`)


_MJCF_JOINTS = ("joint", "freejoint")


def _mjcf_plan(text: str) -> _MjcfPlan:
    """PyBullet's bodies, links and joints of an MJCF file, with fkref's names."""
    plan = _MjcfPlan()
    root = ET.fromstring(text)
    worldbodies = root.findall("worldbody")
    # MuJoCo's ids, as fkref names unnamed elements: bodies depth-first in document
    # order through <frame>s (the world 0), joints body by body, in document order.
    bodies: list[ET.Element] = []
    joints_of: dict[int, list[ET.Element]] = {}

    def walk(element: ET.Element, owner: ET.Element | None) -> None:
        for child in element:
            if child.tag == "body":
                bodies.append(child)
                joints_of[id(child)] = []
                walk(child, child)
            elif child.tag == "frame":
                walk(child, owner)
            elif child.tag in _MJCF_JOINTS and owner is not None:
                joints_of[id(owner)].append(child)

    for worldbody in worldbodies:
        walk(worldbody, None)
    body_name = {id(b): b.get("name") or f"body#{i}" for i, b in enumerate(bodies, 1)}
    joint_name: dict[int, str] = {}
    for body in bodies:
        for joint in joints_of[id(body)]:
            joint_name[id(joint)] = joint.get("name") or f"joint#{len(joint_name)}"
    plan.unnamed = any(not b.get("name") for b in bodies) or any(
        not j.get("name") for b in bodies for j in joints_of[id(b)])

    # PyBullet's names: a model per top-level <body> and <geom>, links counted as created.
    def replay(body: ET.Element, model: int, count: list[int], top: bool) -> None:
        def new() -> str:
            count[0] += 1
            return f"link{model}_{count[0] - 1}"

        link = new()
        plan.links[body_name[id(body)]] = body.get("name") if "name" in body.attrib else link  # type: ignore[assignment]
        has_joint, parent = False, not top
        for child in body:
            if child.tag == "joint":
                if not has_joint:
                    if parent or child.get("type", "") != "free":
                        if not parent:
                            new()  # the massless root it adds at the world
                            plan.world_root = True
                        plan.joint_links[joint_name[id(child)]] = new()
                        has_joint = parent = True
                else:
                    plan.joint_links[joint_name[id(child)]] = new()
            elif child.tag == "body":
                replay(child, model, count, False)

    for worldbody in worldbodies:
        for child in worldbody:
            if child.tag == "geom":
                plan.models.append("geom")
            elif child.tag == "body":
                plan.top_bodies.append(body_name[id(child)])
                replay(child, len(plan.models), [0], True)
                plan.models.append("body")
                for joint in joints_of[id(child)]:
                    if joint.tag == "freejoint" or joint.get("type") == "free":
                        plan.free_joint = joint_name[id(joint)]
    for body in bodies:
        for joint in joints_of[id(body)]:
            if "name" in joint.attrib and joint_name[id(joint)] in plan.joint_links:
                plan.joint_names[joint_name[id(joint)]] = joint.get("name", "")

    # What its importer drops, with what hangs below it.
    typeless = [joint_name[id(j)] for b in bodies for j in joints_of[id(b)] if j.tag == "joint" and "type" not in j.attrib]
    balls = [joint_name[id(j)] for b in bodies for j in joints_of[id(b)] if j.get("type") == "ball"]
    frames = [f for w in worldbodies for f in w.iter("frame") if f.find(".//body") is not None
              or f.find(".//joint") is not None or f.find(".//freejoint") is not None]
    if typeless:
        plan.lacking.append(
            f"joints without a type attribute (MuJoCo's default, hinge; it reads no default class's type) and the "
            f"bodies below them: {names(typeless)}")
    if balls:
        plan.lacking.append(f"ball joints (it makes no spherical joint of them) and the bodies below them: "
                            f"{names(balls)}")
    if frames:
        plan.lacking.append(f"<frame> elements with the bodies and joints in them ({len(frames)} here)")
    global_limited = "false"
    for default in root.findall("default"):  # parseDefaults(m_globalDefaults, ...): the top level's <joint>
        for joint in default.findall("joint"):
            global_limited = joint.get("limited", global_limited)
    plan.limited_without_range = [
        joint_name[id(j)] for b in bodies for j in joints_of[id(b)]
        if j.tag == "joint" and j.get("limited", global_limited) == "true" and "range" not in j.attrib]
    return plan


def _mjcf_includes(text: str) -> int:
    return sum(1 for _ in ET.fromstring(text).iter("include"))


def load_mjcf(robot: Robot, source: ModelSource, pybullet: Any, client: Any) -> PybulletModel:
    """An MJCF file as ``loadMJCF`` builds it (`_mjcf_plan` says what it makes)."""
    if robot.floating_base:
        raise Unsupported("an MJCF model's root is its world body, which PyBullet cannot float")
    try:
        plan = _mjcf_plan(source.text)
    except ET.ParseError as exc:
        raise LoadFailed(one_line(f"ParseError: {exc}")) from None
    if plan.lacking:
        raise Unsupported("PyBullet's MJCF importer drops " + "; ".join(plan.lacking))
    if len(plan.top_bodies) > 1:
        raise Unsupported(
            f"PyBullet's MJCF importer makes one multibody per top-level body ({len(plan.top_bodies)} here: "
            f"{names(plan.top_bodies)}), which it cannot join into one model")
    with tempfile.TemporaryDirectory(prefix="fkref_pybullet_") as tmp:
        try:
            bodies, _ = load_file(client, pybullet, source, "loadMJCF", tmp)
        except LoadFailed as exc:
            hint = (f" (joints limited without a range of their own: {names(plan.limited_without_range)}; it "
                    "reads no default class's range)") if plan.limited_without_range and "crashed" in str(exc) else ""
            raise LoadFailed(f"{exc}{hint}") from None
    if len(bodies) != len(plan.models):
        raise LoadFailed(f"PyBullet made {len(bodies)} bodies of {len(plan.models)} top-level bodies and geoms")
    world = np.eye(4)
    fixed_links = {robot.root_link: world}
    adaptations = [FILE_CRASH_PROBED, MJCF_WORLD]
    if not plan.top_bodies:  # the world body alone: nothing to load
        return PybulletModel(robot=robot, adaptations=adaptations, fixed_links=fixed_links,
                             not_computed={"jacobian": "pybullet: the model has no body below the world"})
    body = bodies[plan.models.index("body")]
    check_size(client, body)
    base_name = client.getBodyInfo(body)[0].decode("utf-8")
    top = plan.links[plan.top_bodies[0]]
    if (base_name == top) == plan.world_root:  # the massless root it adds, else the top-level body itself
        raise LoadFailed(f"PyBullet's base is {base_name!r}, not {'a link of its own' if plan.world_root else top!r}")
    pybullet_links = {name: index for index, _, _, name in joint_infos(client, body)}
    pybullet_links[base_name] = -1
    link_indices = {link: pybullet_links[name] for link, name in plan.links.items() if name in pybullet_links}
    found: dict[str, tuple[int, int]] = {}
    unknown: list[str] = []
    by_link = {link: joint for joint, link in plan.joint_links.items()}
    for index, name, kind, child in joint_infos(client, body):
        if kind == FIXED:
            continue
        joint = by_link.get(child)
        if joint is None or plan.joint_names.get(joint, name) != name:
            unknown.append(name)
        else:
            found[joint] = (index, kind)
    skip = {plan.free_joint} if plan.free_joint else set()
    includes = _mjcf_includes(source.text)
    why = f" (it never reads <include>: {includes} here)" if includes else ""
    slots = check_joints(robot, found, unknown, skip, why)
    missing = [link for link in robot.named_links if link not in link_indices and link not in fixed_links]
    if missing:
        raise LoadFailed(f"PyBullet built no link for {names(missing)}{why}")
    adaptations += [LINK_FRAMES_FROM_COM, BASE_FROM_INERTIAL]
    if plan.unnamed:
        adaptations.append(MJCF_UNNAMED)
    if any(offset for _, _, offset in slots):
        adaptations.append(MJCF_REF_OFFSET)
    if plan.free_joint:
        adaptations.append(MJCF_FREE_BASE)
    position, quat_xyzw = client.getBasePositionAndOrientation(body)
    return finish(robot, client, body, slots, link_indices, adaptations, relative_to_base=False,
                   base_joint=plan.free_joint, fixed_links=fixed_links, base_com=pose(position, quat_xyzw))
