"""Drake (``pydrake``): URDF, MJCF and SDFormat through Drake's own parsers into a
continuous ``MultibodyPlant``.

How it is driven, and why:
- ``MultibodyPlant(time_step=0.0)``, as its users do; without a ``SceneGraph`` the
  parsers skip geometry, so meshes behind ``package://`` need no package map. URDF goes
  through ``Parser(plant).AddModelsFromString(text, "urdf")``; MJCF and SDFormat through
  ``Parser(plant).AddModels(path)`` when the file's name ends in ``.xml`` / ``.sdf``
  (Drake tells the format by it), so that includes resolve from the file's directory,
  else ``AddModelsFromString(text, "xml" | "sdf")`` (standard input, pipes). Body frames
  are the link (body) frames; a link named "world" (URDF, SDFormat's world joints,
  MJCF's world body) is Drake's world body;
- the root link would be a free body (URDF, SDFormat without a joint to the world): for
  a fixed base it is welded to the world at the identity (``WeldFrames``: fkref's poses
  are in the root link's frame), for a floating base a ``QuaternionFloatingJoint`` named
  after the base joint is added (positions ``qw, qx, qy, qz, x, y, z``, read through the
  joint's ``position_start`` and ``position_suffix``). MJCF's root is the world body:
  nothing to weld, and MJCF free joints are the free bodies Drake's parser leaves
  (``SetDefaultFloatingBaseBodyPose``): Finalize gives each a quaternion floating joint
  named after the body, which the adapter finds by its child body;
- names: URDF joints and links by name. SDFormat: every model is a model instance,
  nested ones named ``top::arm``, so fkref's ``arm::hand::link`` is body ``link`` of
  instance ``top::arm::hand``; Drake puts a joint in its child body's instance, not in
  the model that defines it (`SDF_JOINT_INSTANCES`). MJCF: by name, and the bodies and
  joints the file leaves unnamed (fkref's ``body#ID`` / ``joint#ID``, MuJoCo's ids) by
  Drake's own naming rule, replayed on the include-expanded document (`_mjcf_names`:
  ``body{N}`` counting its dummy bodies, ``{parent}-{child}`` for joints);
- values: hinge, slide (``ref`` included: Drake's parser shifts the joint frames and sets
  the default position, so MuJoCo's qpos are Drake's positions), revolute, continuous,
  prismatic: one position; a planar joint is a ``PlanarJoint`` in a frame F whose z is
  the URDF axis, moving along F's x and y. The specification leaves the in-plane axes
  open, so the adapter reads F off the joint and re-expresses fkref's ``(x, y)`` (along
  `fkref.spatial.plane_basis`) in F's axes; measured with drake 1.51.1, F's axes are
  plane_basis's (the smallest rotation taking z to the axis), so the map is the identity
  and no adaptation is listed. A ball joint (MJCF, SDFormat) is a ``BallRpyJoint``,
  positioned by roll-pitch-yaw angles: fkref's quaternion is converted by Drake's own
  ``RollPitchYaw(Quaternion)`` (`BALL_RPY`);
- a ``<mimic>`` becomes a coupler constraint, which only Drake's discrete SAP solver
  honours: ``SetPositions`` and kinematics ignore it, so the adapter drives mimic joints
  (SDFormat 1.11's ``<mimic>`` Drake does not read at all: the same);
- closed loops (SDFormat): fkref's FK is that of the spanning tree it keeps (the joints
  it leaves out are lint ``closed_loop``), and Drake's Finalize refuses loops; Drake is
  given the file's text without those joints (`CLOSED_LOOPS_CUT`; its ``RemoveJoint``
  refuses a plant with joint springs, as Cassie's);
- link poses are the plant's body poses output (``X_WB`` of every body at once) after
  ``SetPositions``, one pose at a time;
- link Jacobians are ``CalcJacobianSpatialVelocity(context, kV, body frame B, point,
  world, E)`` per pose and body: "world_aligned" at B's origin with E the world,
  "local" with E = B, "world" at the body-fixed point passing through the world origin
  (``CalcPointsPositions`` of the world origin in B) with E the world. Drake's rows are
  ``[angular; linear]`` and swapped (`SPATIAL_ROWS_SWAPPED`); its columns are its v,
  mapped by each joint's ``velocity_start``: a quaternion floating joint's v is
  ``(w_WB, v_WBo)``, both in world axes, swapped to fkref's ``(v, w)``
  (`FREE_VELOCITY_SWAPPED`), a ball joint's is ``w_FM`` in its frame F, fkref's ball
  velocity as it is, a planar joint's ``(vx, vy, wz)`` along F's axes (the planar map
  above), and mimic joints, independent coordinates in Drake, are folded into their
  masters' columns (`MIMIC_COLUMNS_FOLDED`);
- the centre of mass is ``CalcCenterOfMassPositionInWorld`` and
  ``CalcJacobianCenterOfMassTranslationalVelocity(context, kV, world, world)`` (of
  every body but the world body), columns as above; none for an MJCF model whose bodies
  without ``<inertial>`` take their mass from geoms (Drake does, as MuJoCo; fkref reads
  no geometry), nor when Drake's plant has no mass;
- the parsers' warnings (unsupported tags, non-physical inertias, joint friction...)
  go to Python's "drake" logger: the adapter collects them during a load
  (`DrakeModel.parser_warnings`) instead of letting them reach the terminal, and
  quotes the one that explains an unsupported model. A failed assertion inside Drake,
  which would abort a C++ program, pydrake raises as SystemExit: the adapter reports it
  as a failed load.
Not adapted, so reported (`FINDINGS`, `MJCF_SDF_FINDINGS`). URDF: a floating joint is not
supported (the parser drops the joint and leaves its child a free body); a ``<mimic>`` on
a fixed joint and a ``<transmission>`` naming a joint that does not exist fail the load;
a root link named "world" cannot float, nor has it any mass (the parser ignores its
``<inertial>``); an ``<inertial>`` of mass 0 with a non-zero inertia weighs 1 kg (the
parser's stand-in for a non-physical inertia). MJCF (MuJoCo's semantics are the
reference): ``<frame>`` is ignored with the bodies in it; the joints of a body with
several but the last are placed at the parent's frame, not the body's; a second
top-level ``<default>`` replaces class main's joint defaults; a ``zaxis`` within 1e-7
rad of +z is not snapped to the identity (1e-8 rad off); ``boundmass`` is ignored; an
``<inertial>`` of mass 0 and a ``name=""`` joint fail an assertion; only ``.obj``
meshes are read. SDFormat: a quaternion pose that is not of unit length moves the
origin; a relative ``<include>`` URI resolves from the working directory only; a
subnormal number fails the load.
The engine is imported by `DrakeEngine.load` only.
"""

from __future__ import annotations

import contextlib
import logging
import os
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.corpus.registry import FLOATING_BASE_SUFFIX
from fkref.engines.base import (
    COM_ENTRIES,
    MIMIC_COLUMNS_FOLDED,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Unsupported,
    column_map,
    names,
    one_line,
)
from fkref.engines.findings import Finding, with_floating_base
from fkref.kinematics.jacobian import FRAMES
from fkref.model.elements import JointType
from fkref.model.joints import JOINT_KINDS
from fkref.readers.sdf.reader import AUXILIARY_SUFFIXES, CLOSED_LOOP
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import normalize_quaternion, plane_basis

