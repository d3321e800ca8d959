"""The compiled path of the reference FK: `fkref.fk`'s formulation, one pose at a time
in machine code (numba), every link of a pose written while it is in cache, blocks of
poses spread over the cores (``numba.prange``; ``NUMBA_NUM_THREADS`` caps them) when
the call is big enough to gain from it (`fkref.threads`), else on the calling thread.
With ``links``, only the joints on the paths to those links are walked, in a scratch
pose, and only those links are written out.

Per joint, from constants prepared once (`CompiledFK` holds the tree as flat arrays):
``T_parent_child = T_parent_joint @ M(q)`` with the motion by the type's kernel code
(`fkref.joints.KernelCode`: fixed, rotation by Rodrigues' formula for revolute and
continuous, translation, planar, free, ball), inverted for a joint walked backwards after
re-rooting, then ``T_root_child = T_root_parent @ T_parent_child``.
``Robot.fk(method="compiled")`` (the default) runs it when numba is installed;
`fkref.fk_numpy` is the NumPy fallback and `fkref.fk` the plain oracle, and property
tests hold all three equal.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .fk_numpy import rodrigues_terms
from .joints import KernelCode
from .spatial import plane_basis
from .threads import parallel_worth_it
from .tree import Tree

try:
    import numba
except ImportError:  # pragma: no cover - numba is a dependency; this keeps fkref importable
    numba = None  # type: ignore[assignment]

AVAILABLE = numba is not None

__all__ = ["AVAILABLE", "CompiledFK", "kernel", "com_kernel", "center_of_mass_kernel"]

# Plain ints for the kernel's branches: numba freezes module-level ints as constants.
FIXED = int(KernelCode.FIXED)
ROTATION = int(KernelCode.ROTATION)
TRANSLATION = int(KernelCode.TRANSLATION)
PLANAR = int(KernelCode.PLANAR)
FREE = int(KernelCode.FREE)
BALL = int(KernelCode.BALL)
BRANCHES = frozenset({FIXED, ROTATION, TRANSLATION, PLANAR, FREE, BALL})  # codes `_poses` has a branch for


class CompiledFK:
    """A tree prepared once for `kernel`: one row per joint in every array."""

    def __init__(self, tree: Tree) -> None:
        index = {name: i for i, name in enumerate(tree.link_order)}
        self.n_links = len(tree.link_order)
        n = len(tree.edges)
        self._kind = np.zeros(n, np.int64)
        self._parent = np.zeros(n, np.int64)
        self._child = np.zeros(n, np.int64)
        self._reverse = np.zeros(n, np.bool_)
        self._col = np.zeros(n, np.int64)
        self._origin = np.zeros((n, 4, 4))
        self._rod = np.zeros((n, 3, 3, 3))  # A, B, C of Rodrigues' formula (fkref.fk_numpy)
        self._axis = np.zeros((n, 3))
        self._e1 = np.zeros((n, 3))  # plane_basis(axis), for planar joints
        self._e2 = np.zeros((n, 3))
        self._columns: list[tuple[str, int]] = []  # (joint, nq) in q-matrix order
        width = 0
        for s, edge in enumerate(tree.edges):
            joint = edge.joint
            kind = joint.type.kind
            if kind.kernel not in BRANCHES:  # pragma: no cover - a new code needs its branch in _poses
                raise NotImplementedError(f"compiled FK has no branch for {kind.kernel!r} ({joint.type.value} joints)")
            self._kind[s] = kind.kernel
            self._parent[s], self._child[s] = index[edge.parent], index[edge.child]
            self._reverse[s] = edge.reversed
            self._origin[s] = joint.origin.matrix
            self._axis[s] = joint.axis
            self._rod[s] = rodrigues_terms(self._origin[s, :3, :3], np.array(joint.axis))
            # Every joint's, used by planar ones only: cheaper than asking which need it.
            self._e1[s], self._e2[s] = plane_basis(np.array(joint.axis))
            if kind.nq:
                self._col[s] = width
                self._columns.append((joint.name, kind.nq))
                width += kind.nq
        self._width = width
        self._plans: dict[tuple[int, ...] | None, tuple[np.ndarray, np.ndarray]] = {}

    def forward_kinematics(self, values: dict[str, np.ndarray], T_world_root: np.ndarray | None, batch: int,
                           out: np.ndarray | None = None, links: tuple[int, ...] | None = None) -> np.ndarray:
        """Same contract as `fkref.fk.forward_kinematics`: ``(B, n_links, 4, 4)``, or
        ``(B, len(links), 4, 4)`` of the links at those indices; into ``out`` if given
        (the caller checked its shape, dtype and layout)."""
        q = np.empty((batch, max(self._width, 1)))
        start = 0
        for name, nq in self._columns:
            q[:, start : start + nq] = values[name]
            start += nq
        base = _IDENTITY if T_world_root is None else np.ascontiguousarray(T_world_root, dtype=np.float64)
        steps, sel = self._plan(links)
        if out is None:
            out = np.empty((batch, self.n_links if links is None else len(links), 4, 4))
        args = (self._kind, self._parent, self._child, self._reverse, self._col, self._origin,
                self._rod, self._axis, self._e1, self._e2, q, base, out, steps, sel, self.n_links)
        if parallel_worth_it(batch * len(steps)):
            kernel(*args)
        else:
            _poses(*args, 0, batch)
        return out

    def _plan(self, links: tuple[int, ...] | None) -> tuple[np.ndarray, np.ndarray]:
        """The steps to run and the links to copy out: every step, in place (no
        selection), or only the steps on the paths from the root to ``links``."""
        plan = self._plans.get(links)
        if plan is None:
            if links is None:
                plan = (np.arange(len(self._kind)), np.empty(0, np.int64))
            else:
                parent_of = dict(zip(self._child.tolist(), self._parent.tolist()))
                needed: set[int] = set()
                for link in links:
                    while link not in needed and link != 0:
                        needed.add(link)
                        link = parent_of[link]
                steps = [s for s, c in enumerate(self._child.tolist()) if c in needed]
                plan = (np.array(steps, np.int64), np.array(links, np.int64))
            self._plans[links] = plan
        return plan


_IDENTITY = np.eye(4)[None]


def _kernel(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base, out, steps, sel, n_links):  # pragma: no cover
    """Fill ``out`` (B, n_out, 4, 4); the poses are split into blocks run in parallel.

    ``rod[s]`` holds ``A, B, C`` with ``R_o Rot(n, t) = A + cos(t) B + sin(t) C``.
    """
    B = q.shape[0]
    n_blocks = min(B, 64)
    for block in numba.prange(n_blocks):
        _poses(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base, out, steps, sel, n_links,
               block * B // n_blocks, (block + 1) * B // n_blocks)


def _poses(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base, out, steps, sel,  # pragma: no cover
           n_links, start, stop):
    """Poses ``start:stop``: every link written in place (``sel`` empty), or computed in
    a scratch pose that stays in cache and only the ``sel`` links copied out."""
    n_out = sel.shape[0]
    scratch = np.empty((n_links if n_out else 1, 4, 4))
    for b in range(start, stop):
        T = out[b] if n_out == 0 else scratch
        _pose(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base, b, T, steps)
        for k in range(n_out):
            src = sel[k]
            for i in range(4):
                for j in range(4):
                    out[b, k, i, j] = T[src, i, j]


def _pose(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base, b, T, steps):  # pragma: no cover
    """One pose's links into ``T`` (n_links, 4, 4): for each step, its joint's transform
    ``J = T_parent_joint @ M(q)`` as twelve scalars (kept in registers), inverted for a
    joint walked backwards, then ``T[child] = T[parent] @ J``."""
    base = b if T_base.shape[0] > 1 else 0  # one identity base serves every pose
    for i in range(4):
        for j in range(4):
            T[0, i, j] = T_base[base, i, j]  # the root: the base pose, or the identity
    for n in range(steps.shape[0]):
        s = steps[n]
        k = kind[s]
        if k == ROTATION:  # Rodrigues, folded into the origin's rotation
            t = q[b, col[s]]
            c, sn = np.cos(t), np.sin(t)
            j00 = rod[s, 0, 0, 0] + c * rod[s, 1, 0, 0] + sn * rod[s, 2, 0, 0]
            j01 = rod[s, 0, 0, 1] + c * rod[s, 1, 0, 1] + sn * rod[s, 2, 0, 1]
            j02 = rod[s, 0, 0, 2] + c * rod[s, 1, 0, 2] + sn * rod[s, 2, 0, 2]
            j10 = rod[s, 0, 1, 0] + c * rod[s, 1, 1, 0] + sn * rod[s, 2, 1, 0]
            j11 = rod[s, 0, 1, 1] + c * rod[s, 1, 1, 1] + sn * rod[s, 2, 1, 1]
            j12 = rod[s, 0, 1, 2] + c * rod[s, 1, 1, 2] + sn * rod[s, 2, 1, 2]
            j20 = rod[s, 0, 2, 0] + c * rod[s, 1, 2, 0] + sn * rod[s, 2, 2, 0]
            j21 = rod[s, 0, 2, 1] + c * rod[s, 1, 2, 1] + sn * rod[s, 2, 2, 1]
            j22 = rod[s, 0, 2, 2] + c * rod[s, 1, 2, 2] + sn * rod[s, 2, 2, 2]
            j03, j13, j23 = origin[s, 0, 3], origin[s, 1, 3], origin[s, 2, 3]
        elif k == FIXED:  # T_parent_child = T_parent_joint
            j00, j01, j02, j03 = origin[s, 0, 0], origin[s, 0, 1], origin[s, 0, 2], origin[s, 0, 3]
            j10, j11, j12, j13 = origin[s, 1, 0], origin[s, 1, 1], origin[s, 1, 2], origin[s, 1, 3]
            j20, j21, j22, j23 = origin[s, 2, 0], origin[s, 2, 1], origin[s, 2, 2], origin[s, 2, 3]
        elif k == TRANSLATION:  # T_parent_joint with its translation moved along the axis
            t = q[b, col[s]]
            t0, t1, t2 = t * axis[s, 0], t * axis[s, 1], t * axis[s, 2]
            j00, j01, j02 = origin[s, 0, 0], origin[s, 0, 1], origin[s, 0, 2]
            j10, j11, j12 = origin[s, 1, 0], origin[s, 1, 1], origin[s, 1, 2]
            j20, j21, j22 = origin[s, 2, 0], origin[s, 2, 1], origin[s, 2, 2]
            j03 = origin[s, 0, 3] + j00 * t0 + j01 * t1 + j02 * t2
            j13 = origin[s, 1, 3] + j10 * t0 + j11 * t1 + j12 * t2
            j23 = origin[s, 2, 3] + j20 * t0 + j21 * t1 + j22 * t2
        else:
            (j00, j01, j02, j03, j10, j11, j12, j13,
             j20, j21, j22, j23) = _other_motion(k, s, col[s], origin, axis, e1, e2, q, b)
        if reverse[s]:  # walked from the URDF child to its parent: the inverse
            j01, j10 = j10, j01
            j02, j20 = j20, j02
            j12, j21 = j21, j12
            x, y, z = j03, j13, j23
            j03 = -(j00 * x + j01 * y + j02 * z)
            j13 = -(j10 * x + j11 * y + j12 * z)
            j23 = -(j20 * x + j21 * y + j22 * z)
        p, ch = parent[s], child[s]
        a00, a01, a02, a03 = T[p, 0, 0], T[p, 0, 1], T[p, 0, 2], T[p, 0, 3]
        a10, a11, a12, a13 = T[p, 1, 0], T[p, 1, 1], T[p, 1, 2], T[p, 1, 3]
        a20, a21, a22, a23 = T[p, 2, 0], T[p, 2, 1], T[p, 2, 2], T[p, 2, 3]
        T[ch, 0, 0] = a00 * j00 + a01 * j10 + a02 * j20
        T[ch, 0, 1] = a00 * j01 + a01 * j11 + a02 * j21
        T[ch, 0, 2] = a00 * j02 + a01 * j12 + a02 * j22
        T[ch, 0, 3] = a03 + a00 * j03 + a01 * j13 + a02 * j23
        T[ch, 1, 0] = a10 * j00 + a11 * j10 + a12 * j20
        T[ch, 1, 1] = a10 * j01 + a11 * j11 + a12 * j21
        T[ch, 1, 2] = a10 * j02 + a11 * j12 + a12 * j22
        T[ch, 1, 3] = a13 + a10 * j03 + a11 * j13 + a12 * j23
        T[ch, 2, 0] = a20 * j00 + a21 * j10 + a22 * j20
        T[ch, 2, 1] = a20 * j01 + a21 * j11 + a22 * j21
        T[ch, 2, 2] = a20 * j02 + a21 * j12 + a22 * j22
        T[ch, 2, 3] = a23 + a20 * j03 + a21 * j13 + a22 * j23
        T[ch, 3, 0] = 0.0
        T[ch, 3, 1] = 0.0
        T[ch, 3, 2] = 0.0
        T[ch, 3, 3] = 1.0


def _other_motion(k, s, c0, origin, axis, e1, e2, q, b):  # pragma: no cover - compiled
    """``T_parent_joint @ M(q)`` for planar, free and ball joints (rarer than the fixed,
    revolute and prismatic ones `_pose` writes out: the general product), as twelve
    scalars row by row; no array is allocated (an allocation per joint doubled the
    kernel's time)."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    t0, t1, t2 = 0.0, 0.0, 0.0
    if k == PLANAR:
        x, y, z = axis[s, 0], axis[s, 1], axis[s, 2]
        c = np.cos(q[b, c0 + 2])
        sn = np.sin(q[b, c0 + 2])
        v = 1.0 - c
        m00 = c + x * x * v
        m01 = x * y * v - z * sn
        m02 = x * z * v + y * sn
        m10 = y * x * v + z * sn
        m11 = c + y * y * v
        m12 = y * z * v - x * sn
        m20 = z * x * v - y * sn
        m21 = z * y * v + x * sn
        m22 = c + z * z * v
        u, w = q[b, c0], q[b, c0 + 1]
        t0 = u * e1[s, 0] + w * e2[s, 0]
        t1 = u * e1[s, 1] + w * e2[s, 1]
        t2 = u * e1[s, 2] + w * e2[s, 2]
    elif k == FREE or k == BALL:  # FREE (x, y, z, qw, qx, qy, qz), BALL (qw, qx, qy, qz)
        cq = c0 + 3 if k == FREE else c0  # where the quaternion starts
        w, x, y, z = q[b, cq], q[b, cq + 1], q[b, cq + 2], q[b, cq + 3]
        # As spatial.normalize_quaternion: scale by the largest component
        # first, so that squares of huge (tiny) components do not overflow.
        big = max(abs(w), abs(x), abs(y), abs(z))
        w, x, y, z = w / big, x / big, y / big, z / big
        norm = np.sqrt(w * w + x * x + y * y + z * z)
        w, x, y, z = w / norm, x / norm, y / norm, z / norm
        m00 = 1 - 2 * (y * y + z * z)
        m01 = 2 * (x * y - z * w)
        m02 = 2 * (x * z + y * w)
        m10 = 2 * (x * y + z * w)
        m11 = 1 - 2 * (x * x + z * z)
        m12 = 2 * (y * z - x * w)
        m20 = 2 * (x * z - y * w)
        m21 = 2 * (y * z + x * w)
        m22 = 1 - 2 * (x * x + y * y)
        if k == FREE:  # a ball joint only turns: M's translation stays 0
            t0, t1, t2 = q[b, c0], q[b, c0 + 1], q[b, c0 + 2]
    o00, o01, o02, o03 = origin[s, 0, 0], origin[s, 0, 1], origin[s, 0, 2], origin[s, 0, 3]
    o10, o11, o12, o13 = origin[s, 1, 0], origin[s, 1, 1], origin[s, 1, 2], origin[s, 1, 3]
    o20, o21, o22, o23 = origin[s, 2, 0], origin[s, 2, 1], origin[s, 2, 2], origin[s, 2, 3]
    return (o00 * m00 + o01 * m10 + o02 * m20, o00 * m01 + o01 * m11 + o02 * m21,
            o00 * m02 + o01 * m12 + o02 * m22, o03 + o00 * t0 + o01 * t1 + o02 * t2,
            o10 * m00 + o11 * m10 + o12 * m20, o10 * m01 + o11 * m11 + o12 * m21,
            o10 * m02 + o11 * m12 + o12 * m22, o13 + o10 * t0 + o11 * t1 + o12 * t2,
            o20 * m00 + o21 * m10 + o22 * m20, o20 * m01 + o21 * m11 + o22 * m21,
            o20 * m02 + o21 * m12 + o22 * m22, o23 + o20 * t0 + o21 * t1 + o22 * t2)


# The centre of mass's kernel (`fkref.mass`) lives here, by the FK it calls: numba's cache
# is keyed on the file of the cached function, so a change to `_poses` must reach it too.
COM_CHUNK = 64  # poses per chunk of the centre of mass's kernel: their FK stays in cache


def _com_kernel(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base,  # pragma: no cover - compiled
                m, moment, subtree_mass, c_parent, c_direction, c_point, c_child, c_rotational, c_at_child,
                c_moved, c_column, c_weight, total, com, J):
    """`_com_chunks` on numba's threads, a chunk of `COM_CHUNK` poses at a time."""
    n_chunks = (q.shape[0] + COM_CHUNK - 1) // COM_CHUNK
    for block in numba.prange(n_chunks):
        _com_chunks(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base, m, moment, subtree_mass,
                    c_parent, c_direction, c_point, c_child, c_rotational, c_at_child, c_moved, c_column, c_weight,
                    total, com, J, block, block + 1)


def _com_chunks(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q, T_base,  # pragma: no cover - compiled
                m, moment, subtree_mass, c_parent, c_direction, c_point, c_child, c_rotational, c_at_child,
                c_moved, c_column, c_weight, total, com, J, first, last):
    """Fill ``com`` (B, 3) and ``J`` (B, 3, nv, zeroed) for chunks ``first:last``, pose
    by pose: the kept links' FK (`_poses`), subtree moments, then each column's
    contribution."""
    B, k, n_cols = q.shape[0], m.shape[0], c_parent.shape[0]
    chunk = COM_CHUNK
    steps = np.arange(kind.shape[0])  # every step, every link written in place
    no_sel = np.empty(0, np.int64)
    for block in range(first, last):
        start = block * chunk
        stop = min(B, start + chunk)
        T = np.empty((stop - start, k, 4, 4))
        base = T_base[start:stop] if T_base.shape[0] > 1 else T_base
        _poses(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, q[start:stop], base, T, steps, no_sel,
               k, 0, stop - start)
        S = np.empty((k, 3))
        for b in range(stop - start):
            Tb = T[b]
            for i in range(k):
                for r in range(3):
                    S[i, r] = (m[i] * Tb[i, r, 3] + Tb[i, r, 0] * moment[i, 0] + Tb[i, r, 1] * moment[i, 1]
                               + Tb[i, r, 2] * moment[i, 2])
            for s in range(kind.shape[0] - 1, -1, -1):  # children before parents
                for r in range(3):
                    S[parent[s], r] += S[child[s], r]
            for r in range(3):
                com[start + b, r] = S[0, r] / total
            for j in range(n_cols):
                p = c_parent[j]
                if p < 0:  # the world: the direction and point as they are
                    d0, d1, d2 = c_direction[j, 0], c_direction[j, 1], c_direction[j, 2]
                    x0, x1, x2 = c_point[j, 0], c_point[j, 1], c_point[j, 2]
                else:
                    R = Tb[p]
                    f0, f1, f2 = c_direction[j, 0], c_direction[j, 1], c_direction[j, 2]
                    d0 = R[0, 0] * f0 + R[0, 1] * f1 + R[0, 2] * f2
                    d1 = R[1, 0] * f0 + R[1, 1] * f1 + R[1, 2] * f2
                    d2 = R[2, 0] * f0 + R[2, 1] * f1 + R[2, 2] * f2
                    o0, o1, o2 = c_point[j, 0], c_point[j, 1], c_point[j, 2]
                    x0 = R[0, 0] * o0 + R[0, 1] * o1 + R[0, 2] * o2 + R[0, 3]
                    x1 = R[1, 0] * o0 + R[1, 1] * o1 + R[1, 2] * o2 + R[1, 3]
                    x2 = R[2, 0] * o0 + R[2, 1] * o1 + R[2, 2] * o2 + R[2, 3]
                if c_at_child[j]:
                    ch = c_child[j]
                    x0, x1, x2 = Tb[ch, 0, 3], Tb[ch, 1, 3], Tb[ch, 2, 3]
                k_j = c_moved[j]
                M_k = subtree_mass[k_j]
                w = c_weight[j]
                col_j = c_column[j]
                if c_rotational[j]:  # w x (S_k - M_k c)
                    a0 = S[k_j, 0] - M_k * x0
                    a1 = S[k_j, 1] - M_k * x1
                    a2 = S[k_j, 2] - M_k * x2
                    J[start + b, 0, col_j] += w * (d1 * a2 - d2 * a1)
                    J[start + b, 1, col_j] += w * (d2 * a0 - d0 * a2)
                    J[start + b, 2, col_j] += w * (d0 * a1 - d1 * a0)
                else:
                    J[start + b, 0, col_j] += w * M_k * d0
                    J[start + b, 1, col_j] += w * M_k * d1
                    J[start + b, 2, col_j] += w * M_k * d2


if AVAILABLE:
    _other_motion = numba.njit(cache=True, nogil=True)(_other_motion)
    _pose = numba.njit(cache=True, nogil=True)(_pose)
    _poses = numba.njit(cache=True, nogil=True)(_poses)
    kernel = numba.njit(cache=True, nogil=True, parallel=True)(_kernel)
    _com_chunks = numba.njit(cache=True, nogil=True)(_com_chunks)
    _com_kernel = numba.njit(cache=True, nogil=True, parallel=True)(_com_kernel)
    com_kernel = _com_kernel
else:  # pragma: no cover
    kernel = None  # type: ignore[assignment]
    com_kernel = None  # type: ignore[assignment]


def center_of_mass_kernel(*args: Any) -> None:
    """`_com_kernel`'s arguments: on numba's threads, or `_com_chunks` on this one
    (`fkref.threads`)."""
    B, n_steps = args[10].shape[0], args[0].shape[0]  # q, kind
    if parallel_worth_it(2 * B * n_steps):  # FK and the moments: about twice an FK's work
        _com_kernel(*args)
    else:
        one_thread: Any = _com_chunks
        one_thread(*args, 0, (B + COM_CHUNK - 1) // COM_CHUNK)
