"""What every format's loader shares: `DrakeModel` (the loaded plant, driven and read),
Drake's parser and Finalize with their failures (`parse`, `finalize`), the root welded or
floating (`attach_root`), Drake's log collected (`drake_messages`), and `finish`, which
turns a loader's `Plan` into the `DrakeModel`."""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    COM_ENTRIES,
    MIMIC_COLUMNS_FOLDED,
    Adaptation,
    EngineModel,
    LoadFailed,
    Unsupported,
    column_map,
    one_line,
)
from fkref.kinematics.jacobian import FRAMES
from fkref.model.elements import JointType
from fkref.model.joints import JOINT_KINDS
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import normalize_quaternion, plane_basis

__all__ = [
    "BALL_RPY", "FLOATING_BASE_JOINT", "FREE_VELOCITY_SWAPPED", "ROOT_WELDED", "SPATIAL_ROWS_SWAPPED", "WORLD",
    "DrakeModel", "Plan", "attach_root", "drake_messages", "finalize", "finish", "from_path", "parse",
]

WORLD = "world"  # a URDF link of this name is Drake's world body
_LOGGER = "drake"  # pydrake sends Drake's (spdlog) messages to this Python logger
# Position suffixes of Drake's joints, in fkref's coordinate order.
_FREE_SUFFIXES = ("x", "y", "z", "qw", "qx", "qy", "qz")
_PLANAR_SUFFIXES = ("x", "y", "qz")
# Drake's spatial velocity (and Jacobian) rows are [angular; linear]: fkref's [linear; angular].
_LINEAR_FIRST = [3, 4, 5, 0, 1, 2]
SPATIAL_ROWS_SWAPPED = Adaptation(
    "spatial_rows_swapped", "Jacobian rows reordered from Drake's [angular; linear] to [linear; angular]"
)
FREE_VELOCITY_SWAPPED = Adaptation(
    "free_velocity_swapped", "floating-base velocity columns reordered from Drake's (w, v) to (v, w), both in world axes"
)
ROOT_WELDED = Adaptation("root_welded", "root link welded to the world (else a free body)")
FLOATING_BASE_JOINT = Adaptation(
    "floating_base_quaternion_joint", "floating base: a QuaternionFloatingJoint from the world to the root body"
)
BALL_RPY = Adaptation(
    "ball_rpy_positions", "ball joints' quaternions converted to the roll-pitch-yaw positions of Drake's BallRpyJoint"
)
_LOOPS = "form one or more loops"  # Finalize's message on a closed kinematic loop
_OBJ_ONLY = "only supports mesh files in .obj format"
_ASSERTION = "Failure at "  # how a failed DRAKE_DEMAND opens its message


class _Collect(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.DEBUG)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.messages.append(one_line(record.getMessage()))


@contextlib.contextmanager
def drake_messages() -> Iterator[list[str]]:
    """Drake's log messages while the block runs, kept off the terminal."""
    logger = logging.getLogger(_LOGGER)
    handler = _Collect()
    propagate, handlers = logger.propagate, logger.handlers[:]
    logger.handlers[:] = [handler]
    logger.propagate = False
    try:
        yield handler.messages
    finally:
        logger.handlers[:] = handlers
        logger.propagate = propagate


def _offsets(joint: Any, suffixes: tuple[str, ...]) -> list[int]:
    """Indices in the plant's q of ``joint``'s positions named by ``suffixes``, in that order."""
    start = joint.position_start()
    by_suffix = {joint.position_suffix(i): start + i for i in range(joint.num_positions())}
    missing = [s for s in suffixes if s not in by_suffix]
    if missing:
        raise LoadFailed(f"Drake joint {joint.name()!r} ({joint.type_name()}) has no positions {missing}: "
                         f"it has {sorted(by_suffix)}")
    return [by_suffix[s] for s in suffixes]


def _quaternions_to_rpy(q_wxyz: np.ndarray) -> np.ndarray:
    """``(B, 4)`` quaternions ``(qw, qx, qy, qz)`` as the roll-pitch-yaw angles ``(B, 3)`` of
    Drake's ``BallRpyJoint`` (``R = Rz(y) Ry(p) Rx(r)``), by Drake's own conversion."""
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.math import RollPitchYaw

    return np.array([RollPitchYaw(Quaternion(row)).vector() for row in normalize_quaternion(q_wxyz)]).reshape(-1, 3)


