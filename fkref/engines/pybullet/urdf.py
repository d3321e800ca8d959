"""URDF through ``loadURDF``: geometry stripped, from a temporary file, fixed links kept;
what its importer prints is captured, so a failed load reports its errors."""

from __future__ import annotations

import os
import tempfile
import xml.etree.ElementTree as ET
from typing import Any

from fkref.engines.base import (
    GEOMETRY_STRIPPED,
    MIMIC_DRIVEN,
    LoadFailed,
    Unsupported,
    names,
    one_line,
    strip_geometry,
)
from fkref.engines.pybullet.common import (
    BASE_FROM_INERTIAL,
    FIXED,
    FLOATING_BASE_RESET,
    LINK_FRAMES_FROM_COM,
    PRISMATIC,
    REVOLUTE,
    PybulletModel,
    captured_output,
    check_size,
    finish,
    joint_infos,
)
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["load_urdf", "prepare_urdf"]


def prepare_urdf(urdf: str) -> str:
    """The URDF as the adapter feeds it to PyBullet: without visual and collision geometry."""
    return ET.tostring(strip_geometry(urdf), encoding="unicode")


def _errors(printed: str) -> str:
    """PyBullet's error lines, condensed (warnings and banners dropped)."""
    parts = printed.split("b3Printf: ")
    errors = [p for p in parts if p.strip() and "b3Warning" not in p.split("\n", 1)[0]]
    text = " ".join(errors) if errors else printed
    return one_line(text.replace("[examples/Importers/ImportURDFDemo/", "["))


def load_urdf(robot: Robot, source: ModelSource, pybullet: Any, client: Any) -> PybulletModel:
    floating = sorted(j.name for j in robot.joints if j.type is JointType.FLOATING)
    if floating:
        raise Unsupported(
            f"floating joints are not supported by PyBullet (it creates a fixed joint instead): {names(floating)}"
        )
    planar = sorted(j.name for j in robot.joints if j.type is JointType.PLANAR)
    if planar:
        raise Unsupported(
            "planar joints cannot be set through PyBullet's API (resetJointState and resetJointStateMultiDof "
            f"leave them at 0): {names(planar)}"
        )
    try:
        urdf = prepare_urdf(source.text)
    except ET.ParseError as exc:
        raise LoadFailed(one_line(f"ParseError: {exc}")) from None
    with tempfile.TemporaryDirectory(prefix="fkref_pybullet_") as tmp:
        path = os.path.join(tmp, "model.urdf")
        with open(path, "w", encoding="utf-8") as f:
            f.write(urdf)
        with captured_output() as printed:
            try:
                body = client.loadURDF(path, useFixedBase=not robot.floating_base)
                error = None
            except pybullet.error as exc:
                error = str(exc)
        if error is not None:
            raise LoadFailed(f"{error} {_errors(printed[0])}".strip()) from None
    adaptations = [GEOMETRY_STRIPPED, LINK_FRAMES_FROM_COM, BASE_FROM_INERTIAL]
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_RESET)
    if robot.mimics:
        adaptations.append(MIMIC_DRIVEN)
    check_size(client, body)
    base_name = client.getBodyInfo(body)[0].decode("utf-8")
    if base_name != robot.root_link:
        raise LoadFailed(f"PyBullet's base is {base_name!r}, fkref's root link {robot.root_link!r}")
    driven = set(robot.joint_names) | set(robot.mimics)
    slots, link_indices = [], {robot.root_link: -1}
    for index, joint_name, kind, child in joint_infos(client, body):
        link_indices[child] = index
        if kind == FIXED:
            if joint_name in driven:
                raise LoadFailed(f"PyBullet made moving joint {joint_name!r} fixed")
            continue
        if joint_name not in driven:
            raise LoadFailed(f"PyBullet has a moving joint fkref does not know: {joint_name!r}")
        if kind not in (REVOLUTE, PRISMATIC):
            raise LoadFailed(f"PyBullet made joint {joint_name!r} of type {kind}, not revolute or prismatic")
        slots.append((joint_name, index, 0.0))
    return finish(robot, client, body, slots, link_indices, adaptations, relative_to_base=not robot.floating_base,
                   base_joint=robot.floating_base)
