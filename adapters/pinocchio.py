"""Pinocchio (``pin``): URDF through its own urdfdom parser, FK per pose from Python.

How it is driven, and why:
- fixed joints become frames, so link poses are the BODY frames of
  ``framesForwardKinematics`` (``data.oMf``);
- continuous joints take ``(cos, sin)`` and planar joints ``(x, y, cos, sin)``, so
  ``nq != nv``; a floating base (and a floating joint) is a free flyer whose quaternion
  is stored ``(x, y, z, w)``;
- mimic joints follow their master only with ``mimic=True``; where that fails to build
  (chains of mimics, romeo.urdf), the model is built without it and the adapter drives
  the mimic joints itself, recorded as an adaptation.
Not adapted, so measured: ``JointModelPlanar`` ignores the URDF axis (normal always z).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

import fkref
from fkref.model import JointType
from fkref.spatial import normalize_quaternion

from .base import Adaptation, Engine, EngineModel, LoadFailed, one_line

__all__ = ["PinocchioEngine"]


def _xyzw(wxyz: np.ndarray) -> np.ndarray:
    q = normalize_quaternion(wxyz)  # Pinocchio needs unit quaternions
    return q[:, [1, 2, 3, 0]]


@dataclass
class PinocchioModel(EngineModel):
    model: pin.Model = None
    data: pin.Data = None
    # (joint name, canonical type, first index in Pinocchio's q) for every joint we set.
    slots: list[tuple[str, JointType, int]] = field(default_factory=list)
    frame_ids: dict[str, int] = field(default_factory=dict)

    def to_engine(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """Canonical values to Pinocchio configurations, ``(B, model.nq)``."""
        q = np.tile(pin.neutral(self.model), (batch_size, 1))
        for name, kind, i in self.slots:
            v = values[name]
            if kind in (JointType.REVOLUTE, JointType.PRISMATIC):
                q[:, i] = v[:, 0]
            elif kind is JointType.CONTINUOUS:
                q[:, i], q[:, i + 1] = np.cos(v[:, 0]), np.sin(v[:, 0])
            elif kind is JointType.PLANAR:
                q[:, i : i + 2] = v[:, :2]
                q[:, i + 2], q[:, i + 3] = np.cos(v[:, 2]), np.sin(v[:, 2])
            elif kind is JointType.FLOATING:
                q[:, i : i + 3] = v[:, :3]
                q[:, i + 3 : i + 7] = _xyzw(v[:, 3:7])
        return q

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        q = self.to_engine(values, batch_size)
        out = {name: np.empty((batch_size, 4, 4)) for name in self.frame_ids}
        items = list(self.frame_ids.items())
        for b in range(batch_size):
            pin.framesForwardKinematics(self.model, self.data, q[b])
            oMf = self.data.oMf
            for name, fid in items:
                out[name][b] = oMf[fid].homogeneous
        return out


class PinocchioEngine(Engine):
    name = "pinocchio"

    def version(self) -> str:
        return pin.__version__

    def _build(self, robot: fkref.Robot, urdf: str, mimic: bool) -> pin.Model:
        if robot.floating_base:
            return pin.buildModelFromXML(urdf, pin.JointModelFreeFlyer(), robot.floating_base, mimic)
        return pin.buildModelFromXML(urdf, mimic)

    def load(self, robot: fkref.Robot, urdf: str) -> PinocchioModel:
        adaptations = []
        driven = {}  # joints the adapter sets: independent ones, and mimics if we drive them
        try:
            model = self._build(robot, urdf, mimic=bool(robot.mimics))
            driven = dict.fromkeys(robot.joint_names)
        except Exception as exc:  # noqa: BLE001 - Pinocchio raises ValueError/RuntimeError/...
            if not robot.mimics:
                raise LoadFailed(one_line(exc)) from None
            try:
                model = self._build(robot, urdf, mimic=False)
            except Exception as exc2:  # noqa: BLE001
                raise LoadFailed(one_line(exc2)) from None
            adaptations.append(
                Adaptation(
                    "mimic_driven_by_adapter",
                    f"mimic joints driven by the adapter (Pinocchio's mimic=True failed: {one_line(exc, 120)})",
                )
            )
            driven = dict.fromkeys(robot.joint_names + tuple(robot.mimics))
        types = {j.name: j.type for j in robot.joints}
        if robot.floating_base:
            types[robot.floating_base] = JointType.FLOATING
        slots = []
        for name in driven:
            if not model.existJointName(name):
                raise LoadFailed(f"Pinocchio model has no joint {name!r}")
            joint = model.joints[model.getJointId(name)]
            slots.append((name, types[name], joint.idx_q))
        frame_ids, missing = {}, {}
        for link in robot.link_names:
            if model.existFrame(link, pin.FrameType.BODY):
                frame_ids[link] = model.getFrameId(link, pin.FrameType.BODY)
            else:
                missing[link] = "no BODY frame of that name in the Pinocchio model"
        return PinocchioModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            model=model,
            data=model.createData(),
            slots=slots,
            frame_ids=frame_ids,
        )
