"""SDFormat: ``kinpy.build_chain_from_sdf(text)`` (the urdf_parser_py SDF parser it
carries); its poses re-expressed in the root link's frame (`SDF_ROOT_FRAME`)."""

from __future__ import annotations

import numpy as np

from fkref.engines.base import Adaptation
from fkref.engines.kinpy.common import KinpyModel, finish, read_chain
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["SDF_ROOT_FRAME", "load_sdf"]

# SDFormat: its chain's root frame carries the root link's <pose> (sdf.py: the root
# frame's joint offset), so its poses (and its Jacobians' axes) are the model frame's;
# fkref's are the root link's.
SDF_ROOT_FRAME = Adaptation(
    "sdf_root_link_frame", "SDFormat poses and Jacobian rows re-expressed in the root link's frame (its own are in "
    "the model frame)"
)


def load_sdf(robot: Robot, source: ModelSource) -> KinpyModel:
    import kinpy

    chain, frames, joint_order, root_pose = read_chain(lambda: kinpy.build_chain_from_sdf(source.text))
    in_chain = {frame.link.name for frame in frames}
    links: dict[str, tuple[str, str] | None] = {
        link: (link, link + "_frame") for link in robot.named_links if link in in_chain}
    joint_names = {name: name for name in (*robot.joint_names, *robot.mimics)}
    adaptations: list[Adaptation] = [SDF_ROOT_FRAME]
    return finish(robot, chain, joint_order, links, joint_names, adaptations, root_inverse=np.linalg.inv(root_pose))
