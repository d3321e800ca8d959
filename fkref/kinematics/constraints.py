"""From maximal coordinates (every link's pose) back to generalized coordinates.

Maximal coordinates can hold dislocated, infeasible poses; generalized ones cannot.
For each joint, ``T_joint_child = T_parent_joint^-1 @ T_world_parent^-1 @ T_world_child``
should be a motion ``M(q)`` of the joint. We project it onto the joint's coordinates
(the angle about the axis, the displacement along it, ...: its type's
`fkref.model.joints.JointKind.project`), rebuild the child's pose from that projection, and
measure what the projection could not explain: the joint point must coincide in parent
and child (``x_p + R_p p_p = x_c + R_c p_c``) and the relative rotation must be one the
joint allows (about the joint axis; any, for floating and ball joints, whose quaternion
comes back with ``qw >= 0``). A mimic joint's projection is the value
its master implies, so breaking a mimic relation shows as a residual too.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from fkref.errors import ConfigurationError
from fkref.kinematics.fk import FREE_BASE, joint_transform
from fkref.kinematics.metrics import position_error, rotation_error
from fkref.model.config import as_real_array
from fkref.model.elements import Joint
from fkref.model.tree import MimicSource, apply_mimics
from fkref.spatial import invert_transform, make_transform

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["JointResidual", "generalized_from_maximal", "constraint_residuals"]


@dataclass(frozen=True)
class JointResidual:
    """A joint's constraint violation per pose: ``position`` [m], ``rotation`` [rad]."""

    position: np.ndarray
    rotation: np.ndarray


def _stacked(robot: Robot, poses: Mapping[str, ArrayLike]) -> dict[str, np.ndarray]:
    if not isinstance(poses, Mapping):
        raise ConfigurationError(
            f"{robot.source}: poses must map every link name to its (4, 4) or (B, 4, 4) pose "
            f"(as robot.fk returns), got {type(poses).__name__}"
        )
    missing = [name for name in robot.link_names if name not in poses]
    if missing:
        raise ConfigurationError(f"{robot.source}: poses lack links {missing[:6]!r} (every link's pose is needed)")
    out = {}
    first: tuple[str, tuple[int, ...]] | None = None
    for name in robot.link_names:
        T = as_real_array(poses[name], f"{robot.source}: pose of link {name!r}")
        if T.shape[-2:] != (4, 4) or T.ndim not in (2, 3):
            raise ConfigurationError(f"{robot.source}: pose of link {name!r} has shape {T.shape}, expected (4, 4) or (B, 4, 4)")
        if first is None:
            first = (name, T.shape)
        elif T.shape != first[1]:  # mixed shapes would broadcast, or unbatch, silently
            raise ConfigurationError(
                f"{robot.source}: pose of link {name!r} has shape {T.shape} but link {first[0]!r} {first[1]}: "
                "give every link's pose with the same batch shape"
            )
        if not np.all(np.isfinite(T)):
            raise ConfigurationError(
                f"{robot.source}: pose of link {name!r} is not finite (NaN or inf): "
                "only finite poses have joint coordinates (see fkref.kinematics.finite.check_finite for FK that overflows)"
            )
        out[name] = T.reshape((-1, 4, 4))
    return out


def _motion(joint: Joint, T: dict[str, np.ndarray]) -> np.ndarray:
    """``T_joint_child``, which is ``M(q)`` when the poses satisfy the joint."""
    return invert_transform(joint.origin.matrix) @ invert_transform(T[joint.parent]) @ T[joint.child]


def _project(joint: Joint, M: np.ndarray) -> np.ndarray:
    """The joint coordinates ``(B, nq)`` best explaining the motion ``M`` ``(B, 4, 4)``."""
    return joint.type.kind.project(np.array(joint.axis), M[:, :3, :3], M[:, :3, 3])


# How many turns either way a continuous joint with mimic followers is searched over:
# covers the +-1000 rad that fkref.testing.strategies draws for "large" angles.
_MAX_TURNS = 200
# Candidates whose squared misfit [rad^2, m^2] is within this of the best one tie, and
# the one with the fewest turns wins (integer multipliers make several fit exactly).
_TIE = 1e-12


def _wrap(angle: np.ndarray) -> np.ndarray:
    return np.arctan2(np.sin(angle), np.cos(angle))


