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
    compose_floating_base,
    ignored_mimics,
    names,
    one_line,
    require_joint_types,
)
from fkref.engines.findings import Finding, with_floating_base
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["Pytransform3dEngine"]

_UNSUPPORTED = PLANAR_AND_FLOATING

_PT3D = "pytransform3d 3.18.0"

# urdf.py, UrdfTransformManager.set_joint: ``value = min(max(value, limits[0]), limits[1])``
# (documented: "joint values are clipped to their limits"), with the limits _parse_limits
# reads from any <limit lower upper>, continuous joints included (_add_joints makes them
# "revolute" with those limits). URDF limits bound what a controller may command; they
# do not change FK: the specification (and fkref) put a joint at q is at q.
_ZERO = ("set_joint clips each value to the joint's limits: at the neutral pose (0), outside these limits, "
         "the joint sits at its nearest limit instead of at 0")
_CONTINUOUS = ("set_joint clips continuous joints to a <limit lower upper> written on them, which the "
               "specification ignores for continuous joints")
_MIMIC = ("set_joint clips a mimic joint (driven with multiplier * master + offset) to its own limits, "
          "which that value leaves")


def _clipped(robot: str, summary: str, links: tuple[str, ...]) -> Finding:
    return Finding("pytransform3d", robot, "disagree", summary, _PT3D, links=links)


_LEGS = ("FL_calf", "FL_foot", "FR_calf", "FR_foot", "RL_calf", "RL_foot", "RR_calf", "RR_foot")
_ALLEGRO = ("link_12.0", "link_13.0", "link_14.0", "link_15.0", "link_15.0_tip")
_KINOVA = ("j2s6s200_end_effector", "j2s6s200_link_2", "j2s6s200_link_3", "j2s6s200_link_4", "j2s6s200_link_5",
           "j2s6s200_link_6", "j2s6s200_link_finger_1", "j2s6s200_link_finger_2", "j2s6s200_link_finger_tip_1",
           "j2s6s200_link_finger_tip_2")
_ICUB = ("l_elbow_1", "l_forearm", "l_forearm_dh_frame", "l_gripper", "l_hand", "l_hand_dh_frame", "l_wrist_1",
         "r_elbow_1", "r_forearm", "r_forearm_dh_frame", "r_gripper", "r_hand", "r_hand_dh_frame", "r_wrist_1")
_PANDA = ("panda_hand", "panda_hand_tcp", "panda_leftfinger", "panda_link4", "panda_link5", "panda_link6",
          "panda_link7", "panda_link8", "panda_rightfinger")
_HUMANOID = ("LARM_LINK2", "LARM_LINK3", "LARM_LINK4", "LARM_LINK5", "LARM_LINK6", "RARM_LINK2", "RARM_LINK3",
             "RARM_LINK4", "RARM_LINK5", "RARM_LINK6", "l_wrist", "r_wrist")
_TALOS = tuple(
    [f"arm_{s}_{i}_link" for s in ("left", "right") for i in range(2, 8)]
    + [f"gripper_{s}_{p}_link" for s in ("left", "right") for p in (
        "base", "fingertip_1", "fingertip_2", "fingertip_3", "inner_double", "inner_single", "motor_double",
        "motor_single")]
    + [f"wrist_{s}_ft{t}_link" for s in ("left", "right") for t in ("", "_tool")]
)

