"""Where FK of a model of finite numbers overflows.

Every number of a URDF can be finite while its FK is not: two joint origins at
x = 1.5e308 in a row sum to inf, a prismatic mimic with multiplier 1e200 of a joint at
1e110 moves by inf, and a rotation of an inf angle is NaN. FK is undefined there, so
the model cannot be cross-checked. `check_finite` finds the first joint, in the tree's
canonical order, where the poses stop being finite, and names it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fkref.errors import NonFiniteError
from fkref.kinematics.frames import LinkPoses

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["check_finite"]


def check_finite(robot: Robot, poses: LinkPoses) -> None:
    """Return if every entry of ``poses.array`` is finite, else raise `NonFiniteError`.

    The one-line message names the source, on how many of the B poses FK is not finite
    and the first such pose, and, on that pose, where it first overflows: the floating
    base if the root's pose is not finite, else the first edge of the tree (canonical
    order) whose child's pose is not finite while its parent's is.
    """
    array = np.asarray(poses.array)
    if np.all(np.isfinite(array)):
        return
    per_link = np.isfinite(array.reshape((-1,) + array.shape[-3:])).all(axis=(-2, -1))  # (B, n_links)
    bad = ~per_link.all(axis=1)
    b = int(np.argmax(bad))
    ok = per_link[b]
    count = f"{int(bad.sum())} of {bad.size} poses (first: pose {b})"
    where = None
    if not ok[poses.index(robot.root_link)]:
        base = robot.floating_base or "the base"
        where = f"the floating base {base!r} (root link {robot.root_link!r})"
    else:
        for edge in robot._tree.edges:
            if ok[poses.index(edge.parent)] and not ok[poses.index(edge.child)]:
                walked = ", walked backwards" if edge.reversed else ""
                where = f"joint {edge.joint.name!r} ({edge.joint.type.value}{walked}, child link {edge.child!r})"
                break
    if where is None:  # unreachable for poses of this robot's tree; say what we know
        where = "links " + repr([name for name, good in zip(poses.link_names, ok) if not good][:6])
    raise NonFiniteError(
        f"{robot.source}: FK overflows float64 (inf or NaN) at {where} on {count}: the model's numbers "
        "are finite but too large together (joint origins, limits, mimic multipliers); scale them down"
    )
