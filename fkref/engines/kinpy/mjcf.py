"""MJCF: ``kinpy.build_chain_from_mjcf(text, model_dir=the file's directory)`` (its own
parser: no MuJoCo compiler); each body read from the frame of its last joint
(`MJCF_BODY_FRAME`, `_mjcf_frame`), the world body the identity (`MJCF_WORLD_IDENTITY`)."""

from __future__ import annotations

import os
import re
from typing import Any

from fkref.engines.base import Adaptation
from fkref.engines.kinpy.common import KinpyModel, finish, read_chain
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["MJCF_BODY_FRAME", "MJCF_WORLD_IDENTITY", "load_mjcf"]


# MJCF: kinpy names a body's frame ``<body>_frame``, whose link ``<body>`` is the body's
# pose before its joints move it; each joint adds a frame whose link is ``<body>_child``
# (``_child_child`` ...): the body as its joints move it, which its own
# build_serial_chain_from_mjcf resolves a body's name to (mjcf.py).
MJCF_BODY_FRAME = Adaptation(
    "mjcf_body_after_its_joints",
    "each MJCF body read from the frame of its last joint (its <body>_child link), as kinpy's serial chains resolve "
    "a body; its link named after the body is the body before its joints move it",
)
MJCF_WORLD_IDENTITY = Adaptation(
    "mjcf_world_identity", "MJCF world body: the identity (its poses are in the world frame; it has no world link)"
)


def _mjcf_frame(chain: Any, body: str) -> Any:
    """The frame kinpy's ``build_serial_chain_from_mjcf`` resolves a body to (mjcf.py,
    ``_resolve_body_serial_frame_name``): the body's own frame ``<body>_frame``, holding
    its pose before its joints move it, then down its joints' frames to the last (whose
    link is ``<body>_child``, ``<body>_child_child`` ... : the body as its joints move it)."""
    frame = chain.find_frame(body + "_frame")
    if frame is None:
        return None
    while len(frame.children) == 1 and frame.children[0].joint.joint_type != "fixed":
        frame = frame.children[0]
    return frame


# MJCF: fkref names an unnamed joint ``joint#ID`` (`fkref.readers.mjcf.reader`); kinpy's Joint names
# it "none". Its world body is no frame there: its poses are in that body's frame.
_UNNAMED_JOINT = re.compile(r"joint#[0-9]+")
_WORLD = "world"  # fkref.readers.mjcf.reader.WORLD


def _mjcf_links(robot: Robot, chain: Any,
                adaptations: list[Adaptation]) -> tuple[dict[str, tuple[str, str] | None], dict[str, str]]:
    """fkref's links of an MJCF model that kinpy has (each body's link as its joints move
    it and that frame, `_mjcf_frame`; the world body the identity, None), and kinpy's name
    of each joint."""
    links: dict[str, tuple[str, str] | None] = {}
    for link in robot.named_links:
        frame = None if link == _WORLD else _mjcf_frame(chain, link)
        if link == _WORLD or frame is not None:
            links[link] = None if frame is None else (frame.link.name, frame.name)
    adaptations += [MJCF_BODY_FRAME, MJCF_WORLD_IDENTITY]
    joints = {name: "none" if _UNNAMED_JOINT.fullmatch(name) else name for name in (*robot.joint_names, *robot.mimics)}
    return links, joints


def load_mjcf(robot: Robot, source: ModelSource) -> KinpyModel:
    import kinpy

    model_dir = os.path.dirname(source.path) if source.path else ""  # includes and assets relative to it
    chain, _, joint_order, _ = read_chain(lambda: kinpy.build_chain_from_mjcf(source.text, model_dir=model_dir))
    adaptations: list[Adaptation] = []
    links, joint_names = _mjcf_links(robot, chain, adaptations)
    return finish(robot, chain, joint_order, links, joint_names, adaptations)