FINDINGS: tuple[Finding, ...] = (
    Finding("pytransform3d", "edge/floating_then_mimic", "unsupported", "floating joints are not supported "
            "(its parser raises 'Unsupported joint type')", _PT3D, message="floating"),
    *with_floating_base(
        Finding("pytransform3d", "edge/floating_inside", "unsupported", "floating joints are not supported", _PT3D,
                message="floating")
    ),
    *with_floating_base(
        Finding("pytransform3d", "edge/planar_tilted", "unsupported", "planar joints are not supported", _PT3D,
                message="planar")
    ),
    # The minimal models of the clipping, one per way it shows.
    _clipped("edge/pytransform3d_limits_exclude_zero", _ZERO, ("knee", "slide")),
    _clipped("edge/pytransform3d_continuous_limits", _CONTINUOUS, ("wheel",)),
    _clipped("edge/pytransform3d_mimic_limits", _MIMIC, ("follower",)),
    # urdf.py, initialize_urdf_transform_manager: ``tm.add_transform(links[0].name,
    # robot_name, np.eye(4))``: frames share one namespace, so a link named like the robot
    # gets an identity edge to the first link, which get_transform takes as a shortcut.
    # Robot and link names are separate in URDF: the specification is right.
    _clipped("edge/pytransform3d_robot_named_like_link",
             "a link named like the robot is joined to the first <link> by an identity (the robot's own frame "
             "shares the link namespace): get_transform returns the identity for it", ("tip",)),
    # The corpus: every case is the clipping (an adapter that clips the canonical values
    # to pytransform3d's limits agrees to 1e-9 on all of them).
    *with_floating_base(_clipped("a1", _ZERO, _LEGS)),
    *with_floating_base(_clipped("panda", _ZERO, _PANDA)),
    _clipped("panda_collision", _ZERO, _PANDA),
    _clipped("allegro_left_hand", _ZERO, _ALLEGRO),
    _clipped("allegro_right_hand", _ZERO, _ALLEGRO),
    _clipped("anymal-kinova", _ZERO, _KINOVA),
    _clipped("kinova", _ZERO + "; and " + _CONTINUOUS.replace("set_joint clips", "it clips")
             + " (at the large-angle edge cases)", ("j2s6s200_link_1",) + _KINOVA),
    _clipped("b1", _ZERO, _LEGS),
    _clipped("b1-z1", _ZERO, _LEGS),
    _clipped("go1", _ZERO, _LEGS),
    _clipped("go2", _ZERO, _LEGS),
    _clipped("laikago", _ZERO, _LEGS),
    _clipped("hyq_no_sensors", _ZERO, ("lf_foot", "lf_lowerleg", "lh_foot", "lh_lowerleg", "rf_foot", "rf_lowerleg",
                                       "rh_foot", "rh_lowerleg")),
    _clipped("centauro", _ZERO, ("arm1_2", "arm1_3", "arm1_4", "arm1_5", "arm1_6", "arm1_8", "arm2_2", "arm2_3",
                                 "arm2_4", "arm2_5", "arm2_6", "arm2_8", "ball1", "ball1_tip", "ball2", "ball2_tip")),
    _clipped("icub", _ZERO, _ICUB),
    _clipped("icub_reduced", _ZERO, _ICUB),
    _clipped("simple_humanoid", _ZERO, _HUMANOID),
    _clipped("simple_humanoid_classical", _ZERO, _HUMANOID),
    _clipped("talos_full_v2", _ZERO, _TALOS),
    _clipped("talos_full_v2_box", _ZERO, _TALOS),
    _clipped("double_pendulum_continuous", _CONTINUOUS + " (here lower = upper = 0: the joints never move)",
             ("link1", "link2")),
    _clipped("pr2", _MIMIC + " (the gripper's parallel root joints, multiplier 1, limits [0, 0.548])",
             ("l_gripper_r_parallel_link", "r_gripper_r_parallel_link")),
)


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
    findings = FINDINGS
    # Its random models leave out planar and floating joints (its parser rejects them) and
    # mimic joints: a generated mimic's multiplier and offset often take it past its own
    # limits, where set_joint clips it (edge/pytransform3d_mimic_limits). Generated
    # continuous joints carry no <limit> (edge/pytransform3d_continuous_limits has one).
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS),
        mimic=False,
    )
    driven = "`UrdfTransformManager(check=False).load_urdf`, `set_joint` per joint and `get_transform(link, root)` per link"
    adapts = "matrix checks off (speed), mimic joints driven by the adapter, floating base composed"

    def notes(self, robot: Robot) -> list[str]:
        lacking = [j.name for j in robot.joints if j.type in _UNSUPPORTED]
        continuous = [j.name for j in robot.joints if j.type is JointType.CONTINUOUS]
        clipped_mimics = [j.name for j in robot.joints if _mimic_leaves_limits(robot, j)]
        first = robot.links[0].name if robot.links else None
        notes = []
        if lacking:
            notes.append(f"does not support planar or floating joints ({names(lacking)})")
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
        require_joint_types(robot, self.name, _UNSUPPORTED)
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
