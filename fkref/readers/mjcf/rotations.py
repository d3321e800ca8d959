"""Rotations for the MJCF reader: MuJoCo's orientation forms, as its compiler resolves
them, and the rotation-matrix-to-rpy conversion that fkref's `Origin` needs.

Quaternions are scalar first ``(w, x, y, z)``, plain floats (the compile-time poses
of a model are few). The orientation forms follow MuJoCo's ``ResolveOrientation``
(src/user/user_objects.cc) and ``mjuu_z2quat`` / ``mjuu_frame2quat`` / ``mjuu_normvec``
(src/user/user_util.cc) to the letter where they differ from the textbook, so that poses
agree with MuJoCo's to rounding:
- a vector is "too small" (an error) when its *squared* norm is below ``mjEPS`` = 1e-14,
  i.e. its norm below 1e-7 (``mjuu_normvec`` returns 0 then);
- ``zaxis``: the minimal rotation taking +z to the axis; when the axis is within about
  1e-7 rad of +z or -z (the cross product's squared norm below 1e-14), MuJoCo snaps it:
  the identity, or a half turn about x;
- ``euler``: three rotations about the axes the compiler's ``eulerseq`` names, a lower
  case letter about the moving (intrinsic) axis, post-multiplied, an upper case one about
  the fixed (extrinsic) axis, pre-multiplied; letters may be mixed ("xYz").
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "MJ_EPS",
    "Quat",
    "Vec3",
    "quat_mul",
    "quat_normalize",
    "rot_vec_quat",
    "axisangle_to_quat",
    "xyaxes_to_quat",
    "zaxis_to_quat",
    "euler_to_quat",
    "quat_to_matrix",
    "matrix_to_rpy",
    "EULER_AXES",
]

MJ_EPS = 1e-14  # MuJoCo's mjEPS
EULER_AXES = "xyzXYZ"

Quat = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]


def _normvec(v: tuple[float, ...]) -> tuple[tuple[float, ...], float]:
    """``mjuu_normvec``: ``(v / |v|, |v|)``, or ``(v, 0)`` when ``|v|^2 < mjEPS``; a
    norm within mjEPS of 1 is left as it is."""
    squared = math.fsum(c * c for c in v)
    if squared < MJ_EPS:
        return v, 0.0
    norm = math.sqrt(squared)
    if abs(norm - 1.0) > MJ_EPS:
        v = tuple(c / norm for c in v)
    return v, norm


def quat_normalize(q: tuple[float, ...]) -> Quat | None:
    """The unit quaternion, or None when it is (nearly) zero (squared norm below mjEPS)."""
    unit, norm = _normvec(q)
    return None if norm == 0.0 else unit  # type: ignore[return-value]


def quat_mul(a: Quat, b: Quat) -> Quat:
    """``a * b``, normalized as ``mjuu_mulquat`` does."""
    q = (
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    )
    return _normvec(q)[0]  # type: ignore[return-value]


def rot_vec_quat(v: Vec3, q: Quat) -> Vec3:
    """``v`` rotated by the unit quaternion ``q`` (``mjuu_rotVecQuat``)."""
    t = (q[0] * v[0] + q[2] * v[2] - q[3] * v[1],
         q[0] * v[1] + q[3] * v[0] - q[1] * v[2],
         q[0] * v[2] + q[1] * v[1] - q[2] * v[0])
    return (v[0] + 2 * (q[2] * t[2] - q[3] * t[1]),
            v[1] + 2 * (q[3] * t[0] - q[1] * t[2]),
            v[2] + 2 * (q[1] * t[1] - q[2] * t[0]))


def axisangle_to_quat(axis: Vec3, angle: float) -> Quat | None:
    """Rotation by ``angle`` [rad] about ``axis`` (normalized); None if the axis is too small."""
    unit, norm = _normvec(axis)
    if norm < MJ_EPS:
        return None
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), s * unit[0], s * unit[1], s * unit[2])


def _cross(a: tuple[float, ...], b: tuple[float, ...]) -> Vec3:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def xyaxes_to_quat(values: tuple[float, ...]) -> Quat | str:
    """The frame whose x axis is ``values[:3]`` and whose y axis is ``values[3:]`` made
    orthogonal to it; or MuJoCo's words for what is too small."""
    x, norm = _normvec(values[:3])
    if norm < MJ_EPS:
        return "its x axis is too small"
    d = sum(a * b for a, b in zip(x, values[3:]))
    y, norm = _normvec(tuple(b - a * d for a, b in zip(x, values[3:])))
    if norm < MJ_EPS:
        return "its y axis is too small (or parallel to x)"
    z, norm = _normvec(_cross(x, y))
    if norm < MJ_EPS:
        return "cross(x axis, y axis) is too small"
    # mjuu_frame2quat: the columns x, y, z of the rotation matrix.
    m = ((x[0], y[0], z[0]), (x[1], y[1], z[1]), (x[2], y[2], z[2]))
    if m[0][0] + m[1][1] + m[2][2] > 0:
        w = 0.5 * math.sqrt(1 + m[0][0] + m[1][1] + m[2][2])
        q = (w, 0.25 * (m[2][1] - m[1][2]) / w, 0.25 * (m[0][2] - m[2][0]) / w, 0.25 * (m[1][0] - m[0][1]) / w)
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        a = 0.5 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = (0.25 * (m[2][1] - m[1][2]) / a, a, 0.25 * (m[0][1] + m[1][0]) / a, 0.25 * (m[0][2] + m[2][0]) / a)
    elif m[1][1] > m[2][2]:
        a = 0.5 * math.sqrt(1 - m[0][0] + m[1][1] - m[2][2])
        q = (0.25 * (m[0][2] - m[2][0]) / a, 0.25 * (m[0][1] + m[1][0]) / a, a, 0.25 * (m[1][2] + m[2][1]) / a)
    else:
        a = 0.5 * math.sqrt(1 - m[0][0] - m[1][1] + m[2][2])
        q = (0.25 * (m[1][0] - m[0][1]) / a, 0.25 * (m[0][2] + m[2][0]) / a, 0.25 * (m[1][2] + m[2][1]) / a, a)
    return _normvec(q)[0]  # type: ignore[return-value]


