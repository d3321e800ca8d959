"""pytorch-kinematics: ``build_chain_from_urdf``, batched ``forward_kinematics`` in float64.

How it is driven, and why:
- the chain is moved to float64 with ``.to(dtype=torch.float64)``; its joint origins
  were built in float32 at parse time, so it is off by about 1e-8 m on real robots:
  that is the engine's precision, and its tolerance says so;
- mimic joints are parsed but not followed: they are ordinary joint parameters, and
  the adapter drives them;
- it has no floating base: the adapter composes the base pose onto its link poses.
Not adapted, so measured: a missing ``<axis>`` defaults to (0, 0, 1) there, not the
specification's (1, 0, 0). Unsupported: planar and floating joints.
"""

from __future__ import annotations

import importlib.metadata
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import pytorch_kinematics as pk
import torch

import fkref
from fkref.model import JointType

from .base import (
    FLOATING_BASE_COMPOSED,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Unsupported,
    compose_floating_base,
    one_line,
)

__all__ = ["PytorchKinematicsEngine"]

_UNSUPPORTED = (JointType.PLANAR, JointType.FLOATING)


@dataclass
class PytorchKinematicsModel(EngineModel):
    chain: pk.Chain = None
    joint_order: list[str] = field(default_factory=list)
    frame_names: list[str] = field(default_factory=list)

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        th = np.zeros((batch_size, len(self.joint_order)))
        for i, name in enumerate(self.joint_order):
            th[:, i] = values[name][:, 0]
        with torch.no_grad():
            out = self.chain.forward_kinematics(torch.from_numpy(th), frame_indices=None)
        poses = {name: out[name].get_matrix().numpy().astype(np.float64) for name in self.frame_names}
        return compose_floating_base(self.robot, values, poses)


class PytorchKinematicsEngine(Engine):
    name = "pytorch-kinematics"

    def version(self) -> str:
        return importlib.metadata.version("pytorch-kinematics")

    def load(self, robot: fkref.Robot, urdf: str) -> PytorchKinematicsModel:
        lacking = sorted({j.type.value for j in robot.joints if j.type in _UNSUPPORTED})
        if lacking:
            raise Unsupported(f"{' and '.join(lacking)} joints are not supported by pytorch-kinematics")
        try:
            chain = pk.build_chain_from_urdf(urdf.encode("utf-8")).to(dtype=torch.float64)
            joint_order = list(chain.get_joint_parameter_names())
            frames = set(chain.get_frame_names(exclude_fixed=False))
        except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        adaptations = []
        if robot.mimics:
            adaptations.append(Adaptation("mimic_driven_by_adapter", "mimic joints driven by the adapter"))
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_COMPOSED)
        unknown = [n for n in joint_order if n not in robot.joint_names and n not in robot.mimics]
        if unknown:
            raise LoadFailed(f"pytorch-kinematics chain has joints fkref does not know: {unknown[:5]}")
        frame_names = [link for link in robot.link_names if link in frames]
        missing = {link: "no frame of that name in the chain" for link in robot.link_names if link not in frames}
        return PytorchKinematicsModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            chain=chain,
            joint_order=joint_order,
            frame_names=frame_names,
        )
