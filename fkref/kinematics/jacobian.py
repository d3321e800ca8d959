"""Reference geometric Jacobians, computed from the FK poses (the centre of mass and its
Jacobian, built on the same columns: `fkref.kinematics.mass`).

Velocity coordinates (``robot.velocity_names``, ``nv`` of them) follow the joint-type
table (`fkref.model.joints`): a one-coordinate joint contributes the rate of its value;
planar ``(x, y, theta)`` the rates of its coordinates; floating (and the floating base)
``(vx, vy, vz, wx, wy, wz)``, the linear velocity of the child's origin then the angular
velocity, both in the joint frame (for the floating base the joint frame is the world);
ball ``(wx, wy, wz)``, the angular velocity in the joint frame.
Mimic joints have no column: their motion adds to their master's column times the
multiplier.

A Jacobian has rows ``[linear (3); angular (3)]``; "world" is the frame FK poses are in
(``robot.frame``: the root link's, or the world with a floating base). For a link with
pose ``T = (R, x)`` and a point ``p_link`` fixed in it (default its origin) at
``p = x + R p_link`` in the world:

- ``"world_aligned"``: ``[v_p; omega]``, the velocity of the point and the angular
  velocity, both in world axes (Pinocchio's LOCAL_WORLD_ALIGNED);
- ``"local"``: ``[R^T v_p; R^T omega]``, the same in the link's axes (LOCAL);
- ``"world"``: the spatial twist ``[v_p - omega x p; omega]``: the velocity of the
  (link-fixed) point passing through the world origin (WORLD). It is the same for
  every point of the link, so ``point`` does not change it.

How: each joint on the path from the root to the link moves the subtree beyond it. For
each of its velocity coordinates k the joint gives, in the world, an angular velocity
``w_k`` and the velocity ``u_k`` of a reference point ``c_k``; a point ``p`` of the
subtree then moves at ``u_k + w_k x (p - c_k)``. Revolute and continuous: ``w = R_J a``
(the axis in the world, ``R_J`` the joint frame's rotation), ``u = 0`` at the joint
frame's origin; prismatic: ``w = 0``, ``u = R_J a``; planar: x and y translate along
``R_J e1``, ``R_J e2`` (`fkref.spatial.plane_basis`), theta turns about ``R_J n``
through the URDF child's origin; floating: ``u = R_J e_i`` and ``w = R_J e_i`` at the
URDF child's origin; ball: ``w = R_J e_i`` at the joint frame's origin. These are the velocities of the URDF child relative to the URDF
parent; an edge walked backwards (after `Robot.reroot`) moves its subtree, the URDF
parent's side, relative to the URDF child's: the same velocity field negated.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from fkref.errors import ConfigurationError, format_choices
from fkref.kinematics.threads import parallel_worth_it
from fkref.model.elements import JointType
from fkref.spatial import plane_basis

if TYPE_CHECKING:
    from fkref.model.config import Configuration
    from fkref.robot import Robot

__all__ = ["FRAMES", "velocity_names", "jacobian", "link_jacobians"]

FRAMES = ("world_aligned", "local", "world")


@dataclass(frozen=True)
class _Column:
    """One velocity coordinate's effect on the subtree beyond a tree edge, in the world.

    ``column`` indexes the robot's velocity vector, ``weight`` is the mimic multiplier
    times the edge's direction (+1, or -1 for an edge walked backwards); ``w``, ``u``,
    ``c`` are ``(B, 3)``: angular velocity, velocity of the reference point, its position.
    """

    column: int
    weight: float
    w: np.ndarray
    u: np.ndarray
    c: np.ndarray


def velocity_names(robot: Robot) -> tuple[str, ...]:
    """Every velocity coordinate, in ``robot.coordinates`` order (floating base first)."""
    return tuple(name for c in robot.coordinates for name in c.kind.velocity_names(c.name))


def _offsets(robot: Robot) -> dict[str, int]:
    """The first column of each independent joint."""
    offsets, n = {}, 0
    for c in robot.coordinates:
        offsets[c.name] = n
        n += c.type.nv
    return offsets


def _poses(robot: Robot, q: Configuration | None, batch_size: int | None) -> tuple[np.ndarray, tuple[int, ...]]:
    """FK poses as ``(B, n_links, 4, 4)`` and the batch shape."""
    poses = robot.fk(q, batch_size)
    batch_shape = poses.batch_shape
    return poses.array.reshape((-1,) + poses.array.shape[-3:]), batch_shape


def _edge_columns(robot: Robot, T: np.ndarray, keys: set[str] | None = None) -> dict[str, list[_Column]]:
    """The columns each tree edge contributes, keyed by the edge's child link; the
    floating base under the key ``""`` (it moves every link). Only ``keys`` if given."""
    index = robot.link_index
    offsets = _offsets(robot)
    B = T.shape[0]
    out: dict[str, list[_Column]] = {}
    if robot.floating_base is not None and (keys is None or "" in keys):
        base = offsets[robot.floating_base]
        root = T[:, index[robot.root_link], :3, 3]
        zero = np.zeros((B, 3))
        cols = []
        for i in range(3):
            e = np.zeros((B, 3))
            e[:, i] = 1.0
            cols.append(_Column(base + i, 1.0, zero, e, root))
            cols.append(_Column(base + 3 + i, 1.0, e, zero, root))
        out[""] = cols
    for edge in robot._tree.edges:
        joint = edge.joint
        if joint.type.nq == 0 or (keys is not None and edge.child not in keys):
            continue
        if joint.mimic is not None:
            mimic = robot.mimics.get(joint.name)
            if mimic is None:  # pragma: no cover - resolve_mimics resolves every moving mimic joint
                continue
            first, multiplier = offsets[mimic.master], mimic.multiplier
        else:
            first, multiplier = offsets[joint.name], 1.0
        weight = -multiplier if edge.reversed else multiplier
        # The joint frame and the URDF child, whichever way the edge is walked.
        T_parent = T[:, index[joint.parent]]
        T_joint = T_parent @ joint.origin.matrix
        R_J, p_J = T_joint[:, :3, :3], T_joint[:, :3, 3]
        p_child = T[:, index[joint.child], :3, 3]
        zero = np.zeros((B, 3))
        axis = R_J @ np.array(joint.axis)
        cols = []
        if joint.type in (JointType.REVOLUTE, JointType.CONTINUOUS):
            cols.append(_Column(first, weight, axis, zero, p_J))
        elif joint.type is JointType.PRISMATIC:
            cols.append(_Column(first, weight, zero, axis, p_J))
        elif joint.type is JointType.PLANAR:
            e1, e2 = plane_basis(np.array(joint.axis))
            cols.append(_Column(first, weight, zero, R_J @ e1, p_child))
            cols.append(_Column(first + 1, weight, zero, R_J @ e2, p_child))
            cols.append(_Column(first + 2, weight, axis, zero, p_child))
        elif joint.type is JointType.FLOATING:
            for i in range(3):
                cols.append(_Column(first + i, weight, zero, R_J[:, :, i], p_child))
            for i in range(3):
                cols.append(_Column(first + 3 + i, weight, R_J[:, :, i], zero, p_child))
        elif joint.type is JointType.BALL:  # turns about the joint frame's axes, through its origin
            for i in range(3):
                cols.append(_Column(first + i, weight, R_J[:, :, i], zero, p_J))
        else:  # pragma: no cover - a new joint type needs its columns here
            raise NotImplementedError(f"no Jacobian columns for {joint.type.value} joints")
        out[edge.child] = cols
    return out


@dataclass(frozen=True)
class _StaticColumns:
    """`_edge_columns` as flat arrays, one row per edge column, in ``keys`` order (the
    floating base ``""`` first, then each edge's child in tree order): the pose-
    independent part, so that a batch's columns take a few array operations, not a few
    per edge. Each column's direction ``d`` is fixed in its joint frame (the world's for
    the floating base); it turns (``rotational``) or translates; its reference point is
    the joint frame's origin or the URDF child's (``at_child``)."""

    keys: tuple[str, ...]  # per column: its `_edge_columns` key
    column: np.ndarray  # (m,) velocity column
    weight: np.ndarray  # (m,) mimic multiplier x edge direction
    parent: np.ndarray  # (m,) link index of the joint's parent, -1 for the world (floating base)
    origin: np.ndarray  # (m, 4, 4) the joint's origin in its parent (identity for the floating base)
    child: np.ndarray  # (m,) link index of the URDF child (the root for the floating base)
    direction: np.ndarray  # (m, 3)
    rotational: np.ndarray  # (m,) bool
    at_child: np.ndarray  # (m,) bool


def static_columns(robot: Robot) -> _StaticColumns:
    index = robot.link_index
    offsets = _offsets(robot)
    rows: list[tuple[str, int, float, int, np.ndarray, int, np.ndarray, bool, bool]] = []
    eye = np.eye(3)
    if robot.floating_base is not None:
        base, root = offsets[robot.floating_base], index[robot.root_link]
        for i in range(3):
            rows.append(("", base + i, 1.0, -1, np.eye(4), root, eye[i], False, True))
            rows.append(("", base + 3 + i, 1.0, -1, np.eye(4), root, eye[i], True, True))
    for edge in robot._tree.edges:
        joint = edge.joint
        if joint.type.nq == 0:
            continue
        if joint.mimic is not None:
            mimic = robot.mimics.get(joint.name)
            if mimic is None:  # pragma: no cover - resolve_mimics resolves every moving mimic joint
                continue
            first, multiplier = offsets[mimic.master], mimic.multiplier
        else:
            first, multiplier = offsets[joint.name], 1.0
        weight = -multiplier if edge.reversed else multiplier
        parent, child, origin = index[joint.parent], index[joint.child], joint.origin.matrix
        axis = np.array(joint.axis, dtype=np.float64)
        if joint.type in (JointType.REVOLUTE, JointType.CONTINUOUS, JointType.PRISMATIC):
            rotational = joint.type is not JointType.PRISMATIC
            rows.append((edge.child, first, weight, parent, origin, child, axis, rotational, False))
        elif joint.type is JointType.PLANAR:
            e1, e2 = plane_basis(axis)
            rows.append((edge.child, first, weight, parent, origin, child, e1, False, True))
            rows.append((edge.child, first + 1, weight, parent, origin, child, e2, False, True))
            rows.append((edge.child, first + 2, weight, parent, origin, child, axis, True, True))
        elif joint.type is JointType.FLOATING:
            for i in range(3):
                rows.append((edge.child, first + i, weight, parent, origin, child, eye[i], False, True))
            for i in range(3):
                rows.append((edge.child, first + 3 + i, weight, parent, origin, child, eye[i], True, True))
        elif joint.type is JointType.BALL:  # as in _edge_columns: at the joint frame's origin
            for i in range(3):
                rows.append((edge.child, first + i, weight, parent, origin, child, eye[i], True, False))
        else:  # pragma: no cover - a new joint type needs its columns here
            raise NotImplementedError(f"no Jacobian columns for {joint.type.value} joints")
    m = len(rows)
    return _StaticColumns(
        keys=tuple(r[0] for r in rows),
        column=np.array([r[1] for r in rows], dtype=np.intp),
        weight=np.array([r[2] for r in rows], dtype=np.float64),
        parent=np.array([r[3] for r in rows], dtype=np.intp),
        origin=np.array([r[4] for r in rows], dtype=np.float64).reshape(m, 4, 4),
        child=np.array([r[5] for r in rows], dtype=np.intp),
        direction=np.array([r[6] for r in rows], dtype=np.float64).reshape(m, 3),
        rotational=np.array([r[7] for r in rows], dtype=bool),
        at_child=np.array([r[8] for r in rows], dtype=bool),
    )


def flat_columns(static: _StaticColumns, T: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``u, w, c`` ``(B, m, 3)`` of every edge column for poses ``T`` (as `_Column`);
    compiled when numba is there."""
    if _compiled_columns is not None:
        B, m = T.shape[0], len(static.keys)
        u, w, c = np.empty((B, m, 3)), np.empty((B, m, 3)), np.empty((B, m, 3))
        _compiled_columns(np.ascontiguousarray(T), static.parent.astype(np.int64), static.origin,
                          static.child.astype(np.int64), static.direction, static.rotational, static.at_child, u, w, c)
        return u, w, c
    B = T.shape[0]
    padded = np.concatenate([T, np.broadcast_to(np.eye(4), (B, 1, 4, 4))], axis=1)  # index -1: the world
    T_joint = padded[:, static.parent] @ static.origin  # (B, m, 4, 4)
    d = np.einsum("bmij,mj->bmi", T_joint[:, :, :3, :3], static.direction)
    rot = static.rotational[None, :, None]
    w = np.where(rot, d, 0.0)
    u = np.where(rot, 0.0, d)
    c = np.where(static.at_child[None, :, None], T[:, static.child][:, :, :3, 3], T_joint[:, :, :3, 3])
    return u, w, c