__all__ = ["DrakeEngine"]

_WORLD = "world"  # a URDF link of this name is Drake's world body
_LOGGER = "drake"  # pydrake sends Drake's (spdlog) messages to this Python logger
# Position suffixes of Drake's joints, in fkref's coordinate order.
_FREE_SUFFIXES = ("x", "y", "z", "qw", "qx", "qy", "qz")
_PLANAR_SUFFIXES = ("x", "y", "qz")
# Drake's spatial velocity (and Jacobian) rows are [angular; linear]: fkref's [linear; angular].
_LINEAR_FIRST = [3, 4, 5, 0, 1, 2]
SPATIAL_ROWS_SWAPPED = Adaptation(
    "spatial_rows_swapped", "Jacobian rows reordered from Drake's [angular; linear] to [linear; angular]"
)
FREE_VELOCITY_SWAPPED = Adaptation(
    "free_velocity_swapped", "floating-base velocity columns reordered from Drake's (w, v) to (v, w), both in world axes"
)
ROOT_WELDED = Adaptation("root_welded", "root link welded to the world (else a free body)")
FLOATING_BASE_JOINT = Adaptation(
    "floating_base_quaternion_joint", "floating base: a QuaternionFloatingJoint from the world to the root body"
)
BALL_RPY = Adaptation(
    "ball_rpy_positions", "ball joints' quaternions converted to the roll-pitch-yaw positions of Drake's BallRpyJoint"
)
MJCF_AS_WRITTEN = Adaptation(
    "mjcf_names_matched", "MJCF loaded as written; fkref's body#ID / joint#ID and free joints matched to Drake's names"
)
CLOSED_LOOPS_CUT = Adaptation(
    "closed_loops_cut",
    "the joints fkref leaves out to cut closed loops (lint closed_loop) removed from Drake's plant, which refuses "
    "loops: both compute the same spanning tree",
)
SDF_JOINT_INSTANCES = Adaptation(
    "sdf_joints_in_child_instance",
    "SDFormat joints looked up in their child link's model instance, where Drake puts them (not their own model's)",
)
_LOOPS = "form one or more loops"
_OBJ_ONLY = "only supports mesh files in .obj format"
_ASSERTION = "Failure at "  # how a failed DRAKE_DEMAND opens its message  # Finalize's message on a closed kinematic loop
_MAX_INCLUDE_DEPTH = 64


_DRAKE = "drake 1.51.1"
_MIMIC_ON_FIXED = "which has 0 DOF cannot mimic"
# Its URDF parser (ParseSpatialInertia) replaces an inertia it finds non-physical by a
# "plausible" solid sphere of the link's mass, or of 1 kg when the mass is not positive:
# a link of mass 0 with a non-zero <inertia> then weighs 1 kg (a parser warning says
# "While re-expressing as central inertia"); by the specification it weighs 0 kg.
_MASSLESS_INERTIA = (
    "its URDF parser gives a link with mass 0 but a non-zero <inertia> a 1 kg stand-in inertia (it warns "
    "'mass > 0' failed), which moves the centre of mass; by the specification the link weighs 0 kg"
)
FINDINGS = (
    *[
        Finding("drake", robot, "disagree", _MASSLESS_INERTIA + note, _DRAKE, links=("com", "com_jacobian"),
                quantity="com")
        for robot, note in (("bolt", " (its feet: mass 0, inertia ~1e-7)"), ("edge/drake_massless_inertia", ""))
    ],
    Finding(
        "drake", "edge/mujoco_world_link_mass", "disagree",
        "a link named 'world' is its world body, which takes no mass: the parser ignores its <inertial> (with a "
        "warning), so the centre of mass and its Jacobian leave out the link's 2 kg; by the specification 'world' "
        "is a link like any other", _DRAKE, links=("com", "com_jacobian"), quantity="com",
    ),
    *with_floating_base(
        Finding(
            "drake", "edge/floating_inside", "unsupported",
            "its URDF parser drops floating joints and leaves the child a free body", _DRAKE,
            message="not supported by MultibodyPlant",
        )
    ),
    Finding(
        "drake", "edge/floating_then_mimic", "unsupported",
        "its URDF parser drops floating joints and leaves the child a free body", _DRAKE,
        message="not supported by MultibodyPlant",
    ),
    Finding(
        "drake", "ur5_robot" + FLOATING_BASE_SUFFIX, "unsupported",
        "a root link named 'world' is Drake's world body, which cannot float", _DRAKE, message="world body",
    ),
    Finding(
        "drake", "edge/roboticstoolbox_transmission_unknown_joint", "load_failed",
        "its parser rejects a <transmission> naming a joint the model does not have (transmissions are not "
        "kinematics)", _DRAKE, message="Transmission specifies joint 'removed_joint' which does not exist",
    ),
    *[
        Finding(
            "drake", robot, "load_failed",
            "its parser rejects a <mimic> on a fixed joint (the grippers' fixed joints), which the specification "
            "leaves without effect", _DRAKE, message=_MIMIC_ON_FIXED,
        )
        for robot in (
            "talos_left_arm", "talos_reduced", "talos_reduced" + FLOATING_BASE_SUFFIX, "talos_reduced_box",
            "talos_reduced_corrected",
        )
    ],
)

# -- MJCF and SDFormat (drake 1.51.1's multibody/parsing/detail_mujoco_parser.cc and
# detail_sdf_parser.cc; MuJoCo's semantics are fkref's reference for MJCF, and MuJoCo
# agrees with it on every model below).
_COM = ("com", "com_jacobian")


def _jacobian_entries(*links: str) -> tuple[str, ...]:
    """The Jacobian entries of ``links`` in all three frames (`fkref.kinematics.jacobian.FRAMES`)."""
    return tuple(f"{link} [{frame}]" for link in links for frame in FRAMES)


def _per_quantity(robot: str, summary: str, links: tuple[str, ...], com: bool = True) -> list[Finding]:
    """One FK finding on ``links``, one Jacobian finding on them in every frame, one
    centre-of-mass finding when ``com`` (a model whose masses fkref reads)."""
    found = [
        Finding("drake", robot, "disagree", summary, _DRAKE, links=links),
        Finding("drake", robot, "disagree", "follows from the FK finding: " + summary, _DRAKE,
                links=_jacobian_entries(*links), quantity="jacobian"),
    ]
    if com:
        found.append(Finding("drake", robot, "disagree", "follows from the FK finding: " + summary, _DRAKE,
                             links=_COM, quantity="com"))
    return found


