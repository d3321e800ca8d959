"""SDFormat through ``loadSDF`` (``UrdfParser::loadSDF``): the model's own links and
joints, what its importer cannot read refused first."""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
from typing import Any

from fkref.engines.base import MIMIC_DRIVEN, LoadFailed, Unsupported, names, one_line
from fkref.engines.pybullet.common import (
    BASE_FROM_INERTIAL,
    FILE_CRASH_PROBED,
    FIXED,
    FLOATING_BASE_RESET,
    LINK_FRAMES_FROM_COM,
    PybulletModel,
    check_joints,
    check_size,
    finish,
    joint_infos,
    load_file,
)
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["load_sdf"]


# -- SDFormat: what UrdfParser::loadSDF reads ------------------------------------------


def _sdf_model(text: str) -> ET.Element | None:
    root = ET.fromstring(text)
    world = root.find("world")
    return (world if world is not None else root).find("model")


def _sdf_lacking(text: str) -> tuple[list[str], list[str]]:
    """What the model uses that PyBullet's SDF importer lacks, and its closed loops
    (links that are the child of several joints, on which it segfaults)."""
    root = ET.fromstring(text)
    world = root.find("world")
    model = (world if world is not None else root).find("model")
    if model is None:
        return (["a <world> whose model is an <include> (it reads <model> elements only)"]
                if world is not None and world.find("include") is not None else []), []
    lacking = []
    nested = [m.get("name", "?") for m in model.findall("model")] + [
        (i.findtext("name") or i.findtext("uri") or "?").strip() for i in model.findall("include")]
    if nested:
        lacking.append(f"nested and included models (it reads the model's own <link> and <joint> only): "
                       f"{names(nested)}")
    joints = model.findall("joint")
    balls = [j.get("name", "?") for j in joints if j.get("type") == "ball"]
    if balls:
        lacking.append(f"ball joints (it knows URDF's 'spherical', not SDFormat's 'ball'): {names(balls)}")
    links = {link.get("name") for link in model.findall("link")}
    to_world = [j.get("name", "?") for j in joints if (j.findtext("parent") or "").strip() == "world"]
    if to_world:
        lacking.append(f"joints to the world (it has no world link): {names(to_world)}")
    to_frames = [j.get("name", "?") for j in joints if j.get("name") not in to_world and any(
        (j.findtext(end) or "").strip() not in links for end in ("parent", "child"))]
    if to_frames:
        lacking.append(f"joints whose <parent> or <child> is a frame, not a link of the model (it finds no such "
                       f"link): {names(to_frames)}")
    children: dict[str, int] = {}
    for j in joints:
        child = (j.findtext("child") or "").strip()
        children[child] = children.get(child, 0) + 1
    return lacking, sorted(c for c, n in children.items() if n > 1)


def load_sdf(robot: Robot, source: ModelSource, pybullet: Any, client: Any) -> PybulletModel:
    """An SDFormat file as ``loadSDF`` builds it: the model's own links and joints."""
    try:
        lacking, loops = _sdf_lacking(source.text)
    except ET.ParseError as exc:
        raise LoadFailed(one_line(f"ParseError: {exc}")) from None
    if lacking:
        raise Unsupported("PyBullet's SDF importer cannot read " + "; ".join(lacking))
    with tempfile.TemporaryDirectory(prefix="fkref_pybullet_") as tmp:
        try:
            bodies, _ = load_file(client, pybullet, source, "loadSDF", tmp)
        except LoadFailed as exc:
            hint = (f" (links that are the child of two joints, a closed loop: {names(loops)})"
                    if loops and "crashed" in str(exc) else "")
            raise LoadFailed(f"{exc}{hint}") from None
    if len(bodies) != 1:
        raise Unsupported(f"PyBullet's SDF importer made {len(bodies)} multibodies of the file, which it cannot join")
    (body,) = bodies
    check_size(client, body)
    base_name = client.getBodyInfo(body)[0].decode("utf-8")
    if base_name != robot.root_link:
        raise LoadFailed(f"PyBullet's base is {base_name!r}, fkref's root link {robot.root_link!r}")
    found: dict[str, tuple[int, int]] = {}
    unknown: list[str] = []
    link_indices = {base_name: -1}
    driven = set(robot.joint_names) | set(robot.mimics)
    for index, name, kind, child in joint_infos(client, body):
        link_indices[child] = index
        if kind == FIXED:
            continue
        if name in driven:
            found[name] = (index, kind)
        else:
            unknown.append(name)
    slots = check_joints(robot, found, unknown, set(), "")
    missing = [link for link in robot.named_links if link not in link_indices]
    if missing:
        raise LoadFailed(f"PyBullet built no link for {names(missing)}")
    adaptations = [FILE_CRASH_PROBED, LINK_FRAMES_FROM_COM, BASE_FROM_INERTIAL]
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_RESET)
    if robot.mimics:
        adaptations.append(MIMIC_DRIVEN)
    return finish(robot, client, body, slots, link_indices, adaptations, relative_to_base=not robot.floating_base,
                   base_joint=robot.floating_base)
