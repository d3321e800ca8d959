"""The mass, the centre of mass and its Jacobian, from the ``<inertial>`` elements.

``com = sum m_i p_i / M`` with ``p_i = x_i + R_i c_i`` each link's centre of mass in the
world. Each joint moves the mass beyond it: with subtree mass ``M_k`` and moment
``S_k = sum m_i p_i`` over that subtree, a joint's column of ``d com / d v`` is
``M_k u + w x (S_k - M_k c)`` over ``M``, for a column that turns about ``w`` through
``c`` or translates along ``u`` (the Jacobians' columns, `fkref.kinematics.jacobian`).

The compiled path computes both in one pass per pose, on a folded tree: links fixed to
their parent are merged into it (their masses and centres moved into its frame), so the
FK walks only the links a joint moves, as rigid-body engines do. Poses are spread over
the cores (``numba.prange``). Without numba, the NumPy path (`_numpy_com`): FK of every
link, then array operations; the tests hold the two equal.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fkref.errors import ConfigurationError
from fkref.kinematics import compiled
from fkref.kinematics.compiled import FIXED
from fkref.kinematics.fk import FREE_BASE, joint_motion
from fkref.kinematics.fk_numpy import rodrigues_terms
from fkref.kinematics.jacobian import static_columns, velocity_names
from fkref.model.config import Configuration
from fkref.spatial import invert_transform, make_transform

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["mass", "center_of_mass", "center_of_mass_jacobian", "center_of_mass_and_jacobian"]


def _masses(robot: Robot) -> list[tuple[str, float, np.ndarray]]:
    """``(link, mass, com in the link frame)`` for links with ``<inertial>`` and a mass."""
    return [
        (link.name, float(link.mass), np.array(link.inertial_origin.xyz, dtype=np.float64))
        for link in robot.links
        if link.inertial_origin is not None and link.mass is not None
    ]


def mass(robot: Robot) -> float:
    """Total mass [kg]: the sum of ``<inertial><mass>`` (links without one weigh 0)."""
    return float(sum(m for _, m, _ in _masses(robot)))


def _total_mass(robot: Robot) -> float:
    total = mass(robot)
    if not total > 0.0:
        raise ConfigurationError(
            f"{robot.source}: total mass is {total} kg, so the centre of mass is undefined "
            "(no link has a positive <inertial><mass>)"
        )
    return total


@dataclass(frozen=True)
class FoldedMass:
    """The robot prepared once for `_com_kernel`: the FK of the kept links (`fk`, a
    `CompiledFK` over them), each kept link's mass and first moment ``m c`` in its own
    frame, its subtree mass, and one row per Jacobian column (`fkref.kinematics.jacobian._StaticColumns`
    re-expressed on the kept links, the constant parts pre-multiplied)."""

    fk: compiled.CompiledFK
    mass: np.ndarray  # (k,)
    moment: np.ndarray  # (k, 3)
    subtree_mass: np.ndarray  # (k,)
    parent: np.ndarray  # (m,) kept link of the column's joint frame, -1: the world
    direction: np.ndarray  # (m, 3) the direction in that link's frame
    point: np.ndarray  # (m, 3) the joint frame's origin in that link's frame
    child: np.ndarray  # (m,) kept link whose origin is the reference point when at_child
    rotational: np.ndarray  # (m,) bool
    at_child: np.ndarray  # (m,) bool
    moved: np.ndarray  # (m,) kept link whose subtree the column moves
    column: np.ndarray  # (m,) velocity column
    weight: np.ndarray  # (m,) mimic multiplier x edge direction, over the total mass
    total: float
    nv: int


def fold_fixed_links(robot: Robot) -> FoldedMass:
    full = robot._compiled_fk
    n_links = full.n_links
    # Kept: the root, every link a joint moves, and the parent of a joint walked backwards
    # (its constant part cannot be folded into the joint's origin, which comes first).
    kept = {0}
    for s in range(len(full._kind)):
        if full._kind[s] != FIXED:
            kept.add(int(full._child[s]))
            if full._reverse[s]:
                kept.add(int(full._parent[s]))
    anchor = np.zeros(n_links, np.int64)  # each link's kept ancestor-or-self (new index)
    T_anchor = np.zeros((n_links, 4, 4))  # the link's pose in it
    T_anchor[0] = np.eye(4)
    steps: list[int] = []
    origins: list[np.ndarray] = []
    n_kept = 1
    for s in range(len(full._kind)):
        p, c = int(full._parent[s]), int(full._child[s])
        if full._kind[s] == FIXED:
            constant = invert_transform(full._origin[s]) if full._reverse[s] else full._origin[s]
            if c not in kept:
                anchor[c], T_anchor[c] = anchor[p], T_anchor[p] @ constant
                continue
            origin = T_anchor[p] @ constant  # a kept fixed link: one constant step
        else:  # reversed joints have a kept parent: T_anchor[p] is the identity
            origin = T_anchor[p] @ full._origin[s]
        anchor[c], T_anchor[c] = n_kept, np.eye(4)
        n_kept += 1
        steps.append(s)
        origins.append(origin)
    fk = copy.copy(full)
    idx = np.array(steps, np.int64)
    fk.n_links = n_kept
    fk._kind = full._kind[idx]
    fk._parent = anchor[full._parent[idx]]
    fk._child = anchor[full._child[idx]]
    fk._reverse = full._reverse[idx] & (full._kind[idx] != FIXED)
    fk._col = full._col[idx]
    fk._origin = np.array(origins).reshape(-1, 4, 4)
    fk._axis = full._axis[idx]
    fk._rod = np.array([rodrigues_terms(o[:3, :3], a) for o, a in zip(fk._origin, fk._axis)]).reshape(-1, 3, 3, 3)
    fk._e1, fk._e2 = full._e1[idx], full._e2[idx]
    # Masses moved into their kept link: m and m c (c in the kept link's frame).
    index = robot.link_index
    m_kept, moment = np.zeros(n_kept), np.zeros((n_kept, 3))
    for name, link_mass, centre in _masses(robot):
        i = index[name]
        m_kept[anchor[i]] += link_mass
        moment[anchor[i]] += link_mass * (T_anchor[i, :3, :3] @ centre + T_anchor[i, :3, 3])
    subtree = m_kept.copy()
    for s in reversed(range(len(steps))):  # children before parents
        subtree[fk._parent[s]] += subtree[fk._child[s]]
    static = static_columns(robot)
    parent = np.where(static.parent < 0, -1, anchor[np.maximum(static.parent, 0)])
    frame = np.where((static.parent < 0)[:, None, None], np.eye(4), T_anchor[np.maximum(static.parent, 0)]) @ static.origin
    total = mass(robot)  # 0 for a massless model, which the callers reject first
    return FoldedMass(
        fk=fk, mass=m_kept, moment=moment, subtree_mass=subtree,
        parent=parent.astype(np.int64),
        direction=np.einsum("mij,mj->mi", frame[:, :3, :3], static.direction),
        point=np.ascontiguousarray(frame[:, :3, 3]),
        child=anchor[static.child].astype(np.int64),
        rotational=static.rotational, at_child=static.at_child,
        moved=np.array([anchor[index[key or robot.root_link]] for key in static.keys], np.int64),
        column=static.column.astype(np.int64),
        weight=static.weight / total if total > 0 else static.weight,
        total=total, nv=len(velocity_names(robot)),
    )


def _base_poses(robot: Robot, values: dict[str, np.ndarray]) -> np.ndarray:
    if not robot.floating_base:
        return np.eye(4)[None]
    R, p = joint_motion(FREE_BASE, values[robot.floating_base])
    return np.ascontiguousarray(make_transform(R, p), dtype=np.float64)


def center_of_mass_and_jacobian(robot: Robot, q: Configuration | None = None, batch_size: int | None = None,
                                method: str = "compiled") -> tuple[np.ndarray, np.ndarray]:
    """The centre of mass ``(3,)`` / ``(B, 3)`` [m] and its Jacobian ``(3, nv)`` /
    ``(B, 3, nv)`` in world axes, from one pass (``method="numpy"``: the NumPy path)."""
    total = _total_mass(robot)
    if method not in ("compiled", "numpy"):
        raise ConfigurationError(f"{robot.source}: method {method!r}, expected 'compiled' or 'numpy'")
    if method == "numpy" or compiled.com_kernel is None:
        return _numpy_com(robot, q, batch_size, total)
    folded = robot._folded_mass
    with np.errstate(over="ignore", invalid="ignore"):
        values, batch_shape = robot.joint_values(robot.neutral_configuration() if q is None else q, batch_size)
        B = int(np.prod(batch_shape)) if batch_shape else 1
        fk = folded.fk
        qm = np.empty((B, max(fk._width, 1)))
        start = 0
        for name, nq in fk._columns:
            qm[:, start:start + nq] = values[name]
            start += nq
        com, J = np.empty((B, 3)), np.zeros((B, 3, folded.nv))
        compiled.center_of_mass_kernel(fk._kind, fk._parent, fk._child, fk._reverse, fk._col, fk._origin, fk._rod, fk._axis, fk._e1,
                                       fk._e2, qm, _base_poses(robot, values), folded.mass, folded.moment,
                                       folded.subtree_mass, folded.parent, folded.direction, folded.point, folded.child,
                                       folded.rotational, folded.at_child, folded.moved, folded.column, folded.weight,
                                       total, com, J)
    return com.reshape(batch_shape + (3,)), J.reshape(batch_shape + (3, folded.nv))


def center_of_mass(robot: Robot, q: Configuration | None = None, batch_size: int | None = None) -> np.ndarray:
    """World position ``(3,)`` or ``(B, 3)`` [m] of the centre of mass."""
    return center_of_mass_and_jacobian(robot, q, batch_size)[0]


def center_of_mass_jacobian(robot: Robot, q: Configuration | None = None, batch_size: int | None = None) -> np.ndarray:
    """``d com / d v``, ``(3, nv)`` or ``(B, 3, nv)``, in world axes."""
    return center_of_mass_and_jacobian(robot, q, batch_size)[1]


def _numpy_com(robot: Robot, q: Configuration | None, batch_size: int | None, total: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """The NumPy path: every link's pose, then the same sums as array operations."""
    from fkref.kinematics.jacobian import flat_columns

    poses = robot.fk(q, batch_size, method="numpy")
    batch_shape = poses.batch_shape
    n = len(robot.link_names)
    T = np.asarray(poses.array).reshape(-1, n, 4, 4)
    order = robot.link_index
    items = _masses(robot)
    idx = np.array([order[name] for name, _, _ in items], dtype=np.intp)
    m = np.array([link_mass for _, link_mass, _ in items], dtype=np.float64).reshape(-1)
    c = np.array([centre for _, _, centre in items], dtype=np.float64).reshape(-1, 3)
    S = np.zeros((n, T.shape[0], 3))
    Ti = np.swapaxes(T[:, idx], 0, 1)  # (k, B, 4, 4)
    S[idx] = m[:, None, None] * (np.einsum("kbij,kj->kbi", Ti[:, :, :3, :3], c) + Ti[:, :, :3, 3])
    sub_mass = np.zeros(n)
    sub_mass[idx] = m
    for edge in reversed(robot._tree.edges):  # children before parents
        S[order[edge.parent]] += S[order[edge.child]]
        sub_mass[order[edge.parent]] += sub_mass[order[edge.child]]
    com = S[0] / total
    static = static_columns(robot)
    nv = len(velocity_names(robot))
    moved = np.array([order[key or robot.root_link] for key in static.keys], dtype=np.intp)
    u, w, point = flat_columns(static, T)
    M_k = sub_mass[moved][None, :, None]
    contribution = M_k * u + np.cross(w, np.swapaxes(S[moved], 0, 1) - M_k * point)  # (B, m, 3)
    W = np.zeros((len(static.keys), nv))
    np.add.at(W, (np.arange(len(static.keys)), static.column), static.weight)
    J = np.swapaxes(contribution, 1, 2) @ W / total
    return com.reshape(batch_shape + (3,)), J.reshape(batch_shape + (3, nv))