@dataclass
class DrakeModel(EngineModel):
    plant: Any = None  # pydrake.multibody.plant.MultibodyPlant
    context: Any = None  # its Context
    q0: np.ndarray = field(default_factory=lambda: np.zeros(0))  # the plant's default positions
    # (canonical joint name, type, indices in the plant's q in fkref's coordinate order
    # (a ball joint's: its roll, pitch, yaw), and for planar joints the (2, 2) map from
    # fkref's (x, y) to Drake's).
    slots: list[tuple[str, JointType, list[int], np.ndarray | None]] = field(default_factory=list)
    body_indices: dict[str, int] = field(default_factory=dict)  # link -> BodyIndex
    parser_warnings: list[str] = field(default_factory=list)  # what Drake logged while loading, one line each
    # (plant nv, robot.nv): fkref's velocity columns from Drake's, ``J_fkref = J_drake @ columns``.
    columns: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    # fkref joints Drake's model does not have (MJCF joints inside a <frame>, or in bodies
    # its parser dropped), with why: the adapter cannot drive them.
    missing_joints: dict[str, str] = field(default_factory=dict)

    def to_engine(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """Canonical values to the plant's generalized positions, ``(B, num_positions)``."""
        q = np.tile(self.q0, (batch_size, 1))
        for name, kind, idx, xy in self.slots:
            v = values[name]
            if kind is JointType.FLOATING:
                q[:, idx[:3]] = v[:, :3]
                q[:, idx[3:]] = normalize_quaternion(v[:, 3:7])  # Drake expects a unit quaternion
            elif kind is JointType.PLANAR:
                assert xy is not None
                q[:, idx[:2]] = v[:, :2] @ xy.T
                q[:, idx[2]] = v[:, 2]
            elif kind is JointType.BALL:
                q[:, idx] = _quaternions_to_rpy(v)
            else:
                q[:, idx[0]] = v[:, 0]
        return q

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        q = self.to_engine(values, batch_size)
        plant, context = self.plant, self.context
        port = plant.get_body_poses_output_port()
        items = list(self.body_indices.items())
        out = {name: np.empty((batch_size, 4, 4)) for name in self.body_indices}
        for b in range(batch_size):
            plant.SetPositions(context, q[b])
            X_WB = port.Eval(context)  # one RigidTransform per body, by BodyIndex
            for name, i in items:
                out[name][b] = X_WB[i].GetAsMatrix4()
        return out

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        from pydrake.multibody.tree import BodyIndex, JacobianWrtVariable

        q = self.to_engine(values, batch_size)
        plant, context = self.plant, self.context
        world = plant.world_frame()
        frames = [(name, plant.get_body(BodyIndex(i)).body_frame()) for name, i in self.body_indices.items()]
        out = {name: np.empty((batch_size, 6, self.robot.nv)) for name in self.body_indices}
        origin = np.zeros((3, 1))
        kV = JacobianWrtVariable.kV
        for b in range(batch_size):
            plant.SetPositions(context, q[b])
            for name, body in frames:
                if frame == "world":
                    # The body-fixed point passing through the world origin (Drake's point Bp
                    # is given in B): its velocity is the spatial twist's linear part.
                    point = plant.CalcPointsPositions(context, world, origin, body)
                    J = plant.CalcJacobianSpatialVelocity(context, kV, body, point, world, world)
                else:
                    J = plant.CalcJacobianSpatialVelocity(context, kV, body, origin, world,
                                                          body if frame == "local" else world)
                out[name][b] = J[_LINEAR_FIRST] @ self.columns
        return out

    def center_of_mass(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        from pydrake.multibody.tree import JacobianWrtVariable

        q = self.to_engine(values, batch_size)
        plant, context = self.plant, self.context
        world = plant.world_frame()
        com, jac = np.empty((batch_size, 3)), np.empty((batch_size, 3, self.robot.nv))
        for b in range(batch_size):
            plant.SetPositions(context, q[b])
            com[b] = plant.CalcCenterOfMassPositionInWorld(context)
            jac[b] = plant.CalcJacobianCenterOfMassTranslationalVelocity(
                context, JacobianWrtVariable.kV, world, world) @ self.columns
        return {"com": com, "com_jacobian": jac}


@dataclass
class Plan:
    """What a format's loader found in Drake's plant, for `finish`: every fkref joint the
    adapter drives (by canonical name) and every named link, each as Drake's object."""

    instance_of: dict[str, Any] = field(default_factory=dict)  # link -> Drake body
    joint_of: dict[str, Any] = field(default_factory=dict)  # fkref joint -> Drake joint
    missing_links: dict[str, str] = field(default_factory=dict)
    missing_joints: dict[str, str] = field(default_factory=dict)
    adaptations: list[Adaptation] = field(default_factory=list)
    not_computed: dict[str, str] = field(default_factory=dict)


def from_path(source: ModelSource, suffix: str) -> bool:
    """Whether Drake's parser reads the model from its file (Drake tells the format by the
    extension), so that its includes resolve from the file's directory, as the format says."""
    return source.path is not None and source.path.lower().endswith(suffix) and os.path.isfile(source.path)


def parse(plant: Any, source: ModelSource, file_type: str) -> list[Any]:
    """Drake's parser on the model: from its path when it can (`from_path`), else from its
    text (includes then resolve from the working directory); a failure is `LoadFailed`,
    a mesh format Drake does not read `Unsupported`."""
    from pydrake.multibody.parsing import Parser

    with _assertions_raised():
        try:
            if from_path(source, "." + file_type):
                return list(Parser(plant).AddModels(Path(str(source.path))))
            return list(Parser(plant).AddModelsFromString(source.text, file_type))
        except Exception as exc:  # noqa: BLE001 - pydrake raises RuntimeError with the parser's text
            message = one_line(exc)
            if _OBJ_ONLY in message:
                raise Unsupported(f"meshes other than .obj: {message}") from None
            raise LoadFailed(message) from None


def attach_root(plant: Any, robot: Robot, root: Any, adaptations: list[Adaptation]) -> Any | None:
    """The root body, which Drake leaves free, welded to the world at the identity (fkref's
    poses are in the root link's frame), or given the robot's floating base (returned)."""
    from pydrake.multibody.tree import QuaternionFloatingJoint

    if robot.floating_base:
        adaptations.append(FLOATING_BASE_JOINT)
        return plant.AddJoint(QuaternionFloatingJoint(robot.floating_base, plant.world_frame(), root.body_frame()))
    plant.WeldFrames(plant.world_frame(), root.body_frame())
    adaptations.append(ROOT_WELDED)
    return None


@contextlib.contextmanager
def _assertions_raised() -> Iterator[None]:
    """A failed assertion inside Drake (DRAKE_DEMAND), which would abort a C++ program and
    which pydrake raises as SystemExit ("Failure at FILE:LINE ..."; bindings/pydrake/
    common/module_py.cc), as `LoadFailed`: the model, not the process, is what failed."""
    try:
        yield
    except SystemExit as exc:
        message = one_line(exc)
        if not message.startswith(_ASSERTION):
            raise
        raise LoadFailed(f"a Drake assertion failed: {message}") from None


def finalize(plant: Any, messages: list[str]) -> None:
    with _assertions_raised():
        try:
            plant.Finalize()
        except Exception as exc:  # noqa: BLE001 - pydrake raises RuntimeError with the plant's text
            message = one_line(exc)
            if _LOOPS in message:
                raise Unsupported(f"closed kinematic loops: {message}") from None
            raise LoadFailed(message) from None


def _planar_map(joint: Any, axis: np.ndarray) -> np.ndarray:
    """The (2, 2) matrix taking fkref's in-plane ``(x, y)`` to Drake's ``(x, y)``.

    Drake moves the child along the x and y axes of the joint's frame F, and sets
    the frame on the child (M) so that F and M coincide at q = 0: so ``R_CM`` is F's
    orientation in the URDF joint frame, and its first two columns are F's in-plane
    axes ``f1, f2`` there. fkref moves by ``x e1 + y e2``; in Drake's terms that is
    ``x_F = (x e1 + y e2) . f1`` and ``y_F = (x e1 + y e2) . f2``.
    """
    R_JF = joint.frame_on_child().GetFixedPoseInBodyFrame().rotation().matrix()
    e1, e2 = plane_basis(axis)
    f1, f2 = R_JF[:, 0], R_JF[:, 1]
    return np.array([[f1 @ e1, f1 @ e2], [f2 @ e1, f2 @ e2]])


def finish(robot: Robot, plant: Any, plan: Plan, messages: list[str]) -> DrakeModel:
    """The `DrakeModel`: each fkref joint's slots in the plant's q and its velocity columns
    in the plant's v (`column_map`), the body indices of the named links."""
    adaptations = list(plan.adaptations)
    if robot.mimics:
        adaptations.append(Adaptation(
            "mimic_driven_by_adapter",
            "mimic joints driven by the adapter (Drake's coupler constraints are not kinematic)",
        ))
    types = {j.name: j.type for j in robot.joints}
    axes = {j.name: np.array(j.axis) for j in robot.joints}
    if robot.floating_base:
        types[robot.floating_base] = JointType.FLOATING
    slots = []
    converted = False
    engine_columns: dict[str, int] = {}  # one-coordinate joints (mimics too) -> Drake's v index
    multi: list[tuple[JointType, int, int, np.ndarray | None]] = []  # (type, fkref column, v start, xy)
    fkref_columns = {n: i for i, n in enumerate(robot.velocity_names)}
    for name in list(robot.joint_names) + list(robot.mimics):
        if name in plan.missing_joints:
            continue
        joint = plan.joint_of[name]
        kind = types[name]
        xy = None
        if kind is JointType.FLOATING:
            idx = _offsets(joint, _FREE_SUFFIXES)
        elif kind is JointType.PLANAR:
            idx = _offsets(joint, _PLANAR_SUFFIXES)
            xy = _planar_map(joint, axes[name])
            converted |= not np.allclose(xy, np.eye(2), rtol=0.0, atol=1e-15)
        elif kind is JointType.BALL:
            if joint.type_name() != "ball_rpy":
                raise LoadFailed(f"Drake joint {name!r} is a {joint.type_name()} joint, not ball_rpy")
            idx = [joint.position_start() + i for i in range(3)]  # roll, pitch, yaw
        else:
            if joint.num_positions() != 1:
                raise LoadFailed(f"Drake joint {name!r} ({joint.type_name()}) has {joint.num_positions()} positions")
            idx = [joint.position_start()]
        slots.append((name, kind, idx, xy))
        if kind in (JointType.FLOATING, JointType.PLANAR, JointType.BALL):
            first = fkref_columns[JOINT_KINDS[kind].velocity_names(name)[0]]
            multi.append((kind, first, joint.velocity_start(), xy))
        else:
            engine_columns[name] = joint.velocity_start()
    if converted:  # never so far: Drake's F has measured fkref's plane_basis axes
        adaptations.append(Adaptation(
            "planar_axes_converted", "planar (x, y) re-expressed along the in-plane axes of Drake's joint frame"
        ))
    columns = column_map(robot, engine_columns, plant.num_velocities())
    for kind, first, start, xy in multi:
        if kind is JointType.FLOATING:
            # Drake's v = (w_WB, v_WBo), both in world axes; fkref's (v_WBo, w_WB).
            columns[start + 3 : start + 6, first : first + 3] = np.eye(3)
            columns[start : start + 3, first + 3 : first + 6] = np.eye(3)
        elif kind is JointType.BALL:  # BallRpyJoint's v is w_FM in F, the joint frame: fkref's
            columns[start : start + 3, first : first + 3] = np.eye(3)
        else:  # Drake's (vx, vy) along F's axes: xy @ fkref's; wz the same rate
            assert xy is not None
            columns[start : start + 2, first : first + 2] = xy
            columns[start + 2, first + 2] = 1.0
    if any(kind is JointType.BALL for _, kind, _, _ in slots):
        adaptations.append(BALL_RPY)
    adaptations.append(SPATIAL_ROWS_SWAPPED)
    if robot.mimics:
        adaptations.append(MIMIC_COLUMNS_FOLDED)
    if any(kind is JointType.FLOATING for _, kind, _, _ in slots):
        adaptations.append(FREE_VELOCITY_SWAPPED)
    body_indices = {link: int(body.index()) for link, body in plan.instance_of.items()}
    context = plant.CreateDefaultContext()
    not_computed = dict(plan.not_computed)
    if not not_computed and not plant.CalcTotalMass(context) > 0:  # Drake's centre of mass would raise
        not_computed["com"] = "Drake's plant has no mass (" + (
            "its MJCF parser dropped the bodies inside <frame>)" if plan.missing_links else "no body weighs anything)")
    return DrakeModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=dict(plan.missing_links),
        jacobian_frames=FRAMES,
        com_entries=() if not_computed else COM_ENTRIES,
        not_computed=not_computed,
        plant=plant,
        context=context,
        q0=np.array(plant.GetPositions(context), dtype=np.float64),
        slots=slots,
        body_indices=body_indices,
        parser_warnings=messages,
        columns=columns,
        missing_joints=dict(plan.missing_joints),
    )
