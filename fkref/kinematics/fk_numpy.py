"""The NumPy path of the reference FK: the same formulation as `fkref.kinematics.fk`, reorganized.

For a joint with origin ``(R_o, p_o)`` and unit axis ``n``, the child's rotation is
``R_c = R_p R_o Rot(n, q)``, and Rodrigues' formula makes ``R_o Rot(n, q)`` a constant
combination ``A + cos(q) B + sin(q) C`` with ``A = R_o n n^T``, ``B = R_o - A`` and
``C = R_o [n]x``. So each joint is one matrix product of all B parent rotations with a
constant ``3 x k`` matrix (``[A B C p_o]`` for a revolute joint, ``[R_o p_o R_o n]`` for
a prismatic one, ``[R_o p_o]`` for a fixed one), done as a single BLAS call, then a few
element-wise operations: no per-pose Python, no batched 3x3 products. Which of these
a type takes is its `fkref.model.joints.JointKind.numpy_step`; the others ("generic": planar,
floating, ball) and walked-backwards (re-rooted) joints take the plain path's formulas. A
revolute joint whose axis is a frame axis (+-x, y or z, as in most robots) is cheaper
still: ``R_p R_o`` by one product, then ``Rot(e_k, q)`` mixes two of its columns.

It computes in a batch-last layout, ``(n_links, 4, 4, B)``, so every operation runs on
contiguous vectors over the batch, and returns the ``(B, n_links, 4, 4)`` view of it
(no copy). Large batches are processed in chunks of `CHUNK` poses, so temporaries stay
small and memory grows only with the output (B x links x 16 floats).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fkref.kinematics.fk import joint_transform
from fkref.model.elements import Joint
from fkref.model.tree import Tree
from fkref.spatial import rpy_to_matrix

__all__ = ["NumpyFK", "CHUNK", "rodrigues_terms"]

CHUNK = 4096  # poses per chunk: temporaries of a few MB


@dataclass(frozen=True)
class _Step:
    kind: str  # "fixed", "revolute", "revolute_axis", "prismatic", "generic"
    parent: int
    child: int
    K: np.ndarray | None  # (3, k) constant, see the module docstring
    joint: Joint
    reversed: bool
    # For "revolute_axis" (axis along +-x, y or z): the two columns the rotation mixes
    # and the sign of the angle.
    columns: tuple[int, int] = (0, 1)
    sign: float = 1.0


# Rot(e_k, q) on the right mixes two columns (a, b) of R: a' = c a + s b, b' = c b - s a.
_MIXED_COLUMNS = {0: (1, 2), 1: (2, 0), 2: (0, 1)}


def _skew(n: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])


def rodrigues_terms(R_o: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C)`` with ``R_o Rot(n, q) = A + cos(q) B + sin(q) C`` (module docstring)."""
    A = R_o @ np.outer(n, n)
    return A, R_o - A, R_o @ _skew(n)