_FRAME_DROPPED = (
    "its MJCF parser ignores <frame> with everything in it (ParseBody: WarnUnsupportedElement 'frame'; it warns the "
    "tag is unsupported), so the bodies in a frame are missing (their poses, Jacobians and masses); by MuJoCo's "
    "semantics a frame only places what it holds"
)
_MULTI_JOINT = (
    "its MJCF parser places every joint of a body but the last between dummy bodies at the parent body's frame "
    "(ParseBody: ParseJoint(joint, last_body, dummy_body, X_WP, RigidTransformd())), so a body with several joints "
    "that is not at its parent's origin moves about the wrong axes; by MuJoCo's semantics every joint of a body is "
    "in the body's frame, applied in order (MuJoCo agrees with fkref)"
)
_ZAXIS = (
    "zaxis within 1e-7 rad of +z: MuJoCo's compiler snaps it to the identity (mjuu_z2quat: mjuu_normvec returns 0 "
    "below a squared norm of 1e-14), and fkref follows it; its MJCF parser keeps the exact minimal rotation "
    "(Quaternion::FromTwoVectors), 1e-8 rad here. By MuJoCo's documentation ('the minimal rotation') Drake is "
    "right, by its compiler, which defines the model's poses, it is 1e-8 rad off"
)
_DEFAULT_REPEATED = (
    "its MJCF parser keeps only the last <joint> default of a class (ParseClassDefaults: defaults_[key] = e): a "
    "second top-level <default> replaces the first's joint defaults of class 'main' instead of adding to them, so "
    "the joint loses the axis the first one gives (MuJoCo merges them)"
)
_ZERO_MASS = (
    "its MJCF parser fails an assertion on an <inertial> of mass 0 (UnitInertia::SetFromRotationalInertia: "
    "'mass > 0'), which pydrake raises as SystemExit (a C++ program aborts): the model does not load; MuJoCo "
    "compiles such bodies (its URDF importer writes them for massless links)"
)
_ZERO_MASS_ROBOTS = (
    "TwoDofs", "a1", "alex_nub_hands", "alex_sake_hands", "alexander_v1.lowerBodyOnly", "anymal-anymal_c_simple",
    "bolt", "borinot_flying_arm_2", "centauro", "double_pendulum_simple", "go1", "go2", "hextilt_flying_arm_5",
    "icub", "icub_reduced", "kinova", "laikago", "panda", "panda_collision", "romeo", "talos_full_v2",
    "talos_full_v2_box", "talos_reduced", "talos_reduced_box", "talos_reduced_corrected", "tiago", "tiago_dual",
    "tiago_no_hand", "ur10_joint_limited_robot", "ur10_robot", "ur3_gripper", "ur3_joint_limited_robot",
    "ur3_robot", "ur5_gripper", "ur5_joint_limited_robot", "ur5_robot",
)
_EMPTY_NAME = (
    "its MJCF parser takes name=\"\" as a joint's name, and the plant fails an assertion on it (LinkJointGraph::"
    "Joint: '!name_.empty()'), which pydrake raises as SystemExit: the model does not load; MuJoCo reads an empty "
    "name as no name"
)
_RELATIVE_INCLUDE = (
    "its SDFormat parser resolves a relative <include><uri> from the working directory only (its find callback: "
    "ResolveUri(..., \".\")), not from the including file's directory as Gazebo and fkref do (a relative "
    "reference against its document): the load fails outside that directory"
)
MJCF_SDF_FINDINGS = (
    *[f for robot, links in (
        ("edge/drake_frame", ("in_frame",)), ("edge/mjcf_eulerseq_extrinsic", ("b", "c")),
        ("edge/mjcf_eulerseq_intrinsic", ("b", "c")), ("edge/mjcf_eulerseq_mixed", ("b", "c")),
        ("edge/mjcf_free", ("framed",)), ("edge/pybullet_mjcf_frame", ("b",)),
    ) for f in _per_quantity(robot, _FRAME_DROPPED, links)],
    # Every body of edge/mjcf_frames is in a frame: Drake's plant has no mass, so no centre of mass.
    *_per_quantity("edge/mjcf_frames", _FRAME_DROPPED, ("a", "b", "c"), com=False),
    *[f for robot, links, com in (
        ("edge/drake_multi_joint", ("tip",), True), ("edge/mjcf_multi_joint", ("a", "b"), True),
        ("edge/pybullet_mjcf_multi_joint_pos", ("a", "b", "c"), True),
        ("dm_control/fish", ("finleft", "finright", "tail1", "tail2"), False),
        ("dm_control/humanoid", (
            "left_foot", "left_hand", "left_lower_arm", "left_shin", "left_thigh", "left_upper_arm", "lower_waist",
            "pelvis", "right_foot", "right_hand", "right_lower_arm", "right_shin", "right_thigh", "right_upper_arm"),
         False),
        ("dm_control/humanoid_CMU", (
            "head", "lclavicle", "lfemur", "lfingers", "lfoot", "lhand", "lhumerus", "lowerneck", "lradius",
            "lthumb", "ltibia", "ltoes", "lwrist", "rclavicle", "rfemur", "rfingers", "rfoot", "rhand", "rhumerus",
            "rradius", "rthumb", "rtibia", "rtoes", "rwrist", "thorax", "upperback", "upperneck"), False),
        ("dm_control/quadruped", tuple(f"{part}_{leg}" for part in ("ankle", "hip", "knee", "toe")
                                       for leg in ("back_left", "back_right", "front_left", "front_right")), False),
    ) for f in _per_quantity(robot, _MULTI_JOINT, links, com)],
    *_per_quantity("edge/drake_default_repeated", _DEFAULT_REPEATED, ("arm", "tip")),
    *_per_quantity(
        "edge/mjcf_defaults",
        "three of its MJCF differences: the second top-level <default> replaces class main's joint defaults (base's "
        "main_joint and carriage's carriage_hinge lose axis y: see edge/drake_default_repeated), the bodies with "
        "several joints (upper, carriage) move about the wrong axes (edge/drake_multi_joint), and hand, in a "
        "<frame>, is missing (edge/drake_frame)", ("base", "carriage", "hand", "lower", "upper"),
    ),
    Finding("drake", "edge/drake_zaxis_snap", "disagree", _ZAXIS, _DRAKE, links=("nearly_up",)),
    Finding("drake", "edge/drake_zaxis_snap", "disagree", "follows from the FK finding: " + _ZAXIS, _DRAKE,
            links=("nearly_up [world]", "nearly_up [world_aligned]"), quantity="jacobian"),
    Finding("drake", "edge/mjcf_orientations", "disagree",
            "two of its MJCF differences: in_frames and in_zaxis_frame are in <frame>s, which it drops "
            "(edge/drake_frame), and zaxis_nearly_up is 1e-8 rad off (" + _ZAXIS + ")", _DRAKE,
            links=("in_frames", "in_zaxis_frame", "zaxis_nearly_up")),
    Finding("drake", "edge/mjcf_orientations", "disagree",
            "follows from the FK finding: the bodies in <frame>s are missing, zaxis_nearly_up's local Jacobian is "
            "turned by 1e-8 rad", _DRAKE,
            links=(*_jacobian_entries("in_frames", "in_zaxis_frame"), "zaxis_nearly_up [local]"), quantity="jacobian"),
    Finding("drake", "edge/mjcf_orientations", "disagree",
            "follows from the FK finding: the bodies in <frame>s and their 1 kg are missing", _DRAKE, links=_COM,
            quantity="com"),
    Finding("drake", "edge/drake_boundmass", "disagree",
            "its MJCF parser ignores <compiler boundmass> (it warns the attribute is unsupported), so a body "
            "lighter than the bound keeps its own mass; by MuJoCo's semantics it weighs the bound (1 kg here, 0.1 kg "
            "in Drake): the centre of mass is off", _DRAKE, links=_COM, quantity="com"),
    *[Finding("drake", robot, "load_failed", _ZERO_MASS, _DRAKE, message="condition 'mass > 0' failed")
      for robot in ("edge/drake_zero_mass", *[f"mjcf/{name}" for name in _ZERO_MASS_ROBOTS])],
    *[Finding("drake", robot, "load_failed", _EMPTY_NAME, _DRAKE, message="!name_.empty()")
      for robot in ("edge/drake_empty_joint_name", "edge/mjcf_unnamed")],
    *[Finding(
        "drake", robot, "load_failed",
        "its parser rejects an inertia that breaks the triangle inequality (SpatialInertia::IsPhysicallyValid; "
        "link_14.0: A + B < C by 1e-10, rounding in MuJoCo's conversion); MuJoCo's own compiler rejects this file "
        "too ('inertia must satisfy A + B >= C'): Drake is right, the file is invalid by MuJoCo's rules (fkref "
        "reads no inertia)", _DRAKE, message="SpatialInertia::IsPhysicallyValid()",
    ) for robot in ("mjcf/allegro_left_hand", "mjcf/allegro_right_hand")],
    Finding("drake", "dm_control/dog", "unsupported",
            "its MJCF parser reads only .obj meshes (it computes mass from geoms, so it opens them even without "
            "geometry): the dog's .stl meshes fail the load", _DRAKE, message="meshes other than .obj"),
    Finding("drake", "edge/sdf_quat_not_unit", "disagree",
            "its SDFormat parser (libsdformat's pose graph, gz-math's Quaternion * Vector3, whose formula holds for "
            "unit quaternions only) moves a link whose quat_xyzw <pose> is not of unit length by 0.012 m (|q| = "
            "0.975); by the specification x y z are the origin whatever the quaternion (the rotations agree; "
            "tests/readers/test_sdf.py measures the mechanism)", _DRAKE, links=("tilted",)),
    Finding("drake", "edge/sdf_quat_not_unit", "disagree",
            "follows from the FK finding: the moved link's 1 kg moves the centre of mass (its Jacobian is empty: no "
            "joint moves)", _DRAKE, links=("com",), quantity="com"),
    *[Finding("drake", robot, "load_failed", _RELATIVE_INCLUDE, _DRAKE, message="Unable to find uri")
      for robot in ("edge/drake_sdf_include", "edge/sdf_include")],
    Finding("drake", "edge/drake_sdf_subnormal", "load_failed",
            "its SDFormat parser (libsdformat, std::stod throwing out_of_range on underflow) rejects a subnormal "
            "number (1e-310) in a <pose>; the specification's type is a double, and a subnormal is one",
            _DRAKE, message="Error reading element <pose>"),
)


