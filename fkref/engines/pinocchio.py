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
Jacobians: ``computeJointJacobians`` then ``getFrameJacobian`` of every BODY frame in
its three reference frames (LOCAL, LOCAL_WORLD_ALIGNED, WORLD are fkref's "local",
"world_aligned", "world"); the centre of mass: ``centerOfMass`` and
``jacobianCenterOfMass``. Velocity coordinates are mapped to fkref's: a free flyer's
velocity is in the body's own frame (fkref's: the joint frame's axes, the world's for
the floating base), a planar joint's ``(vx, vy)`` in the rotated child frame, and with
``mimic=False`` the mimic joints' own columns are folded into their masters'.
Not adapted, so measured: ``JointModelPlanar`` ignores the URDF axis (normal always z);
``getFrameJacobian`` crashes on a model without a degree of freedom, so the harness
never asks an engine for a Jacobian with no column (``nv = 0``).
The engine is imported by `PinocchioEngine.load` only.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    COM_ENTRIES,
    MIMIC_COLUMNS_FOLDED,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    column_map,
    mimic_chains,
    names,
    one_line,
)
from fkref.engines.findings import load_findings
from fkref.model.elements import JointType
from fkref.model.joints import JOINT_KINDS
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import normalize_quaternion, quat_wxyz_to_matrix

__all__ = ["PinocchioEngine"]


def _xyzw(wxyz: np.ndarray) -> np.ndarray:
    q = normalize_quaternion(wxyz)  # Pinocchio needs unit quaternions
    return q[:, [1, 2, 3, 0]]


FINDINGS = load_findings(Path(__file__).with_suffix(".findings.toml"), "pinocchio")
# tests/engines/test_jacobian_pinocchio.py reproduces it.
NO_DOF_JACOBIAN = FINDINGS["NO_DOF_JACOBIAN"]


