"""Compare an engine's link poses with the reference's, link by link."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from fkref.engines.tolerances import Tolerance
from fkref.kinematics.metrics import position_error, rotation_error

__all__ = ["LinkError", "compare_poses", "compare_jacobians", "compare_com", "disagreeing_links", "describe"]


@dataclass(frozen=True)
class LinkError:
    """Per pose errors of one link: ``position`` [m] and ``rotation`` [rad], shape ``(B,)``;
    ``distance`` [m] is the reference position's distance from the frame's origin."""

    position: np.ndarray
    rotation: np.ndarray
    distance: np.ndarray

    def ratio(self, tol: Tolerance) -> np.ndarray:
        """How far outside tolerance, per pose: the larger of position error / allowed
        position error (relative term included) and rotation error / allowed rotation
        error; above 1 is outside. NaN (an engine returning NaN) counts as infinitely far:
        NaN never agrees. The one score every part of fkref ranks and judges by."""
        allowed = tol.position + tol.position_relative * self.distance
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio = np.maximum(self.position / allowed, self.rotation / tol.rotation)
        return np.where(np.isnan(ratio), np.inf, ratio)

    def exceeds(self, tol: Tolerance) -> np.ndarray:
        return self.ratio(tol) > 1.0


def compare_poses(reference: Mapping[str, np.ndarray], engine: Mapping[str, np.ndarray]) -> dict[str, LinkError]:
    """Errors of every link the engine provides, against the reference ``(B, 4, 4)`` poses."""
    return {
        link: LinkError(
            position_error(T, reference[link]),
            rotation_error(reference[link], T),
            np.linalg.norm(reference[link][..., :3, 3], axis=-1),
        )
        for link, T in engine.items()
    }


def _worst_column(diff: np.ndarray) -> np.ndarray:
    """``(B, 3, nv)`` -> ``(B,)``: the largest column norm (0 when nv = 0)."""
    norms = np.linalg.norm(diff, axis=-2)
    return norms.max(axis=-1, initial=0.0) if norms.shape[-1] else np.zeros(norms.shape[:-1])


def compare_jacobians(
    reference: Mapping[str, np.ndarray], engine: Mapping[str, np.ndarray], distance: Mapping[str, np.ndarray]
) -> dict[str, LinkError]:
    """Errors of ``(B, 6, nv)`` Jacobians: ``position`` is the worst column's linear
    velocity error [m/s per unit of coordinate rate], ``rotation`` its angular velocity
    error [rad/s per unit]; NaN anywhere makes both NaN. ``distance`` [m] per entry (its
    point's distance from the frame's origin) scales the relative tolerance: linear
    columns are angular velocities times lever arms."""
    out = {}
    for key, J in engine.items():
        diff = np.asarray(J, dtype=np.float64) - reference[key]
        bad = ~np.all(np.isfinite(diff), axis=(-2, -1))
        position, rotation = _worst_column(diff[:, :3]), _worst_column(diff[:, 3:])
        out[key] = LinkError(np.where(bad, np.nan, position), np.where(bad, np.nan, rotation), distance[key])
    return out


def compare_com(reference: Mapping[str, np.ndarray], engine: Mapping[str, np.ndarray]) -> dict[str, LinkError]:
    """Errors of the centre of mass: ``"com"`` ``(B, 3)`` (position error [m]) and
    ``"com_jacobian"`` ``(B, 3, nv)`` (worst column [m/s per unit rate]); no rotation."""
    out = {}
    distance = np.linalg.norm(reference["com"], axis=-1) if "com" in reference else None
    for key, value in engine.items():
        diff = np.asarray(value, dtype=np.float64) - reference[key]
        if key == "com":
            error = np.linalg.norm(diff, axis=-1)
        else:
            bad = ~np.all(np.isfinite(diff), axis=(-2, -1))
            error = np.where(bad, np.nan, _worst_column(diff))
        error = np.where(np.isfinite(error), error, np.nan)
        d = distance if distance is not None else np.zeros(error.shape)
        out[key] = LinkError(error, np.zeros(error.shape), d)
    return out


def disagreeing_links(errors: Mapping[str, LinkError], tol: Tolerance) -> set[str]:
    return {link for link, e in errors.items() if np.any(e.exceeds(tol))}


def describe(link: str, error: LinkError, reference: np.ndarray, engine: np.ndarray, tol: Tolerance) -> str:
    """The worst pose of one link, in words, with both poses."""
    b = int(np.argmax(error.ratio(tol)))
    with np.printoptions(precision=6, suppress=True):
        return (
            f"link {link!r} off by {error.position[b]:.3g} m and {error.rotation[b]:.3g} rad at pose {b} "
            f"(tolerance {tol.position:g} m + {tol.position_relative:g} m/m, {tol.rotation:g} rad: {tol.reason})\n"
            f"reference T =\n{reference[b]}\nengine T =\n{engine[b]}"
        )