class _Collect(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.DEBUG)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.messages.append(one_line(record.getMessage()))


@contextlib.contextmanager
def _drake_messages() -> Iterator[list[str]]:
    """Drake's log messages while the block runs, kept off the terminal."""
    logger = logging.getLogger(_LOGGER)
    handler = _Collect()
    propagate, handlers = logger.propagate, logger.handlers[:]
    logger.handlers[:] = [handler]
    logger.propagate = False
    try:
        yield handler.messages
    finally:
        logger.handlers[:] = handlers
        logger.propagate = propagate


def _offsets(joint: Any, suffixes: tuple[str, ...]) -> list[int]:
    """Indices in the plant's q of ``joint``'s positions named by ``suffixes``, in that order."""
    start = joint.position_start()
    by_suffix = {joint.position_suffix(i): start + i for i in range(joint.num_positions())}
    missing = [s for s in suffixes if s not in by_suffix]
    if missing:
        raise LoadFailed(f"Drake joint {joint.name()!r} ({joint.type_name()}) has no positions {missing}: "
                         f"it has {sorted(by_suffix)}")
    return [by_suffix[s] for s in suffixes]


def _quaternions_to_rpy(q_wxyz: np.ndarray) -> np.ndarray:
    """``(B, 4)`` quaternions ``(qw, qx, qy, qz)`` as the roll-pitch-yaw angles ``(B, 3)`` of
    Drake's ``BallRpyJoint`` (``R = Rz(y) Ry(p) Rx(r)``), by Drake's own conversion."""
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.math import RollPitchYaw

    return np.array([RollPitchYaw(Quaternion(row)).vector() for row in normalize_quaternion(q_wxyz)]).reshape(-1, 3)