def _path(robot: Robot, link: str) -> list[str]:
    """Keys of `_edge_columns` whose motion moves ``link``: the edges from the root."""
    parent = {edge.child: edge.parent for edge in robot._tree.edges}
    keys = []
    while link in parent:
        keys.append(link)
        link = parent[link]
    if robot.floating_base is not None:
        keys.append("")
    return keys


def _check_link(robot: Robot, link: str) -> None:
    robot.link(link)  # UnknownNameError listing the links


def _check_frame(robot: Robot, frame: str) -> None:
    if frame not in FRAMES:
        raise ConfigurationError(
            f"{robot.source}: Jacobian frame {frame!r} ({format_choices(str(frame), FRAMES)})"
        )


def _point(robot: Robot, point: ArrayLike | None) -> np.ndarray:
    if point is None:
        return np.zeros(3)
    p = np.asarray(point, dtype=np.float64)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ConfigurationError(f"{robot.source}: point of shape {p.shape}, expected 3 finite numbers in the link frame")
    return p


def jacobian(
    robot: Robot,
    q: Configuration | None,
    link: str,
    frame: str = "world_aligned",
    point: ArrayLike | None = None,
    batch_size: int | None = None,
) -> np.ndarray:
    """The geometric Jacobian of ``link`` (module docstring), ``(6, nv)`` or ``(B, 6, nv)``."""
    _check_link(robot, link)
    _check_frame(robot, frame)
    p_link = _point(robot, point)
    T, batch_shape = _poses(robot, q, batch_size)
    B = T.shape[0]
    i = robot.link_names.index(link)
    R, x = T[:, i, :3, :3], T[:, i, :3, 3]
    p = x + R @ p_link  # (B, 3) the point in the world
    nv = len(velocity_names(robot))
    J = np.zeros((B, 6, nv))
    path = _path(robot, link)
    columns = _edge_columns(robot, T, set(path))
    for key in path:
        for col in columns.get(key, ()):
            J[:, :3, col.column] += col.weight * (col.u + np.cross(col.w, p - col.c))
            J[:, 3:, col.column] += col.weight * col.w
    if frame == "local":
        Rt = np.swapaxes(R, -1, -2)
        J = np.concatenate([Rt @ J[:, :3], Rt @ J[:, 3:]], axis=1)
    elif frame == "world":
        # v at the world origin: v_p - w x p = v_p + p x w.
        J[:, :3] += np.cross(p[:, None, :], np.swapaxes(J[:, 3:], -1, -2)).swapaxes(-1, -2)
    return J.reshape(batch_shape + (6, nv))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` over the second axis of ``(B, 3, ...)`` arrays (``a`` may be ``(B, 3, 1)``)."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                     a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


def _in_frame(J_world: np.ndarray, T: np.ndarray, frame: str) -> np.ndarray:
    """A link's spatial Jacobian ``(B, 6, nv)`` ("world") expressed at its origin in ``frame``."""
    if frame == "world":
        return J_world
    R, x = T[:, :3, :3], T[:, :3, 3]
    J = J_world.copy()
    J[:, :3] += _cross(J_world[:, 3:], x[:, :, None])  # the origin's velocity: v_x = v_O + w x x
    if frame == "local":
        Rt = np.swapaxes(R, -1, -2)
        J[:, :3], J[:, 3:] = Rt @ J[:, :3], Rt @ J[:, 3:]
    return J


def _structure(robot: Robot, static: _StaticColumns) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per link: the indices of the edge columns (``static``'s rows) that move it, and
    ``W`` ``(k, nv)`` mapping them onto velocity columns with their weights (mimic
    multipliers, reversed edges), so that ``J = C[idx] @ W``."""
    nv = len(velocity_names(robot))
    rows: dict[str, list[int]] = {}
    for j, key in enumerate(static.keys):
        rows.setdefault(key, []).append(j)
    out = {}
    for link in robot.link_names:
        idx = np.array([j for key in _path(robot, link) for j in rows.get(key, ())], dtype=np.intp)
        W = np.zeros((len(idx), nv))
        np.add.at(W, (np.arange(len(idx)), static.column[idx]), static.weight[idx])
        out[link] = (idx, W)
    return out


def link_jacobians(
    robot: Robot,
    q: Configuration | None,
    frame: str = "world_aligned",
    links: tuple[str, ...] | None = None,
    batch_size: int | None = None,
) -> dict[str, np.ndarray]:
    """The Jacobian of every link (or of ``links``) at its origin, ``{link: (B, 6, nv)}``
    (``(6, nv)`` unbatched), from one FK pass.

    The spatial ("world") Jacobian does not depend on the point: each edge column is
    ``[u + c x w; w]`` whatever link it moves, so every edge column is computed once
    (``C``, ``(B, 6, m)``) and a link's spatial Jacobian is ``C`` of the edges on its
    path, weighted onto velocity columns (``C[idx] @ W``, mimics included); it is then
    expressed at the link's origin in ``frame`` (same as `jacobian`).
    """
    _check_frame(robot, frame)
    wanted = robot.link_names if links is None else links
    for link in wanted:
        _check_link(robot, link)
    T, batch_shape = _poses(robot, q, batch_size)
    B = T.shape[0]
    plan: JacobianPlan = robot._jacobian_plan
    static, structure, nv = plan.static, plan.structure, plan.nv
    u, w, c = flat_columns(static, T)
    C = np.empty((B, 6, len(static.keys)))
    C[:, :3] = np.swapaxes(u + np.cross(c, w), 1, 2)  # the spatial column: the world origin's velocity
    C[:, 3:] = np.swapaxes(w, 1, 2)
    if _compiled_assemble is not None:
        J = _assemble_compiled(plan.csr(tuple(wanted)), C, T, len(wanted), nv, frame)
        return {link: J[:, i].reshape(batch_shape + (6, nv)) for i, link in enumerate(wanted)}
    index = robot.link_index
    out = {}
    for link in wanted:
        idx, W = structure[link]
        J_world = C[:, :, idx] @ W if len(idx) else np.zeros((B, 6, nv))
        out[link] = _in_frame(J_world, T[:, index[link]], frame).reshape(batch_shape + (6, nv))
    return out


_FRAME_CODES = {"world": 0, "world_aligned": 1, "local": 2}


class JacobianPlan:
    """What `link_jacobians` needs of a robot that does not depend on the poses, built
    once per robot (`Robot._jacobian_plan`): rebuilding it cost more than the arithmetic
    at the harness's blocks of a few hundred poses."""

    def __init__(self, robot: Robot) -> None:
        self.static = static_columns(robot)
        self.structure = _structure(robot, self.static)
        self.nv = len(velocity_names(robot))
        self._index = robot.link_index
        self._csr: dict[tuple[str, ...], tuple[np.ndarray, ...]] = {}

    def csr(self, wanted: tuple[str, ...]) -> tuple[np.ndarray, ...]:
        """``rows, indptr, cols, targets, weights, uptr, ucols`` of `_assemble`: each
        wanted link's edge columns with their velocity column and weight, and its
        velocity columns that can be nonzero, each once."""
        found = self._csr.get(wanted)
        if found is None:
            indptr, cols, targets, weights, uptr, ucols = [0], [], [], [], [0], []
            for link in wanted:
                idx, W = self.structure[link]
                for k, j in enumerate(idx):
                    for t in np.flatnonzero(W[k]):
                        cols.append(j)
                        targets.append(t)
                        weights.append(W[k, t])
                indptr.append(len(cols))
                ucols += sorted(set(targets[indptr[-2]:]))
                uptr.append(len(ucols))
            found = (np.array([self._index[link] for link in wanted], np.int64), np.array(indptr, np.int64),
                     np.array(cols, np.int64), np.array(targets, np.int64), np.array(weights, np.float64),
                     np.array(uptr, np.int64), np.array(ucols, np.int64))
            self._csr[wanted] = found
        return found


def _assemble_compiled(csr: tuple[np.ndarray, ...], C: np.ndarray, T: np.ndarray, n_wanted: int, nv: int,
                       frame: str) -> np.ndarray:
    """``(B, n_wanted, 6, nv)``: `_assemble` over the plan's flat arrays."""
    out = np.empty((C.shape[0], n_wanted, 6, nv))  # zeroed by the kernel
    assert _compiled_assemble is not None and _compiled_assemble_poses is not None
    args = (C, T, *csr, _FRAME_CODES[frame], out)
    # Work in joint steps (`fkref.kinematics.threads`, ~30 ns): an entry is 6 multiply-adds, a
    # column's change of frame about 20 operations, some 10 entries make a step; and
    # the output's first touch, about 1 ns a number (fresh pages), 30 a step.
    per_pose = (len(csr[2]) + 3 * len(csr[6])) // 10 + n_wanted * 6 * nv // 30
    if parallel_worth_it(C.shape[0] * per_pose):
        _compiled_assemble(*args)
    else:
        one_thread: Any = _compiled_assemble_poses
        one_thread(*args, 0, C.shape[0])
    return out


def _assemble(C, T, rows, indptr, cols, targets, weights, uptr, ucols, frame, out):  # pragma: no cover - compiled
    """`_assemble_poses` on numba's threads, in blocks of poses."""
    B = C.shape[0]
    n_blocks = min(B, 64)
    for block in numba.prange(n_blocks):
        _assemble_poses(C, T, rows, indptr, cols, targets, weights, uptr, ucols, frame, out,
                        block * B // n_blocks, (block + 1) * B // n_blocks)


def _assemble_poses(C, T, rows, indptr, cols, targets, weights, uptr, ucols, frame, out,  # pragma: no cover
                    start, stop):
    """Per pose ``start:stop`` and wanted link: its spatial Jacobian from the edge columns
    ``C`` on its path, then (frame 1, 2) the origin's velocity ``v_O + w x x``, and (2)
    both rotated into the link's axes by ``R^T``: for its nonzero columns ``ucols``
    only (the others stay zero in every frame), which on a big tree are a few of nv."""
    nv = out.shape[3]
    for b in range(start, stop):
        for i in range(rows.shape[0]):
            J = out[b, i]
            for r in range(6):  # zeroed here, in parallel, rather than by np.zeros' page faults
                for t in range(nv):
                    J[r, t] = 0.0
            for p in range(indptr[i], indptr[i + 1]):
                k, t, w = cols[p], targets[p], weights[p]
                for r in range(6):
                    J[r, t] += w * C[b, r, k]
            if frame == 0:
                continue
            li = rows[i]
            x0, x1, x2 = T[b, li, 0, 3], T[b, li, 1, 3], T[b, li, 2, 3]
            R = T[b, li]
            for p in range(uptr[i], uptr[i + 1]):
                c = ucols[p]
                w0, w1, w2 = J[3, c], J[4, c], J[5, c]
                v0 = J[0, c] + w1 * x2 - w2 * x1
                v1 = J[1, c] + w2 * x0 - w0 * x2
                v2 = J[2, c] + w0 * x1 - w1 * x0
                if frame == 2:
                    J[0, c] = R[0, 0] * v0 + R[1, 0] * v1 + R[2, 0] * v2
                    J[1, c] = R[0, 1] * v0 + R[1, 1] * v1 + R[2, 1] * v2
                    J[2, c] = R[0, 2] * v0 + R[1, 2] * v1 + R[2, 2] * v2
                    J[3, c] = R[0, 0] * w0 + R[1, 0] * w1 + R[2, 0] * w2
                    J[4, c] = R[0, 1] * w0 + R[1, 1] * w1 + R[2, 1] * w2
                    J[5, c] = R[0, 2] * w0 + R[1, 2] * w1 + R[2, 2] * w2
                else:
                    J[0, c], J[1, c], J[2, c] = v0, v1, v2


def _columns(T, parent, origin, child, direction, rotational, at_child, u, w, c):  # pragma: no cover - compiled
    """`flat_columns` per pose and edge column: the joint frame ``T[parent] @ origin``
    (the world's for parent -1), the direction in the world, the reference point."""
    B, m = T.shape[0], parent.shape[0]
    for b in range(B):
        for j in range(m):
            p = parent[j]
            d0, d1, d2 = direction[j, 0], direction[j, 1], direction[j, 2]
            # the direction and the origin in the joint's parent: origin @ [d; 0], origin @ [0; 1]
            e0 = origin[j, 0, 0] * d0 + origin[j, 0, 1] * d1 + origin[j, 0, 2] * d2
            e1 = origin[j, 1, 0] * d0 + origin[j, 1, 1] * d1 + origin[j, 1, 2] * d2
            e2 = origin[j, 2, 0] * d0 + origin[j, 2, 1] * d1 + origin[j, 2, 2] * d2
            o0, o1, o2 = origin[j, 0, 3], origin[j, 1, 3], origin[j, 2, 3]
            for r in range(3):
                if p < 0:
                    d = e0 if r == 0 else (e1 if r == 1 else e2)
                    x = o0 if r == 0 else (o1 if r == 1 else o2)
                else:
                    d = T[b, p, r, 0] * e0 + T[b, p, r, 1] * e1 + T[b, p, r, 2] * e2
                    x = T[b, p, r, 0] * o0 + T[b, p, r, 1] * o1 + T[b, p, r, 2] * o2 + T[b, p, r, 3]
                if rotational[j]:
                    w[b, j, r] = d
                    u[b, j, r] = 0.0
                else:
                    w[b, j, r] = 0.0
                    u[b, j, r] = d
                c[b, j, r] = T[b, child[j], r, 3] if at_child[j] else x


try:  # the compiled path, as for FK (`fkref.kinematics.compiled`); NumPy otherwise
    import numba
except ImportError:  # pragma: no cover
    _compiled_assemble = _compiled_assemble_poses = _compiled_columns = None
else:
    _compiled_assemble_poses = numba.njit(cache=True, nogil=True)(_assemble_poses)
    _assemble_poses = _compiled_assemble_poses  # what _assemble's loop calls, compiled
    _compiled_assemble = numba.njit(cache=True, nogil=True, parallel=True)(_assemble)
    _compiled_columns = numba.njit(cache=True, nogil=True)(_columns)