@dataclass
class PinocchioModel(EngineModel):
    model: Any = None  # pinocchio.Model
    data: Any = None  # pinocchio.Data
    # (joint name, canonical type, first index in Pinocchio's q) for every joint we set.
    slots: list[tuple[str, JointType, int]] = field(default_factory=list)
    frame_ids: dict[str, int] = field(default_factory=dict)
    # J_fkref = J_pinocchio @ M: the pose-independent part of the velocity map.
    velocity_map: np.ndarray | None = None
    # (canonical type, first column in Pinocchio's v, first fkref column) of free flyers and
    # planar joints, whose velocity coordinates are in a moving frame.
    moving_velocities: list[tuple[str, JointType, int, int]] = field(default_factory=list)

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


    def _velocity_maps(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """``(B, nv_pinocchio, nv)``: J_fkref = J_pinocchio @ M per pose."""
        assert self.velocity_map is not None
        M = np.tile(self.velocity_map, (batch_size, 1, 1))
        for name, kind, iv, col in self.moving_velocities:
            v = values[name]
            if kind is JointType.FLOATING:  # v_pin = (R^T v, R^T w), R the child's rotation in the joint frame
                Rt = np.swapaxes(quat_wxyz_to_matrix(normalize_quaternion(v[:, 3:7])), -1, -2)
                M[:, iv : iv + 3, col : col + 3] = Rt
                M[:, iv + 3 : iv + 6, col + 3 : col + 6] = Rt
            else:  # planar: (vx, vy) in the child frame, turned by theta from the plane basis
                c, s = np.cos(v[:, 2]), np.sin(v[:, 2])
                M[:, iv, col], M[:, iv, col + 1] = c, s
                M[:, iv + 1, col], M[:, iv + 1, col + 1] = -s, c
                M[:, iv + 2, col + 2] = 1.0
        return M

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        import pinocchio as pin

        reference = getattr(pin.ReferenceFrame, _REFERENCE_FRAMES[frame])
        q = self.to_engine(values, batch_size)
        M = self._velocity_maps(values, batch_size)
        nv = self.model.nv
        out = {name: np.empty((batch_size, 6, nv)) for name in self.frame_ids}
        items = list(self.frame_ids.items())
        for b in range(batch_size):
            pin.computeJointJacobians(self.model, self.data, q[b])
            pin.updateFramePlacements(self.model, self.data)
            for name, fid in items:
                out[name][b] = np.reshape(pin.getFrameJacobian(self.model, self.data, fid, reference), (6, nv))
        return {name: J @ M for name, J in out.items()}

    def center_of_mass(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import pinocchio as pin

        q = self.to_engine(values, batch_size)
        com = np.empty((batch_size, 3))
        J = np.empty((batch_size, 3, self.model.nv))
        for b in range(batch_size):
            com[b] = pin.centerOfMass(self.model, self.data, q[b])
            J[b] = np.reshape(pin.jacobianCenterOfMass(self.model, self.data, q[b]), (3, self.model.nv))
        J = J @ self._velocity_maps(values, batch_size)
        # UNIVERSE_MASS_ADDED: the links fixed to the world weigh in, and do not move.
        fixed = self.model.inertias[0]
        moving = float(self.data.mass[0])
        if fixed.mass > 0.0:
            if moving == 0.0:  # nothing moves: Pinocchio's own COM is 0 / 0
                com, J = np.tile(np.asarray(fixed.lever), (batch_size, 1)), np.zeros_like(J)
            else:
                total = moving + fixed.mass
                com = (moving * com + fixed.mass * np.asarray(fixed.lever)) / total
                J = J * (moving / total)
        return {"com": com, "com_jacobian": J}


# fkref's Jacobian frames as Pinocchio's ReferenceFrame names.
_REFERENCE_FRAMES = {"local": "LOCAL", "world_aligned": "LOCAL_WORLD_ALIGNED", "world": "WORLD"}
FREE_FLYER_VELOCITY = Adaptation(
    "free_flyer_velocity_mapped", "free-flyer velocity columns mapped from the body frame to fkref's joint-frame axes"
)
PLANAR_VELOCITY = Adaptation(
    "planar_velocity_mapped", "planar (vx, vy) columns mapped from the child frame to the joint frame's plane basis"
)


# By design Pinocchio's centre of mass counts only the links in motion: a fixed base's
# root and the links welded to it (its "universe" body, model.inertias[0]) are left out
# (stack-of-tasks/pinocchio#1230); fkref's is the whole robot's, so the adapter adds them.
UNIVERSE_MASS_ADDED = Adaptation(
    "universe_mass_added", "the mass of the links fixed to the world (Pinocchio's universe body) added to its COM"
)


class PinocchioEngine(Engine):
    name = "pinocchio"
    distribution = "pin"
    module = "pinocchio"
    extra = "pinocchio"
    findings = FINDINGS.corpus
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out planar joints (JointModelPlanar ignores the axis:
    # edge/planar_tilted) and mimics of continuous joints (edge/mimic_continuous).
    support = Support(misreads=(JointType.PLANAR,), mimic_of_continuous=False)
    driven = ("`buildModelFromXML`, `framesForwardKinematics`, BODY frames; continuous as (cos, sin), free flyer "
              "quaternion (x, y, z, w)")
    adapts = "`mimic=True`; where it fails, mimic joints driven by the adapter"
    jacobians = ("world_aligned, local, world: `computeJointJacobians`, `getFrameJacobian` in LOCAL_WORLD_ALIGNED, "
                 "LOCAL, WORLD; free-flyer velocity from the body's axes, planar (vx, vy) from the child's, mimic "
                 "columns folded when the adapter drives mimics")
    center_of_mass = ("`centerOfMass`, `jacobianCenterOfMass`; the links fixed to the world (its universe body) "
                      "added, which it leaves out by design")

    def _build(self, robot: Robot, urdf: str, mimic: bool) -> Any:
        import pinocchio as pin

        if robot.floating_base:
            return pin.buildModelFromXML(urdf, pin.JointModelFreeFlyer(), robot.floating_base, mimic)
        return pin.buildModelFromXML(urdf, mimic)

    def notes(self, robot: Robot) -> list[str]:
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

    def load(self, robot: Robot, source: ModelSource) -> PinocchioModel:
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
        columns: dict[str, int] = {}
        moving: list[tuple[str, JointType, int, int]] = []
        for name in driven:
            joint = model.joints[model.getJointId(name)]
            if joint.nv == 0:  # Pinocchio's JointModelMimic: folded into its master by Pinocchio
                continue
            kind = types[name]
            if kind in (JointType.FLOATING, JointType.PLANAR):
                moving.append((name, kind, joint.idx_v, robot.velocity_names.index(JOINT_KINDS[kind].velocity_names(name)[0])))
            else:
                columns[name] = joint.idx_v
        velocity_map = column_map(robot, columns, model.nv)
        if any(name in robot.mimics for name in columns):
            adaptations.append(MIMIC_COLUMNS_FOLDED)
        if any(kind is JointType.FLOATING for _, kind, _, _ in moving):
            adaptations.append(FREE_FLYER_VELOCITY)
        if any(kind is JointType.PLANAR for _, kind, _, _ in moving):
            adaptations.append(PLANAR_VELOCITY)
        if model.inertias[0].mass > 0.0:
            adaptations.append(UNIVERSE_MASS_ADDED)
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
            jacobian_frames=tuple(_REFERENCE_FRAMES),
            com_entries=COM_ENTRIES,
            velocity_map=velocity_map,
            moving_velocities=moving,
        )
