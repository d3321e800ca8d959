"""What every format's loader shares: `PytorchKinematicsModel` (the loaded chain, driven
and read), the depth past which it computes no Jacobian (`SERIAL_DEPTH_LIMIT`), and
`finish`, which makes the `PytorchKinematicsModel` of a float64 chain."""

from __future__ import annotations

import copy
import sys
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fkref.engines.base import (
    FLOATING_BASE_COMPOSED,
    FLOATING_BASE_JACOBIAN_COMPOSED,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    Adaptation,
    EngineModel,
    LoadFailed,
    column_map,
    compose_floating_base,
    compose_floating_base_jacobians,
    one_line,
)
from fkref.robot import Robot

__all__ = ["SERIAL_DEPTH_LIMIT", "PytorchKinematicsModel", "finish"]


# SerialChain deep-copies each ancestor frame with its whole subtree, recursively (6
# Python frames per level), once per link: past ~160 frames deep that is a RecursionError
# at Python's default limit, and the work grows as depth^3 (50 s of CPU for the 129 frames
# of edge/pybullet_128_links). The adapter raises the recursion limit while it builds
# them (8 frames per level leaves a margin), and computes no Jacobian for a deeper path
# (edge/deep_chain's 241: minutes).
SERIAL_DEPTH_LIMIT = 150
_FRAMES_PER_LEVEL = 8



