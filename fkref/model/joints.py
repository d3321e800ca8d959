"""One table of joint types: everything fkref knows that depends on a joint's type.

`JOINT_KINDS` maps each `JointType` to a `JointKind`; the rest of fkref looks types up
here instead of testing them. Adding a joint type means an enum member and an entry
below, plus, only if its motion needs new maths in machine code, a `KernelCode` and one
branch of the compiled kernel (`fkref.kinematics.compiled`).

Conventions:
- Configuration (``nq`` values per joint): revolute, continuous: angle [rad] about the
  unit axis; prismatic: displacement [m] along it; fixed: none; planar: ``(x, y, theta)``,
  x, y [m] along ``plane_basis(axis)`` in the plane normal to the axis, then theta [rad]
  about it; floating: ``(x, y, z, qw, qx, qy, qz)``, [m] then a quaternion, scalar first
  (normalized before use; a zero one is an error); ball (MJCF's and SDFormat's):
  ``(qw, qx, qy, qz)``, a quaternion as floating's. A one-coordinate value is a scalar,
  shape ``()``; others have shape ``(nq,)``; batched, ``(B,)`` and ``(B, nq)``.
- Neutral value: the type's ``neutral`` (0, the identity), which a joint left out of a
  configuration takes unless the joint has its own ``default`` (`fkref.model.Joint`,
  MJCF's qpos0).
- Velocity (``nv`` values per joint, for Jacobians): one-coordinate joints: the rate of
  their value [rad/s or m/s]; planar ``(x, y, theta)``: the rates of its coordinates
  [m/s, m/s, rad/s]; floating ``(vx, vy, vz, wx, wy, wz)``: the linear velocity [m/s] of
  the child's origin, then the angular velocity [rad/s], both in the joint frame (the
  parent-side frame that ``origin`` places); ball ``(wx, wy, wz)``: the angular
  velocity in the joint frame, as floating's. So a floating joint has nq 7 but nv 6, a
  ball joint nq 4 but nv 3.
- Motion: the child's frame is the joint frame moved by ``M(q)``; `JointKind.motion`
  gives it for a batch as rotations ``(B, 3, 3)`` and translations ``(B, 3)``, from
  values ``(B, nq)``; `JointKind.project` is its inverse on motions: the coordinates
  that best explain a motion (`fkref.kinematics.constraints`). A ball joint's motion is the
  quaternion's rotation about the joint frame's origin (no translation, no axis).
- URDF has six of these types (`fkref.readers.urdf.reader.URDF_JOINT_TYPES`); ball comes from MJCF
  and SDFormat only.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from fkref.spatial import (
    angle_about_axis,
    axis_angle_to_matrix,
    matrix_to_quat_wxyz,
    plane_basis,
    quat_wxyz_to_matrix,
)

if TYPE_CHECKING:
    from fkref.model.elements import Limits

__all__ = [
    "JointType",
    "JointKind",
    "JOINT_KINDS",
    "KernelCode",
    "CONTINUOUS_RANGE",
    "UNBOUNDED_TRANSLATION",
    "HUGE_LIMIT",
    "LARGE_ANGLES",
    "N_EDGE_CASES",
    "sampling_window",
]


class JointType(str, enum.Enum):
    """Joint types: URDF's six, then ball (MJCF, SDFormat); what each one means is its
    `JointKind` (``JOINT_KINDS[t]``)."""

    REVOLUTE = "revolute"
    CONTINUOUS = "continuous"
    PRISMATIC = "prismatic"
    FIXED = "fixed"
    FLOATING = "floating"
    PLANAR = "planar"
    BALL = "ball"

    @property
    def kind(self) -> JointKind:
        return JOINT_KINDS[self]

    @property
    def nq(self) -> int:
        """Size of the joint's configuration coordinates."""
        return JOINT_KINDS[self].nq

    @property
    def nv(self) -> int:
        """Size of the joint's velocity coordinates."""
        return JOINT_KINDS[self].nv

    @property
    def has_axis(self) -> bool:
        """Whether the URDF ``<axis>`` element means something for this type."""
        return JOINT_KINDS[self].has_axis


