"""MJCF: ``build_chain_from_mjcf``'s own steps on MuJoCo's model compiled from the file
(its joint-type map keyed by int while it builds, `MJCF_JOINT_TYPES_BY_INT`); bodies and
joints named as MjModel names them, "" when unnamed."""

from __future__ import annotations

import re

import numpy as np

from fkref.engines.base import Adaptation, LoadFailed, Unsupported, one_line
from fkref.engines.pytorch_kinematics.common import PytorchKinematicsModel, finish
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["MJCF_JOINT_TYPES_BY_INT", "load_mjcf"]


# Its MJCF reader maps MjModel's jnt_type (an np.int32 array entry) to its joint types by
# a dict keyed by mujoco.mjtJoint members: MuJoCo 4's enums compare unequal to np.int32,
# so every hinge or slide joint is a KeyError there (mjcf.py, _build_chain_recurse:
# JOINT_TYPE_MAP[joint.type[0]]). The adapter keys its map by int while it builds.
MJCF_JOINT_TYPES_BY_INT = Adaptation(
    "mjcf_joint_types_by_int",
    "its MJCF JOINT_TYPE_MAP keyed by int while it builds (its mjtJoint keys miss MuJoCo 4's np.int32 jnt_type)",
)
# MJCF: fkref names an unnamed body ``body#ID`` and an unnamed joint ``joint#ID``
# (`fkref.readers.mjcf.reader`); MuJoCo's MjModel, which pytorch-kinematics reads, names them "".
_UNNAMED = re.compile(r"(?:body|joint)#[0-9]+")


def _mjcf_name(name: str) -> str:
    return "" if _UNNAMED.fullmatch(name) else name


def load_mjcf(robot: Robot, source: ModelSource) -> PytorchKinematicsModel:
    """``build_chain_from_mjcf``'s own steps on MuJoCo's model of the file."""
    import mujoco
    import pytorch_kinematics as pk
    import pytorch_kinematics.mjcf as pk_mjcf
    import pytorch_kinematics.transforms as pk_tf
    import torch

    try:  # from its path when it has one: includes and assets are relative to it
        m = mujoco.MjModel.from_xml_path(source.path) if source.path else mujoco.MjModel.from_xml_string(source.text)
    except Exception as exc:  # noqa: BLE001 - MuJoCo raises ValueError with the compiler's text
        raise LoadFailed(one_line(f"MuJoCo (which compiles it for pytorch-kinematics): {exc}")) from None
    adaptations: list[Adaptation] = []
    own = pk_mjcf.JOINT_TYPE_MAP
    if np.int32(mujoco.mjtJoint.mjJNT_HINGE) not in own:
        pk_mjcf.JOINT_TYPE_MAP = {int(k): v for k, v in own.items()}
        adaptations.append(MJCF_JOINT_TYPES_BY_INT)
    try:
        root = m.body(0)
        root_frame = pk.frame.Frame(root.name, link=pk.frame.Link(root.name, offset=pk_tf.Transform3d(
            rot=root.quat, pos=root.pos)), joint=pk.frame.Joint())
        pk_mjcf._build_chain_recurse(m, root_frame, root)
        chain = pk.chain.Chain(root_frame).to(dtype=torch.float64)
    except ValueError as exc:
        if "composite joints" in str(exc):
            raise Unsupported(f"several joints in one body are not supported by pytorch-kinematics ({exc})") from None
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    except Exception as exc:  # noqa: BLE001 - its reader raises many kinds
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    finally:
        pk_mjcf.JOINT_TYPE_MAP = own
    links = {link: _mjcf_name(link) for link in robot.named_links}
    joints = {name: _mjcf_name(name) for name in robot.joint_names}
    return finish(robot, chain, links, joints, adaptations)