@dataclass
class DrakeModel(EngineModel):
    plant: Any = None  # pydrake.multibody.plant.MultibodyPlant
    context: Any = None  # its Context
    q0: np.ndarray = field(default_factory=lambda: np.zeros(0))  # the plant's default positions
    # (canonical joint name, type, indices in the plant's q in fkref's coordinate order
    # (a ball joint's: its roll, pitch, yaw), and for planar joints the (2, 2) map from
    # fkref's (x, y) to Drake's).
    slots: list[tuple[str, JointType, list[int], np.ndarray | None]] = field(default_factory=list)
    body_indices: dict[str, int] = field(default_factory=dict)  # link -> BodyIndex
    parser_warnings: list[str] = field(default_factory=list)  # what Drake logged while loading, one line each
    # (plant nv, robot.nv): fkref's velocity columns from Drake's, ``J_fkref = J_drake @ columns``.
    columns: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    # fkref joints Drake's model does not have (MJCF joints inside a <frame>, or in bodies
    # its parser dropped), with why: the adapter cannot drive them.
    missing_joints: dict[str, str] = field(default_factory=dict)

    def to_engine(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """Canonical values to the plant's generalized positions, ``(B, num_positions)``."""
        q = np.tile(self.q0, (batch_size, 1))
        for name, kind, idx, xy in self.slots:
            v = values[name]
            if kind is JointType.FLOATING:
                q[:, idx[:3]] = v[:, :3]
                q[:, idx[3:]] = normalize_quaternion(v[:, 3:7])  # Drake expects a unit quaternion
            elif kind is JointType.PLANAR:
                assert xy is not None
                q[:, idx[:2]] = v[:, :2] @ xy.T
                q[:, idx[2]] = v[:, 2]
            elif kind is JointType.BALL:
                q[:, idx] = _quaternions_to_rpy(v)
            else:
                q[:, idx[0]] = v[:, 0]
        return q

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        q = self.to_engine(values, batch_size)
        plant, context = self.plant, self.context
        port = plant.get_body_poses_output_port()
        items = list(self.body_indices.items())
        out = {name: np.empty((batch_size, 4, 4)) for name in self.body_indices}
        for b in range(batch_size):
            plant.SetPositions(context, q[b])
            X_WB = port.Eval(context)  # one RigidTransform per body, by BodyIndex
            for name, i in items:
                out[name][b] = X_WB[i].GetAsMatrix4()
        return out

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        from pydrake.multibody.tree import BodyIndex, JacobianWrtVariable

        q = self.to_engine(values, batch_size)
        plant, context = self.plant, self.context
        world = plant.world_frame()
        frames = [(name, plant.get_body(BodyIndex(i)).body_frame()) for name, i in self.body_indices.items()]
        out = {name: np.empty((batch_size, 6, self.robot.nv)) for name in self.body_indices}
        origin = np.zeros((3, 1))
        kV = JacobianWrtVariable.kV
        for b in range(batch_size):
            plant.SetPositions(context, q[b])
            for name, body in frames:
                if frame == "world":
                    # The body-fixed point passing through the world origin (Drake's point Bp
                    # is given in B): its velocity is the spatial twist's linear part.
                    point = plant.CalcPointsPositions(context, world, origin, body)
                    J = plant.CalcJacobianSpatialVelocity(context, kV, body, point, world, world)
                else:
                    J = plant.CalcJacobianSpatialVelocity(context, kV, body, origin, world,
                                                          body if frame == "local" else world)
                out[name][b] = J[_LINEAR_FIRST] @ self.columns
        return out

    def center_of_mass(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        from pydrake.multibody.tree import JacobianWrtVariable

        q = self.to_engine(values, batch_size)
        plant, context = self.plant, self.context
        world = plant.world_frame()
        com, jac = np.empty((batch_size, 3)), np.empty((batch_size, 3, self.robot.nv))
        for b in range(batch_size):
            plant.SetPositions(context, q[b])
            com[b] = plant.CalcCenterOfMassPositionInWorld(context)
            jac[b] = plant.CalcJacobianCenterOfMassTranslationalVelocity(
                context, JacobianWrtVariable.kV, world, world) @ self.columns
        return {"com": com, "com_jacobian": jac}


@dataclass
class _Plan:
    """What a format's loader found in Drake's plant, for `_finish`: every fkref joint the
    adapter drives (by canonical name) and every named link, each as Drake's object."""

    instance_of: dict[str, Any] = field(default_factory=dict)  # link -> Drake body
    joint_of: dict[str, Any] = field(default_factory=dict)  # fkref joint -> Drake joint
    missing_links: dict[str, str] = field(default_factory=dict)
    missing_joints: dict[str, str] = field(default_factory=dict)
    adaptations: list[Adaptation] = field(default_factory=list)
    not_computed: dict[str, str] = field(default_factory=dict)


def _from_path(source: ModelSource, suffix: str) -> bool:
    """Whether Drake's parser reads the model from its file (Drake tells the format by the
    extension), so that its includes resolve from the file's directory, as the format says."""
    return source.path is not None and source.path.lower().endswith(suffix) and os.path.isfile(source.path)


def _parse(plant: Any, source: ModelSource, file_type: str) -> list[Any]:
    """Drake's parser on the model: from its path when it can (`_from_path`), else from its
    text (includes then resolve from the working directory); a failure is `LoadFailed`,
    a mesh format Drake does not read `Unsupported`."""
    from pydrake.multibody.parsing import Parser

    with _assertions_raised():
        try:
            if _from_path(source, "." + file_type):
                return list(Parser(plant).AddModels(Path(str(source.path))))
            return list(Parser(plant).AddModelsFromString(source.text, file_type))
        except Exception as exc:  # noqa: BLE001 - pydrake raises RuntimeError with the parser's text
            message = one_line(exc)
            if _OBJ_ONLY in message:
                raise Unsupported(f"meshes other than .obj: {message}") from None
            raise LoadFailed(message) from None


def _attach_root(plant: Any, robot: Robot, root: Any, adaptations: list[Adaptation]) -> Any | None:
    """The root body, which Drake leaves free, welded to the world at the identity (fkref's
    poses are in the root link's frame), or given the robot's floating base (returned)."""
    from pydrake.multibody.tree import QuaternionFloatingJoint

    if robot.floating_base:
        adaptations.append(FLOATING_BASE_JOINT)
        return plant.AddJoint(QuaternionFloatingJoint(robot.floating_base, plant.world_frame(), root.body_frame()))
    plant.WeldFrames(plant.world_frame(), root.body_frame())
    adaptations.append(ROOT_WELDED)
    return None


@contextlib.contextmanager
def _assertions_raised() -> Iterator[None]:
    """A failed assertion inside Drake (DRAKE_DEMAND), which would abort a C++ program and
    which pydrake raises as SystemExit ("Failure at FILE:LINE ..."; bindings/pydrake/
    common/module_py.cc), as `LoadFailed`: the model, not the process, is what failed."""
    try:
        yield
    except SystemExit as exc:
        message = one_line(exc)
        if not message.startswith(_ASSERTION):
            raise
        raise LoadFailed(f"a Drake assertion failed: {message}") from None


def _finalize(plant: Any, messages: list[str]) -> None:
    with _assertions_raised():
        try:
            plant.Finalize()
        except Exception as exc:  # noqa: BLE001 - pydrake raises RuntimeError with the plant's text
            message = one_line(exc)
            if _LOOPS in message:
                raise Unsupported(f"closed kinematic loops: {message}") from None
            raise LoadFailed(message) from None


def _floating_joint(plant: Any, body: Any) -> Any:
    """The joint Drake's Finalize gave a free body (a ``QuaternionFloatingJoint`` named
    after the body, not after the file's free joint)."""
    for index in plant.GetJointIndices(body.model_instance()):
        joint = plant.get_joint(index)
        if joint.child_body().index() == body.index():
            return joint
    raise LoadFailed(f"Drake gave body {body.name()!r} no joint")


def _finish(robot: Robot, plant: Any, plan: _Plan, messages: list[str]) -> DrakeModel:
    """The `DrakeModel`: each fkref joint's slots in the plant's q and its velocity columns
    in the plant's v (`column_map`), the body indices of the named links."""
    adaptations = list(plan.adaptations)
    if robot.mimics:
        adaptations.append(Adaptation(
            "mimic_driven_by_adapter",
            "mimic joints driven by the adapter (Drake's coupler constraints are not kinematic)",
        ))
    types = {j.name: j.type for j in robot.joints}
    axes = {j.name: np.array(j.axis) for j in robot.joints}
    if robot.floating_base:
        types[robot.floating_base] = JointType.FLOATING
    slots = []
    converted = False
    engine_columns: dict[str, int] = {}  # one-coordinate joints (mimics too) -> Drake's v index
    multi: list[tuple[JointType, int, int, np.ndarray | None]] = []  # (type, fkref column, v start, xy)
    fkref_columns = {n: i for i, n in enumerate(robot.velocity_names)}
    for name in list(robot.joint_names) + list(robot.mimics):
        if name in plan.missing_joints:
            continue
        joint = plan.joint_of[name]
        kind = types[name]
        xy = None
        if kind is JointType.FLOATING:
            idx = _offsets(joint, _FREE_SUFFIXES)
        elif kind is JointType.PLANAR:
            idx = _offsets(joint, _PLANAR_SUFFIXES)
            xy = DrakeEngine._planar_map(joint, axes[name])
            converted |= not np.allclose(xy, np.eye(2), rtol=0.0, atol=1e-15)
        elif kind is JointType.BALL:
            if joint.type_name() != "ball_rpy":
                raise LoadFailed(f"Drake joint {name!r} is a {joint.type_name()} joint, not ball_rpy")
            idx = [joint.position_start() + i for i in range(3)]  # roll, pitch, yaw
        else:
            if joint.num_positions() != 1:
                raise LoadFailed(f"Drake joint {name!r} ({joint.type_name()}) has {joint.num_positions()} positions")
            idx = [joint.position_start()]
        slots.append((name, kind, idx, xy))
        if kind in (JointType.FLOATING, JointType.PLANAR, JointType.BALL):
            first = fkref_columns[JOINT_KINDS[kind].velocity_names(name)[0]]
            multi.append((kind, first, joint.velocity_start(), xy))
        else:
            engine_columns[name] = joint.velocity_start()
    if converted:  # never so far: Drake's F has measured fkref's plane_basis axes
        adaptations.append(Adaptation(
            "planar_axes_converted", "planar (x, y) re-expressed along the in-plane axes of Drake's joint frame"
        ))
    columns = column_map(robot, engine_columns, plant.num_velocities())
    for kind, first, start, xy in multi:
        if kind is JointType.FLOATING:
            # Drake's v = (w_WB, v_WBo), both in world axes; fkref's (v_WBo, w_WB).
            columns[start + 3 : start + 6, first : first + 3] = np.eye(3)
            columns[start : start + 3, first + 3 : first + 6] = np.eye(3)
        elif kind is JointType.BALL:  # BallRpyJoint's v is w_FM in F, the joint frame: fkref's
            columns[start : start + 3, first : first + 3] = np.eye(3)
        else:  # Drake's (vx, vy) along F's axes: xy @ fkref's; wz the same rate
            assert xy is not None
            columns[start : start + 2, first : first + 2] = xy
            columns[start + 2, first + 2] = 1.0
    if any(kind is JointType.BALL for _, kind, _, _ in slots):
        adaptations.append(BALL_RPY)
    adaptations.append(SPATIAL_ROWS_SWAPPED)
    if robot.mimics:
        adaptations.append(MIMIC_COLUMNS_FOLDED)
    if any(kind is JointType.FLOATING for _, kind, _, _ in slots):
        adaptations.append(FREE_VELOCITY_SWAPPED)
    body_indices = {link: int(body.index()) for link, body in plan.instance_of.items()}
    context = plant.CreateDefaultContext()
    not_computed = dict(plan.not_computed)
    if not not_computed and not plant.CalcTotalMass(context) > 0:  # Drake's centre of mass would raise
        not_computed["com"] = "Drake's plant has no mass (" + (
            "its MJCF parser dropped the bodies inside <frame>)" if plan.missing_links else "no body weighs anything)")
    return DrakeModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=dict(plan.missing_links),
        jacobian_frames=FRAMES,
        com_entries=() if not_computed else COM_ENTRIES,
        not_computed=not_computed,
        plant=plant,
        context=context,
        q0=np.array(plant.GetPositions(context), dtype=np.float64),
        slots=slots,
        body_indices=body_indices,
        parser_warnings=messages,
        columns=columns,
        missing_joints=dict(plan.missing_joints),
    )


def _load_urdf(robot: Robot, source: ModelSource) -> DrakeModel:
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    plan = _Plan()
    plant = MultibodyPlant(time_step=0.0)
    with _drake_messages() as messages:
        try:
            instances = Parser(plant).AddModelsFromString(source.text, "urdf")
        except Exception as exc:  # noqa: BLE001 - pydrake raises RuntimeError with the parser's text
            raise LoadFailed(one_line(exc)) from None
        floating = [j.name for j in robot.joints if j.type is JointType.FLOATING]
        if floating:
            said = next((m for m in messages if "floating" in m), "")
            raise Unsupported(f"floating joints ({names(floating)}): {said or 'not supported by Drake'}")
        if len(instances) != 1:
            raise LoadFailed(f"Drake's parser made {len(instances)} model instances, expected 1")
        instance = instances[0]
        if robot.root_link != _WORLD:
            if not plant.HasBodyNamed(robot.root_link, instance):
                raise LoadFailed(f"Drake model has no body {robot.root_link!r}")
            _attach_root(plant, robot, plant.GetBodyByName(robot.root_link, instance), plan.adaptations)
        _finalize(plant, messages)
    for name in list(robot.joint_names) + list(robot.mimics):
        if plant.HasJointNamed(name, instance):
            plan.joint_of[name] = plant.GetJointByName(name, instance)
        else:
            raise LoadFailed(f"Drake model has no joint {name!r}")
    for link in robot.named_links:
        if link == _WORLD:
            plan.instance_of[link] = plant.world_body()
        elif plant.HasBodyNamed(link, instance):
            plan.instance_of[link] = plant.GetBodyByName(link, instance)
        else:
            plan.missing_links[link] = "no Drake body of that name"
    return _finish(robot, plant, plan, messages)


@dataclass
class _SdfPlant:
    """Drake's plant of an SDFormat model (not finalized), and its names in fkref's terms."""

    plant: Any
    top: str  # the top model's instance name
    scopes: dict[str, Any]  # fkref's scope ("", "arm", "arm::hand") -> model instance
    joints: dict[str, Any]  # fkref's joint name -> Drake's joint
    unmatched: list[tuple[str, str]]  # Drake's joints fkref has none of: (fkref's scope of its instance, name)

    def body(self, name: str) -> Any | None:
        """fkref's link "arm::hand::link" is Drake's body "link" of instance "top::arm::hand"."""
        scope, _, local = name.rpartition("::")
        instance = self.scopes.get(scope)
        return self.plant.GetBodyByName(local, instance) if instance is not None and self.plant.HasBodyNamed(
            local, instance) else None


def _sdf_plant(robot: Robot, source: ModelSource) -> _SdfPlant:
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(time_step=0.0)
    instances = _parse(plant, source, "sdf")
    scoped = {plant.GetModelInstanceName(i): i for i in instances}
    tops = [n for n in scoped if not any(n.startswith(other + "::") for other in scoped)]
    if len(tops) != 1:
        raise LoadFailed(f"Drake's parser made {len(tops)} top-level model instances ({names(tops)}), expected 1")
    top = tops[0]
    scopes = {("" if n == top else n[len(top) + 2 :]): i for n, i in scoped.items()}
    # Drake puts a joint in its child body's model instance (MultibodyTree::AddJoint), not
    # in the model that defines it: a joint "shoulder" of the top model moving the nested
    # model's "arm::upper" is Drake's "top::arm::shoulder". fkref's name of a Drake joint is
    # its local name scoped by that instance's model or by one around it.
    sdf_joints = {j.name for j in robot.joints if not j.name.endswith(AUXILIARY_SUFFIXES[1])}
    joints: dict[str, Any] = {}
    unmatched = []
    for scope, instance in scopes.items():
        parts = scope.split("::") if scope else []
        for index in plant.GetJointIndices(instance):
            joint = plant.get_joint(index)
            candidates = ["::".join(parts[:k] + [joint.name()]) for k in range(len(parts), -1, -1)]
            name = next((c for c in candidates if c in sdf_joints and c not in joints), None)
            if name is None:
                unmatched.append((scope, joint.name()))
            else:
                joints[name] = joint
    return _SdfPlant(plant, top, scopes, joints, unmatched)


def _without_joints(text: str, cut: list[tuple[str, str]]) -> str | None:
    """The SDFormat text without the ``<joint>`` elements ``cut`` names (the scope of the
    Drake instance they are in, and the name), each looked up in that model or a model
    around it; None when one is not in this file (in an included one)."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError:
        return None
    top = root.find("model")
    if top is None and root.find("world") is not None:
        top = root.find("world/model")  # type: ignore[union-attr]
    if top is None:
        return None
    for scope, name in cut:
        parts = scope.split("::") if scope else []
        for k in range(len(parts), -1, -1):
            model: ET.Element | None = top
            for part in parts[:k]:
                model = next((m for m in model.findall("model") if m.get("name") == part), None) if model else None
            element = next((j for j in model.findall("joint") if j.get("name") == name), None) if model else None
            if model is not None and element is not None:
                model.remove(element)
                break
        else:
            return None
    return ET.tostring(root, encoding="unicode")


def _load_sdf(robot: Robot, source: ModelSource) -> DrakeModel:
    """SDFormat through Drake's parser (libsdformat's frame semantics): every model a
    model instance, nested ones named ``top::arm``, their links by local name, their
    joints in their child link's instance."""
    plan = _Plan()
    with _drake_messages() as messages:
        parsed = _sdf_plant(robot, source)
        loops = [w for w in robot.warnings if w.code == CLOSED_LOOP]
        if parsed.unmatched and loops:
            # fkref's spanning tree leaves out the joints that close loops (lint
            # closed_loop), and Drake's Finalize refuses loops: Drake is given the file
            # without them (Drake's RemoveJoint refuses plants with joint springs).
            text = _without_joints(source.text, parsed.unmatched)
            if text is None:
                raise Unsupported(f"closed kinematic loops ({loops[0].message}), in an included file: the adapter "
                                  "cannot cut them for Drake, which refuses loops")
            parsed = _sdf_plant(robot, ModelSource(text.encode(), source.name, "sdf", None))
            plan.adaptations.append(CLOSED_LOOPS_CUT)
        if parsed.unmatched:
            raise LoadFailed(f"Drake's joints {names([n for _, n in parsed.unmatched])} are none of fkref's")
        plant, found = parsed.plant, parsed.joints
        if any(parsed.scopes.get(n.rpartition("::")[0]) != j.model_instance() for n, j in found.items()):
            plan.adaptations.append(SDF_JOINT_INSTANCES)
        if robot.root_link != _WORLD:
            root = parsed.body(robot.root_link)
            if root is None:
                raise LoadFailed(f"Drake model has no body {robot.root_link!r}")
            floating = _attach_root(plant, robot, root, plan.adaptations)
            if floating is not None:
                found[robot.floating_base] = floating  # type: ignore[index]
        _finalize(plant, messages)
    for name in list(robot.joint_names) + list(robot.mimics):
        if name not in found:
            raise LoadFailed(f"Drake model has no joint {name!r}")
        plan.joint_of[name] = found[name]
    for link in robot.named_links:
        body = plant.world_body() if link == _WORLD else parsed.body(link)
        if body is None:
            plan.missing_links[link] = "no Drake body of that name"
        else:
            plan.instance_of[link] = body
    return _finish(robot, plant, plan, messages)


