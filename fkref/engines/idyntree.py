"""iDynTree: URDF through its own parser (``ModelLoader``), FK by ``KinDynComputations``.

How it is driven, and why:
- ``ModelLoader().loadModelFromString(urdf)`` (the full model, no joint lumping), then
  ``KinDynComputations.loadRobotModel`` and ``setFloatingBase(root link)``; per pose,
  ``setRobotState(world_H_base, s, 0, 0, gravity)`` and ``getWorldTransform`` of every
  URDF link, looked up by frame index;
- its parser turns a "fake link" (massless leaf attached by a fixed joint) into an
  additional frame of its neighbour, the URDF root included; a frame and a link are
  both named frames of ``getWorldTransform``, and ``setFloatingBase`` takes a frame
  too (its ``world_H_base`` is then that frame's pose), so nothing is adapted there;
- fixed base: ``world_H_base`` is the identity; floating base: iDynTree's own free
  floating base, ``world_H_base`` built with its ``Rotation.RotationFromQuaternion``
  (w, x, y, z; the quaternion normalized first, as the canonical configuration says);
- continuous joints are one-DOF revolute joints (angle, no wrap); joint positions are in
  iDynTree's DOF order, mapped by joint name (``getDOFsOffset``);
- its parser ignores ``<mimic>``: a mimic joint is an ordinary DOF there, and the
  adapter drives it with the value fkref computes from its master;
- link Jacobians are ``getFrameFreeFloatingJacobian(frame index)`` per pose and link,
  ``(6, 6 + n)`` with rows ``[linear; angular]`` as fkref's, after
  ``setFrameVelocityRepresentation``: MIXED is "world_aligned", BODY_FIXED "local",
  INERTIAL_FIXED "world". Its first 6 columns are the base's velocity, in the same
  representation: a fixed base drops them (`FIXED_BASE_COLUMNS_DROPPED`); a floating
  base maps them to fkref's (the root's origin velocity and angular velocity in world
  axes) from the base pose the adapter set (`BASE_COLUMNS_MAPPED`). The joint columns
  are mapped by DOF offset, mimic joints (ordinary DOFs here) folded into their masters'
  (`MIMIC_COLUMNS_FOLDED`);
- the centre of mass is ``getCenterOfMassPosition`` and ``getCenterOfMassJacobian``
  (``(3, 6 + n)``, its base columns in MIXED, columns mapped as above);
- a value returned by ``toNumPy`` is a view of the iDynTree object's memory: the object
  is kept alive until it is copied;
- its parser rejects planar and floating joints (and then still reports success,
  with an empty model): they are unsupported; its messages go to stderr, which the
  adapter captures while loading to condense into the reason.
The engine is imported by `IdyntreeEngine.load` only.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    COM_ENTRIES,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    Unsupported,
    column_map,
    ignored_mimics,
    one_line,
)
from fkref.engines.findings import load_findings
from fkref.kinematics.jacobian import FRAMES
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import normalize_quaternion, quat_wxyz_to_matrix

__all__ = ["IdyntreeEngine"]

FINDINGS = load_findings(Path(__file__).with_suffix(".findings.toml"), "idyntree")
_NOT_SUPPORTED = FINDINGS["NOT_SUPPORTED"].message  # its parser's message for a joint type it lacks
# fkref's Jacobian frames as iDynTree's frame velocity representations.
_REPRESENTATIONS = {
    "world_aligned": "MIXED_REPRESENTATION",
    "local": "BODY_FIXED_REPRESENTATION",
    "world": "INERTIAL_FIXED_REPRESENTATION",
}
FIXED_BASE_COLUMNS_DROPPED = Adaptation(
    "base_columns_dropped", "fixed base: the 6 base columns of iDynTree's free-floating Jacobians dropped"
)
BASE_COLUMNS_MAPPED = Adaptation(
    "base_velocity_mapped",
    "floating base: iDynTree's base velocity (in the frame's representation: body-fixed, or the twist at the world "
    "origin) mapped to the root's origin and angular velocity in world axes",
)


def _skew(p: np.ndarray) -> np.ndarray:
    """``(B, 3)`` -> ``(B, 3, 3)``: ``_skew(p) @ w == p x w``."""
    S = np.zeros(p.shape[:-1] + (3, 3))
    S[..., 0, 1], S[..., 0, 2], S[..., 1, 2] = -p[..., 2], p[..., 1], -p[..., 0]
    S[..., 1, 0], S[..., 2, 0], S[..., 2, 1] = p[..., 2], -p[..., 1], p[..., 0]
    return S


@contextlib.contextmanager
def _captured_stderr() -> Iterator[list[str]]:
    """What iDynTree's C++ reporter writes to file descriptor 2, as lines."""
    lines: list[str] = []
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield lines
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            lines.extend(tmp.read().decode("utf-8", "replace").splitlines())


