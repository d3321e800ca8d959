"""The compiled path of the reference FK: `fkref.kinematics.fk`'s formulation in machine code
(numba), `LANES` poses at a time side by side so that each joint's arithmetic runs on
vectors of poses (SIMD, with sin and cos of its own, `_sincos`), blocks of poses spread
over the cores (``numba.prange``; ``NUMBA_NUM_THREADS`` caps them) when the call is big
enough to gain from it (`fkref.kinematics.threads`), else on the calling thread. With ``links``,
only the joints on the paths to those links are walked and only those links written out.

Per joint, from constants prepared once (`CompiledFK` holds the tree as flat arrays):
``T_parent_child = T_parent_joint @ M(q)`` with the motion by the type's kernel code
(`fkref.model.joints.KernelCode`: fixed, rotation by Rodrigues' formula for revolute and
continuous, translation, planar, free, ball), inverted for a joint walked backwards after
re-rooting, then ``T_root_child = T_root_parent @ T_parent_child``.
``Robot.fk(method="compiled")`` (the default) runs it when numba is installed;
`fkref.kinematics.fk_numpy` is the NumPy fallback and `fkref.kinematics.fk` the plain oracle, and property
tests hold all three equal.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fkref.kinematics.fk_numpy import rodrigues_terms
from fkref.kinematics.threads import parallel_worth_it
from fkref.model.joints import KernelCode
from fkref.model.tree import Tree
from fkref.spatial import plane_basis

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
        self._rod = np.zeros((n, 3, 3, 3))  # A, B, C of Rodrigues' formula (fkref.kinematics.fk_numpy)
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
        """Same contract as `fkref.kinematics.fk.forward_kinematics`: ``(B, n_links, 4, 4)``, or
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

LANES = 16  # poses a block of `_poses` carries through the joints together (4 AVX2 vectors)

# sin and cos for the kernel's loops over lanes, which the C library's calls would keep
# scalar (about 22 ns a pair against 3 on this project's machine): fdlibm's reduction by
# pi/2 in three parts of 33 bits each (k * _PIO2_1 and k * _PIO2_2 are exact for
# |k| < 2**20, and x - k * _PIO2_1 is exact by Sterbenz's lemma) and its kernels on
# [-pi/4, pi/4] (k_sin.c, k_cos.c). Within 2**-52 of the C library's results in absolute
# terms (tests/kinematics/test_numerics.py); an angle beyond `SINCOS_LIMIT` (or NaN) gets the C
# library's.
SINCOS_LIMIT = 2.0**19 * np.pi / 2
_INV_PIO2 = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e+00  # the first 33 bits of pi/2
_PIO2_2 = 6.07710050630396597660e-11  # the next 33 bits
_PIO2_3 = 2.02226624871116645580e-21  # the next 33 (pi/2 to about 99 bits in all)
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11


