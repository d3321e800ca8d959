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
The engine (and torch) is imported by `PytorchKinematicsEngine.load` only.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import fkref
from fkref.model import JointType
from fkref.source import ModelSource

from .base import (
    FLOATING_BASE_COMPOSED,
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Engine,
    EngineModel,
    LoadFailed,
    compose_floating_base,
    ignored_mimics,
    names,
    one_line,
    require_joint_types,
)
from .findings import Finding, with_floating_base
from .tolerances import Tolerance

__all__ = ["PytorchKinematicsEngine"]

_UNSUPPORTED = PLANAR_AND_FLOATING


_PK = "pytorch-kinematics 0.10.0"
FINDINGS = (
    Finding("pytorch-kinematics", "edge/floating_then_mimic", "unsupported", "floating joints are not supported", _PK,
            message="floating"),
    *with_floating_base(
        Finding(
            "pytorch-kinematics", "edge/axes", "disagree",
            "a missing <axis> defaults to (0, 0, 1), not the specification's (1, 0, 0)",
            _PK, links=("l4", "l5"),
        )
    ),
    *with_floating_base(
        Finding("pytorch-kinematics", "edge/floating_inside", "unsupported", "floating joints are not supported", _PK,
                message="floating")
    ),
    *with_floating_base(
        Finding("pytorch-kinematics", "edge/planar_tilted", "unsupported", "planar joints are not supported", _PK,
                message="planar")
    ),
    Finding(
        "pytorch-kinematics", "edge/kinpy_link_origin", "disagree",
        "its parser reads an <origin> directly under <link> (not part of URDF; urdfdom ignores it) and moves that "
        "link and its children by it", _PK, links=("offset_link", "tip"),
    ),
    Finding(
        "pytorch-kinematics", "icub", "load_failed",
        "its parser rejects a <material><texture> without a filename", _PK, message="texture",
    ),
    Finding(
        "pytorch-kinematics", "icub_reduced", "load_failed",
        "its parser rejects a <material><texture> without a filename", _PK, message="texture",
    ),
    Finding(
        "pytorch-kinematics", "pr2", "load_failed",
        "its parser fails on a <transmission> it does not know (pr2_mechanism_model)", _PK, message="transmission",
    ),
    Finding(
        "pytorch-kinematics", "romeo_laas_small", "load_failed",
        "its parser rejects a <material><texture> without filename", _PK, message="texture",
    ),
    Finding(
        "pytorch-kinematics", "quadrotor_base", "load_failed",
        "a URDF with no joint at all crashes its parser (UnboundLocalError)", _PK, message="UnboundLocalError",
    ),
)


@dataclass
class PytorchKinematicsModel(EngineModel):
    chain: Any = None  # pytorch_kinematics.Chain
    joint_order: list[str] = field(default_factory=list)
    frame_names: list[str] = field(default_factory=list)

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import torch

        th = np.zeros((batch_size, len(self.joint_order)))
        for i, name in enumerate(self.joint_order):
            th[:, i] = values[name][:, 0]
        with torch.no_grad():
            out = self.chain.forward_kinematics(torch.from_numpy(th), frame_indices=None)
        poses = {name: out[name].get_matrix().numpy().astype(np.float64) for name in self.frame_names}
        return compose_floating_base(self.robot, values, poses)


class PytorchKinematicsEngine(Engine):
    name = "pytorch-kinematics"
    distribution = "pytorch-kinematics"
    module = "pytorch_kinematics"
    extra = "pytorch-kinematics"
    findings = FINDINGS
    # Its joint origins are built in float32 at parse time (even after .to(float64)):
    # measured up to 3e-7 m and 5e-7 rad on example-robot-data; float32 epsilon is 1.2e-7.
    # A float32 rotation (e.g. sin(pi) = -8.7e-8) moves a point 115 m away by 1e-5 m, so
    # the position bound also grows with distance: 1e-6 m per m, 8 float32 epsilons.
    tolerance = Tolerance(
        1e-5, 1e-5, "joint origins built in float32 (eps 1.2e-7): measured up to 5e-7", position_relative=1e-6
    )
    # Its random models leave out planar and floating joints (unsupported) and missing
    # axes (+z there: edge/axes).
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS),
        missing_axes=False,
    )
    driven = "`build_chain_from_urdf(...).to(float64)`, batched `forward_kinematics`"
    adapts = "mimic joints driven by the adapter, floating base composed"

    def notes(self, robot: fkref.Robot) -> list[str]:
        missing_axis = [j.name for j in robot.joints if j.type.has_axis and j.axis_written is None]
        lacking = [j.name for j in robot.joints if j.type in _UNSUPPORTED]
        notes = []
        if missing_axis:
            notes.append(f"reads the missing <axis> of {names(missing_axis)} as +z, not the specification's +x")
        notes += ignored_mimics(robot)
        if lacking:
            notes.append(f"does not support planar or floating joints ({names(lacking)})")
        if not robot.joints:
            notes.append("crashes on a URDF with no joint at all")
        notes.append("builds joint origins in float32: expect errors around 1e-7 m")
        return notes

    def load(self, robot: fkref.Robot, source: ModelSource) -> PytorchKinematicsModel:
        require_joint_types(robot, self.name, _UNSUPPORTED)
        import pytorch_kinematics as pk
        import torch

        urdf = source.text
        try:
            chain = pk.build_chain_from_urdf(urdf.encode("utf-8")).to(dtype=torch.float64)
            joint_order = list(chain.get_joint_parameter_names())
            frames = set(chain.get_frame_names(exclude_fixed=False))
        except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        adaptations = []
        if robot.mimics:
            adaptations.append(MIMIC_DRIVEN)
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