def _mjcf_tree(source: ModelSource, base_dir: str) -> ET.Element | None:
    """The MJCF document with its ``<include>``s replaced as Drake's parser does it
    (lexically, every file relative to the main file's directory), to name bodies and
    joints as Drake does; None when Drake's parser would fail on it anyway."""
    def expand(element: ET.Element, depth: int) -> None:
        if depth > _MAX_INCLUDE_DEPTH:
            raise ValueError("includes nested too deep")
        out: list[ET.Element] = []
        for child in list(element):
            if child.tag == "include":
                included = ET.parse(os.path.join(base_dir, child.get("file", ""))).getroot()
                holder = ET.Element("include")
                holder[:] = list(included)
                expand(holder, depth + 1)
                out += list(holder)
            else:
                expand(child, depth)
                out.append(child)
        element[:] = out

    try:
        root = ET.fromstring(source.text)
        expand(root, 0)
    except (ET.ParseError, OSError, ValueError):
        return None
    return root


def _mjcf_names(robot: Robot, root: ET.Element) -> tuple[dict[str, str | None], dict[str, str | None]]:
    """Drake's names of fkref's MJCF bodies (``robot.named_links`` but the world) and of
    its joints, None for those Drake drops; raises ValueError when fkref's names do not
    follow MuJoCo's ids as expected (then only names written in the file are matched).

    MuJoCo's ids (fkref's ``body#ID``, ``joint#ID``) count bodies depth-first in document
    order through ``<frame>``s, joints body by body. Drake's parser (ParseBody) reads only
    the ``<body>`` and ``<joint>`` children of a body (a ``<frame>`` is ignored, with what
    it holds), names an unnamed body ``body{N}`` (N: the plant's bodies so far, the world
    and its own dummy bodies included), a body's k-th dummy body (one per joint but the
    last) ``{body}{k}``, and an unnamed joint ``{parent}-{child}`` (Drake's body names)."""
    bodies: list[ET.Element] = []  # MuJoCo's id order
    joints: list[ET.Element] = []

    def body_joints(element: ET.Element) -> list[ET.Element]:  # its joints, through frames
        found = []
        for child in element:
            if child.tag in ("joint", "freejoint"):
                found.append(child)
            elif child.tag == "frame":
                found += body_joints(child)
        return found

    def mujoco(element: ET.Element) -> None:
        for child in element:
            if child.tag == "body":
                bodies.append(child)
                mujoco(child)
            elif child.tag == "frame":
                mujoco(child)

    drake_body: dict[int, str] = {}
    drake_joint: dict[int, str] = {}
    count = 1  # the world body

    def drake(element: ET.Element, parent: str) -> None:
        nonlocal count
        for child in element:
            if child.tag != "body":
                continue
            name = child.get("name", f"body{count}")
            count += 1
            drake_body[id(child)] = name
            own = [j for j in child if j.tag == "joint"]
            last = parent
            for k, joint in enumerate(own):
                moved = f"{name}{k}" if k < len(own) - 1 else name
                count += k < len(own) - 1
                drake_joint[id(joint)] = joint.get("name", f"{last}-{moved}")
                last = moved
            drake(child, name)

    for world in root.findall("worldbody"):
        mujoco(world)
        drake(world, _WORLD)
    for body in bodies:
        joints += body_joints(body)
    links, joint_names = robot.named_links[1:], robot.joint_names
    if len(links) != len(bodies) or len(joint_names) != len(joints):
        raise ValueError("fkref's bodies and joints are not MuJoCo's")
    for i, (element, name) in enumerate([*zip(bodies, links), *zip(joints, joint_names)]):
        written, prefix = element.get("name") or None, "body" if i < len(bodies) else "joint"
        ordinal = i + 1 if i < len(bodies) else i - len(bodies)
        if name != (written or f"{prefix}#{ordinal}"):
            raise ValueError(f"fkref's {name!r} is not MuJoCo's {prefix} {ordinal}")
    return ({link: drake_body.get(id(b)) for link, b in zip(links, bodies)},
            {name: (None if j.tag == "freejoint" else drake_joint.get(id(j), None)) for name, j in zip(joint_names, joints)})


