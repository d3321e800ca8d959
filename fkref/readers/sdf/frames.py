"""SDFormat's frame graph, for `fkref.readers.sdf.reader`: every frame's pose at the initial configuration.

Each frame (a link, joint, ``<frame>``, model, or the world) has a raw pose ``X_R_F``
relative to one other frame R (its ``//pose/@relative_to`` or that element's default)
and is attached to one frame (a link moves with itself, a joint with its child, a
``<frame>`` with its ``@attached_to``, a model with its canonical link). Poses are
resolved in the top model's frame ``M``: ``X_M_F`` is ``X_M_R @ X_R_F`` down the chain
of ``relative_to``; the world's is the inverse of the top model's pose. Chains are walked
iteratively, so a long chain costs no recursion and a cycle is an error naming it.

Frames are named by their scoped names: ``link`` in the top model, ``arm::link`` in a
nested model ``arm``; a nested model's own frame is its scoped name (``arm``, also
reachable as ``arm::__model__``), the top model's is ``__model__``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from fkref.errors import SDFError
from fkref.spatial import invert_transform, make_transform, rpy_to_matrix

__all__ = ["FrameNode", "FrameGraph", "MODEL_FRAME", "WORLD", "matrix_to_rpy", "pose_matrix"]

MODEL_FRAME = "__model__"  # the top model's frame: every pose is resolved in it
WORLD = "world"
_IDENTITY = np.eye(4)
_IDENTITY.setflags(write=False)


def pose_matrix(xyz: tuple[float, float, float], rpy: tuple[float, float, float]) -> np.ndarray:
    """``(4, 4)`` from a position and fixed-axis roll, pitch, yaw (SDFormat's and URDF's)."""
    return make_transform(rpy_to_matrix(np.array(rpy, dtype=np.float64)), np.array(xyz, dtype=np.float64))


def matrix_to_rpy(R: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw [rad] with ``rpy_to_matrix(rpy) == R``, accurate to a few ulp for
    every rotation, gimbal lock (pitch +-pi/2) included.

    Pitch comes from ``atan2(-R20, hypot(R00, R10))`` (well conditioned everywhere), yaw
    from ``atan2(R10, R00)``. Near gimbal lock that yaw is poorly determined, so roll is
    not read from ``R21, R22`` (then tiny) but from ``Rz(yaw)^T R = Ry(pitch) Rx(roll)``,
    whose second row ``(0, cos roll, -sin roll)`` has unit size whatever the pitch: the
    roll then absorbs the yaw's error, and the product reproduces ``R``.
    """
    R = np.asarray(R, dtype=np.float64)
    yaw = math.atan2(R[1, 0], R[0, 0])  # atan2(0, 0) = 0 at exact gimbal lock
    c, s = math.cos(yaw), math.sin(yaw)
    # Rz(yaw)^T @ R: rows 0 and 1 rotated back about z; row 2 unchanged.
    m00 = c * R[0, 0] + s * R[1, 0]
    m11 = -s * R[0, 1] + c * R[1, 1]
    m12 = -s * R[0, 2] + c * R[1, 2]
    pitch = math.atan2(-R[2, 0], m00)
    roll = math.atan2(-m12, m11)
    return (roll + 0.0, pitch + 0.0, yaw + 0.0)  # + 0.0: no -0.0 in origins


@dataclass
class FrameNode:
    """One frame. ``relative_to`` and ``attached_to`` are scoped frame names, filled in
    once every element of the file is known (None: the graph's root, or not applicable).

    ``placement``: for a model placed by ``@placement_frame``, that frame's scoped name:
    the raw pose is then the placement frame's, and the model frame's is derived from it.
    ``where`` and ``error`` name the element in messages.
    """

    name: str
    kind: str  # "link", "joint", "frame", "model", "world"
    pose: np.ndarray
    where: str
    error: Callable[[str, str], SDFError]
    relative_to: str | None = None
    attached_to: str | None = None
    placement: str | None = None
    chain_where: str = ""  # the element whose @relative_to (or default) makes the link, for cycle messages


class FrameGraph:
    """The frames of one model (its nested and included models too) and their poses."""

    def __init__(self) -> None:
        self.nodes: dict[str, FrameNode] = {}
        self._in_model: dict[str, np.ndarray] = {MODEL_FRAME: _IDENTITY}
        self._links: dict[str, str] = {}

    def add(self, node: FrameNode) -> None:
        self.nodes[node.name] = node

    # -- poses -------------------------------------------------------------------------
    def in_model(self, name: str) -> np.ndarray:
        """``X_M_F``: frame ``name``'s pose in the top model's frame."""
        known = self._in_model.get(name)
        if known is not None:
            return known
        # Walk up to a frame whose pose is known, then compose back down.
        chain: list[str] = []
        on_chain: dict[str, int] = {}
        current: str | None = name
        while current is not None and current not in self._in_model:
            if current in on_chain:
                self._cycle(chain[on_chain[current]:] + [current], "relative_to")
            on_chain[current] = len(chain)
            chain.append(current)
            current = self.nodes[current].relative_to
        X = self._in_model[current] if current is not None else _IDENTITY
        for frame in reversed(chain):
            X = X @ self._raw(frame)
            self._in_model[frame] = X
        return self._in_model[name]

    def relative(self, frame: str, to: str) -> np.ndarray:
        """``X_to_frame``: frame's pose in frame ``to``. When ``to`` lies on ``frame``'s
        chain of ``relative_to`` (a joint posed in its child, the default), only the raw
        poses between them are multiplied: no inverse, no rounding of what cancels."""
        if frame == to:
            return _IDENTITY
        X = _IDENTITY
        current: str | None = frame
        seen: set[str] = set()
        while current is not None and current != to and current not in seen:
            seen.add(current)
            node = self.nodes.get(current)
            if node is None or node.relative_to is None:
                break
            X = self._raw(current) @ X
            current = node.relative_to
        if current == to:
            return X
        return invert_transform(self.in_model(to)) @ self.in_model(frame)

    def _raw(self, name: str) -> np.ndarray:
        node = self.nodes[name]
        if node.placement is None:
            return node.pose
        # //pose places the placement frame P: X_R_P = X_R_M @ X_M_P, so X_R_M = X_R_P @ X_M_P^-1.
        # X_M_P lies inside the model, whose frames all resolve up to M itself.
        return node.pose @ invert_transform(self.relative(node.placement, name))

    # -- attachment --------------------------------------------------------------------
    def attached_link(self, name: str) -> str:
        """The link (or the world) frame ``name`` moves with: follows ``attached_to``
        (a joint is attached to its child, a model to its canonical link)."""
        known = self._links.get(name)
        if known is not None:
            return known
        chain: list[str] = []
        on_chain: dict[str, int] = {}
        current = name
        while self.nodes[current].kind not in ("link", "world") and current not in self._links:
            if current in on_chain:
                self._cycle(chain[on_chain[current]:] + [current], "attached_to")
            on_chain[current] = len(chain)
            chain.append(current)
            target = self.nodes[current].attached_to
            assert target is not None, current  # set for every frame, joint and model
            current = target
        link = self._links.get(current, current)
        for frame in chain:
            self._links[frame] = link
        return link

    def _cycle(self, frames: list[str], attribute: str) -> None:
        first = self.nodes[frames[0]]
        shown = " -> ".join(repr(f) for f in frames)
        if attribute == "relative_to":
            raise first.error(first.chain_where or first.where,
                              f"the poses form a cycle of @relative_to (or of its default): {shown}")
        raise first.error(first.where, f"the frames' @attached_to form a cycle: {shown}")
