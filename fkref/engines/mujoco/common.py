"""What both formats' loaders share: `MujocoModel`, the compiled model, driven and read
(qpos from fkref's values, body frames, Jacobians and the centre of mass, MuJoCo's
velocity columns mapped to fkref's)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fkref.engines.base import EngineModel
from fkref.model.elements import JointType
from fkref.spatial import normalize_quaternion, quat_wxyz_to_matrix

__all__ = ["MujocoModel"]


@dataclass
class MujocoModel(EngineModel):
    model: Any = None  # mujoco.MjModel
    data: Any = None  # mujoco.MjData
    # (canonical joint name, type, qpos addresses) for every joint the adapter sets.
    slots: list[tuple[str, JointType, list[int]]] = field(default_factory=list)
    body_ids: dict[str, int] = field(default_factory=dict)
    # J_fkref = J_mujoco @ velocity_map, but for the free joint's angular columns, which
    # are in the root body's axes: (its first dof, its body, fkref's first column).
    velocity_map: np.ndarray | None = None
    free_joint: tuple[int, int, int] | None = None
    # Ball joints (MJCF): angular velocity in the child's axes in MuJoCo, in the joint
    # frame in fkref: (first dof, first qpos, fkref's first column); R from the quaternion.
    ball_joints: list[tuple[int, int, int]] = field(default_factory=list)

    def to_engine(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """Canonical values to ``qpos`` rows, ``(B, model.nq)``."""
        qpos = np.tile(self.model.qpos0, (batch_size, 1))
        for name, kind, adr in self.slots:
            v = values[name]
            if kind is JointType.FLOATING:
                qpos[:, adr[0] : adr[0] + 3] = v[:, :3]
                qpos[:, adr[0] + 3 : adr[0] + 7] = normalize_quaternion(v[:, 3:7])
            elif kind is JointType.BALL:
                qpos[:, adr[0] : adr[0] + 4] = normalize_quaternion(v)
            else:  # one qpos per coordinate: scalar joints, and planar's TX, TY, RZ
                for k, a in enumerate(adr):
                    qpos[:, a] = v[:, k]
        return qpos

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import mujoco

        qpos = self.to_engine(values, batch_size)
        ids = np.array(list(self.body_ids.values()), dtype=int)
        T = np.zeros((batch_size, len(ids), 4, 4))
        T[:, :, 3, 3] = 1.0
        m, d = self.model, self.data
        for b in range(batch_size):
            d.qpos[:] = qpos[b]
            mujoco.mj_kinematics(m, d)
            T[b, :, :3, :3] = d.xmat[ids].reshape(-1, 3, 3)
            T[b, :, :3, 3] = d.xpos[ids]
        return {name: T[:, i] for i, name in enumerate(self.body_ids)}

    def _columns(self, J: np.ndarray, R_root: np.ndarray | None, qpos: np.ndarray) -> np.ndarray:
        """MuJoCo's ``(B, ..., rows, model.nv)`` as fkref's columns ``(B, ..., rows, robot.nv)``."""
        assert self.velocity_map is not None
        out = J @ self.velocity_map
        lead = (1,) * (J.ndim - 3) + (3, 3)
        if self.free_joint is not None and R_root is not None:
            dof, _, col = self.free_joint
            # qvel[dof + 3 : dof + 6] = R^T w_world: J_fkref[:, w] = J_mujoco[:, w_body] @ R^T.
            Rt = np.swapaxes(R_root, -1, -2).reshape((R_root.shape[0],) + lead)
            out[..., col + 3 : col + 6] = J[..., dof + 3 : dof + 6] @ Rt
        for dof, adr, col in self.ball_joints:  # w_child = R(q)^T w_joint
            Rt = np.swapaxes(quat_wxyz_to_matrix(qpos[:, adr : adr + 4]), -1, -2).reshape((qpos.shape[0],) + lead)
            out[..., col : col + 3] = J[..., dof : dof + 3] @ Rt
        return out

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        import mujoco

        if frame not in self.jacobian_frames:
            raise ValueError(f"MuJoCo computes Jacobians in {self.jacobian_frames}, not {frame!r}")
        qpos = self.to_engine(values, batch_size)
        ids = list(self.body_ids.values())
        m, d = self.model, self.data
        J = np.zeros((batch_size, len(ids), 6, m.nv))
        root = self.free_joint[1] if self.free_joint is not None else None
        R_root = np.zeros((batch_size, 3, 3)) if root is not None else None
        for b in range(batch_size):
            d.qpos[:] = qpos[b]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)  # cdof and subtree_com, which mj_jac reads
            for k, bid in enumerate(ids):
                mujoco.mj_jacBody(m, d, J[b, k, :3], J[b, k, 3:], bid)
            if R_root is not None:
                R_root[b] = d.xmat[root].reshape(3, 3)
        out = self._columns(J, R_root, qpos)
        return {name: out[:, i] for i, name in enumerate(self.body_ids)}

    def center_of_mass(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import mujoco

        qpos = self.to_engine(values, batch_size)
        m, d = self.model, self.data
        com = np.zeros((batch_size, 3))
        J = np.zeros((batch_size, 3, m.nv))
        root = self.free_joint[1] if self.free_joint is not None else None
        R_root = np.zeros((batch_size, 3, 3)) if root is not None else None
        for b in range(batch_size):
            d.qpos[:] = qpos[b]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            com[b] = d.subtree_com[0]  # the world body's subtree: every body
            mujoco.mj_jacSubtreeCom(m, d, J[b], 0)
            if R_root is not None:
                R_root[b] = d.xmat[root].reshape(3, 3)
        out = {"com": com, "com_jacobian": self._columns(J, R_root, qpos)}
        return {key: out[key] for key in self.com_entries}