class KernelCode(enum.IntEnum):
    """The compiled kernel's branches (`fkref.kinematics.compiled`): one per formula, not per type
    (revolute and continuous share ROTATION). Machine code cannot look a motion up in a
    table, so the kernel keeps one branch per code."""

    FIXED = 0  # M = I
    ROTATION = 1  # Rodrigues, folded into the origin's rotation
    TRANSLATION = 2  # along the axis
    PLANAR = 3  # in the plane, then about the normal
    FREE = 4  # translation, then a quaternion
    BALL = 5  # a quaternion alone


# -- sampling ranges -----------------------------------------------------------------
# Random configurations draw joints without finite limits from these ranges.
CONTINUOUS_RANGE = np.pi  # continuous joints, planar theta: uniform in [-pi, pi] rad
UNBOUNDED_TRANSLATION = 1.0  # planar x, y and floating x, y, z: uniform in [-1, 1] m
# (floating and ball rotations: uniform over SO(3))
# A limit beyond this magnitude [rad or m] counts as no limit on its side. No robot
# turns 1e4 rad (1600 turns) or travels 1e4 m; larger bounds are exporters' stand-ins
# for "unlimited" (1e16, 3.4e38, 1.8e308). Sampling them would overflow the range
# (+-1e308) or put angles where float64 keeps no digits (ulp(1e16) = 2 rad), and every
# engine would "disagree". Below it, q keeps ulp <= 2e-12, well inside engine tolerances.
HUGE_LIMIT = 1e4
# Angles without limits are also driven far beyond +-pi, where angle wrapping goes wrong.
LARGE_ANGLES = (10 * np.pi + 0.3, -1000.0)
# Edge-case rows, in order: neutral, lower limits, upper limits, then `LARGE_ANGLES`.
N_EDGE_CASES = 3 + len(LARGE_ANGLES)


def _usable(bound: float | None) -> bool:
    return bound is not None and abs(bound) <= HUGE_LIMIT  # False for NaN and inf too


def sampling_window(lower: float | None, upper: float | None, half_width: float) -> tuple[float, float]:
    """Where a one-coordinate joint is sampled: ``(lo, hi)``, always ``lo <= hi``, finite.

    - Inverted limits (``lower > upper``, which lint warns about and keeps as written)
      are swapped first: the joint is sampled between their min and max.
    - Both limits within +-`HUGE_LIMIT`: the limits.
    - A bound that is missing, not finite or beyond `HUGE_LIMIT` counts as no bound on
      its side. The joint is then sampled in a window of half-width ``w``
      (``half_width``: `CONTINUOUS_RANGE` [rad] for revolute and continuous joints,
      `UNBOUNDED_TRANSLATION` [m] for prismatic ones). The window is centred on the
      allowed value nearest 0 and cut at the usable bound: no usable bound gives
      ``(-w, w)``; a lower bound ``L`` alone gives ``(max(L, -w), max(L, 0) + w)``;
      an upper bound ``U`` alone ``(min(U, 0) - w, min(U, w))``. So ``[0, 1e308]`` on a
      prismatic joint samples ``[0, 1]`` m, ``[-1e308, 1e308]`` on a revolute one
      ``[-pi, pi]``.
    - Both bounds beyond `HUGE_LIMIT`, on opposite sides or on the same side (say
      ``lower = 1e20, upper = 1e30``): neither is usable, so ``(-w, w)``, even though
      that lies outside a same-side range: every value there is too large to mean
      anything in float64, and limits do not enter FK, which such samples check all
      the same.
    """
    w = half_width
    if lower is not None and upper is not None and lower > upper:
        lower, upper = upper, lower  # inverted: the same interval, then the rules below
    if _usable(lower) and _usable(upper):
        return lower, upper  # type: ignore[return-value]
    if _usable(lower):
        assert lower is not None
        return max(lower, -w), max(lower, 0.0) + w
    if _usable(upper):
        assert upper is not None
        return min(upper, 0.0) - w, min(upper, w)
    return -w, w