def _errors(lines: list[str]) -> list[str]:
    return [line for line in lines if line.startswith("[ERROR]")]


@dataclass
class IdyntreeModel(EngineModel):
    kindyn: Any = None  # idyntree KinDynComputations
    n_dofs: int = 0
    offsets: list[tuple[str, int]] = field(default_factory=list)  # (URDF joint, DOF index)
    frames: list[tuple[str, int]] = field(default_factory=list)  # (URDF link, frame index)

    # (n_dofs, nv): fkref's velocity columns from iDynTree's DOFs (its columns 6 on),
    # ``J_fkref = J_idyntree[:, 6:] @ columns``, plus the base's (`_base_columns`).
    columns: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))

    def _states(self, values: Mapping[str, np.ndarray], batch_size: int) -> Iterator[int]:
        """Sets each pose's state in turn, yielding its index."""
        import idyntree.bindings as idt

        s = np.zeros((batch_size, self.n_dofs))
        for name, i in self.offsets:
            s[:, i] = values[name][:, 0]
        world_H_base: list[Any]
        if self.robot.floating_base:
            v = values[self.robot.floating_base]
            quat = normalize_quaternion(v[:, 3:7])
            world_H_base = [
                idt.Transform(idt.Rotation.RotationFromQuaternion(quat[b]), idt.Position(*v[b, :3]))
                for b in range(batch_size)
            ]
        else:
            world_H_base = [idt.Transform.Identity()] * batch_size
        zero_s, zero_twist, gravity = np.zeros(self.n_dofs), np.zeros(6), np.array([0.0, 0.0, -9.81])
        kd = self.kindyn
        for b in range(batch_size):
            if not kd.setRobotState(world_H_base[b], s[b], zero_twist, zero_s, gravity):
                raise RuntimeError("KinDynComputations.setRobotState returned false")
            yield b

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        out = {link: np.empty((batch_size, 4, 4)) for link, _ in self.frames}
        kd = self.kindyn
        for b in self._states(values, batch_size):
            for link, idx in self.frames:
                H = kd.getWorldTransform(idx).asHomogeneousTransform()  # kept alive while toNumPy's view is read
                out[link][b] = H.toNumPy()
        return out

    def _base_columns(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> np.ndarray | None:
        """``(B, 6, 6)`` taking fkref's floating-base velocity (origin velocity, angular
        velocity, both in world axes) to iDynTree's base velocity in ``frame``'s
        representation (None without a floating base): MIXED is fkref's; BODY_FIXED is
        both in the base's axes; INERTIAL_FIXED is the twist at the world origin."""
        if not self.robot.floating_base:
            return None
        v = values[self.robot.floating_base]
        M = np.tile(np.eye(6), (batch_size, 1, 1))
        if frame == "local":
            Rt = np.swapaxes(quat_wxyz_to_matrix(normalize_quaternion(v[:, 3:7])), -1, -2)
            M[:, :3, :3] = M[:, 3:, 3:] = Rt
        elif frame == "world":  # v_O = v_p - w x p = v_p + p x w
            M[:, :3, 3:] = _skew(v[:, :3])
        return M

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        import idyntree.bindings as idt

        kd = self.kindyn
        if not kd.setFrameVelocityRepresentation(getattr(idt, _REPRESENTATIONS[frame])):
            raise RuntimeError("KinDynComputations.setFrameVelocityRepresentation returned false")
        base = self._base_columns(values, batch_size, frame)
        out = {link: np.empty((batch_size, 6, self.robot.nv)) for link, _ in self.frames}
        J = idt.MatrixDynSize(6, 6 + self.n_dofs)
        for b in self._states(values, batch_size):
            for link, idx in self.frames:
                if not kd.getFrameFreeFloatingJacobian(idx, J):
                    raise RuntimeError(f"KinDynComputations.getFrameFreeFloatingJacobian({link!r}) returned false")
                out[link][b] = self._columns(J.toNumPy(), base, b)
        return out

    def _columns(self, J: np.ndarray, base: np.ndarray | None, b: int) -> np.ndarray:
        """iDynTree's ``(rows, 6 + n)`` free-floating Jacobian as fkref's ``(rows, nv)``:
        joint columns mapped, base columns mapped (floating base) or dropped (fixed)."""
        out = J[:, 6:] @ self.columns
        if base is not None:
            out[:, :6] += J[:, :6] @ base[b]
        return out

    def center_of_mass(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import idyntree.bindings as idt

        kd = self.kindyn
        # Its COM Jacobian's base columns follow the representation: MIXED's is fkref's.
        if not kd.setFrameVelocityRepresentation(idt.MIXED_REPRESENTATION):
            raise RuntimeError("KinDynComputations.setFrameVelocityRepresentation returned false")
        base = self._base_columns(values, batch_size, "world_aligned")
        com, jac = np.empty((batch_size, 3)), np.empty((batch_size, 3, self.robot.nv))
        J = idt.MatrixDynSize(3, 6 + self.n_dofs)
        for b in self._states(values, batch_size):
            position = kd.getCenterOfMassPosition()  # kept alive: toNumPy is a view of its memory
            com[b] = position.toNumPy()
            if not kd.getCenterOfMassJacobian(J):
                raise RuntimeError("KinDynComputations.getCenterOfMassJacobian returned false")
            jac[b] = self._columns(J.toNumPy(), base, b)
        return {"com": com, "com_jacobian": jac}


class IdyntreeEngine(Engine):
    name = "idyntree"
    distribution = "idyntree"
    module = "idyntree"
    imports = ("idyntree.bindings",)
    extra = "idyntree"
    findings = FINDINGS.corpus
    findings_outside_corpus = FINDINGS.outside_corpus
    # Double precision throughout (FLOAT64, the default tolerance).
    # Its parser rejects planar and floating joints itself (with its own message, a finding).
    # Its random models keep links within metres of the base: its centre-of-mass Jacobian
    # loses digits far out (COM_JACOBIAN_FAR_FROM_BASE, findings.toml).
    support = Support(lacks=PLANAR_AND_FLOATING, checked=False, then="; its loader then reports success with an empty "
                      "model", far_links=False)
    driven = ("`ModelLoader.loadModelFromString`, `KinDynComputations`: `setFloatingBase(root)`, `setRobotState`, "
              "`getWorldTransform` per link frame; `getFrameFreeFloatingJacobian` in MIXED / BODY_FIXED / "
              "INERTIAL_FIXED, `getCenterOfMassPosition`, `getCenterOfMassJacobian`")
    adapts = ("mimic joints driven by the adapter; Jacobian base columns dropped (fixed base) or mapped to world "
              "axes (floating), mimic columns folded")
    jacobians = ("world_aligned, local, world: `getFrameFreeFloatingJacobian` in MIXED, BODY_FIXED, "
                 "INERTIAL_FIXED; base columns dropped (fixed base) or mapped per representation, mimic columns folded")
    center_of_mass = "`getCenterOfMassPosition`, `getCenterOfMassJacobian` (MIXED)"

    def notes(self, robot: Robot) -> list[str]:
        notes = self.support.notes(robot, self.formats)
        notes += ignored_mimics(robot)
        return notes

    def load(self, robot: Robot, source: ModelSource) -> IdyntreeModel:
        import idyntree.bindings as idt

        with _captured_stderr() as log:
            loader = idt.ModelLoader()
            ok = loader.loadModelFromString(source.text, "urdf")
            model = loader.model() if ok else None
        unsupported = [line for line in log if _NOT_SUPPORTED in line]
        if unsupported:
            raise Unsupported(one_line(unsupported[0]))
        if not ok or model is None or model.getNrOfLinks() == 0:
            raise LoadFailed(one_line(" ".join(_errors(log)) or "ModelLoader.loadModelFromString failed"))
        with _captured_stderr() as log:
            kindyn = idt.KinDynComputations()
            ok = kindyn.loadRobotModel(model) and kindyn.setFloatingBase(robot.root_link)
        if not ok:
            raise LoadFailed(one_line(" ".join(_errors(log)) or "KinDynComputations could not take the model"))
        model = kindyn.model()
        offsets = []
        for j in robot.joints:
            if j.type is JointType.FIXED:
                continue
            if not model.isJointNameUsed(j.name):
                raise LoadFailed(f"iDynTree's model has no joint {j.name!r}")
            joint = model.getJoint(model.getJointIndex(j.name))
            if joint.getNrOfDOFs() != 1:
                raise LoadFailed(f"iDynTree's joint {j.name!r} has {joint.getNrOfDOFs()} DOFs, expected 1")
            offsets.append((j.name, joint.getDOFsOffset()))
        frames = [(link, model.getFrameIndex(link)) for link in robot.link_names if model.isFrameNameUsed(link)]
        missing = {link: "no frame of that name in iDynTree's model" for link in robot.link_names
                   if not model.isFrameNameUsed(link)}
        adaptations = []
        if robot.mimics:
            adaptations += [MIMIC_DRIVEN, MIMIC_COLUMNS_FOLDED]
        adaptations.append(FIXED_BASE_COLUMNS_DROPPED if not robot.floating_base else BASE_COLUMNS_MAPPED)
        n_dofs = model.getNrOfDOFs()
        return IdyntreeModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            kindyn=kindyn,
            n_dofs=n_dofs,
            offsets=offsets,
            frames=frames,
            columns=column_map(robot, dict(offsets), n_dofs),
            jacobian_frames=FRAMES,
            com_entries=COM_ENTRIES,
        )
