"""URDF: ``kinpy.build_chain_from_urdf(text)``; each link is its ``<link>_frame``."""

from __future__ import annotations

from fkref.engines.base import Adaptation
from fkref.engines.kinpy.common import KinpyModel, finish, read_chain
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["load_urdf"]


def load_urdf(robot: Robot, source: ModelSource) -> KinpyModel:
    import kinpy

    chain, frames, joint_order, _ = read_chain(lambda: kinpy.build_chain_from_urdf(source.text))
    in_chain = {frame.link.name for frame in frames}
    links: dict[str, tuple[str, str] | None] = {
        link: (link, link + "_frame") for link in robot.named_links if link in in_chain}
    joint_names = {name: name for name in (*robot.joint_names, *robot.mimics)}
    adaptations: list[Adaptation] = []
    return finish(robot, chain, joint_order, links, joint_names, adaptations)