def zaxis_to_quat(axis: Vec3) -> Quat | None:
    """The minimal rotation taking +z to ``axis`` (``mjuu_z2quat``, its snapping near
    +-z included); None if the axis is too small."""
    v, norm = _normvec(axis)
    if norm < MJ_EPS:
        return None
    c, s = _normvec(_cross((0.0, 0.0, 1.0), v))
    if s < 1e-10:
        c = (1.0, 0.0, 0.0)
    angle = math.atan2(s, v[2])
    h = math.sin(angle / 2)
    return (math.cos(angle / 2), c[0] * h, c[1] * h, c[2] * h)


def euler_to_quat(angles: Vec3, sequence: str) -> Quat:
    """Three rotations [rad] about the axes of ``sequence`` (three of ``xyzXYZ``, checked
    by the caller): lower case about the moving axes, upper case about the fixed ones."""
    q: Quat = (1.0, 0.0, 0.0, 0.0)
    for angle, letter in zip(angles, sequence):
        s = math.sin(angle / 2)
        k = "xyz".index(letter.lower())
        rotation = (math.cos(angle / 2), s if k == 0 else 0.0, s if k == 1 else 0.0, s if k == 2 else 0.0)
        q = quat_mul(q, rotation) if letter.islower() else quat_mul(rotation, q)
    return q


def quat_to_matrix(q: Quat) -> np.ndarray:
    """``(3, 3)`` rotation of the unit quaternion ``q``."""
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def matrix_to_rpy(R: np.ndarray) -> Vec3:
    """Roll, pitch, yaw [rad] with ``Rz(yaw) Ry(pitch) Rx(roll) = R`` (URDF's convention,
    `fkref.spatial.rpy_to_matrix`), for any rotation, gimbal lock included.

    Pitch comes from the third row (accurate even at +-pi/2: ``atan2`` of -R[2,0] and the
    first column's length); yaw from the first column; roll then from
    ``(Rz(yaw) Ry(pitch))^T R``, a rotation about x whose entries are of order 1, so any
    error of yaw near gimbal lock (where it trades off against roll) is absorbed and the
    three angles reproduce ``R`` to a few ulp.
    """
    R = np.asarray(R, dtype=np.float64)
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    yaw = math.atan2(R[1, 0], R[0, 0])
    cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)
    A = np.array([[cy * cp, -sy, cy * sp], [sy * cp, cy, sy * sp], [-sp, 0.0, cp]])  # Rz(yaw) Ry(pitch)
    M = A.T @ R
    roll = math.atan2(M[2, 1] - M[1, 2], M[1, 1] + M[2, 2])
    return (float(roll) + 0.0, float(pitch) + 0.0, float(yaw) + 0.0)  # + 0.0: no -0.0