def _hypothesis() -> Any:
    # Imported on first use: `import fkref` does not pay for Hypothesis (~0.1 s).
    from hypothesis import strategies as st

    return st


def _finite(lo: float, hi: float) -> Any:
    return _hypothesis().floats(lo, hi, allow_nan=False, allow_infinity=False)


def _translation() -> Any:
    return _finite(-UNBOUNDED_TRANSLATION, UNBOUNDED_TRANSLATION)


# -- the entry ------------------------------------------------------------------------
Motion = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]
Projection = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


def _no_problem(values: np.ndarray) -> str | None:
    return None


@dataclass(frozen=True)
class JointKind:
    """What one joint type is, as fkref's every part needs it (conventions: module docstring).

    Attributes:
        type: the `JointType` this entry describes.
        nq, nv: sizes of its configuration and velocity coordinates.
        neutral: the neutral value, ``nq`` numbers (0, or the identity pose).
        velocity_suffixes: appended to the joint's name to name each velocity
            coordinate (``""`` for one-coordinate joints: the joint's own name).
        position_suffixes: the same for its ``nq`` configuration coordinates (a
            trajectory file's columns: ``base:x`` ... ``base:qz``).
        has_axis: whether ``<axis>`` means something (else it is ignored).
        reads_limit: whether ``<limit>`` is read at all (its effort and velocity).
        bounded: whether ``<limit lower upper>`` bound the value; then ``<limit>`` is
            required, and the bounds pin down the turn count of a recovered angle.
        mimic: whether it can mimic or be mimicked (one-coordinate types).
        periodic: whether the value is an angle, known from poses only modulo 2 pi.
        window: ``window(limits) -> (lo, hi)``, where a one-coordinate joint is sampled
            (`sampling_window`); None for the others.
        motion: ``motion(axis (3,), q (B, nq)) -> (R (B, 3, 3), p (B, 3))``, ``M(q)``.
        project: ``project(axis, R, p) -> (B, nq)``, the coordinates best explaining
            the motion ``(R, p)``; ``project(motion(q)) == q`` up to 2 pi for angles and
            the quaternion's sign (it returns ``qw >= 0``).
        sample: ``sample(limits, rng, n) -> (n,) + shape``, uniform random values
            (within the sampling window; floating and ball rotations uniform over SO(3)).
        edge_values: ``edge_values(limits) -> (N_EDGE_CASES,) + shape``, the value in
            each edge-case row (neutral, lower, upper, `LARGE_ANGLES`).
        strategy: ``strategy(limits, mode)``, a Hypothesis strategy for one value, mode
            one of "zero", "near_zero", "uniform", "limits", "large".
        problem: ``problem(values (..., nq)) -> str | None``, why finite values cannot
            be used (a zero quaternion), or None.
        kernel: the compiled kernel's branch for its motion.
        numpy_step: the NumPy path's specialised step for it ("fixed", "revolute",
            "prismatic"), or "generic" (the plain path's `motion`).
    """

    type: JointType
    nq: int
    nv: int
    neutral: tuple[float, ...]
    velocity_suffixes: tuple[str, ...]
    position_suffixes: tuple[str, ...]
    has_axis: bool
    reads_limit: bool
    bounded: bool
    mimic: bool
    periodic: bool
    window: Callable[[Limits], tuple[float, float]] | None
    motion: Motion
    project: Projection
    sample: Callable[[Limits, np.random.Generator, int], np.ndarray]
    edge_values: Callable[[Limits], np.ndarray]
    strategy: Callable[[Limits, str], Any]
    kernel: KernelCode
    numpy_step: str = "generic"
    problem: Callable[[np.ndarray], str | None] = _no_problem

    @property
    def checks_values(self) -> bool:
        """Whether `problem` can find anything (the quaternion types'): the others skip it."""
        return self.problem is not _no_problem

    @property
    def shape(self) -> tuple[int, ...]:
        """An unbatched value's shape: ``()`` for one coordinate, else ``(nq,)``."""
        return () if self.nq == 1 else (self.nq,)

    def velocity_names(self, joint_name: str) -> tuple[str, ...]:
        """Names of the joint's ``nv`` velocity coordinates, e.g. ``base:vx``."""
        return tuple(joint_name + suffix for suffix in self.velocity_suffixes)

    def position_names(self, joint_name: str) -> tuple[str, ...]:
        """Names of the joint's ``nq`` configuration coordinates, e.g. ``base:qw``."""
        return tuple(joint_name + suffix for suffix in self.position_suffixes)

    def default_problem(self, default: tuple[float, ...]) -> str | None:
        """Why ``default`` cannot stand for a left-out joint's value (`fkref.model.Joint`'s
        ``default``: ``nq`` finite real numbers the type accepts), or None."""
        if len(default) != self.nq:
            return f"default has {len(default)} values, a {self.type.value} joint takes {self.nq}"
        # bool is an int subclass; strings and None would only fail later, inside FK.
        if not all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))
                   for v in default):
            return f"default {default!r} is not {self.nq} real numbers"
        values = np.array(default, dtype=np.float64)
        if not np.all(np.isfinite(values)):
            return f"default {default!r} is not finite"
        problem = self.problem(values[None])
        return None if problem is None else f"default: {problem}"