def _load_mjcf(robot: Robot, source: ModelSource) -> DrakeModel:
    """MJCF through Drake's MuJoCo parser, as written: fkref's values are MuJoCo's qpos,
    which are Drake's positions but for ball joints (roll-pitch-yaw in Drake)."""
    from pydrake.multibody.plant import MultibodyPlant

    base_dir = os.path.dirname(os.path.abspath(str(source.path))) if _from_path(source, ".xml") else os.getcwd()
    root = _mjcf_tree(source, base_dir)
    try:
        bodies, joints = _mjcf_names(robot, root) if root is not None else ({}, {})
    except ValueError:
        bodies, joints = {}, {}
    plan = _Plan(adaptations=[MJCF_AS_WRITTEN])
    plant = MultibodyPlant(time_step=0.0)
    with _drake_messages() as messages:
        instances = _parse(plant, source, "xml")
        if len(instances) != 1:
            raise LoadFailed(f"Drake's parser made {len(instances)} model instances, expected 1")
        _finalize(plant, messages)
    instance = instances[0]
    dropped = next((m for m in messages if "'frame'" in m), "")
    for link in robot.named_links:
        if link == _WORLD:
            plan.instance_of[link] = plant.world_body()
            continue
        name = bodies.get(link, link if "#" not in link else None)
        if name is not None and plant.HasBodyNamed(name, instance):
            plan.instance_of[link] = plant.GetBodyByName(name, instance)
        else:
            plan.missing_links[link] = ("Drake's parser drops the bodies inside a <frame> (it warns: the tag is "
                                        "unsupported)" if dropped else "no Drake body of that name")
    for name in robot.joint_names:
        joint = robot.joint(name)
        if joint.type is JointType.FLOATING:  # Drake's own floating joint of the free body
            if joint.child in plan.instance_of:
                plan.joint_of[name] = _floating_joint(plant, plan.instance_of[joint.child])
                continue
        else:
            drake_name = joints.get(name, name if "#" not in name else None)
            if drake_name is not None and plant.HasJointNamed(drake_name, instance):
                plan.joint_of[name] = plant.GetJointByName(drake_name, instance)
                continue
        if not dropped:
            raise LoadFailed(f"Drake model has no joint {name!r}")
        plan.missing_joints[name] = "Drake's parser drops what is inside a <frame>"
    if any(w.code == "mass_from_geometry" for w in robot.warnings):
        plan.not_computed["com"] = ("bodies without <inertial> take their mass from their geoms (Drake and MuJoCo), "
                                    "which fkref does not read")
    return _finish(robot, plant, plan, messages)


