"""Link poses from FK, and the frame operations on them.

``poses[link]`` is ``T_world_link`` (``(4, 4)``, or ``(B, 4, 4)`` for a batch), where
"world" is the root link's frame, or the world frame when the robot has a floating base.
A point ``p_link`` given in a link's frame sits at ``p_world = x + R @ p_link``.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

import numpy as np
from numpy.typing import ArrayLike

from fkref.errors import UnknownNameError, format_choices
from fkref.spatial import invert_transform

__all__ = ["LinkPoses"]


class LinkPoses(Mapping[str, np.ndarray]):
    """Every link's pose, keyed by link name; ``array`` stacks them.

    ``array`` has shape ``(n_links, 4, 4)`` or ``(B, n_links, 4, 4)``, links in
    ``link_names`` order. ``frame`` names the frame the poses are expressed in.
    """

    def __init__(self, array: np.ndarray, link_names: tuple[str, ...], frame: str) -> None:
        self.array = array
        self.link_names = link_names
        self.frame = frame
        self._index = {name: i for i, name in enumerate(link_names)}

    def index(self, link: str) -> int:
        try:
            return self._index[link]
        except KeyError:
            raise UnknownNameError(f"no link {link!r} ({format_choices(link, self.link_names)})") from None

    def __getitem__(self, link: str) -> np.ndarray:
        return self.array[..., self.index(link), :, :]

    def __iter__(self) -> Iterator[str]:
        return iter(self.link_names)

    def __len__(self) -> int:
        return len(self.link_names)

    def __repr__(self) -> str:
        return f"LinkPoses({len(self)} links in frame {self.frame!r}, array shape {self.array.shape})"

    @property
    def batch_shape(self) -> tuple[int, ...]:
        return self.array.shape[:-3]

    def point_to_world(self, link: str, p_link: ArrayLike) -> np.ndarray:
        """``p_world = x + R @ p_link`` for points ``(..., 3)`` given in ``link``'s frame."""
        T = self[link]
        return (T[..., :3, :3] @ np.asarray(p_link, dtype=np.float64)[..., None])[..., 0] + T[..., :3, 3]

    def point_from_world(self, link: str, p_world: ArrayLike) -> np.ndarray:
        """``p_link = R^T (p_world - x)``: the inverse of `point_to_world`."""
        T = self[link]
        d = np.asarray(p_world, dtype=np.float64) - T[..., :3, 3]
        return (np.swapaxes(T[..., :3, :3], -1, -2) @ d[..., None])[..., 0]

    def direction_to_world(self, link: str, v_link: ArrayLike) -> np.ndarray:
        """``v_world = R @ v_link``: a direction (free vector) is only rotated."""
        return (self[link][..., :3, :3] @ np.asarray(v_link, dtype=np.float64)[..., None])[..., 0]

    def direction_from_world(self, link: str, v_world: ArrayLike) -> np.ndarray:
        """``v_link = R^T @ v_world``."""
        R = self[link][..., :3, :3]
        return (np.swapaxes(R, -1, -2) @ np.asarray(v_world, dtype=np.float64)[..., None])[..., 0]

    def relative(self, link: str, reference: str) -> np.ndarray:
        """``T_reference_link``: the pose of ``link`` in ``reference``'s frame
        (``poses.relative("toe", "thigh")`` is the toe in the thigh's frame)."""
        return invert_transform(self[reference]) @ self[link]
