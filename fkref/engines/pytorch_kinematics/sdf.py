"""SDFormat: ``build_chain_from_sdf(text)`` (the urdf_parser_py SDF parser it vendors); its
poses re-expressed in the root link's frame (`SDF_ROOT_FRAME`)."""

from __future__ import annotations

import numpy as np

from fkref.engines.base import Adaptation, LoadFailed, one_line
from fkref.engines.pytorch_kinematics.common import PytorchKinematicsModel, finish
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["SDF_ROOT_FRAME", "load_sdf"]

# Its SDF chain's root frame carries the root link's <pose> (sdf.py: the root frame's
# joint offset): its poses are in the model frame, fkref's in the root link's.
SDF_ROOT_FRAME = Adaptation(
    "sdf_root_link_frame", "SDFormat poses re-expressed in the root link's frame (its own are in the model frame)"
)


def load_sdf(robot: Robot, source: ModelSource) -> PytorchKinematicsModel:
    """``build_chain_from_sdf(text)``; its poses re-expressed in its root link's frame."""
    import pytorch_kinematics as pk
    import torch

    try:
        chain = pk.build_chain_from_sdf(source.text).to(dtype=torch.float64)
        with torch.no_grad():
            root = chain.forward_kinematics(torch.zeros(1, chain.n_joints, dtype=torch.float64))[chain._root.name]
        T_model_root = root.get_matrix().numpy()[0].astype(np.float64)
    except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    names = {name: name for name in (*robot.joint_names, *robot.mimics)}
    return finish(robot, chain, {link: link for link in robot.named_links}, names, [SDF_ROOT_FRAME],
                  np.linalg.inv(T_model_root))
