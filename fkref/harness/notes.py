"""In plain words, what each engine does differently with a given URDF.

These are read off the parsed model (no engine runs, no second parser), from the behaviours recorded in
adapters/findings.py and the adaptations in adapters/, so `fkref check` can warn about
what an engine *would* do even where the adapter works around it.
"""

from __future__ import annotations

import math

from ..model import JointType
from ..robot import Robot

_SCALAR = (JointType.REVOLUTE, JointType.CONTINUOUS, JointType.PRISMATIC)


def _names(items: list[str], limit: int = 4) -> str:
    shown = ", ".join(items[:limit])
    return shown + (f" and {len(items) - limit} more" if len(items) > limit else "")


def _axes_as_written(robot: Robot) -> dict[str, tuple[float, ...] | None]:
    """Each moving joint's ``<axis xyz>`` as written, before normalization (None when missing)."""
    return {j.name: j.axis_written for j in robot.joints if j.type.has_axis}


def engine_notes(robot: Robot) -> dict[str, list[str]]:
    """Engine name -> sentences about this model, read off the parsed model."""
    axes = _axes_as_written(robot)
    joints = {j.name: j for j in robot.joints}
    mimics = sorted(robot.mimics)
    fixed_children = [j.child for j in robot.joints if j.type is JointType.FIXED]
    missing_axis = [n for n, a in axes.items() if a is None and joints[n].type is not JointType.FIXED]
    long_prismatic = [
        f"{n} (|axis| = {math.sqrt(sum(v * v for v in a)):.3g})"
        for n, a in axes.items()
        if a and joints[n].type is JointType.PRISMATIC and abs(math.sqrt(sum(v * v for v in a)) - 1) > 1e-9
    ]
    planar = [j.name for j in robot.joints if j.type is JointType.PLANAR]
    planar_tilted = [j.name for j in robot.joints if j.type is JointType.PLANAR and j.axis != (0.0, 0.0, 1.0)]
    floating_inside = [j.name for j in robot.joints if j.type is JointType.FLOATING]
    chains = [n for n in mimics if joints[n].mimic.joint in robot.mimics]  # type: ignore[union-attr]
    continuous_masters = [
        n for n in mimics
        if joints[robot.mimics[n].master].type is JointType.CONTINUOUS and robot.mimics[n].multiplier != round(robot.mimics[n].multiplier)
    ]
    siblings_first = [
        n for n in mimics
        if joints[n].mimic.joint in joints and joints[joints[n].mimic.joint].parent == joints[n].parent  # type: ignore[union-attr]
        and n < joints[n].mimic.joint  # type: ignore[union-attr]
    ]
    names_in_order = [j.name for j in robot.joints]  # document order, as yourdfpy keeps them
    notes: dict[str, list[str]] = {"pinocchio": [], "mujoco": [], "pytorch-kinematics": [], "yourdfpy": []}

    pin = notes["pinocchio"]
    if mimics:
        pin.append(f"by default (mimic=False) treats {len(mimics)} mimic joint(s) as independent ({_names(mimics)})")
    if chains:
        pin.append(f"mimic=True fails on chains of mimics ({_names(chains)}); the adapter drives them itself")
    if siblings_first:
        pin.append(f"mimic=True fails where a mimic joint's name sorts before its master's ({_names(siblings_first)})")
    if continuous_masters:
        pin.append(f"with mimic=True, {_names(continuous_masters)} turn wrongly beyond +-pi (continuous master "
                   "stored as cos, sin; non-integer multiplier)")
    if planar_tilted:
        pin.append(f"ignores the axis of planar joints {_names(planar_tilted)} (its plane normal is always z)")

    mj = notes["mujoco"]
    if fixed_children:
        mj.append(f"would fuse {len(fixed_children)} fixed links into their parents by default (fusestatic); "
                  "the adapter keeps them")
    if mimics:
        mj.append(f"makes {len(mimics)} mimic joint(s) independent degrees of freedom ({_names(mimics)})")
    if floating_inside:
        mj.append(f"cannot load floating joints below the top of the tree ({_names(floating_inside)})")
    if planar:
        mj.append(f"turns planar joints into three joints each ({_names(planar)})")

    pk = notes["pytorch-kinematics"]
    if missing_axis:
        pk.append(f"reads the missing <axis> of {_names(missing_axis)} as +z, not the specification's +x")
    if mimics:
        pk.append(f"ignores the mimic on {_names(mimics)} (the adapter drives them)")
    if planar or floating_inside:
        pk.append(f"does not support planar or floating joints ({_names(planar + floating_inside)})")
    if not robot.joints:
        pk.append("crashes on a URDF with no joint at all")
    pk.append("builds joint origins in float32: expect errors around 1e-7 m")

    yd = notes["yourdfpy"]
    if long_prismatic:
        yd.append(f"moves prismatic joints by q * |axis|, not q: {_names(long_prismatic)}")
    if planar or floating_inside:
        yd.append(f"ignores the values of planar and floating joints ({_names(planar + floating_inside)})")
    if chains:
        yd.append(f"does not follow mimics of mimics ({_names(chains)}): they take 0 + offset")
    multi = [j.name for j in robot.joints if j.type in (JointType.PLANAR, JointType.FLOATING)]
    first_multi = min((names_in_order.index(n) for n in multi), default=None)
    misread = [n for n in mimics if first_multi is not None
               and names_in_order.index(robot.mimics[n].master) > first_multi]
    if misread:
        yd.append(f"reads the masters of {_names(misread)} from the wrong configuration entry "
                  "(a floating or planar joint comes before them)")
    yd.append("through get_transform, drops a joint motion under 1e-8 from the previous pose (its scene graph); "
              "the adapter bypasses the scene graph")
    return notes
