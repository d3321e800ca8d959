"""What in a model sets off a known engine behaviour: each trigger is computed from the
parsed model (`fkref.robot.Robot`), so a rule (`fkref.engines.rules`) applies to any
model, not only to the corpus's robots its findings were recorded on.

A trigger returns the elements that set it off (joints, by name) and the links the
engine will then get wrong: the child of each such joint and every link after it. None
when the model has no such element.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from fkref.model.elements import JointType

if TYPE_CHECKING:
    from fkref.model.elements import Joint
    from fkref.robot import Robot

__all__ = ["Trigger", "TRIGGERS", "fire"]


@dataclass(frozen=True)
class Trigger:
    """``joints`` set it off (each with why, ``"limits [0.1, 2]"``); ``links``: those
    the engine gets wrong because of them."""

    joints: tuple[tuple[str, str], ...]
    links: frozenset[str]
    kind: str = "joint"  # what `joints` names: "joint", or "link" for a trigger of links

    def text(self, limit: int = 4) -> str:
        shown = ", ".join(f"{name!r} ({why})" for name, why in self.joints[:limit])
        more = f" and {len(self.joints) - limit} more" if len(self.joints) > limit else ""
        return f"{self.kind}{'s' if len(self.joints) > 1 else ''} {shown}{more}"


def _after(robot: Robot, joints: Iterable[Joint]) -> frozenset[str]:
    """The child links of ``joints`` and every link after them."""
    children: dict[str, list[str]] = {}
    for j in robot.joints:
        children.setdefault(j.parent, []).append(j.child)
    out: set[str] = set()
    stack = [j.child for j in joints]
    while stack:
        link = stack.pop()
        if link not in out:
            out.add(link)
            stack += children.get(link, [])
    return frozenset(out)


def _joints_where(robot: Robot, why: Callable[[Joint], str | None]) -> Trigger | None:
    hits = [(j, reason) for j in robot.joints if (reason := why(j)) is not None]
    if not hits:
        return None
    return Trigger(tuple((j.name, reason) for j, reason in hits), _after(robot, (j for j, _ in hits)))


def _limits(j: Joint) -> str:
    return f"limits [{j.limits.lower:g}, {j.limits.upper:g}]"


def limits_exclude_zero(robot: Robot) -> Trigger | None:
    """A revolute or prismatic joint (not a mimic) whose limits leave out 0: an engine
    that clips to the limits moves it at the neutral pose."""
    def why(j: Joint) -> str | None:
        lo, hi = j.limits.lower, j.limits.upper
        if j.mimic is None and j.type in (JointType.REVOLUTE, JointType.PRISMATIC) and lo is not None \
                and hi is not None and (lo > 0 or hi < 0):
            return _limits(j)
        return None
    return _joints_where(robot, why)


def continuous_with_limits(robot: Robot) -> Trigger | None:
    """A continuous joint with a ``<limit lower upper>`` written on it (the specification
    ignores them for continuous joints)."""
    def why(j: Joint) -> str | None:
        if j.type is JointType.CONTINUOUS and j.limits_written is not None:
            lo, hi = j.limits_written
            return f"limits [{'-' if lo is None else f'{lo:g}'}, {'-' if hi is None else f'{hi:g}'}] on a continuous joint"
        return None
    return _joints_where(robot, why)


def mimic_with_limits(robot: Robot) -> Trigger | None:
    """A mimic joint with limits of its own, which the value its master drives may leave."""
    def why(j: Joint) -> str | None:
        if j.mimic is not None and j.limits.lower is not None and j.limits.upper is not None \
                and j.type in (JointType.REVOLUTE, JointType.PRISMATIC):
            return f"mimics {j.mimic.joint!r}, {_limits(j)}"
        return None
    return _joints_where(robot, why)


def _written(j: Joint) -> tuple[float, float, float] | None:
    return j.axis_written if j.type.kind.has_axis else None


def multi_component_axis(robot: Robot) -> Trigger | None:
    """A joint axis, as written, with two or more non-zero components (a tilted axis, or
    an exporter's 6e-17 of noise beside a unit axis)."""
    def why(j: Joint) -> str | None:
        axis = j.axis_written  # a fixed joint's too: some loaders turn its frame by it
        if axis is not None and sum(1 for c in axis if c != 0.0) >= 2:
            return f"axis {' '.join(f'{c:g}' for c in axis)}"
        return None
    return _joints_where(robot, why)


def non_unit_axis(robot: Robot) -> Trigger | None:
    """A joint axis, as written, whose length is not 1 (to float64 rounding)."""
    def why(j: Joint) -> str | None:
        axis = _written(j)
        if axis is not None and abs(math.sqrt(sum(c * c for c in axis)) - 1.0) > 1e-12:
            return f"axis {' '.join(f'{c:g}' for c in axis)}, length {math.sqrt(sum(c * c for c in axis)):.9g}"
        return None
    return _joints_where(robot, why)


def non_unit_prismatic_axis(robot: Robot) -> Trigger | None:
    """A prismatic joint's axis, as written, whose length is not 1."""
    found = non_unit_axis(robot)
    if found is None:
        return None
    prismatic = {j.name for j in robot.joints if j.type is JointType.PRISMATIC}
    hits = tuple((name, why) for name, why in found.joints if name in prismatic)
    if not hits:
        return None
    return Trigger(hits, _after(robot, (robot.joint(name) for name, _ in hits)))


def missing_axis(robot: Robot) -> Trigger | None:
    """A URDF joint that moves about or along an axis and has no ``<axis>``: the
    specification's default is (1, 0, 0); some loaders take (0, 0, 1)."""
    if robot.format != "urdf":  # MJCF's and SDFormat's defaults differ, and their readers say so
        return None
    return _joints_where(robot, lambda j: "no <axis> (the specification's 1 0 0)" if j.type.has_axis
                         and j.axis_written is None else None)


def mimic_on_fixed(robot: Robot) -> Trigger | None:
    """A ``<mimic>`` on a fixed joint, which has no value to copy (some loaders refuse it)."""
    return _joints_where(robot, lambda j: f"mimics {j.mimic.joint!r}" if j.mimic is not None
                         and j.type is JointType.FIXED else None)


def zero_mass_link(robot: Robot) -> Trigger | None:
    """A link whose ``<inertial>`` gives mass 0 and a non-zero ``<inertia>`` (an engine
    may weigh it otherwise); one whose reader keeps no inertia (MJCF, SDFormat) counts
    when its mass is 0."""
    hits = tuple((link.name, "mass 0, inertia not 0" if link.inertia else "mass 0") for link in robot.links
                 if link.mass == 0.0 and (link.inertia is None or any(link.inertia)))
    return Trigger(hits, frozenset(name for name, _ in hits), kind="link") if hits else None


TRIGGERS: dict[str, Callable[[Robot], Trigger | None]] = {
    f.__name__: f for f in (limits_exclude_zero, continuous_with_limits, mimic_with_limits, multi_component_axis,
                            non_unit_axis, non_unit_prismatic_axis, missing_axis, mimic_on_fixed, zero_mass_link)
}


def fire(name: str, robot: Robot) -> Trigger | None:
    """The trigger called ``name`` on ``robot``; `KeyError` listing the triggers."""
    try:
        trigger = TRIGGERS[name]
    except KeyError:
        raise KeyError(f"no trigger {name!r} (triggers: {', '.join(TRIGGERS)})") from None
    return trigger(robot)