# -- motions and their projections ------------------------------------------------------
def _identity(B: int) -> tuple[np.ndarray, np.ndarray]:
    return np.broadcast_to(np.eye(3), (B, 3, 3)), np.zeros((B, 3))


def _fixed_motion(axis: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return _identity(q.shape[0])


def _fixed_project(axis: np.ndarray, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    return np.zeros((R.shape[0], 0))


def _rotation_motion(axis: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return axis_angle_to_matrix(axis, q[:, 0]), np.zeros((q.shape[0], 3))


def _rotation_project(axis: np.ndarray, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    return angle_about_axis(R, axis)[:, None]


def _translation_motion(axis: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return _identity(q.shape[0])[0], q[:, 0:1] * axis


def _translation_project(axis: np.ndarray, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    return (p @ axis)[:, None]


def _planar_motion(axis: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    e1, e2 = plane_basis(axis)
    return axis_angle_to_matrix(axis, q[:, 2]), q[:, 0:1] * e1 + q[:, 1:2] * e2


def _planar_project(axis: np.ndarray, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    e1, e2 = plane_basis(axis)
    return np.column_stack([p @ e1, p @ e2, angle_about_axis(R, axis)])


def _floating_motion(axis: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return quat_wxyz_to_matrix(q[:, 3:7]), q[:, 0:3].copy()


def _floating_project(axis: np.ndarray, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    return np.concatenate([p, matrix_to_quat_wxyz(R)], axis=-1)


def _ball_motion(axis: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return quat_wxyz_to_matrix(q), np.zeros((q.shape[0], 3))


def _ball_project(axis: np.ndarray, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    return matrix_to_quat_wxyz(R)  # the translation cannot be explained: constraints measure it


def _zero_quaternion_from(start: int) -> Callable[[np.ndarray], str | None]:
    """The ``problem`` of a type whose values end in a quaternion at ``start``."""

    def problem(values: np.ndarray) -> str | None:
        # Zero test, not the norm: the norm of a tiny quaternion (1e-200) underflows to 0.
        if np.any(np.all(values[..., start:] == 0.0, axis=-1)):
            return "quaternion (qw, qx, qy, qz) is zero: it has no rotation (the identity is 1, 0, 0, 0)"
        return None

    return problem


_zero_quaternion = _zero_quaternion_from(3)  # floating: (x, y, z, qw, qx, qy, qz)
_zero_ball_quaternion = _zero_quaternion_from(0)  # ball: (qw, qx, qy, qz)


# -- sampling of the multi-coordinate and the zero-coordinate kinds ---------------------
def _constant_edges(neutral: tuple[float, ...]) -> Callable[[Limits], np.ndarray]:
    def edge_values(limits: Limits) -> np.ndarray:
        return np.tile(np.array(neutral, dtype=np.float64), (N_EDGE_CASES, 1))  # no limits: neutral rows

    return edge_values


def _fixed_sample(limits: Limits, rng: np.random.Generator, n: int) -> np.ndarray:
    return np.zeros((n, 0))


def _fixed_strategy(limits: Limits, mode: str) -> Any:
    return _hypothesis().just(())


def _planar_sample(limits: Limits, rng: np.random.Generator, n: int) -> np.ndarray:
    return np.column_stack(
        [
            rng.uniform(-UNBOUNDED_TRANSLATION, UNBOUNDED_TRANSLATION, (n, 2)),
            rng.uniform(-CONTINUOUS_RANGE, CONTINUOUS_RANGE, n),
        ]
    )


def _planar_strategy(limits: Limits, mode: str) -> Any:
    st = _hypothesis()
    if mode == "zero":
        return st.just((0.0, 0.0, 0.0))
    angle = _finite(-100.0, 100.0) if mode == "large" else _finite(-CONTINUOUS_RANGE, CONTINUOUS_RANGE)
    return st.tuples(_translation(), _translation(), angle)


def _random_quaternions(rng: np.random.Generator, n: int) -> np.ndarray:
    quat = rng.normal(size=(n, 4))  # a normalized Gaussian is uniform over SO(3)
    quat /= np.linalg.norm(quat, axis=-1, keepdims=True)
    return quat


def _quaternion() -> Any:
    """Hypothesis: quaternions of norm above 0.1, not normalized (FK normalizes them)."""
    return _hypothesis().tuples(*[_finite(-1.0, 1.0)] * 4).filter(lambda v: math.sqrt(sum(c * c for c in v)) > 0.1)


def _floating_sample(limits: Limits, rng: np.random.Generator, n: int) -> np.ndarray:
    quat = _random_quaternions(rng, n)  # drawn before the translation: seeds keep their poses
    return np.concatenate([rng.uniform(-UNBOUNDED_TRANSLATION, UNBOUNDED_TRANSLATION, (n, 3)), quat], axis=-1)


def _floating_strategy(limits: Limits, mode: str) -> Any:
    st = _hypothesis()
    if mode == "zero":
        return st.just((0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0))
    quaternion = _quaternion()
    return st.tuples(_translation(), _translation(), _translation()).flatmap(
        lambda xyz: quaternion.map(lambda q: xyz + q)
    )


def _ball_sample(limits: Limits, rng: np.random.Generator, n: int) -> np.ndarray:
    return _random_quaternions(rng, n)


def _ball_strategy(limits: Limits, mode: str) -> Any:
    if mode == "zero":
        return _hypothesis().just((1.0, 0.0, 0.0, 0.0))
    return _quaternion()


# -- the one-coordinate kinds, which share their sampling ---------------------------------
def _one_coordinate(
    joint_type: JointType,
    *,
    half_width: float,
    bounded: bool,
    periodic: bool,
    motion: Motion,
    project: Projection,
    kernel: KernelCode,
    numpy_step: str,
) -> JointKind:
    def window(limits: Limits) -> tuple[float, float]:
        return sampling_window(limits.lower, limits.upper, half_width)

    large = periodic and not bounded  # an angle without limits: driven far beyond +-pi

    def sample(limits: Limits, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.uniform(*window(limits), n)

    def edge_values(limits: Limits) -> np.ndarray:
        rows = np.zeros(N_EDGE_CASES)
        # Joints without any limit stay at 0 in the limit rows.
        if limits.lower is not None or limits.upper is not None:
            rows[1], rows[2] = window(limits)
        if large:
            rows[3:] = LARGE_ANGLES
        return rows

    def strategy(limits: Limits, mode: str) -> Any:
        st = _hypothesis()
        lo, hi = window(limits)
        if mode == "zero":
            return st.just(0.0)
        if mode == "near_zero":
            return _finite(-1e-6, 1e-6).map(lambda v: min(max(v, lo), hi))
        if mode == "limits":
            return st.sampled_from([lo, hi, min(lo + 1e-9, hi), max(hi - 1e-9, lo), min(lo + 1e-6, hi), max(hi - 1e-6, lo)])
        if mode == "large" and large:  # far beyond +-pi
            return _finite(-1000.0, 1000.0)
        return _finite(lo, hi)

    return JointKind(
        type=joint_type, nq=1, nv=1, neutral=(0.0,), velocity_suffixes=("",), position_suffixes=("",),
        has_axis=True,
        reads_limit=True, bounded=bounded, mimic=True, periodic=periodic, window=window,
        motion=motion, project=project, sample=sample, edge_values=edge_values,
        strategy=strategy, kernel=kernel, numpy_step=numpy_step,
    )


# -- the table ----------------------------------------------------------------------------
_FLOATING_NEUTRAL = (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)
_BALL_NEUTRAL = (1.0, 0.0, 0.0, 0.0)

# Registration order is the order generated models draw types from
# (`fkref.testing.strategies.ALL_JOINT_TYPES`): Hypothesis shrinks towards the first. Ball, which
# URDF lacks, comes last, after URDF's six.
JOINT_KINDS: dict[JointType, JointKind] = {
    kind.type: kind
    for kind in (
        _one_coordinate(
            JointType.REVOLUTE, half_width=CONTINUOUS_RANGE, bounded=True, periodic=True,
            motion=_rotation_motion, project=_rotation_project, kernel=KernelCode.ROTATION, numpy_step="revolute",
        ),
        JointKind(
            type=JointType.FIXED, nq=0, nv=0, neutral=(), velocity_suffixes=(), position_suffixes=(), has_axis=False,
            reads_limit=False, bounded=False, mimic=False, periodic=False, window=None,
            motion=_fixed_motion, project=_fixed_project, sample=_fixed_sample,
            edge_values=_constant_edges(()), strategy=_fixed_strategy, kernel=KernelCode.FIXED, numpy_step="fixed",
        ),
        _one_coordinate(
            JointType.PRISMATIC, half_width=UNBOUNDED_TRANSLATION, bounded=True, periodic=False,
            motion=_translation_motion, project=_translation_project, kernel=KernelCode.TRANSLATION,
            numpy_step="prismatic",
        ),
        _one_coordinate(
            JointType.CONTINUOUS, half_width=CONTINUOUS_RANGE, bounded=False, periodic=True,
            motion=_rotation_motion, project=_rotation_project, kernel=KernelCode.ROTATION, numpy_step="revolute",
        ),
        JointKind(
            type=JointType.PLANAR, nq=3, nv=3, neutral=(0.0, 0.0, 0.0), velocity_suffixes=(":x", ":y", ":theta"),
            position_suffixes=(":x", ":y", ":theta"), has_axis=True,  # the plane's normal
            reads_limit=False, bounded=False, mimic=False, periodic=False, window=None,
            motion=_planar_motion, project=_planar_project, sample=_planar_sample,
            edge_values=_constant_edges((0.0, 0.0, 0.0)), strategy=_planar_strategy, kernel=KernelCode.PLANAR,
        ),
        JointKind(
            type=JointType.FLOATING, nq=7, nv=6, neutral=_FLOATING_NEUTRAL,
            velocity_suffixes=(":vx", ":vy", ":vz", ":wx", ":wy", ":wz"),
            position_suffixes=(":x", ":y", ":z", ":qw", ":qx", ":qy", ":qz"), has_axis=False,
            reads_limit=False, bounded=False, mimic=False, periodic=False, window=None,
            motion=_floating_motion, project=_floating_project, sample=_floating_sample,
            edge_values=_constant_edges(_FLOATING_NEUTRAL), strategy=_floating_strategy, kernel=KernelCode.FREE,
            problem=_zero_quaternion,
        ),
        JointKind(
            type=JointType.BALL, nq=4, nv=3, neutral=_BALL_NEUTRAL, velocity_suffixes=(":wx", ":wy", ":wz"),
            position_suffixes=(":qw", ":qx", ":qy", ":qz"), has_axis=False, reads_limit=False, bounded=False,
            mimic=False, periodic=False, window=None,
            motion=_ball_motion, project=_ball_project, sample=_ball_sample,
            edge_values=_constant_edges(_BALL_NEUTRAL), strategy=_ball_strategy, kernel=KernelCode.BALL,
            problem=_zero_ball_quaternion,
        ),
    )
}
