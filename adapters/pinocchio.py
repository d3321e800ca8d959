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
The engine is imported by `PinocchioEngine.load` only.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import fkref
from fkref.model import JointType
from fkref.source import ModelSource
from fkref.spatial import normalize_quaternion

from .base import Adaptation, Engine, EngineModel, LoadFailed, mimic_chains, names, one_line
from .findings import Finding, with_floating_base

__all__ = ["PinocchioEngine"]


def _xyzw(wxyz: np.ndarray) -> np.ndarray:
    q = normalize_quaternion(wxyz)  # Pinocchio needs unit quaternions
    return q[:, [1, 2, 3, 0]]


_PIN = "pin 4.1.0"
FINDINGS = (
    *with_floating_base(
        Finding(
            "pinocchio", "edge/planar_tilted", "disagree",
            "JointModelPlanar ignores the URDF axis: the plane's normal is always z", _PIN,
            links=("slider", "arm"),
        )
    ),
    Finding(
        "pinocchio", "edge/mimic_continuous", "disagree",
        "a mimic of a continuous joint sees the master's angle only modulo 2 pi (stored as cos, sin), "
        "so with a non-integer multiplier the follower is wrong beyond +-pi", _PIN, links=("follower",),
    ),
)


# Found by the Jacobian cross-check (tests/test_jacobian_pinocchio.py reproduces it in a
# child process): not an FK finding, so outside the corpus's FK cases.
NO_DOF_JACOBIAN = Finding(
    "pinocchio", "edge/no_moving_joint", "outside_corpus",
    "getFrameJacobian crashes the process (SIGSEGV) on a model without a degree of freedom (nv = 0); the URDF "
    "is valid and its Jacobian is the empty 6 x 0 matrix", _PIN,
)


@dataclass
class PinocchioModel(EngineModel):
    model: Any = None  # pinocchio.Model
    data: Any = None  # pinocchio.Data
    # (joint name, canonical type, first index in Pinocchio's q) for every joint we set.
    slots: list[tuple[str, JointType, int]] = field(default_factory=list)
    frame_ids: dict[str, int] = field(default_factory=dict)

    def to_engine(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """Canonical values to Pinocchio configurations, ``(B, model.nq)``."""
        import pinocchio as pin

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
        import pinocchio as pin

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
    distribution = "pin"
    module = "pinocchio"
    extra = "pinocchio"
    findings = FINDINGS
    findings_outside_corpus = (NO_DOF_JACOBIAN,)
    # Its random models leave out planar joints (JointModelPlanar ignores the axis:
    # edge/planar_tilted) and mimics of continuous joints (edge/mimic_continuous).
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS, JointType.FLOATING),
        mimic_of_continuous=False,
    )
    driven = ("`buildModelFromXML`, `framesForwardKinematics`, BODY frames; continuous as (cos, sin), free flyer "
              "quaternion (x, y, z, w)")
    adapts = "`mimic=True`; where it fails, mimic joints driven by the adapter"

    def _build(self, robot: fkref.Robot, urdf: str, mimic: bool) -> Any:
        import pinocchio as pin

        if robot.floating_base:
            return pin.buildModelFromXML(urdf, pin.JointModelFreeFlyer(), robot.floating_base, mimic)
        return pin.buildModelFromXML(urdf, mimic)

    def notes(self, robot: fkref.Robot) -> list[str]:
        joints = {j.name: j for j in robot.joints}
        mimics = sorted(robot.mimics)
        chains = mimic_chains(robot)
        siblings_first = [
            n for n in mimics
            if joints[n].mimic.joint in joints and joints[joints[n].mimic.joint].parent == joints[n].parent  # type: ignore[union-attr]
            and n < joints[n].mimic.joint  # type: ignore[union-attr]
        ]
        continuous_masters = [
            n for n in mimics
            if joints[robot.mimics[n].master].type is JointType.CONTINUOUS
            and robot.mimics[n].multiplier != round(robot.mimics[n].multiplier)
        ]
        planar_tilted = [j.name for j in robot.joints if j.type is JointType.PLANAR and j.axis != (0.0, 0.0, 1.0)]
        notes = []
        if mimics:
            notes.append(f"by default (mimic=False) treats {len(mimics)} mimic joint(s) as independent ({names(mimics)})")
        if chains:
            notes.append(f"mimic=True fails on chains of mimics ({names(chains)}); the adapter drives them itself")
        if siblings_first:
            notes.append(f"mimic=True fails where a mimic joint's name sorts before its master's ({names(siblings_first)})")
        if continuous_masters:
            notes.append(f"with mimic=True, {names(continuous_masters)} turn wrongly beyond +-pi (continuous master "
                         "stored as cos, sin; non-integer multiplier)")
        if planar_tilted:
            notes.append(f"ignores the axis of planar joints {names(planar_tilted)} (its plane normal is always z)")
        return notes

    def load(self, robot: fkref.Robot, source: ModelSource) -> PinocchioModel:
        import pinocchio as pin

        urdf = source.text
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
