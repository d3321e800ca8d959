"""Batched rotation and rigid-transform helpers (float64 NumPy).

Conventions, used throughout fkref:
- a transform ``T_a_b`` maps coordinates in frame b to frame a: ``p_a = T_a_b @ p_b``;
- homogeneous 4x4 arrays, batched over leading axes ``(..., 4, 4)``;
- quaternions are scalar first: ``wxyz``;
- ``rpy`` is URDF's fixed-axis roll, pitch, yaw: ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``.
"""

from __future__ import annotations

import numpy as np

from fkref.errors import ConfigurationError

__all__ = [
    "rpy_to_matrix",
    "axis_angle_to_matrix",
    "quat_wxyz_to_matrix",
    "normalize_quaternion",
    "matrix_to_quat_wxyz",
    "rotation_angle",
    "angle_about_axis",
    "skew_vector",
    "make_transform",
    "invert_transform",
    "plane_basis",
]


def rpy_to_matrix(rpy: np.ndarray) -> np.ndarray:
    """``(..., 3)`` roll, pitch, yaw [rad] to ``(..., 3, 3)``, ``Rz(yaw) Ry(pitch) Rx(roll)``."""
    rpy = np.asarray(rpy, dtype=np.float64)
    cr, cp, cy = np.cos(rpy[..., 0]), np.cos(rpy[..., 1]), np.cos(rpy[..., 2])
    sr, sp, sy = np.sin(rpy[..., 0]), np.sin(rpy[..., 1]), np.sin(rpy[..., 2])
    R = np.empty(rpy.shape[:-1] + (3, 3))
    R[..., 0, 0] = cy * cp
    R[..., 0, 1] = cy * sp * sr - sy * cr
    R[..., 0, 2] = cy * sp * cr + sy * sr
    R[..., 1, 0] = sy * cp
    R[..., 1, 1] = sy * sp * sr + cy * cr
    R[..., 1, 2] = sy * sp * cr - cy * sr
    R[..., 2, 0] = -sp
    R[..., 2, 1] = cp * sr
    R[..., 2, 2] = cp * cr
    return R