def _unwrap(
    joint: Joint, angle: np.ndarray, T: dict[str, np.ndarray], followers: list[tuple[Joint, MimicSource]]
) -> np.ndarray:
    """Choose the turn count ``k`` of a rotational joint's angle ``angle + 2 pi k``.

    The poses fix the angle only modulo 2 pi. Two things pin ``k`` down: a revolute
    joint's limits (UR arms go to +-2 pi), and the joint's mimic followers, whose poses
    see ``multiplier * (angle + 2 pi k) + offset``. Fewest turns break ties.
    """
    lim = joint.limits
    bounded = joint.type.kind.bounded
    if bounded and lim.lower is not None and lim.upper is not None:
        turns = int(np.ceil(max(abs(lim.lower), abs(lim.upper)) / (2 * np.pi))) + 1
    elif followers:
        turns = _MAX_TURNS
    else:
        return angle
    k = np.array(sorted(range(-turns, turns + 1), key=abs), dtype=np.float64)
    candidates = angle[:, None] + 2 * np.pi * k  # (B, K)
    misfit = np.zeros_like(candidates)
    if bounded:
        outside = (candidates < lim.lower - 1e-9) | (candidates > lim.upper + 1e-9)  # type: ignore[operator]
        misfit += np.where(outside, 1.0, 0.0)
    for follower, m in followers:
        measured = _project(follower, _motion(follower, T))[:, :1]
        diff = m.value(candidates) - measured
        if follower.type.kind.periodic:  # a follower's angle, too, is known modulo 2 pi
            diff = _wrap(diff)
        misfit += diff**2
    best = np.argmax(misfit <= misfit.min(axis=1, keepdims=True) + _TIE, axis=1)
    return np.take_along_axis(candidates, best[:, None], axis=1)[:, 0]


def _projected_values(robot: Robot, T: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    # Followers grouped once: looking them up per joint is quadratic on long mimic chains.
    followers: dict[str, list[tuple[Joint, MimicSource]]] = {}
    for name, m in robot.mimics.items():
        followers.setdefault(m.master, []).append((robot.joint(name), m))
    values = {}
    for joint in robot.joints:
        if joint.mimic is None:
            value = _project(joint, _motion(joint, T))
            if joint.type.kind.periodic:
                value = _unwrap(joint, value[:, 0], T, followers.get(joint.name, []))[:, None]
            values[joint.name] = value
    return apply_mimics(robot.mimics, values)


def _unbatch(robot: Robot, poses: Mapping[str, ArrayLike], value: np.ndarray) -> np.ndarray:
    return value[0] if np.asarray(poses[robot.link_names[0]]).ndim == 2 else value


def generalized_from_maximal(robot: Robot, poses: Mapping[str, ArrayLike]) -> dict[str, np.ndarray]:
    """The canonical configuration whose FK best matches ``poses`` (exactly, if feasible).

    Without a floating base, only relative poses matter (the root need not be at the
    identity). Poses fix angles only modulo 2 pi: a revolute angle is the one within its
    limits, a continuous one the one in (-pi, pi] unless its mimic followers' poses
    call for more turns (see `_unwrap`); the poses round-trip exactly either way.
    """
    T = _stacked(robot, poses)
    values = _projected_values(robot, T)
    q: dict[str, np.ndarray] = {}
    for name in robot.joint_names:
        if name == robot.floating_base:  # the root's pose in the world, as a floating joint's value
            value = _project(FREE_BASE, T[robot.root_link])
        else:
            value = values[name]
        if value.shape[-1] == 1:
            value = value[:, 0]
        q[name] = _unbatch(robot, poses, value)
    return q


def constraint_residuals(robot: Robot, poses: Mapping[str, ArrayLike]) -> dict[str, JointResidual]:
    """Per joint: how far ``poses`` violate it, zero (to rounding) for any FK output."""
    T = _stacked(robot, poses)
    values = _projected_values(robot, T)
    out = {}
    for joint in robot.joints:
        R_j, p_j = joint_transform(joint, values.get(joint.name, np.zeros((T[joint.child].shape[0], 0))))
        T_expected = T[joint.parent] @ make_transform(R_j, p_j)
        out[joint.name] = JointResidual(
            position=_unbatch(robot, poses, position_error(T_expected, T[joint.child])),
            rotation=_unbatch(robot, poses, rotation_error(T_expected, T[joint.child])),
        )
    return out
