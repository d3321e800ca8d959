"""URDF: ``build_chain_from_urdf(text)``, moved to float64; links are its frames' names."""

from __future__ import annotations

from fkref.engines.base import LoadFailed, one_line
from fkref.engines.pytorch_kinematics.common import PytorchKinematicsModel, finish
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["load_urdf"]


def load_urdf(robot: Robot, source: ModelSource) -> PytorchKinematicsModel:
    """``build_chain_from_urdf(text)``, moved to float64."""
    import pytorch_kinematics as pk
    import torch

    try:
        chain = pk.build_chain_from_urdf(source.text.encode("utf-8")).to(dtype=torch.float64)
    except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    names = {name: name for name in (*robot.joint_names, *robot.mimics)}
    return finish(robot, chain, {link: link for link in robot.link_names}, names, [])