class DrakeEngine(Engine):
    name = "drake"
    distribution = "drake"
    module = "pydrake"
    imports = ("pydrake.multibody.parsing", "pydrake.multibody.plant", "pydrake.multibody.tree", "pydrake.math")
    extra = "drake"
    formats = ("urdf", "mjcf", "sdf")
    findings = FINDINGS + MJCF_SDF_FINDINGS
    # Its random models leave out floating joints: its URDF parser drops them
    # (edge/floating_inside).
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS, JointType.PLANAR),
    )
    driven = ("`Parser(plant).AddModelsFromString` (URDF) or `AddModels` (MJCF, SDFormat: from the file, so includes "
              "resolve) into `MultibodyPlant(time_step=0)`, `SetPositions`, body poses output; free-flyer positions "
              "(qw, qx, qy, qz, x, y, z), ball joints roll-pitch-yaw; `CalcJacobianSpatialVelocity`, "
              "`CalcCenterOfMassPositionInWorld`, `CalcJacobianCenterOfMassTranslationalVelocity`")
    adapts = ("root welded to the world (URDF, SDFormat), floating base as a quaternion floating joint, mimic joints "
              "driven by the adapter, ball quaternions as roll-pitch-yaw, unnamed MJCF bodies and joints matched to "
              "Drake's names; Jacobian rows [w; v] and free-flyer velocity (w, v) swapped, mimic columns folded")
    jacobians = ("world_aligned, local, world: `CalcJacobianSpatialVelocity` (kV) at the body origin, expressed in "
                 "the world or the body; rows [w; v] and the floating joint's (w, v) swapped, mimic columns folded, "
                 "ball joints' w_FM (joint frame) as fkref's")
    centre_of_mass = ("`CalcCenterOfMassPositionInWorld`, `CalcJacobianCenterOfMassTranslationalVelocity`; none for "
                      "MJCF bodies whose mass comes from geoms")

    def notes(self, robot: Robot) -> list[str]:
        mimics = sorted(robot.mimics)
        mimic_on_fixed = [j.name for j in robot.joints if j.mimic is not None and j.type is JointType.FIXED]
        floating = [j.name for j in robot.joints if j.type is JointType.FLOATING]
        balls = [j.name for j in robot.joints if j.type is JointType.BALL]
        notes = []
        if mimic_on_fixed:
            notes.append(f"fails to load a <mimic> on a fixed joint ({names(mimic_on_fixed)})")
        if floating and all(link.name != _WORLD for link in robot.links):  # a URDF's: MJCF and SDFormat have world
            notes.append(f"does not support floating joints ({names(floating)}): its parser leaves the child a free body")
        if mimics:
            notes.append(f"turns {len(mimics)} mimic joint(s) into coupler constraints that kinematics ignores "
                         f"({names(mimics)}); the adapter drives them")
        auxiliary = {link.name for link in robot.links if link.auxiliary}
        # A moving joint after an auxiliary link: the second (third...) joint of an MJCF body.
        stacked = sorted({j.child for j in robot.joints if j.parent in auxiliary and j.type is not JointType.FIXED})
        if stacked:
            notes.append(f"places every joint of an MJCF body with several but the last at the parent body's frame, "
                         f"not the body's ({len(stacked)} such joint(s)): they move about other axes unless the body "
                         "sits at its parent's origin")
        if balls:
            notes.append(f"parameterizes ball joints by roll-pitch-yaw angles ({names(balls)}); the adapter converts "
                         "the quaternions")
        if robot.floating_base and robot.root_link == _WORLD:
            notes.append(f"cannot float a root link named {_WORLD!r} (it is Drake's world body)")
        world = next((link for link in robot.links if link.name == _WORLD), None)
        if world is not None and world.mass:
            notes.append(f"ignores the <inertial> of link {_WORLD!r} (its world body has no mass): its centre of mass "
                         "is off")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> DrakeModel:
        if robot.floating_base and robot.root_link == _WORLD:
            raise Unsupported(f"root link {_WORLD!r} is Drake's world body, which cannot take a floating base")
        if source.format == "mjcf":
            return _load_mjcf(robot, source)
        if source.format == "sdf":
            return _load_sdf(robot, source)
        return _load_urdf(robot, source)

    @staticmethod
    def _planar_map(joint: Any, axis: np.ndarray) -> np.ndarray:
        """The (2, 2) matrix taking fkref's in-plane ``(x, y)`` to Drake's ``(x, y)``.

        Drake moves the child along the x and y axes of the joint's frame F, and sets
        the frame on the child (M) so that F and M coincide at q = 0: so ``R_CM`` is F's
        orientation in the URDF joint frame, and its first two columns are F's in-plane
        axes ``f1, f2`` there. fkref moves by ``x e1 + y e2``; in Drake's terms that is
        ``x_F = (x e1 + y e2) . f1`` and ``y_F = (x e1 + y e2) . f2``.
        """
        R_JF = joint.frame_on_child().GetFixedPoseInBodyFrame().rotation().matrix()
        e1, e2 = plane_basis(axis)
        f1, f2 = R_JF[:, 0], R_JF[:, 1]
        return np.array([[f1 @ e1, f1 @ e2], [f2 @ e1, f2 @ e2]])
