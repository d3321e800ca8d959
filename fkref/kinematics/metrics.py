"""Error metrics shared by the whole harness: position [m] and rotation [rad] errors."""

from __future__ import annotations

import numpy as np

from fkref.spatial import rotation_angle

__all__ = ["position_error", "rotation_error"]


def position_error(T_a: np.ndarray, T_b: np.ndarray) -> np.ndarray:
    """``||p_a - p_b||`` [m] of transforms ``(..., 4, 4)``."""
    return np.linalg.norm(np.asarray(T_a)[..., :3, 3] - np.asarray(T_b)[..., :3, 3], axis=-1)


def rotation_error(T_a: np.ndarray, T_b: np.ndarray) -> np.ndarray:
    """Geodesic angle [rad] of ``R_a^T R_b``, in [0, pi], for ``(..., 4, 4)`` or ``(..., 3, 3)``.

    Accurate near 0 and near pi (see `fkref.spatial.rotation_angle`).
    """
    R_a = np.asarray(T_a)[..., :3, :3]
    R_b = np.asarray(T_b)[..., :3, :3]
    return rotation_angle(np.swapaxes(R_a, -1, -2) @ R_b)