def _sincos(x):  # pragma: no cover - compiled
    """``(sin(x), cos(x))`` for ``|x| <= SINCOS_LIMIT``, without a branch or a call, so
    that a loop of them compiles to SIMD."""
    k = np.round(x * _INV_PIO2)
    r = ((x - k * _PIO2_1) - k * _PIO2_2) - k * _PIO2_3  # x - k pi/2, in [-pi/4, pi/4]
    z = r * r
    s = r + (z * r) * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
    h = 0.5 * z
    w = 1.0 - h
    c = w + (((1.0 - w) - h) + z * (z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))))
    quadrant = k - 4.0 * np.floor(k * 0.25)  # k mod 4, exactly
    odd = quadrant == 1.0 or quadrant == 3.0
    sin_x = c if odd else s
    cos_x = s if odd else c
    return (-sin_x if quadrant >= 2.0 else sin_x), (-cos_x if quadrant == 1.0 or quadrant == 2.0 else cos_x)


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
    """Poses ``start:stop`` into ``out``: every link (``sel`` empty) or the ``sel`` links.

    `LANES` poses at a time, each link's pose held across them lane-innermost (``P[link,
    entry, lane]``, the top three rows of its 4 x 4), and each joint's transform too
    (``J[entry, lane]``), so that every loop over the lanes is one entry's arithmetic on
    vectors of poses (SIMD); then written out pose by pose. (The loops run to ``w``, known
    only at run time: LLVM unrolls a loop of a constant 16 into scalar code instead; and
    a loop that computes all twelve entries at once stays scalar.)
    """
    n_out = sel.shape[0]
    lanes = max(1, min(LANES, stop - start))  # a call for one pose allocates for one
    P = np.empty((n_links, 12, lanes))  # the block's poses, lane-innermost
    J = np.empty((12, lanes))  # the step's T_parent_child, per lane
    angle = np.empty(lanes)
    sn = np.empty(lanes)
    cs = np.empty(lanes)
    one_base = T_base.shape[0] == 1  # one identity base serves every pose
    for b0 in range(start, stop, lanes):
        w = min(lanes, stop - b0)
        for e in range(12):  # the root: the base pose, or the identity
            for i in range(w):
                P[0, e, i] = T_base[0 if one_base else b0 + i, e // 4, e % 4]
        for n in range(steps.shape[0]):
            s = steps[n]
            k, c0 = kind[s], col[s]
            if k == ROTATION:  # Rodrigues, folded into the origin's rotation: A + cos B + sin C
                for i in range(w):
                    angle[i] = q[b0 + i, c0]
                for i in range(w):  # in a loop of its own, which is SIMD (with the gather above, it was not)
                    sn[i], cs[i] = _sincos(angle[i])
                for i in range(w):  # the rare angle `_sincos` does not reduce
                    if not abs(angle[i]) <= SINCOS_LIMIT:
                        sn[i], cs[i] = np.sin(angle[i]), np.cos(angle[i])
                for e in range(9):
                    r, c = e // 3, e % 3
                    a, bc, bs = rod[s, 0, r, c], rod[s, 1, r, c], rod[s, 2, r, c]
                    for i in range(w):
                        J[4 * r + c, i] = a + cs[i] * bc + sn[i] * bs
                for r in range(3):
                    t = origin[s, r, 3]
                    for i in range(w):
                        J[4 * r + 3, i] = t
            elif k == FIXED or k == TRANSLATION:  # T_parent_joint, moved along the axis
                for e in range(12):
                    t = origin[s, e // 4, e % 4]
                    for i in range(w):
                        J[e, i] = t
                if k == TRANSLATION:
                    for r in range(3):
                        d = origin[s, r, 0] * axis[s, 0] + origin[s, r, 1] * axis[s, 1] + origin[s, r, 2] * axis[s, 2]
                        for i in range(w):
                            J[4 * r + 3, i] += q[b0 + i, c0] * d
            else:
                for i in range(w):
                    (J[0, i], J[1, i], J[2, i], J[3, i], J[4, i], J[5, i], J[6, i], J[7, i],
                     J[8, i], J[9, i], J[10, i], J[11, i]) = _other_motion(k, s, c0, origin, axis, e1, e2, q, b0 + i)
            if reverse[s]:  # walked from the URDF child to its parent: the inverse
                for i in range(w):
                    j01, j02, j10, j12, j20, j21 = J[1, i], J[2, i], J[4, i], J[6, i], J[8, i], J[9, i]
                    J[1, i], J[2, i], J[4, i], J[6, i], J[8, i], J[9, i] = j10, j20, j01, j21, j02, j12
                    x, y, z = J[3, i], J[7, i], J[11, i]
                    J[3, i] = -(J[0, i] * x + J[1, i] * y + J[2, i] * z)
                    J[7, i] = -(J[4, i] * x + J[5, i] * y + J[6, i] * z)
                    J[11, i] = -(J[8, i] * x + J[9, i] * y + J[10, i] * z)
            p, ch = parent[s], child[s]
            for r in range(3):  # T_root_child = T_root_parent @ T_parent_child, entry by entry
                for c in range(3):
                    for i in range(w):
                        P[ch, 4 * r + c, i] = (P[p, 4 * r, i] * J[c, i] + P[p, 4 * r + 1, i] * J[4 + c, i]
                                               + P[p, 4 * r + 2, i] * J[8 + c, i])
                for i in range(w):
                    P[ch, 4 * r + 3, i] = (P[p, 4 * r + 3, i] + P[p, 4 * r, i] * J[3, i]
                                           + P[p, 4 * r + 1, i] * J[7, i] + P[p, 4 * r + 2, i] * J[11, i])
        for i in range(w):
            b = b0 + i
            for k in range(n_links if n_out == 0 else n_out):
                link = k if n_out == 0 else sel[k]
                for e in range(12):
                    out[b, k, e // 4, e % 4] = P[link, e, i]
                out[b, k, 3, 0] = 0.0
                out[b, k, 3, 1] = 0.0
                out[b, k, 3, 2] = 0.0
                out[b, k, 3, 3] = 1.0


def _other_motion(k, s, c0, origin, axis, e1, e2, q, b):  # pragma: no cover - compiled
    """``T_parent_joint @ M(q)`` for planar, free and ball joints (rarer than the fixed,
    revolute and prismatic ones `_poses` writes out: the general product), as twelve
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


# The centre of mass's kernel (`fkref.kinematics.mass`) lives here, by the FK it calls: numba's cache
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
        # Contiguous copies: the same array types as FK's call, so numba compiles `_poses`
        # once for both (slices were another signature, which doubled the first compile).
        base = np.ascontiguousarray(T_base[start:stop] if T_base.shape[0] > 1 else T_base)
        _poses(kind, parent, child, reverse, col, origin, rod, axis, e1, e2, np.ascontiguousarray(q[start:stop]), base,
               T, steps, no_sel, k, 0, stop - start)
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
    _sincos = numba.njit(cache=True, nogil=True)(_sincos)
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
    (`fkref.kinematics.threads`)."""
    B, n_steps = args[10].shape[0], args[0].shape[0]  # q, kind
    if parallel_worth_it(2 * B * n_steps):  # FK and the moments: about twice an FK's work
        _com_kernel(*args)
    else:
        one_thread: Any = _com_chunks
        one_thread(*args, 0, (B + COM_CHUNK - 1) // COM_CHUNK)
