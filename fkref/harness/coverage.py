"""What a pose sample exercises: a joint that takes one value only in every pose within
its range (a range that is one point, a mimic with multiplier 0) was compared at that
value only, and so was every link that only such joints (and fixed ones) connect to the
root. A verdict names them: "agree" says nothing of a motion no pose made."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from fkref.model.elements import JointType, Limits

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["Unexercised", "unexercised"]


@dataclass(frozen=True)
class Unexercised:
    """The moving joints whose value never changed over ``poses`` poses, and the links
    that therefore never moved (with a fixed base: those a fixed joint alone holds to the
    root are static by design and not named)."""

    joints: tuple[str, ...]
    links: tuple[str, ...]
    poses: int

    def __bool__(self) -> bool:
        return bool(self.joints)

    def to_json(self) -> dict[str, Any]:
        return {"joints": list(self.joints), "links": list(self.links), "poses": self.poses}

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Unexercised:
        return cls(tuple(data.get("joints", ())), tuple(data.get("links", ())), int(data.get("poses", 0)))

    def sentence(self, limit: int = 6) -> str:
        """``joint 'a' never moved within its range in the 261 poses (nor did links 'b', 'c')``."""
        def listed(kind: str, names: tuple[str, ...]) -> str:
            shown = ", ".join(repr(n) for n in names[:limit])
            more = f" and {len(names) - limit} more" if len(names) > limit else ""
            return f"{kind}{'s' if len(names) > 1 else ''} {shown}{more}"

        text = f"{listed('joint', self.joints)} never moved within {'its range' if len(self.joints) == 1 else 'their ranges'} in the {self.poses} poses"
        if self.links:
            text += f" (nor did {listed('link', self.links)})"
        return text


def unexercised(robot: Robot, q: Mapping[str, np.ndarray], poses: int) -> Unexercised:
    """The joints of ``robot`` (mimic joints included) whose value is the same in each of
    the ``poses`` poses of ``q``, and the links left motionless by them."""
    values, _ = robot.joint_values(q, poses)
    still = {c.name for c in robot.coordinates if _one_value(values[c.name], c.limits)}
    # A mimic joint moves exactly when its master does (unless its multiplier is 0).
    still |= {name for name, m in robot.mimics.items() if m.multiplier == 0 or m.master in still}
    if not still:
        return Unexercised((), (), poses)
    parent_joint = {j.child: j for j in robot.joints}
    motionless: dict[str, bool] = {}  # link -> no joint between it and the root moved
    named: list[str] = []
    for link in robot.link_names:  # depth-first: a parent link comes before its children
        joint = parent_joint.get(link)
        if joint is None:
            motionless[link] = robot.floating_base is None or robot.floating_base in still
            continue
        held = joint.type is JointType.FIXED or joint.name in still
        motionless[link] = held and motionless[joint.parent]
        if motionless[link] and _moved_by_still_joint(link, parent_joint, still):
            named.append(link)
    joints = tuple(name for name in (robot.floating_base, *(j.name for j in robot.joints)) if name in still)
    return Unexercised(joints, tuple(named), poses)


def _one_value(v: np.ndarray, limits: Limits) -> bool:
    """Whether ``v`` (poses x coordinates) takes one value only. An independent joint's
    values outside its limits (the neutral pose of a range that excludes 0) do not count:
    they are not a motion the model allows."""
    if v.shape[1] == 1 and limits.lower is not None and limits.upper is not None:
        v = v[(v[:, 0] >= limits.lower) & (v[:, 0] <= limits.upper)]
    return len(v) == 0 or bool(np.all(v == v[:1]))


def _moved_by_still_joint(link: str, parent_joint: Mapping[str, Any], still: set[str]) -> bool:
    """Whether a joint that could move (but never did) lies between ``link`` and the root."""
    joint = parent_joint.get(link)
    while joint is not None:
        if joint.name in still:
            return True
        joint = parent_joint.get(joint.parent)
    return False