@dataclass
class PytorchKinematicsModel(EngineModel):
    chain: Any = None  # pytorch_kinematics.Chain
    joint_order: list[str] = field(default_factory=list)  # its joint parameters (th's columns), its names
    # Per th column, the fkref joint (or mimic joint) whose value it takes.
    joint_sources: list[str] = field(default_factory=list)
    frames: dict[str, str] = field(default_factory=dict)  # fkref link -> its frame's name in the chain
    # (4, 4) left-multiplied onto its poses: SDFormat's model frame -> the root link's frame.
    root_inverse: np.ndarray | None = None
    # Per link: its SerialChain, the chain's joints as indices into joint_order, and M
    # with J_fkref = J_engine @ M; built on first use.
    serial: dict[str, tuple[Any, np.ndarray, np.ndarray]] = field(default_factory=dict)
    # Each frame name's first pytorch_kinematics.Frame, depth-first (what its find_frame returns).
    frames_by_name: dict[str, Any] = field(default_factory=dict)

    @property
    def frame_names(self) -> list[str]:
        """The fkref links it provides, in fkref's order."""
        return list(self.frames)

    def _th(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        th = np.zeros((batch_size, len(self.joint_order)))
        for i, source in enumerate(self.joint_sources):
            th[:, i] = values[source][:, 0]
        return th

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import torch

        th = self._th(values, batch_size)
        with torch.no_grad():
            out = self.chain.forward_kinematics(torch.from_numpy(th), frame_indices=None)
        poses = {link: out[name].get_matrix().numpy().astype(np.float64) for link, name in self.frames.items()}
        if self.root_inverse is not None:
            poses = {link: self.root_inverse @ T for link, T in poses.items()}
        return compose_floating_base(self.robot, values, poses)

    def _serial_chain(self, link: str) -> Any:
        """``SerialChain(chain, frame)`` for ``link``'s frame, built as that constructor
        builds it without its cost on a tree (it initializes a Chain of the whole tree and
        deep-copies every ancestor's whole subtree): ``Chain(path)``, ``path`` shallow
        copies of the frames from the root to it, each with the next as its only child,
        the first's joint and link offset reset (as it resets them: the root is the
        origin of its Jacobians)."""
        import pytorch_kinematics as pk
        import torch

        chain = self.chain
        ancestors = chain.parents_indices[chain.frame_to_idx[self.frames[link]]]
        path = [copy.copy(self.frames_by_name[chain.idx_to_frame[int(i)]]) for i in ancestors]
        for parent, child in zip(path, path[1:]):
            parent.children = [child]
        path[-1].children = []
        path[0].joint = pk.frame.Joint()
        path[0].link = copy.copy(path[0].link)
        path[0].link.offset = None
        return pk.SerialChain(pk.Chain(path[0], dtype=torch.float64), self.frames[link], dtype=torch.float64)

    def _serial_chains(self) -> dict[str, tuple[Any, np.ndarray, np.ndarray]]:
        if not self.serial:
            index: dict[str, int] = {}
            fkref_name: dict[str, str] = {}
            for i, (name, source) in enumerate(zip(self.joint_order, self.joint_sources)):
                index.setdefault(name, i)  # as its Chain: a repeated name's first column
                fkref_name.setdefault(name, source)
            limit = sys.getrecursionlimit()
            sys.setrecursionlimit(max(limit, _FRAMES_PER_LEVEL * SERIAL_DEPTH_LIMIT + 1000))
            try:
                for link in self.frames:
                    serial = self._serial_chain(link)
                    joints = serial.get_joint_parameter_names()
                    engine_columns = {fkref_name.get(n, n): i for i, n in enumerate(joints)}
                    M = column_map(self.robot, engine_columns, len(joints))
                    self.serial[link] = (serial, np.array([index[n] for n in joints], dtype=int), M)
            finally:
                sys.setrecursionlimit(limit)
        return self.serial

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        if frame != "world_aligned":
            raise ValueError(f"pytorch-kinematics computes Jacobians in the root frame's axes only, not {frame!r}")
        import torch

        th = self._th(values, batch_size)
        floating = self.robot.floating_base is not None
        out, positions = {}, {}
        with torch.no_grad():
            for link, (serial, idx, M) in self._serial_chains().items():
                if floating:
                    J, T = serial.jacobian(torch.from_numpy(th[:, idx]), ret_eef_pose=True)
                    positions[link] = T[:, :3, 3].numpy().astype(np.float64)
                else:
                    J = serial.jacobian(torch.from_numpy(th[:, idx]))
                out[link] = J.numpy().astype(np.float64) @ M
        return compose_floating_base_jacobians(self.robot, values, out, positions)


def _walk(chain: Any) -> list[Any]:
    """Every frame of ``chain``, depth-first from its root."""
    frames, stack = [], [chain._root]
    while stack:
        frame = stack.pop()
        frames.append(frame)
        stack.extend(reversed(frame.children))
    return frames


def finish(robot: Robot, chain: Any, link_names: Mapping[str, str], joint_names: Mapping[str, str],
           adaptations: list[Adaptation], root_inverse: np.ndarray | None = None) -> PytorchKinematicsModel:
    """The model of a float64 ``chain``: ``link_names`` maps fkref's links to its frame
    names, ``joint_names`` fkref's joints (and mimic joints) to its joint names; a frame
    name several frames share (its forward_kinematics returns one of them) is missing."""
    try:
        frames = _walk(chain)
        joint_order = list(chain.get_joint_parameter_names())
        depth = max(len(ancestors) for ancestors in chain.parents_indices)
    except Exception as exc:  # noqa: BLE001 - a chain it built but cannot walk
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    count = Counter(frame.name for frame in frames)
    by_name: dict[str, Any] = {}
    for frame in frames:  # a repeated name's first, depth-first: the frame its find_frame returns
        by_name.setdefault(frame.name, frame)
    by_engine_name: dict[str, list[str]] = {}
    for name in (*robot.joint_names, *robot.mimics):
        if name in joint_names:
            by_engine_name.setdefault(joint_names[name], []).append(name)
    sources: list[str] = []
    taken = Counter[str]()
    for name in joint_order:
        candidates = by_engine_name.get(name, [])
        if not candidates:
            raise LoadFailed(f"pytorch-kinematics chain has joints fkref does not know: {name!r}")
        sources.append(candidates[min(taken[name], len(candidates) - 1)])
        taken[name] += 1
    if robot.mimics:
        adaptations.append(MIMIC_DRIVEN)
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_COMPOSED)
    if any(source in robot.mimics for source in sources):
        adaptations.append(MIMIC_COLUMNS_FOLDED)
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_JACOBIAN_COMPOSED)
    present, missing = {}, {}
    for link in robot.named_links:
        frame_name = link_names.get(link)
        if frame_name is None or count[frame_name] == 0:
            missing[link] = "no frame of that name in the chain"
        elif count[frame_name] > 1:
            missing[link] = (f"its chain has {count[frame_name]} frames named {frame_name!r} (forward_kinematics "
                             "returns one)")
        else:
            present[link] = frame_name
    return PytorchKinematicsModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=missing,
        chain=chain,
        joint_order=joint_order,
        joint_sources=sources,
        frames=present,
        root_inverse=root_inverse,
        jacobian_frames=("world_aligned",) if depth <= SERIAL_DEPTH_LIMIT else (),
        not_computed={} if depth <= SERIAL_DEPTH_LIMIT else {
            "jacobian": f"pytorch-kinematics: no Jacobian on a path of {depth} frames (its SerialChain copies "
                        f"frames recursively: RecursionError beyond about 160; the adapter stops at "
                        f"{SERIAL_DEPTH_LIMIT})"},
        frames_by_name=by_name,
    )


