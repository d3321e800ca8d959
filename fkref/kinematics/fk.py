"""Reference forward kinematics, batched over poses: the oracle, kept plain on purpose.

Down the tree, from the root: ``T_root_child = T_root_parent @ T_parent_joint @ M(q)``,
with ``T_parent_joint`` the joint's origin and ``M(q)`` its motion (its type's
`fkref.model.joints.JointKind.motion`). Every step works on a whole batch at once, as
rotations ``(B, 3, 3)`` and translations ``(B, 3)``; the only Python loop is over joints.
"""

from __future__ import annotations

import numpy as np

from fkref.model.elements import Joint, JointType
from fkref.model.tree import Tree
from fkref.spatial import rpy_to_matrix

__all__ = ["joint_motion", "joint_transform", "forward_kinematics", "FREE_BASE"]

# The floating base as a joint: its motion is the root link's pose in the world.
FREE_BASE = Joint("floating_base", JointType.FLOATING, "world", "root")


def joint_motion(joint: Joint, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``M(q)`` for values ``q`` of shape ``(B, nq)``: rotations ``(B,3,3)``, translations ``(B,3)``."""
    return joint.type.kind.motion(np.array(joint.axis), q)


def joint_transform(joint: Joint, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``T_parent_child = T_parent_joint @ M(q)`` as rotation ``(B,3,3)`` and translation ``(B,3)``."""
    R_o = rpy_to_matrix(np.array(joint.origin.rpy))
    p_o = np.array(joint.origin.xyz)
    R_m, p_m = joint_motion(joint, q)
    return R_o @ R_m, p_o + p_m @ R_o.T


def forward_kinematics(
    tree: Tree, values: dict[str, np.ndarray], T_world_root: np.ndarray | None, batch: int
) -> np.ndarray:
    """Every link's pose, ``(B, n_links, 4, 4)`` in ``tree.link_order``.

    ``values`` holds ``(B, nq)`` for every moving joint (mimic joints included), and
    ``T_world_root`` is ``(B, 4, 4)`` for a floating base or None (poses in the root frame).
    """
    R_world = {}
    p_world = {}
    if T_world_root is None:
        R_world[tree.root] = np.broadcast_to(np.eye(3), (batch, 3, 3))
        p_world[tree.root] = np.zeros((batch, 3))
    else:
        R_world[tree.root] = T_world_root[:, :3, :3]
        p_world[tree.root] = T_world_root[:, :3, 3]
    empty = np.zeros((batch, 0))
    for edge in tree.edges:
        R_j, p_j = joint_transform(edge.joint, values.get(edge.joint.name, empty))
        if edge.reversed:  # walking from the URDF child to its parent: the inverse
            R_j = np.swapaxes(R_j, -1, -2)
            p_j = -np.einsum("bij,bj->bi", R_j, p_j)
        R_p, p_p = R_world[edge.parent], p_world[edge.parent]
        R_world[edge.child] = R_p @ R_j
        p_world[edge.child] = p_p + np.einsum("bij,bj->bi", R_p, p_j)
    T = np.zeros((batch, len(tree.link_order), 4, 4))
    for i, link in enumerate(tree.link_order):
        T[:, i, :3, :3] = R_world[link]
        T[:, i, :3, 3] = p_world[link]
    T[:, :, 3, 3] = 1.0
    return T
