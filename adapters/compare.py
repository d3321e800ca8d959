"""Compare an engine's link poses with the reference's, link by link."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

import fkref

from .tolerances import Tolerance

__all__ = ["LinkError", "compare_poses", "disagreeing_links", "describe"]


@dataclass(frozen=True)
class LinkError:
    """Per pose errors of one link: ``position`` [m] and ``rotation`` [rad], shape ``(B,)``;
    ``distance`` [m] is the reference position's distance from the frame's origin."""

    position: np.ndarray
    rotation: np.ndarray
    distance: np.ndarray

    def exceeds(self, tol: Tolerance) -> np.ndarray:
        allowed = tol.position + tol.position_relative * self.distance
        return (self.position > allowed) | (self.rotation > tol.rotation)


def compare_poses(reference: fkref.LinkPoses, engine: Mapping[str, np.ndarray]) -> dict[str, LinkError]:
    """Errors of every link the engine provides, against the reference ``(B, 4, 4)`` poses."""
    return {
        link: LinkError(
            fkref.position_error(T, reference[link]),
            fkref.rotation_error(reference[link], T),
            np.linalg.norm(reference[link][..., :3, 3], axis=-1),
        )
        for link, T in engine.items()
    }


def disagreeing_links(errors: Mapping[str, LinkError], tol: Tolerance) -> set[str]:
    return {link for link, e in errors.items() if np.any(e.exceeds(tol))}


def describe(link: str, error: LinkError, reference: np.ndarray, engine: np.ndarray, tol: Tolerance) -> str:
    """The worst pose of one link, in words, with both poses."""
    b = int(np.argmax(np.maximum(error.position / tol.position, error.rotation / tol.rotation)))
    with np.printoptions(precision=6, suppress=True):
        return (
            f"link {link!r} off by {error.position[b]:.3g} m and {error.rotation[b]:.3g} rad at pose {b} "
            f"(tolerance {tol.position:g} m + {tol.position_relative:g} m/m, {tol.rotation:g} rad: {tol.reason})\n"
            f"reference T =\n{reference[b]}\nengine T =\n{engine[b]}"
        )