def axis_angle_to_matrix(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotation by ``angle`` [rad] ``(...,)`` about the unit ``axis`` ``(3,)`` (Rodrigues)."""
    x, y, z = np.asarray(axis, dtype=np.float64)
    angle = np.asarray(angle, dtype=np.float64)
    c, s = np.cos(angle), np.sin(angle)
    v = 1.0 - c
    R = np.empty(angle.shape + (3, 3))
    R[..., 0, 0] = c + x * x * v
    R[..., 0, 1] = x * y * v - z * s
    R[..., 0, 2] = x * z * v + y * s
    R[..., 1, 0] = y * x * v + z * s
    R[..., 1, 1] = c + y * y * v
    R[..., 1, 2] = y * z * v - x * s
    R[..., 2, 0] = z * x * v - y * s
    R[..., 2, 1] = z * y * v + x * s
    R[..., 2, 2] = c + z * z * v
    return R


def _unit(q: np.ndarray) -> np.ndarray:
    """``q / |q|`` over the last axis, scaled by the largest ``|component|`` first: the
    squares of components beyond ~1e154 overflow (and below ~1e-154 underflow)."""
    scale = np.max(np.abs(q), axis=-1, keepdims=True)
    q = q / scale
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def normalize_quaternion(q_wxyz: np.ndarray) -> np.ndarray:
    """Unit quaternions ``(..., 4)`` from any nonzero finite ones, scalar first.

    Scaled before the norm, so components of any magnitude (1e-300 or 1e300) work. Raises
    `ConfigurationError` for a zero or non-finite quaternion, which has no rotation.
    """
    q = np.asarray(q_wxyz, dtype=np.float64)
    if q.shape[-1:] != (4,):
        raise ConfigurationError(f"quaternion of shape {q.shape}, expected (..., 4) as (qw, qx, qy, qz)")
    if not np.all(np.isfinite(q)):
        raise ConfigurationError("quaternion (qw, qx, qy, qz) is not finite: pass finite numbers")
    if np.any(np.all(q == 0.0, axis=-1)):
        raise ConfigurationError("quaternion (qw, qx, qy, qz) is zero: it has no rotation (identity is 1, 0, 0, 0)")
    return _unit(q)


def quat_wxyz_to_matrix(q_wxyz: np.ndarray) -> np.ndarray:
    """``(..., 4)`` quaternion, scalar first, to ``(..., 3, 3)``; normalized first
    (`normalize_quaternion`, so zero or non-finite ones raise `ConfigurationError`)."""
    q = normalize_quaternion(q_wxyz)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - z * w)
    R[..., 0, 2] = 2 * (x * z + y * w)
    R[..., 1, 0] = 2 * (x * y + z * w)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - x * w)
    R[..., 2, 0] = 2 * (x * z - y * w)
    R[..., 2, 1] = 2 * (y * z + x * w)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def matrix_to_quat_wxyz(R: np.ndarray) -> np.ndarray:
    """``(..., 3, 3)`` rotation to a unit quaternion ``(..., 4)``, scalar first, ``w >= 0``.

    Uses the largest of the four diagonal combinations for each matrix, so it is
    accurate for every rotation (Shepperd's method).
    """
    R = np.asarray(R, dtype=np.float64)
    m00, m11, m22 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    # 4 q_i^2 for i = w, x, y, z; pick the largest to divide by.
    d = np.stack(
        [1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22],
        axis=-1,
    )
    k = np.argmax(d, axis=-1)
    s = 2.0 * np.sqrt(np.maximum(np.take_along_axis(d, k[..., None], -1)[..., 0], 1e-300))
    r21_m_r12 = R[..., 2, 1] - R[..., 1, 2]
    r02_m_r20 = R[..., 0, 2] - R[..., 2, 0]
    r10_m_r01 = R[..., 1, 0] - R[..., 0, 1]
    r01_p_r10 = R[..., 0, 1] + R[..., 1, 0]
    r02_p_r20 = R[..., 0, 2] + R[..., 2, 0]
    r12_p_r21 = R[..., 1, 2] + R[..., 2, 1]
    candidates = np.stack(
        [
            np.stack([s / 4, r21_m_r12 / s, r02_m_r20 / s, r10_m_r01 / s], -1),
            np.stack([r21_m_r12 / s, s / 4, r01_p_r10 / s, r02_p_r20 / s], -1),
            np.stack([r02_m_r20 / s, r01_p_r10 / s, s / 4, r12_p_r21 / s], -1),
            np.stack([r10_m_r01 / s, r02_p_r20 / s, r12_p_r21 / s, s / 4], -1),
        ],
        axis=-2,
    )
    q = _unit(np.take_along_axis(candidates, k[..., None, None], -2)[..., 0, :])
    return np.where(q[..., :1] < 0, -q, q)


def skew_vector(R: np.ndarray) -> np.ndarray:
    """``vee((R - R^T) / 2)``: equals ``sin(angle) * axis`` for a rotation."""
    return 0.5 * np.stack(
        [R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]],
        axis=-1,
    )


def rotation_angle(R: np.ndarray) -> np.ndarray:
    """Geodesic angle [rad] in [0, pi] of rotations ``(..., 3, 3)``.

    ``atan2(|sin|, cos)`` from the skew part and the trace: accurate to a few ulp
    both near 0 (where ``arccos`` of the trace loses ~1e-8 rad) and near pi.
    """
    sin = np.linalg.norm(skew_vector(R), axis=-1)
    cos = 0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1.0)
    return np.arctan2(sin, cos)


def angle_about_axis(R: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The angle [rad] in (-pi, pi] of the rotation about unit ``axis`` closest to ``R``.

    Exact for a rotation about ``axis``; for any other ``R`` it is the Frobenius-nearest
    such rotation's angle (``R`` projected onto the joint's one degree of freedom).
    """
    axis = np.asarray(axis, dtype=np.float64)
    sin = skew_vector(R) @ axis
    # tr(R) = 1 + 2 cos for a pure rotation about axis; the axis term removes the rest.
    aRa = np.einsum("i,...ij,j->...", axis, R, axis)
    cos = 0.5 * (np.trace(R, axis1=-2, axis2=-1) - aRa)
    return np.arctan2(sin, cos)


def make_transform(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Stack rotations ``(..., 3, 3)`` and translations ``(..., 3)`` into ``(..., 4, 4)``."""
    R = np.asarray(R, dtype=np.float64)
    p = np.asarray(p, dtype=np.float64)
    shape = np.broadcast_shapes(R.shape[:-2], p.shape[:-1])
    T = np.zeros(shape + (4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = p
    T[..., 3, 3] = 1.0
    return T


def invert_transform(T: np.ndarray) -> np.ndarray:
    """Inverse of rigid transforms ``(..., 4, 4)``: ``T_b_a`` from ``T_a_b``."""
    R = T[..., :3, :3]
    Rt = np.swapaxes(R, -1, -2)
    return make_transform(Rt, -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3]))


def plane_basis(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors ``(e1, e2)`` spanning the plane normal to unit ``normal``.

    ``(e1, e2, normal)`` is right-handed, and for ``normal = +z`` it is ``(x, y)``:
    ``e1, e2`` are the images of x and y under the smallest rotation taking z to
    ``normal`` (for ``normal = -z``, the rotation by pi about x). Planar joints use it.
    """
    n = np.asarray(normal, dtype=np.float64)
    z = np.array([0.0, 0.0, 1.0])
    c = float(n @ z)
    v = np.cross(z, n)
    s = float(np.linalg.norm(v))
    # Only an exactly (anti)parallel normal lacks a rotation axis: a normal 1e-9 rad from
    # -z still has one, and the special case there would tilt the plane off its normal.
    if s == 0.0:
        R = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        R = axis_angle_to_matrix(v / s, np.arctan2(s, c))
    return R[:, 0].copy(), R[:, 1].copy()
