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
from typing import Any

import numpy as np

import fkref
from fkref.model import JointType
from fkref.source import ModelSource
from fkref.spatial import normalize_quaternion

from .base import (
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Engine,
    EngineModel,
    LoadFailed,
    Unsupported,
    ignored_mimics,
    names,
    one_line,
)
from .findings import Finding, with_floating_base

__all__ = ["IdyntreeEngine"]

_UNSUPPORTED = PLANAR_AND_FLOATING
_NOT_SUPPORTED = "not currently supported by iDynTree"  # its parser's message for a joint type it lacks


_IDT = "idyntree 15.1.0"
FINDINGS = (
    Finding("idyntree", "edge/floating_then_mimic", "unsupported", "floating joints are not supported", _IDT,
            message=_NOT_SUPPORTED),
    *with_floating_base(
        Finding("idyntree", "edge/floating_inside", "unsupported", "floating joints are not supported", _IDT,
                message=_NOT_SUPPORTED)
    ),
    *with_floating_base(
        Finding("idyntree", "edge/planar_tilted", "unsupported", "planar joints are not supported", _IDT,
                message=_NOT_SUPPORTED)
    ),
)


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

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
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
        out = {link: np.empty((batch_size, 4, 4)) for link, _ in self.frames}
        kd = self.kindyn
        for b in range(batch_size):
            if not kd.setRobotState(world_H_base[b], s[b], zero_twist, zero_s, gravity):
                raise RuntimeError("KinDynComputations.setRobotState returned false")
            for link, idx in self.frames:
                out[link][b] = kd.getWorldTransform(idx).asHomogeneousTransform().toNumPy()
        return out


class IdyntreeEngine(Engine):
    name = "idyntree"
    distribution = "idyntree"
    module = "idyntree"
    extra = "idyntree"
    findings = FINDINGS
    # Double precision throughout (FLOAT64, the default tolerance).
    # Its random models leave out planar and floating joints (its parser rejects them).
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS),
    )
    driven = ("`ModelLoader.loadModelFromString`, `KinDynComputations`: `setFloatingBase(root)`, `setRobotState`, "
              "`getWorldTransform` per link frame")
    adapts = "mimic joints driven by the adapter"

    def notes(self, robot: fkref.Robot) -> list[str]:
        lacking = [j.name for j in robot.joints if j.type in _UNSUPPORTED]
        notes = []
        if lacking:
            notes.append(f"does not support planar or floating joints ({names(lacking)}); its loader then "
                         "reports success with an empty model")
        notes += ignored_mimics(robot)
        return notes

    def load(self, robot: fkref.Robot, source: ModelSource) -> IdyntreeModel:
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
            adaptations.append(MIMIC_DRIVEN)
        return IdyntreeModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            kindyn=kindyn,
            n_dofs=model.getNrOfDOFs(),
            offsets=offsets,
            frames=frames,
        )