class NumpyFK:
    """A tree prepared once for batched FK in NumPy (see the module docstring)."""

    def __init__(self, tree: Tree) -> None:
        index = {name: i for i, name in enumerate(tree.link_order)}
        self.n_links = len(tree.link_order)
        self.root = index[tree.root]
        steps = []
        for edge in tree.edges:
            joint = edge.joint
            R_o = rpy_to_matrix(np.array(joint.origin.rpy))
            p_o = np.array(joint.origin.xyz)[:, None]
            n = np.array(joint.axis)
            kind, K = "generic", None
            formula = joint.type.kind.numpy_step
            if not edge.reversed:
                if formula == "fixed":
                    kind, K = "fixed", np.hstack([R_o, p_o])
                elif formula == "revolute":
                    k = int(np.argmax(np.abs(n)))
                    if np.count_nonzero(n) == 1:  # exactly along a frame axis, as in most robots
                        steps.append(
                            _Step("revolute_axis", index[edge.parent], index[edge.child], np.hstack([R_o, p_o]),
                                  joint, False, _MIXED_COLUMNS[k], float(n[k]))
                        )
                        continue
                    kind, K = "revolute", np.hstack([*rodrigues_terms(R_o, n), p_o])
                elif formula == "prismatic":
                    kind, K = "prismatic", np.hstack([R_o, p_o, (R_o @ n)[:, None]])
            steps.append(_Step(kind, index[edge.parent], index[edge.child], K, joint, edge.reversed))
        self.steps = tuple(steps)

    def forward_kinematics(self, values: dict[str, np.ndarray], T_world_root: np.ndarray | None, batch: int) -> np.ndarray:
        """Same contract as `fkref.kinematics.fk.forward_kinematics`: ``(B, n_links, 4, 4)``, a view
        of a batch-last array ``(n_links, 4, 4, B)``, the layout the arithmetic runs in."""
        T = np.empty((self.n_links, 4, 4, batch))
        T[:, 3, :3, :] = 0.0
        T[:, 3, 3, :] = 1.0
        for start in range(0, batch, CHUNK):
            stop = min(batch, start + CHUNK)
            chunk = {name: v[start:stop] for name, v in values.items()}
            base = None if T_world_root is None else T_world_root[start:stop]
            self._chunk(chunk, base, stop - start, T[..., start:stop])
        return T.transpose(3, 0, 1, 2)

    def _chunk(self, values: dict[str, np.ndarray], T_world_root: np.ndarray | None, B: int, T: np.ndarray) -> None:
        """Fill ``T`` ``(n_links, 4, 4, B)``; rotations are ``T[l, :3, :3]`` ``(3, 3, B)``."""
        root = T[self.root]
        if T_world_root is None:
            root[:3, :4] = np.eye(3, 4)[:, :, None]
        else:
            root[:3, :4] = T_world_root[:, :3, :4].transpose(1, 2, 0)
        for step in self.steps:
            parent, child = T[step.parent], T[step.child]
            if step.kind == "generic":
                R_j, p_j = joint_transform(step.joint, values.get(step.joint.name, np.zeros((B, 0))))
                if step.reversed:
                    R_j = np.swapaxes(R_j, -1, -2)
                    p_j = -np.einsum("bij,bj->bi", R_j, p_j)
                child[:3, :3] = np.einsum("ijb,bjk->ikb", parent[:3, :3], R_j)
                child[:3, 3] = parent[:3, 3] + np.einsum("ijb,bj->ib", parent[:3, :3], p_j)
                continue
            assert step.K is not None
            if step.kind in ("fixed", "revolute_axis"):
                # child[:3, :4] = R_p [R_o p_o], written in place by one BLAS product per
                # row (out= has the same (3, 4, B) layout), then p_c = p_p + R_p p_o.
                np.matmul(step.K.T, parent[:3, :3], out=child[:3, :4])
                child[:3, 3] += parent[:3, 3]
                if step.kind == "revolute_axis":  # Rot(e_k, q) mixes two columns of R_p R_o
                    q = values[step.joint.name][:, 0]
                    c, s = np.cos(q), step.sign * np.sin(q)
                    a, b = step.columns
                    col_a = child[:3, a].copy()
                    child[:3, a] = c * col_a + s * child[:3, b]
                    child[:3, b] = c * child[:3, b] - s * col_a
                continue
            # X[i, k, b] = sum_j R_p[i, j, b] K[j, k]: three BLAS products for the batch.
            X = np.matmul(step.K.T, parent[:3, :3])
            if step.kind == "revolute":
                q = values[step.joint.name][:, 0]
                c, s = np.cos(q), np.sin(q)
                child[:3, :3] = X[:, 0:3] + c * X[:, 3:6] + s * X[:, 6:9]
                child[:3, 3] = parent[:3, 3] + X[:, 9]
            else:  # prismatic
                q = values[step.joint.name][:, 0]
                child[:3, :3] = X[:, 0:3]
                child[:3, 3] = parent[:3, 3] + X[:, 3] + q * X[:, 4]
