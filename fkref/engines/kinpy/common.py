"""What every format's loader shares: `KinpyModel` (the loaded chain, driven and read),
the chain read from its builder (`read_chain`), and `finish`, which makes the
`KinpyModel` of a chain."""

from __future__ import annotations

from collections.abc import Callable, Mapping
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
    names,
    one_line,
)
from fkref.robot import Robot

__all__ = ["KinpyModel", "finish", "read_chain"]


@dataclass
class KinpyModel(EngineModel):
    chain: Any = None  # kinpy.chain.Chain
    joint_order: list[str] = field(default_factory=list)  # its joint names
    # Per joint of joint_order, the fkref joint (or mimic joint) whose value it takes.
    joint_sources: list[str] = field(default_factory=list)
    # fkref link -> (its link in forward_kinematics' result, the frame a SerialChain to it
    # ends at); None for a link it has no frame for whose pose is the identity (MJCF's
    # world body: the frame its poses are in).
    links: dict[str, tuple[str, str] | None] = field(default_factory=dict)
    # (4, 4) left-multiplied onto its poses: SDFormat's model frame -> the root link's frame.
    root_inverse: np.ndarray | None = None
    # Per link: its SerialChain (None when no joint moves it), the chain's joints as
    # indices into joint_order, and M with J_fkref = J_kinpy @ M; built on first use.
    serial: dict[str, tuple[Any, np.ndarray, np.ndarray]] = field(default_factory=dict)

    @property
    def link_order(self) -> list[str]:
        """The fkref links it provides, in fkref's order."""
        return list(self.links)

    def _link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        """Every link's pose in the root link's (MJCF: the world's) frame, per pose."""
        out = {name: np.empty((batch_size, 4, 4)) for name in self.links}
        columns = [(name, values[source][:, 0]) for name, source in zip(self.joint_order, self.joint_sources)]
        keys = [(link, None if key is None else key[0]) for link, key in self.links.items()]
        chain = self.chain
        for b in range(batch_size):
            th = {name: float(column[b]) for name, column in columns}
            poses = chain.forward_kinematics(th)
            for link, key in keys:
                out[link][b] = np.eye(4) if key is None else poses[key].matrix()
        if self.root_inverse is not None:
            out = {link: self.root_inverse @ T for link, T in out.items()}
        return out

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        return compose_floating_base(self.robot, values, self._link_poses(values, batch_size))

    def _serial_chains(self) -> dict[str, tuple[Any, np.ndarray, np.ndarray]]:
        if not self.serial:
            from kinpy.chain import SerialChain

            index: dict[str, int] = {}
            for i, name in enumerate(self.joint_order):
                index.setdefault(name, i)
            fkref_name = dict(zip(self.joint_order, self.joint_sources))
            root = self.chain._root.name
            for link, key in self.links.items():
                serial, joints = None, []
                if key is not None and key[1] != root:
                    serial = SerialChain(self.chain, key[1])
                    joints = serial.get_joint_parameter_names()
                M = column_map(self.robot, {fkref_name.get(n, n): i for i, n in enumerate(joints)}, len(joints))
                self.serial[link] = (serial if joints else None, np.array([index[n] for n in joints], dtype=int), M)
        return self.serial

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        if frame != "world_aligned":
            raise ValueError(f"kinpy computes Jacobians in the root frame's axes only, not {frame!r}")
        th = np.zeros((batch_size, len(self.joint_order)))
        for i, source in enumerate(self.joint_sources):
            th[:, i] = values[source][:, 0]
        out = {}
        for link, (serial, idx, M) in self._serial_chains().items():
            J = np.zeros((batch_size, 6, len(idx)))
            if serial is not None:
                for b in range(batch_size):
                    J[b] = serial.jacobian(list(th[b, idx]))
            out[link] = J @ M
        if self.root_inverse is not None:  # rows from the model frame's axes into the root link's
            R = self.root_inverse[:3, :3]
            out = {link: np.concatenate([R @ J[:, :3], R @ J[:, 3:]], axis=1) for link, J in out.items()}
        if not self.robot.floating_base:
            return out
        positions = {link: T[:, :3, 3] for link, T in self._link_poses(values, batch_size).items()}
        return compose_floating_base_jacobians(self.robot, values, out, positions)


# Deeper paths get no Jacobian: every link's serial-chain Jacobian costs O(depth^2) in
# Python per pose (1.4 s per pose on the 241-link edge/deep_chain, 6 minutes a case).
_JACOBIAN_DEPTH_LIMIT = 150


def _depth(robot: Robot) -> int:
    parent = {j.child: j.parent for j in robot.joints}
    deepest = 0
    for link in robot.link_names:
        n = 0
        while link in parent:
            link, n = parent[link], n + 1
        deepest = max(deepest, n)
    return deepest


def read_chain(build: Callable[[], Any]) -> tuple[Any, list[Any], list[str], np.ndarray]:
    """The chain ``build()`` makes, its frames, its joint names and its root link's pose
    at zero; any exception of its parsers a `LoadFailed`."""
    try:
        chain = build()
        frames = list(chain)
        joint_order = list(chain.get_joint_parameter_names())
        root_pose = chain.forward_kinematics(dict.fromkeys(joint_order, 0.0))[chain._root.link.name].matrix()
    except Exception as exc:  # noqa: BLE001 - its parsers raise many kinds
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    return chain, frames, joint_order, root_pose


def finish(robot: Robot, chain: Any, joint_order: list[str], links: dict[str, tuple[str, str] | None],
           joint_names: dict[str, str], adaptations: list[Adaptation],
           root_inverse: np.ndarray | None = None) -> KinpyModel:
    """The `KinpyModel` of a loaded chain: fkref's links it has (``links``), kinpy's name
    of each fkref joint (``joint_names``), the format's adaptations so far."""
    by_kinpy_name: dict[str, list[str]] = {}
    for name in (*robot.joint_names, *robot.mimics):
        by_kinpy_name.setdefault(joint_names[name], []).append(name)
    unknown = [n for n in joint_order if n not in by_kinpy_name]
    if unknown:
        raise LoadFailed(f"kinpy chain has joints fkref does not know: {names(unknown)}")
    sources = [by_kinpy_name[n][0] for n in joint_order]
    if robot.mimics:
        adaptations.append(MIMIC_DRIVEN)
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_COMPOSED)
    if any(name in robot.mimics for name in sources):
        adaptations.append(MIMIC_COLUMNS_FOLDED)
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_JACOBIAN_COMPOSED)
    depth = _depth(robot)
    missing = {link: "no link of that name in the chain" for link in robot.named_links if link not in links}
    return KinpyModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=missing,
        chain=chain,
        joint_order=joint_order,
        joint_sources=sources,
        links=links,
        root_inverse=root_inverse,
        jacobian_frames=("world_aligned",) if depth <= _JACOBIAN_DEPTH_LIMIT else (),
        not_computed={} if depth <= _JACOBIAN_DEPTH_LIMIT else {
            "jacobian": f"kinpy: not computed on a path of {depth} links (its Jacobian is O(depth^2) Python "
                        f"per link: 1.4 s per pose on edge/deep_chain; the adapter stops at "
                        f"{_JACOBIAN_DEPTH_LIMIT})"},
    )
