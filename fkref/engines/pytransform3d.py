"""pytransform3d: ``UrdfTransformManager``, ``set_joint`` per joint, ``get_transform`` per link.

How it is driven, and why:
- as its users do: ``UrdfTransformManager(check=False)``, ``load_urdf(text)`` without a
  mesh path (no geometry is loaded), then per pose ``set_joint(name, value)`` for every
  moving joint and ``get_transform(link, root_link)`` (``T_root_link``) for every link;
  float64 throughout;
- ``check=False`` (its documented switch: "might significantly slow down some
  operations") skips re-validating every matrix of every concatenation: with the default
  95% of the time went to ``check_transform`` (34 ms per Panda pose, 150 ms per Talos
  pose; a 241-link chain would exceed the case timeout). It only validates, it changes no
  value: models whose matrices it would reject still load and are measured;
- mimic joints are not parsed at all: they are ordinary joints there, and the adapter
  drives them with the values fkref computed from their masters;
- it has no floating base: the adapter composes the base pose onto its link poses.
Not adapted, so measured (its documented behaviour, but not URDF's FK): ``set_joint``
clips every value to the joint's ``<limit>`` (the neutral pose of many robots lies
outside their limits),
also for continuous joints (which have no limits by the specification) and for mimic
joints (whose value is their master's, scaled and offset), and with inverted limits
(lower > upper) it always returns the upper one. Its transform graph names a frame
after the robot and joins it to the first ``<link>``: a link named like the robot gets
that extra edge. Unsupported: planar and floating joints (its parser rejects them).
The engine is imported by `Pytransform3dEngine.load` only.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    FLOATING_BASE_COMPOSED,
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    compose_floating_base,
    ignored_mimics,
    names,
    one_line,
)
from fkref.engines.findings import load_findings
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["Pytransform3dEngine"]


FINDINGS = load_findings(Path(__file__).with_suffix(".findings.toml"), "pytransform3d")


@dataclass
class Pytransform3dModel(EngineModel):
    tm: Any = None  # pytransform3d.urdf.UrdfTransformManager
    joint_order: list[str] = field(default_factory=list)  # moving joints, mimics included
    link_order: list[str] = field(default_factory=list)
    root: str = ""

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        tm, root = self.tm, self.root
        out = {name: np.empty((batch_size, 4, 4)) for name in self.link_order}
        columns = [(name, values[name][:, 0]) for name in self.joint_order]
        for b in range(batch_size):
            for name, column in columns:
                tm.set_joint(name, float(column[b]))
            for link in self.link_order:
                out[link][b] = tm.get_transform(link, root)
        return compose_floating_base(self.robot, values, out)


def _has_joint(tm: Any, name: str) -> bool:
    try:
        tm.get_joint_limits(name)
    except KeyError:
        return False
    return True


def _mimic_leaves_limits(robot: Robot, joint: Any) -> bool:
    """Whether a mimic joint's value can leave its own limits (set_joint then clips it)."""
    if joint.mimic is None or joint.type is JointType.CONTINUOUS:
        return False
    lo, hi = joint.limits.lower, joint.limits.upper
    if lo is None or hi is None:
        return False
    master = robot.joint(joint.mimic.joint).limits
    if master.lower is None or master.upper is None:
        return True
    ends = [joint.mimic.multiplier * v + joint.mimic.offset for v in (master.lower, master.upper)]
    return min(ends) < lo - 1e-12 or max(ends) > hi + 1e-12


class Pytransform3dEngine(Engine):
    name = "pytransform3d"
    distribution = "pytransform3d"
    module = "pytransform3d"
    imports = ("pytransform3d.urdf",)
    extra = "pytransform3d"
    findings = FINDINGS.corpus
    rules = FINDINGS.rules
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out planar and floating joints (its parser rejects them) and
    # mimic joints: a generated mimic's multiplier and offset often take it past its own
    # limits, where set_joint clips it (edge/pytransform3d_mimic_limits). Generated
    # continuous joints carry no <limit> (edge/pytransform3d_continuous_limits has one).
    support = Support(lacks=PLANAR_AND_FLOATING, mimic=False)
    driven = "`UrdfTransformManager(check=False).load_urdf`, `set_joint` per joint and `get_transform(link, root)` per link"
    adapts = "matrix checks off (speed), mimic joints driven by the adapter, floating base composed"

    def notes(self, robot: Robot) -> list[str]:
        continuous = [j.name for j in robot.joints if j.type is JointType.CONTINUOUS]
        clipped_mimics = [j.name for j in robot.joints if _mimic_leaves_limits(robot, j)]
        first = robot.links[0].name if robot.links else None
        notes = self.support.notes(robot, self.formats)
        notes += ignored_mimics(robot)
        if clipped_mimics:
            notes.append(f"clips the mimic joints {names(clipped_mimics)} to their own limits, which their "
                         "master's range leaves")
        if continuous:
            notes.append(f"clips the continuous joints {names(continuous)} to a <limit lower upper> if one is "
                         "written (the specification ignores it)")
        if robot.name in robot.link_names and robot.name != first:
            notes.append(f"joins a frame named after the robot, {robot.name!r}, to the first link {first!r}: "
                         "the link of that name gets a wrong pose")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> Pytransform3dModel:
        self.support.check(robot, self.name)
        from pytransform3d.urdf import UrdfTransformManager

        tm = UrdfTransformManager(check=False)
        try:
            tm.load_urdf(source.text)
        except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        moving = [j.name for j in robot.joints if j.type is not JointType.FIXED]
        unknown = [n for n in moving if not _has_joint(tm, n)]
        if unknown:
            raise LoadFailed(f"pytransform3d has no joint named {names(unknown)}")
        adaptations = [Adaptation("checks_disabled", "UrdfTransformManager(check=False): no per-matrix validation")]
        if robot.mimics:
            adaptations.append(MIMIC_DRIVEN)
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_COMPOSED)
        present = [link for link in robot.link_names if tm.has_frame(link)]
        missing = {link: "no frame of that name in its transform graph" for link in robot.link_names
                   if not tm.has_frame(link)}
        return Pytransform3dModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            tm=tm,
            joint_order=moving,
            link_order=present,
            root=robot.root_link,
        )
