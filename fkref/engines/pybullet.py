"""PyBullet: ``loadURDF`` / ``loadMJCF`` / ``loadSDF`` into a private ``BulletClient(DIRECT)``,
link frames from ``getLinkStates``.

How it is driven, and why:
- one private ``bullet_client.BulletClient(connection_mode=pybullet.DIRECT)`` per loaded
  model (disconnected when the model is garbage-collected);
- URDF: ``loadURDF`` from a temporary file with ``useFixedBase=True`` (without it for a
  floating base) and no flags: fixed links are kept (``URDF_MERGE_FIXED_LINKS`` is
  opt-in), so every URDF link but the root is a PyBullet link, named after its parent
  joint's child. Visual and collision geometry is stripped first (meshes behind
  ``package://`` are not found from a temporary file, and FK needs no geometry; link
  frames do not depend on it). What the importer prints is captured, so a failed load
  reports its errors;
- MJCF and SDFormat: ``loadMJCF`` / ``loadSDF`` read the file from its own path (its
  meshes are relative to it; neither importer reads ``<include>``), or from a temporary
  file of its text when it has none or it is no regular file (standard input, a pipe:
  read once). Both importers are fragile: on valid files PyBullet's MJCF importer
  aborts (``std::logic_error`` on a limited joint without a ``range`` of its own) and
  its SDF importer segfaults (a link that is the child of two joints, a closed loop), so
  each file is first loaded by a throw-away ``python -c`` subprocess: a crash there is a
  `LoadFailed` naming the signal, never a crash of the caller. Each top-level MJCF
  ``<body>`` (and each top-level ``<geom>``, world geometry the adapter ignores) and
  each SDFormat ``<model>`` is a multibody of its own; a model that makes more than one
  (several top-level bodies) is `Unsupported`: PyBullet cannot join them;
- joints are set with ``resetJointState``; PyBullet ignores ``<mimic>`` (its parsers
  never read it), so the adapter drives mimic joints with their computed values.
  Neither the MJCF nor the SDF importer makes a spherical joint (an MJCF ball joint is
  dropped, SDFormat's ``ball`` is a type it does not know), so no ball joint is ever
  driven (``resetJointStateMultiDof``): such models are `Unsupported`;
- PyBullet's link and base poses are the centre of mass. ``getLinkStates(...,
  computeForwardKinematics=True)`` also gives the link frame
  (``worldLinkFramePosition/Orientation``, entries 4 and 5), but computed in float32
  (``b3GetLinkState``, see `LINK_FRAME_FLOAT32`); the adapter composes the same product
  in float64 from the float64 entries: ``T_world_com`` (0, 1) times the inverse local
  inertial pose (2, 3). The base's comes from ``getBasePositionAndOrientation`` and
  ``getDynamicsInfo``'s local inertial pose; for a floating base (URDF, SDFormat) and an
  MJCF top-level free joint the adapter sets the centre of mass that puts the base frame
  at the requested pose (``resetBasePositionAndOrientation``, quaternion x, y, z, w).
  Links without ``<inertial>`` get mass 1 and an identity inertial frame (frames
  unchanged). Poses are in the root link's frame (URDF, SDFormat: relative to the
  base) or in PyBullet's world (a floating base; MJCF, whose world body is PyBullet's
  world: ``BulletMJCFImporter::getRootTransformInWorld`` is the identity);
- Jacobians (world_aligned only: its one frame) with ``calculateJacobian(body, link,
  point, q, 0, 0)`` per link and pose, ``q`` the movable joints in PyBullet's order
  (mimic joints independent: their columns are folded into their masters'). It builds
  an inverse-dynamics tree (float64) of its own: the base's centre of mass at the
  identity whatever the base pose, body origins at the joint pivots. So the point is 0
  for a link (its pivot is the link origin), the base frame's origin in the base's
  centre-of-mass frame for the base; the rows are rotated from the base's
  centre-of-mass axes to fkref's frame; a floating base's 6 leading columns (angular,
  then linear velocity of the base's centre of mass, in its axes) are mapped to fkref's
  or, where no fkref joint drives the base (an SDFormat body, whose massive root makes
  it float; a massive MJCF top-level body without joints), dropped. A body without a
  moving joint gets none (calculateJacobian refuses it). It computes no centre of mass
  of the whole body.

MJCF, as ``BulletMJCFImporter`` (examples/Importers/ImportMJCFDemo) reads it:
- each body is a link named after it (an unnamed one ``link<model>_<n>``, its creation
  count: the adapter replays that count to find fkref's ``body#ID``); each joint is a
  link of its own (``link<model>_<n>``), then a fixed joint ``jointfix_*`` to the body
  (``parseBody``); a top-level body with a joint hangs from a massless root link it
  adds at the world's origin (a fixed base), a top-level body without one is the base
  itself. Unnamed joints get a process-wide counter (``joint<uid>_<link>_<n>``): the
  adapter maps every joint by its link, named ones checked by name;
- ``ref`` is never read (``parseJoint``): PyBullet's coordinate is 0 where the file
  poses the body, MuJoCo's qpos is ``ref`` there; the adapter feeds ``qpos - ref``
  (adaptation ``mjcf_ref_offset``). A joint's ``pos`` is read, for the first joint of a
  body right; with several joints each later joint and the body undo the first joint's
  ``pos``, not the previous one's (`_MJCF_MULTI_JOINT`);
- on bodies only ``pos`` and ``quat`` are read (``parseTransform``): ``euler``,
  ``axisangle``, ``xyaxes``, ``zaxis`` are ignored, so ``<compiler angle>`` (it
  converts hinge ``range`` only) and ``eulerseq`` have no effect on kinematics;
  numbers are parsed into float (``btArray<float>`` in ``parseVector3/4``): every
  ``pos``, ``quat`` and ``axis`` is rounded to float32 (`_MJCF_FLOAT32`); a joint without
  ``axis`` turns about x (MuJoCo: z), and a slide's axis is not normalized;
- defaults: only ``<default><joint limited>`` is read (``parseDefaults``), never a
  class's type, axis, pos, ref or range (``class``/``childclass`` bring nothing else);
  a joint without ``type`` (MuJoCo's default, hinge) and ``type="ball"`` make no joint
  at all: the link made for it becomes a second root and everything below it is
  dropped ("URDF file with multiple root links found"): `Unsupported`, as ``<frame>``
  (dropped with its contents) and ``<include>`` (never read) where they hold bodies;
- a top-level free joint (``<freejoint>`` is an unknown element, ``type="free"`` is
  skipped) leaves the body the base, floating when it has mass: the adapter sets it
  (``resetBasePositionAndOrientation``); a top-level body is placed with its centre of
  mass, not its frame, at its ``pos``/``quat`` (``ConvertURDF2Bullet``:
  ``setBaseWorldTransform(linkTransformInWorldSpace)`` without the inertial frame for
  MJCF), which the free joint's pose removes and a welded body keeps (`_MJCF_BASE_COM`).
SDFormat, as ``UrdfParser::loadSDF`` and ``ConvertURDF2Bullet`` (``CUF_USE_SDF``) read it:
- one multibody per ``<model>`` of the file (or of its ``<world>``), of that model's own
  ``<link>`` and ``<joint>`` elements: nested ``<model>`` and ``<include>`` are never
  read, ``ball`` joints are an unknown type (it knows URDF's ``spherical``), joints to
  ``world`` or to a ``<frame>`` find no link: `Unsupported`;
- link poses are taken in the model frame whatever ``@relative_to`` says; every joint
  frame is its child link's frame (``parent2joint = T_world_parent^-1 T_world_child``):
  ``<joint><pose>`` is never read (it reads URDF's ``<origin>``), ``<xyz>`` is taken in
  the child frame whatever ``@expressed_in`` or ``<use_parent_model_frame>`` say and in
  1.4 (its model frame); ``<pose>`` is ``x y z r p y`` only: ``@degrees`` and
  ``@rotation_format="quat_xyzw"`` are ignored (the last three numbers taken as
  roll, pitch, yaw); the root (mass 1 without ``<inertial>``) makes a floating body;
- ``<inertial>`` without ``<inertia>``, revolute and prismatic joints without
  ``<limit>`` are load errors (both optional in SDFormat).
Not adapted, so measured: prismatic motion scales with |axis| (the axis is never
normalized: UrdfParser::parseJoint, btMultiBody::setupPrismatic). Unsupported: floating
joints (made fixed, with a warning) and planar joints (its API cannot set them) in URDF,
bodies of 128 links or more below the root (state requests fail). A root link named
"world" without ``<inertial>`` weighs 0 and a massless base is fixed even with a
floating base: its Jacobians then lack the base's columns (measured). Its Jacobians
normalize a non-unit axis (its tree does), unlike its link poses: they agree on edge/axes.
PyBullet is built with ``BT_USE_DOUBLE_PRECISION``: float64 throughout (measured ~1e-15,
Jacobians ~3e-15), but for MJCF numbers, parsed as float32.
The engine is imported by `PybulletEngine.load` only.
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import subprocess
import sys
import tempfile
import weakref
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fkref.engines.base import (
    GEOMETRY_STRIPPED,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Unsupported,
    column_map,
    ignored_mimics,
    names,
    one_line,
    strip_geometry,
)
from fkref.engines.findings import Finding, disagreements, with_floating_base
from fkref.model.elements import JointType
from fkref.model.joints import JOINT_KINDS
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import make_transform, quat_wxyz_to_matrix

__all__ = ["PybulletEngine"]

# getJointInfo's jointType values (pybullet.JOINT_*), without importing pybullet.
_REVOLUTE, _PRISMATIC, _SPHERICAL, _FIXED = 0, 1, 2, 4
_KINDS = {JointType.REVOLUTE: _REVOLUTE, JointType.CONTINUOUS: _REVOLUTE, JointType.PRISMATIC: _PRISMATIC}


# A body's state message holds fewer than this many PyBullet links (the URDF's links but
# the root): PhysicsServerCommandProcessor fails every state request beyond it.
_MAX_LINKS = 128  # MAX_DEGREE_OF_FREEDOM, examples/SharedMemory/SharedMemoryCommands.h
# How long the throw-away subprocess may take to load a file (`_crash_probe`).
_PROBE_TIMEOUT = 300.0

_PYBULLET = "pybullet 3.2.7"
_FLOATING = (
    "floating joints are turned into fixed joints (URDF2Bullet: 'joint unsupported, creating a fixed joint instead')"
)
_PLANAR = "planar joints cannot be set through its API (the client sizes them 2 coordinates, the multibody 3)"
_MANY = "a body with 128 links or more (below the root) cannot report its state: every getLinkState fails"
_UNNORMALIZED = "prismatic motion scales with |axis|: a non-unit axis is not normalized"
_WORLD_ROOT = (
    "a root link named 'world' without <inertial> gets mass 0 (UrdfParser::parseLink) and a massless base is "
    "fixed (URDF2Bullet: isFixedBase = mass == 0), whatever useFixedBase says: calculateJacobian has no base "
    "columns, so every link lacks the floating base's 6 (its joints' columns agree); the specification's "
    "floating base moves every link"
)
FINDINGS: tuple[Finding, ...] = (
    *with_floating_base(
        Finding("pybullet", "edge/axes", "disagree", _UNNORMALIZED, _PYBULLET, links=("l2", "l3", "l4", "l5"))
    ),
    Finding("pybullet", "edge/pybullet_prismatic_axis", "disagree", _UNNORMALIZED, _PYBULLET, links=("slider",)),
    *with_floating_base(
        Finding("pybullet", "edge/floating_inside", "unsupported", _FLOATING, _PYBULLET, message="floating joints")
    ),
    Finding("pybullet", "edge/floating_then_mimic", "unsupported", _FLOATING, _PYBULLET, message="floating joints"),
    *with_floating_base(
        Finding("pybullet", "edge/planar_tilted", "unsupported", _PLANAR, _PYBULLET, message="planar joints")
    ),
    Finding(
        "pybullet", "ur5_robot+floating_base", "disagree", _WORLD_ROOT, _PYBULLET, quantity="jacobian",
        links=tuple(f"{link} [world_aligned]" for link in (
            "base", "base_link", "ee_link", "forearm_link", "shoulder_link", "tool0", "upper_arm_link", "world",
            "wrist_1_link", "wrist_2_link", "wrist_3_link")),
    ),
    Finding("pybullet", "edge/deep_chain", "unsupported", _MANY, _PYBULLET, message="128 links"),
    Finding("pybullet", "edge/pybullet_128_links", "unsupported", _MANY, _PYBULLET, message="128 links"),
    Finding("pybullet", "tiago_dual", "unsupported", _MANY, _PYBULLET, message="128 links"),
)


# -- MJCF and SDFormat findings (BulletMJCFImporter.cpp, UrdfParser.cpp and URDF2Bullet.cpp
# of bullet3 3.2.7, examples/Importers/) ------------------------------------------------


def _disagree(robot: str, summary: str, links: tuple[str, ...], jacobian: tuple[str, ...] | None = None,
              jacobian_summary: str = "") -> list[Finding]:
    """An FK finding and, where its links' Jacobians disagree too (``jacobian``), the
    Jacobian finding that follows from it."""
    jacobian_summary = jacobian_summary or f"follows from the FK finding: {summary}"
    return list(disagreements("pybullet", _PYBULLET, summary, jacobian_summary, ((robot, links, jacobian or ()),)))


_MJCF_TYPELESS = (
    "a joint without a type attribute (MuJoCo's default, hinge; no <default> class's type is read either) makes no "
    "joint: BulletMJCFImporter::parseJoint warns \"expected 'type' attribute for joint\" and returns false, and the "
    "link parseBody made for the joint is left a second root, so every body below it is dropped (\"URDF file with "
    "multiple root links found\"); by the specification the joint is a hinge"
)
_MJCF_BALL = (
    "ball joints make no joint (parseJoint handles fixed, slide and hinge, and drops any other type silently): the "
    "bodies below them are dropped as below a joint without a type; by the specification a ball joint turns its body "
    "about its pos"
)
_MJCF_FRAME = (
    "<frame> is an element it does not know (parseBody: \"unknown field 'frame'\", parseRootLevel: \"unhandled root "
    "element 'frame'\"): the frame is dropped with the bodies and joints in it; by the specification a frame moves "
    "what it holds"
)
_MJCF_BODIES = (
    "it makes one multibody per top-level body (parseRootLevel: a UrdfModel per <body>), which cannot be joined into "
    "the one tree under the world body the specification describes"
)
_MJCF_ABORT = (
    "a joint limited by <default><joint limited=\"true\"> (the one default it reads) without a range attribute of its "
    "own aborts the process: parseJoint splits the missing range (urdfStringSplit of a null char*: std::logic_error, "
    "basic_string::_S_construct null not valid, SIGABRT); by the specification the range comes from the default"
)
_MJCF_MULTI_JOINT = (
    "several joints in one body at different pos: parseBody places each joint after the first, and the fixed joint "
    "to the body, from the inverse of the first joint's pos (joint2nextjoint = jointTrans.inverse(), \"todo: compute "
    "relative joint transforms\"), not the previous one's, so the body is off by the difference of the pos even at "
    "qpos 0; by the specification each joint acts at its own pos"
)
_MJCF_ORIENTATIONS = (
    "a body's euler, axisangle, xyaxes and zaxis are ignored (parseTransform reads pos and quat only): those bodies "
    "keep their parent's axes, and <compiler angle> and eulerseq change nothing; by the specification they orient "
    "the body"
)
_MJCF_FLOAT32 = (
    "MJCF numbers are parsed into float32 (parseVector3 and parseVector4 collect them in a btArray<float>): every "
    "body pos and quat and joint pos and axis that float32 cannot hold is rounded (errors ~1e-8 m, ~1e-8 rad); by the "
    "specification (MuJoCo) they are float64"
)
_MJCF_DEFAULT_AXIS = (
    "joint attributes of <default> classes (axis, pos, through class and childclass) are ignored: parseDefaults reads "
    "<joint limited> only, so those joints turn about x (its default) at the body origin; by the specification the "
    "class gives them"
)
_MJCF_NO_AXIS = (
    "a joint without axis turns and slides along x (parseJoint: jointAxis(1, 0, 0), \"joint without axis "
    "attribute\"); by the specification (MuJoCo) the default axis is z"
)
_MJCF_SLIDE_AXIS = (
    "a slide's axis is not normalized: it moves q * |axis| (btMultiBody::setupPrismatic takes it as given), as a "
    "URDF prismatic axis; by the specification (MuJoCo normalizes every axis) it moves q metres (a hinge's axis is "
    "normalized, and agrees)"
)
_MJCF_BASE_COM = (
    "a top-level body without a joint is the base, placed with its centre of mass, not its frame, at the body's pos "
    "and quat (ConvertURDF2Bullet: for CUF_USE_MJCF setBaseWorldTransform(linkTransformInWorldSpace), without the "
    "local inertial frame the URDF path applies): the body and every body below it are off by the inverse of its "
    "<inertial> pose; by the specification the body frame is at pos and quat"
)
_SDF_JOINT_POSE = (
    "<joint><pose> is never read (UrdfParser::parseJoint reads URDF's <origin>) and every joint frame is its child "
    "link's (ConvertURDF2Bullet, CUF_USE_SDF: parent2joint = T_world_parent^-1 T_world_child): the child moves about "
    "its own origin; by the specification the joint frame is the joint's pose in the child"
)
_SDF_RELATIVE_TO = (
    "a link's <pose @relative_to> is taken in the model frame (UrdfParser::parseLink reads the pose's text only); by "
    "the specification it is in the named frame"
)
_SDF_EXPRESSED_IN = (
    "<xyz @expressed_in> is ignored: the axis is taken in the joint frame, its child link's (UrdfParser::parseJoint "
    "reads the text only); by the specification it is in the named frame"
)
_SDF_PARENT_MODEL_FRAME = (
    "<use_parent_model_frame> is never read: the axis is taken in the joint frame, its child link's; by the "
    "specification (1.5, 1.6) it is in the model frame"
)
_SDF_V14 = (
    "the file's version is never read: a 1.4 axis, in the model frame by its specification, is taken in the joint "
    "frame, its child link's"
)
_SDF_POSE_FORMATS = (
    "<pose @degrees> and @rotation_format are never read: every pose is x y z roll pitch yaw in radians "
    "(UrdfParser::parseTransform takes the last three numbers as roll, pitch and yaw), so degrees are read as "
    "radians and a quat_xyzw's qy qz qw as angles; by the specification (1.9) they are degrees and a quaternion"
)
_SDF_NO_INERTIA = (
    "an <inertial> without <inertia> is refused (\"Inertial element must have inertia element\", "
    "UrdfParser::parseInertia); by the specification <inertia> is optional"
)
_SDF_NO_LIMIT = (
    "a revolute or prismatic joint without <limit> is refused (\"Joint is of type REVOLUTE but it does not specify "
    "limits\", UrdfParser::parseJoint); by the specification <limit> is optional"
)
_SDF_NESTED = (
    "nested and included models are never read (UrdfParser::loadSDF reads the model's own <link> and <joint> "
    "elements): the joints reaching into them find no link (\"Cannot find child link for joint\")"
)
_SDF_BALL = "'ball' joints are a type it does not know (UrdfParser::parseJoint knows URDF's 'spherical')"
_SDF_WORLD = "a joint to 'world' finds no parent link (\"Cannot find parent link for a joint\"): it has no world link"
_SDF_FRAME_JOINT = (
    "a joint whose <parent> or <child> is a frame (1.8) finds no link (\"Cannot find child link for joint\"); by "
    "the specification it stands for the link the frame is attached to"
)
_SDF_LOOP = (
    "a link that is the child of two joints (a closed loop, which SDFormat allows) crashes the process (SIGSEGV in "
    "loadSDF); fkref follows the spanning tree"
)

_MJCF_TYPELESS_MODELS = (
    "dm_control/ball_in_cup", "dm_control/cartpole", "dm_control/cheetah", "dm_control/dog", "dm_control/finger",
    "dm_control/fish", "dm_control/hopper", "dm_control/humanoid", "dm_control/humanoid_CMU",
    "dm_control/manipulator", "dm_control/quadruped", "dm_control/reacher", "dm_control/stacker",
    "dm_control/walker", "edge/drake_boundmass", "edge/drake_default_repeated", "edge/drake_empty_joint_name",
    "edge/drake_frame", "edge/drake_multi_joint", "edge/drake_zaxis_snap", "edge/drake_zero_mass",
    "edge/mjcf_angle_degree", "edge/mjcf_angle_radian", "edge/mjcf_defaults", "edge/mjcf_eulerseq_extrinsic",
    "edge/mjcf_eulerseq_intrinsic", "edge/mjcf_eulerseq_mixed", "edge/mjcf_frames", "edge/mjcf_free",
    "edge/mjcf_ignored", "edge/mjcf_include", "edge/mjcf_include_arm", "edge/mjcf_multi_joint",
    "edge/mjcf_orientations", "edge/mjcf_ref", "edge/mjcf_unnamed", "edge/pybullet_mjcf_default_hinge",
    "mjcf/TwoDofs", "mjcf/a1", "mjcf/alex_nub_hands", "mjcf/alex_sake_hands", "mjcf/alexander_v1.lowerBodyOnly",
    "mjcf/allegro_left_hand", "mjcf/allegro_right_hand", "mjcf/anymal-anymal_b_simple",
    "mjcf/anymal-anymal_c_simple", "mjcf/anymal-kinova", "mjcf/b1", "mjcf/b1-z1", "mjcf/baxter", "mjcf/bolt",
    "mjcf/borinot_flying_arm_2", "mjcf/centauro", "mjcf/double_pendulum", "mjcf/double_pendulum_continuous",
    "mjcf/double_pendulum_simple", "mjcf/finger_edu", "mjcf/g1_29dof_rev_1_0", "mjcf/g1_29dof_with_hand_rev_1_0",
    "mjcf/go1", "mjcf/go2", "mjcf/hextilt_flying_arm_5", "mjcf/human", "mjcf/hyq_no_sensors", "mjcf/icub",
    "mjcf/icub_reduced", "mjcf/iris", "mjcf/kinova", "mjcf/laikago", "mjcf/panda", "mjcf/panda_collision",
    "mjcf/pr2", "mjcf/quadruped", "mjcf/romeo", "mjcf/romeo_laas_small", "mjcf/romeo_small", "mjcf/simple_humanoid",
    "mjcf/simple_humanoid_classical", "mjcf/so100", "mjcf/so101", "mjcf/solo", "mjcf/solo12", "mjcf/talos_full_v2",
    "mjcf/talos_full_v2_box", "mjcf/talos_left_arm", "mjcf/talos_reduced", "mjcf/talos_reduced_box",
    "mjcf/talos_reduced_corrected", "mjcf/tiago", "mjcf/tiago_dual", "mjcf/tiago_no_hand", "mjcf/tiago_pro",
    "mjcf/ur10_joint_limited_robot", "mjcf/ur10_robot", "mjcf/ur3_gripper", "mjcf/ur3_joint_limited_robot",
    "mjcf/ur3_robot", "mjcf/ur5_gripper", "mjcf/ur5_joint_limited_robot", "mjcf/ur5_robot", "mjcf/xarm7", "mjcf/z1",
)

MJCF_SDF_FINDINGS: tuple[Finding, ...] = (
    *(Finding("pybullet", name, "unsupported", _MJCF_TYPELESS, _PYBULLET, message="joints without a type attribute")
      for name in _MJCF_TYPELESS_MODELS),
    Finding("pybullet", "edge/mjcf_ball", "unsupported", _MJCF_BALL, _PYBULLET, message="ball joints"),
    Finding("pybullet", "edge/pybullet_mjcf_frame", "unsupported", _MJCF_FRAME, _PYBULLET, message="<frame> elements"),
    *(Finding("pybullet", name, "unsupported", _MJCF_BODIES, _PYBULLET, message="one multibody per top-level body")
      for name in ("edge/pybullet_mjcf_two_bodies", "edge/kinpy_mjcf_two_trees")),
    *(Finding("pybullet", name, "load_failed", _MJCF_ABORT, _PYBULLET, message="std::logic_error")
      for name in ("edge/pybullet_mjcf_limited_no_range", "dm_control/point_mass")),
    *_disagree("edge/pybullet_mjcf_multi_joint_pos", _MJCF_MULTI_JOINT, ("a", "b"), ("a", "b")),
    *_disagree("edge/kinpy_mjcf_multi_joint", f"{_MJCF_MULTI_JOINT}; and {_MJCF_FLOAT32}", ("a", "b", "tip"),
               ("a", "b", "tip")),
    *_disagree("edge/pybullet_mjcf_orientations", _MJCF_ORIENTATIONS, ("axisangle", "euler", "xyaxes", "zaxis")),
    *_disagree(
        "edge/kinpy_mjcf_orientations",
        f"{_MJCF_ORIENTATIONS} (by_quat and tip hang from them); and {_MJCF_FLOAT32}",
        ("by_axisangle", "by_euler", "by_quat", "by_xyaxes", "by_zaxis", "tip"),
        ("by_axisangle", "by_euler", "by_quat", "by_xyaxes", "by_zaxis", "tip")),
    *_disagree("edge/pybullet_mjcf_float32", _MJCF_FLOAT32, ("a", "b"), ("a", "b")),
    *_disagree("dm_control/pendulum", f"{_MJCF_FLOAT32} (the hinge's pos 0 0 0.6)", ("pole",)),
    *_disagree("dm_control/swimmer", f"{_MJCF_FLOAT32} (the head's pos .05)", ("head",)),
    *_disagree("edge/kinpy_mjcf_joint_pos", _MJCF_FLOAT32, ("a", "b", "tip"), ("a", "b", "tip")),
    *_disagree("edge/kinpy_mjcf_joint_ref", _MJCF_FLOAT32, ("a", "b", "tip"), ("b", "tip")),
    *_disagree("edge/kinpy_mjcf_unnamed_joints", _MJCF_FLOAT32, ("a", "b", "tip"), ("b", "tip")),
    *_disagree("edge/pytorch_kinematics_unnamed_bodies", _MJCF_FLOAT32, ("body#1", "body#3", "middle", "tip"),
               ("body#3", "middle", "tip")),
    *_disagree("edge/pybullet_mjcf_default_axis", _MJCF_DEFAULT_AXIS, ("a", "b", "c"), ("a", "b", "c")),
    *_disagree("edge/kinpy_mjcf_defaults", f"{_MJCF_DEFAULT_AXIS}; and {_MJCF_FLOAT32} (base)",
               ("base", "lower", "tip", "upper"), ("lower", "tip", "upper")),
    *_disagree("edge/pybullet_mjcf_no_axis", _MJCF_NO_AXIS, ("a", "b"), ("a", "b")),
    *_disagree("edge/pybullet_mjcf_slide_axis", _MJCF_SLIDE_AXIS, ("b",)),
    *_disagree("edge/kinpy_mjcf_slide_axis", f"{_MJCF_SLIDE_AXIS}; and {_MJCF_FLOAT32} (the Jacobian, 3e-9)",
               ("arm", "carriage", "tip"), ("tip",)),
    *_disagree("edge/pybullet_mjcf_base_inertial", _MJCF_BASE_COM, ("arm", "base"), ("arm",)),
    *_disagree("mjcf/quadrotor_base", _MJCF_BASE_COM, ("base_link",)),
    *_disagree("mjcf/iris_simple", _MJCF_BASE_COM, (
        "iris__/imu_link", "iris__base_link", "iris__rotor_0", "iris__rotor_1", "iris__rotor_2", "iris__rotor_3")),
    # SDFormat
    *_disagree("edge/pybullet_sdf_joint_pose", _SDF_JOINT_POSE, ("arm",), ("arm",)),
    *_disagree("edge/sdf_joint_pose", _SDF_JOINT_POSE, ("a", "b", "c", "d", "e"), ("a", "b", "c", "d", "e")),
    *_disagree("edge/sdf_include_part", _SDF_JOINT_POSE, ("distal",), ("distal",)),
    *_disagree("edge/kinpy_sdf_joint_pose", _SDF_JOINT_POSE, ("slid", "swung"), ("slid", "swung")),
    *_disagree("edge/pybullet_sdf_relative_to", _SDF_RELATIVE_TO, ("tip",), ("tip",)),
    *_disagree("edge/kinpy_sdf_relative_to", _SDF_RELATIVE_TO, ("hand",), ("hand",)),
    *_disagree(
        "edge/sdf_relative_to",
        f"{_SDF_RELATIVE_TO}; {_SDF_POSE_FORMATS}; {_SDF_JOINT_POSE}; and {_SDF_EXPRESSED_IN}",
        ("l1", "l2", "l3", "l4"), ("l1", "l2", "l3", "l4")),
    *_disagree("edge/pybullet_sdf_expressed_in", _SDF_EXPRESSED_IN, ("arm",), ("arm",)),
    *_disagree("edge/kinpy_sdf_expressed_in", _SDF_EXPRESSED_IN, ("in_model", "in_parent"), ("in_model", "in_parent")),
    *_disagree("edge/pybullet_sdf_use_parent_model_frame", _SDF_PARENT_MODEL_FRAME, ("arm",), ("arm",)),
    *_disagree("edge/kinpy_sdf_use_parent_model_frame", _SDF_PARENT_MODEL_FRAME, ("model_frame_axis",),
               ("model_frame_axis",)),
    *_disagree(
        "edge/sdf_v16_use_parent_model_frame",
        f"{_SDF_PARENT_MODEL_FRAME}; {_SDF_JOINT_POSE}; 1.6's <pose @frame> is ignored as 1.7's @relative_to is; and "
        f"{_UNNORMALIZED}",
        ("l1", "l2", "l3"), ("l1", "l2", "l3")),
    *_disagree("edge/pybullet_sdf_v14_axis", _SDF_V14, ("arm",), ("arm",)),
    *_disagree("edge/kinpy_sdf_v14_axis", _SDF_V14, ("tilted",), ("tilted",)),
    *_disagree("edge/pybullet_sdf_pose_formats", _SDF_POSE_FORMATS, ("degrees", "quat"), ("degrees", "quat")),
    *_disagree("edge/sdf_quat_not_unit", _SDF_POSE_FORMATS, ("tilted",)),
    *(Finding("pybullet", name, "load_failed", _SDF_NO_INERTIA, _PYBULLET, message="must have inertia element")
      for name in ("edge/pybullet_sdf_inertial_without_inertia", "edge/sdf_v14_axis_model_frame")),
    *(Finding("pybullet", name, "load_failed", _SDF_NO_LIMIT, _PYBULLET, message="does not specify limits")
      for name in ("edge/pybullet_sdf_revolute_without_limit", "edge/drake_sdf_include_part", "edge/drake_sdf_subnormal")),
    *(Finding("pybullet", name, "unsupported", _SDF_NESTED, _PYBULLET, message="nested and included models")
      for name in ("edge/sdf_nested", "edge/sdf_include", "edge/kinpy_sdf_nested", "edge/drake_sdf_include")),
    *(Finding("pybullet", name, "unsupported", _SDF_BALL, _PYBULLET, message="ball joints")
      for name in ("edge/sdf_ball", "sdf/cassie_reduced", "sdf/cassie_simple", "sdf/cassie_v2",
                   "sdf/cassie_wo_gearbox_spring")),
    *(Finding("pybullet", name, "unsupported", _SDF_WORLD, _PYBULLET, message="joints to the world")
      for name in ("edge/sdf_world_joint", "edge/kinpy_sdf_world_joint")),
    Finding("pybullet", "edge/sdf_axis_expressed_in", "unsupported", _SDF_FRAME_JOINT, _PYBULLET,
            message="is a frame, not a link"),
    Finding("pybullet", "edge/sdf_closed_loop", "load_failed", _SDF_LOOP, _PYBULLET, message="SIGSEGV"),
)


# Found while writing the adapter: getLinkState's worldLinkFramePosition/Orientation
# (entries 4 and 5) are computed in float32 (b3Transform in b3GetLinkState,
# PhysicsClientC_API.cpp, and pybullet is built without B3_USE_DOUBLE_PRECISION), while
# the centre-of-mass pose and local inertial frame it is computed from are float64. The
# adapter composes them itself in float64; tests/engines/test_pybullet.py reproduces it.
LINK_FRAME_FLOAT32 = Finding(
    "pybullet",
    "edge/joint_types",
    "outside_corpus",
    "getLinkState's worldLinkFramePosition/Orientation are rounded to float32 (errors ~1e-8 m, 4e-7 rad)",
    _PYBULLET,
)


# calculateJacobian (processCalculateJacobianCommand) builds an inverse-dynamics tree with
# the base's centre of mass at the identity (btMultiBodyTreeCreator: "compute inverse
# dynamics in body-fixed frame") and gives it no base coordinates (left 0): its
# Jacobians are in the base's centre-of-mass axes, whatever the base pose.
JACOBIAN_FROM_BASE_FRAME = Adaptation(
    "jacobian_from_base_com_frame",
    "calculateJacobian's rows rotated from the base's centre-of-mass axes (where it puts its world) to fkref's world",
)
# Its tree's body origins are the joint pivots (m_dVector: pivot to centre of mass), so
# its localPosition is measured from the URDF link origin, in the centre-of-mass frame's
# axes (the base's from its centre of mass): not from the centre of mass its link poses use.
JACOBIAN_POINT = Adaptation(
    "jacobian_point_from_pivot",
    "calculateJacobian's localPosition given from the link's joint pivot (the URDF link origin: 0), the base's "
    "from its centre of mass",
)
# A floating base's 6 columns come first: angular then linear velocity of the base's
# centre of mass (its tree's floating joint: u[0:3] angular, u[3:6] linear velocity),
# both in the base's centre-of-mass axes.
JACOBIAN_BASE_COLUMNS = Adaptation(
    "jacobian_base_columns",
    "calculateJacobian's base columns (angular then linear velocity of the base's centre of mass, in its axes) "
    "mapped to the root origin's linear and angular velocity in world axes",
)
# An SDFormat body floats (its root has mass) and so may an MJCF top-level body without
# joints, though no fkref joint moves their base: its 6 columns are left out.
JACOBIAN_BASE_COLUMNS_DROPPED = Adaptation(
    "jacobian_base_columns_dropped",
    "calculateJacobian's 6 base columns dropped: PyBullet's base floats (it has mass), the model's does not",
)

LINK_FRAMES_FROM_COM = Adaptation(
    "link_frames_from_com",
    "link frames composed in float64 from PyBullet's centre-of-mass "
    "poses and local inertial frames (its own worldLinkFrame entries are float32)",
)
BASE_FROM_INERTIAL = Adaptation(
    "base_from_inertial",
    "base frame converted from PyBullet's base centre of mass with the base's local inertial pose",
)
FLOATING_BASE_RESET = Adaptation(
    "floating_base_reset",
    "floating base set with resetBasePositionAndOrientation (centre of mass "
    "placed so that the root frame takes the pose)",
)

# MJCF and SDFormat.
MJCF_REF_OFFSET = Adaptation(
    "mjcf_ref_offset",
    "PyBullet's MJCF importer never reads a joint's ref (its coordinate is 0 where the file poses the body): "
    "it is set to qpos - ref",
)
MJCF_WORLD = Adaptation(
    "mjcf_world_is_pybullet_world",
    "the MJCF world body is PyBullet's world frame (its MJCF importer's root transform is the identity)",
)
MJCF_UNNAMED = Adaptation(
    "mjcf_unnamed_by_creation_order",
    "unnamed bodies and joints found by PyBullet's own names (link<model>_<n>, its creation count, replayed)",
)
MJCF_FREE_BASE = Adaptation(
    "mjcf_free_joint_as_base",
    "a top-level free joint set through resetBasePositionAndOrientation (PyBullet makes the body its floating base; "
    "centre of mass placed so that the body frame takes the pose)",
)
FILE_CRASH_PROBED = Adaptation(
    "import_crash_probed",
    "the file loaded once by a throw-away subprocess first (PyBullet's MJCF and SDFormat importers crash on some "
    "valid files)",
)


def prepare_urdf(urdf: str) -> str:
    """The URDF as the adapter feeds it to PyBullet: without visual and collision geometry."""
    return ET.tostring(strip_geometry(urdf), encoding="unicode")


@contextlib.contextmanager
def _captured_output() -> Iterator[list[str]]:
    """What C code prints on file descriptors 1 and 2 meanwhile (PyBullet's importer
    reports its errors and warnings there, not in the exception): the list gets it."""
    out: list[str] = []
    sys.stdout.flush()
    sys.stderr.flush()
    with tempfile.TemporaryFile(mode="w+b") as sink:
        saved = [os.dup(1), os.dup(2)]
        try:
            os.dup2(sink.fileno(), 1)
            os.dup2(sink.fileno(), 2)
            yield out
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            sink.seek(0)
            out.append(sink.read().decode("utf-8", "replace"))


def _errors(printed: str) -> str:
    """PyBullet's error lines, condensed (warnings and banners dropped)."""
    parts = printed.split("b3Printf: ")
    errors = [p for p in parts if p.strip() and "b3Warning" not in p.split("\n", 1)[0]]
    text = " ".join(errors) if errors else printed
    return one_line(text.replace("[examples/Importers/ImportURDFDemo/", "["))


_MESSAGE = re.compile(r"b3(Error|Warning)\[[^\]]*\]:\s*")


def _importer_errors(printed: str) -> str:
    """The MJCF and SDFormat importers' ``b3Error`` messages, condensed to one line."""
    pieces = _MESSAGE.split(printed)
    # pieces: text before the first message, then (kind, text) pairs
    errors = [" ".join(text.split()) for kind, text in zip(pieces[1::2], pieces[2::2]) if kind == "Error"]
    return one_line(" ".join(e for e in errors if e))


def _pose(position: Any, quat_xyzw: Any) -> np.ndarray:
    x, y, z, w = quat_xyzw
    return make_transform(quat_wxyz_to_matrix(np.array([w, x, y, z])), np.asarray(position, dtype=np.float64))


def _matrix_to_quat_xyzw(R: np.ndarray) -> tuple[float, float, float, float]:
    from fkref.spatial import matrix_to_quat_wxyz

    w, x, y, z = matrix_to_quat_wxyz(R)
    return float(x), float(y), float(z), float(w)


@dataclass
class PybulletModel(EngineModel):
    client: Any = None  # pybullet_utils.bullet_client.BulletClient, private to this model
    body: int = -1  # -1: no PyBullet body (an MJCF model of the world body alone)
    # (fkref joint, PyBullet joint index, what is subtracted from its value: MJCF's ref),
    # in PyBullet's joint order.
    slots: list[tuple[str, int, float]] = field(default_factory=list)
    link_indices: dict[str, int] = field(default_factory=dict)  # fkref link -> PyBullet link index, -1 the base
    fixed_links: dict[str, np.ndarray] = field(default_factory=dict)  # fkref links PyBullet has not: constant poses
    base_inertial: np.ndarray = field(default_factory=lambda: np.eye(4))  # T_base_com of PyBullet's base
    # The base's centre of mass in fkref's frame when no fkref joint drives the base.
    base_com: np.ndarray = field(default_factory=lambda: np.eye(4))
    com_to_link: np.ndarray = field(default_factory=lambda: np.eye(4)[None])  # (1 + links, 4, 4): T_link_com^-1
    relative_to_base: bool = True  # poses in the base frame (a fixed URDF root, SDFormat), else PyBullet's world
    base_joint: str | None = None  # the fkref floating joint PyBullet's base stands for
    # calculateJacobian's columns (floating base first, then `slots`) -> fkref's (`column_map`)
    columns: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    base_dofs: int = 0  # calculateJacobian's base columns: 6 for a floating body, else 0

    def _set_base(self, v: np.ndarray) -> None:
        T_world_base = make_transform(quat_wxyz_to_matrix(v[3:7]), v[:3])
        T_world_com = T_world_base @ self.base_inertial
        self.client.resetBasePositionAndOrientation(
            self.body, T_world_com[:3, 3].tolist(), _matrix_to_quat_xyzw(T_world_com[:3, :3])
        )

    def _pybullet_links(self) -> list[int]:
        return [index for index in self.link_indices.values() if index >= 0]

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        out = {link: np.broadcast_to(T, (batch_size, 4, 4)).copy() for link, T in self.fixed_links.items()}
        if self.body < 0:
            return out
        c, body = self.client, self.body
        indices = self._pybullet_links()
        n = 1 + len(indices)  # the base, then the links
        position = np.empty((batch_size, n, 3))
        quat_xyzw = np.empty((batch_size, n, 4))
        for b in range(batch_size):
            if self.base_joint:
                self._set_base(values[self.base_joint][b])
            for name, index, offset in self.slots:
                c.resetJointState(body, index, float(values[name][b, 0]) - offset)
            position[b, 0], quat_xyzw[b, 0] = c.getBasePositionAndOrientation(body)
            if indices:
                for k, state in enumerate(c.getLinkStates(body, indices, computeForwardKinematics=True), 1):
                    position[b, k], quat_xyzw[b, k] = state[0], state[1]  # centre of mass, float64
        # T_world_link = T_world_com @ T_link_com^-1, in float64 (PyBullet's own
        # worldLinkFramePosition/Orientation is the same product in float32).
        T_world_com = make_transform(quat_wxyz_to_matrix(quat_xyzw[..., [3, 0, 1, 2]]), position)
        T = T_world_com @ self.com_to_link
        if self.relative_to_base:
            T = _inverse(T[:, :1]) @ T
        column = {index: k for k, index in enumerate(indices, 1)} | {-1: 0}
        out.update({link: T[:, column[index]] for link, index in self.link_indices.items()})
        return out

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        """``calculateJacobian`` per link and pose, in its one frame (world_aligned)."""
        if frame != "world_aligned":
            raise ValueError(f"PyBullet computes Jacobians in world_aligned only, not {frame!r}")
        c, body, robot = self.client, self.body, self.robot
        links = self.link_indices
        # The point is measured from the link's joint pivot, its link origin (0); the
        # base has no pivot: from its centre of mass, so the base frame's origin is given
        # in the base's centre-of-mass frame (`JACOBIAN_POINT`).
        points = {link: [0.0, 0.0, 0.0] for link in links}
        for link, index in links.items():
            if index < 0:
                points[link] = self.com_to_link[0, :3, 3].tolist()
        J = {link: np.empty((batch_size, 6, self.columns.shape[0])) for link in links}
        zeros = [0.0] * len(self.slots)
        for b in range(batch_size):
            q = [float(values[name][b, 0]) - offset for name, _, offset in self.slots]
            for link, index in links.items():
                J[link][b, :3], J[link][b, 3:] = c.calculateJacobian(body, index, points[link], q, zeros, zeros)
        # Its world is the base's centre-of-mass frame (`JACOBIAN_FROM_BASE_FRAME`).
        T_world_com = np.broadcast_to(self.base_com, (batch_size, 4, 4))
        M = np.broadcast_to(self.columns, (batch_size, *self.columns.shape)).copy()
        if self.base_joint:
            v = values[self.base_joint]
            T_world_com = make_transform(quat_wxyz_to_matrix(v[:, 3:7]), v[:, :3]) @ self.base_inertial
            if self.base_dofs:
                # Its base columns, (wx, wy, wz, vx, vy, vz) of the base's centre of mass in
                # its axes, from fkref's (vx, vy, vz, wx, wy, wz) of the base origin in world
                # axes (`JACOBIAN_BASE_COLUMNS`): w_c = R^T w, v_c = R^T (v + w x r), r = com - origin.
                col = robot.velocity_names.index(JOINT_KINDS[JointType.FLOATING].velocity_names(self.base_joint)[0])
                Rt = np.swapaxes(T_world_com[:, :3, :3], -1, -2)
                r = T_world_com[:, :3, 3] - v[:, :3]
                M[:, 0:3, col + 3 : col + 6] = Rt
                M[:, 3:6, col : col + 3] = Rt
                M[:, 3:6, col + 3 : col + 6] = -Rt @ _skew(r)
        R = T_world_com[:, :3, :3]
        out = {link: np.zeros((batch_size, 6, robot.nv)) for link in self.fixed_links}
        for link, Je in J.items():
            Jm = Je @ M
            out[link] = np.concatenate([R @ Jm[:, :3], R @ Jm[:, 3:]], axis=1)
        return out


def _skew(v: np.ndarray) -> np.ndarray:
    """``(B, 3)`` -> ``(B, 3, 3)``: ``skew(v) @ x = v x x``."""
    S = np.zeros(v.shape[:-1] + (3, 3))
    S[..., 0, 1], S[..., 0, 2], S[..., 1, 2] = -v[..., 2], v[..., 1], -v[..., 0]
    return S - np.swapaxes(S, -1, -2)


def _inverse(T: np.ndarray) -> np.ndarray:
    R = np.swapaxes(T[..., :3, :3], -1, -2)
    return make_transform(R, -(R @ T[..., :3, 3:])[..., 0])


def _disconnect(client: Any) -> None:
    """Ends a model's private client (also at exit, before pybullet's module is torn
    down: BulletClient.__del__ then fails on ``except pybullet.error``)."""
    if client._client >= 0:
        client.disconnect()
        client._client = -1


# -- MJCF: what BulletMJCFImporter builds of a file ------------------------------------


@dataclass
class _MjcfPlan:
    """What PyBullet's MJCF importer makes of a file, replayed from its source
    (``parseRootLevel``, ``parseBody``, ``createBody``), and what fkref names it."""

    models: list[str] = field(default_factory=list)  # per PyBullet body: "body" or "geom" (world geometry)
    top_bodies: list[str] = field(default_factory=list)  # fkref names of the top-level bodies
    links: dict[str, str] = field(default_factory=dict)  # fkref body -> PyBullet link name
    joint_links: dict[str, str] = field(default_factory=dict)  # fkref joint -> PyBullet link made for it
    joint_names: dict[str, str] = field(default_factory=dict)  # fkref joint -> its own name in the file
    world_root: bool = False  # the top-level body has a joint: PyBullet's base is a massless link at the world
    free_joint: str | None = None  # fkref name of the top-level body's free joint
    lacking: list[str] = field(default_factory=list)  # what the file uses that the importer drops
    unnamed: bool = False  # some body or joint has no name
    limited_without_range: list[str] = field(default_factory=list)  # its abort (`_crash_probe`)


_MJCF_JOINTS = ("joint", "freejoint")


def _mjcf_plan(text: str) -> _MjcfPlan:
    """PyBullet's bodies, links and joints of an MJCF file, with fkref's names."""
    plan = _MjcfPlan()
    root = ET.fromstring(text)
    worldbodies = root.findall("worldbody")
    # MuJoCo's ids, as fkref names unnamed elements: bodies depth-first in document
    # order through <frame>s (the world 0), joints body by body, in document order.
    bodies: list[ET.Element] = []
    joints_of: dict[int, list[ET.Element]] = {}

    def walk(element: ET.Element, owner: ET.Element | None) -> None:
        for child in element:
            if child.tag == "body":
                bodies.append(child)
                joints_of[id(child)] = []
                walk(child, child)
            elif child.tag == "frame":
                walk(child, owner)
            elif child.tag in _MJCF_JOINTS and owner is not None:
                joints_of[id(owner)].append(child)

    for worldbody in worldbodies:
        walk(worldbody, None)
    body_name = {id(b): b.get("name") or f"body#{i}" for i, b in enumerate(bodies, 1)}
    joint_name: dict[int, str] = {}
    for body in bodies:
        for joint in joints_of[id(body)]:
            joint_name[id(joint)] = joint.get("name") or f"joint#{len(joint_name)}"
    plan.unnamed = any(not b.get("name") for b in bodies) or any(
        not j.get("name") for b in bodies for j in joints_of[id(b)])

    # PyBullet's names: a model per top-level <body> and <geom>, links counted as created.
    def replay(body: ET.Element, model: int, count: list[int], top: bool) -> None:
        def new() -> str:
            count[0] += 1
            return f"link{model}_{count[0] - 1}"

        link = new()
        plan.links[body_name[id(body)]] = body.get("name") if "name" in body.attrib else link  # type: ignore[assignment]
        has_joint, parent = False, not top
        for child in body:
            if child.tag == "joint":
                if not has_joint:
                    if parent or child.get("type", "") != "free":
                        if not parent:
                            new()  # the massless root it adds at the world
                            plan.world_root = True
                        plan.joint_links[joint_name[id(child)]] = new()
                        has_joint = parent = True
                else:
                    plan.joint_links[joint_name[id(child)]] = new()
            elif child.tag == "body":
                replay(child, model, count, False)

    for worldbody in worldbodies:
        for child in worldbody:
            if child.tag == "geom":
                plan.models.append("geom")
            elif child.tag == "body":
                plan.top_bodies.append(body_name[id(child)])
                replay(child, len(plan.models), [0], True)
                plan.models.append("body")
                for joint in joints_of[id(child)]:
                    if joint.tag == "freejoint" or joint.get("type") == "free":
                        plan.free_joint = joint_name[id(joint)]
    for body in bodies:
        for joint in joints_of[id(body)]:
            if "name" in joint.attrib and joint_name[id(joint)] in plan.joint_links:
                plan.joint_names[joint_name[id(joint)]] = joint.get("name", "")

    # What its importer drops, with what hangs below it.
    typeless = [joint_name[id(j)] for b in bodies for j in joints_of[id(b)] if j.tag == "joint" and "type" not in j.attrib]
    balls = [joint_name[id(j)] for b in bodies for j in joints_of[id(b)] if j.get("type") == "ball"]
    frames = [f for w in worldbodies for f in w.iter("frame") if f.find(".//body") is not None
              or f.find(".//joint") is not None or f.find(".//freejoint") is not None]
    if typeless:
        plan.lacking.append(
            f"joints without a type attribute (MuJoCo's default, hinge; it reads no default class's type) and the "
            f"bodies below them: {names(typeless)}")
    if balls:
        plan.lacking.append(f"ball joints (it makes no spherical joint of them) and the bodies below them: "
                            f"{names(balls)}")
    if frames:
        plan.lacking.append(f"<frame> elements with the bodies and joints in them ({len(frames)} here)")
    global_limited = "false"
    for default in root.findall("default"):  # parseDefaults(m_globalDefaults, ...): the top level's <joint>
        for joint in default.findall("joint"):
            global_limited = joint.get("limited", global_limited)
    plan.limited_without_range = [
        joint_name[id(j)] for b in bodies for j in joints_of[id(b)]
        if j.tag == "joint" and j.get("limited", global_limited) == "true" and "range" not in j.attrib]
    return plan


def _mjcf_includes(text: str) -> int:
    return sum(1 for _ in ET.fromstring(text).iter("include"))


# -- SDFormat: what UrdfParser::loadSDF reads ------------------------------------------


def _sdf_model(text: str) -> ET.Element | None:
    root = ET.fromstring(text)
    world = root.find("world")
    return (world if world is not None else root).find("model")


def _sdf_lacking(text: str) -> tuple[list[str], list[str]]:
    """What the model uses that PyBullet's SDF importer lacks, and its closed loops
    (links that are the child of several joints, on which it segfaults)."""
    root = ET.fromstring(text)
    world = root.find("world")
    model = (world if world is not None else root).find("model")
    if model is None:
        return (["a <world> whose model is an <include> (it reads <model> elements only)"]
                if world is not None and world.find("include") is not None else []), []
    lacking = []
    nested = [m.get("name", "?") for m in model.findall("model")] + [
        (i.findtext("name") or i.findtext("uri") or "?").strip() for i in model.findall("include")]
    if nested:
        lacking.append(f"nested and included models (it reads the model's own <link> and <joint> only): "
                       f"{names(nested)}")
    joints = model.findall("joint")
    balls = [j.get("name", "?") for j in joints if j.get("type") == "ball"]
    if balls:
        lacking.append(f"ball joints (it knows URDF's 'spherical', not SDFormat's 'ball'): {names(balls)}")
    links = {link.get("name") for link in model.findall("link")}
    to_world = [j.get("name", "?") for j in joints if (j.findtext("parent") or "").strip() == "world"]
    if to_world:
        lacking.append(f"joints to the world (it has no world link): {names(to_world)}")
    to_frames = [j.get("name", "?") for j in joints if j.get("name") not in to_world and any(
        (j.findtext(end) or "").strip() not in links for end in ("parent", "child"))]
    if to_frames:
        lacking.append(f"joints whose <parent> or <child> is a frame, not a link of the model (it finds no such "
                       f"link): {names(to_frames)}")
    children: dict[str, int] = {}
    for j in joints:
        child = (j.findtext("child") or "").strip()
        children[child] = children.get(child, 0) + 1
    return lacking, sorted(c for c, n in children.items() if n > 1)


# -- loading -----------------------------------------------------------------------------


_PROBE = "import sys, pybullet\npybullet.connect(pybullet.DIRECT)\ngetattr(pybullet, sys.argv[1])(sys.argv[2])\n"


def _crash_probe(loader: str, path: str) -> str | None:
    """Why ``pybullet.<loader>(path)`` kills a process (a signal, or no end within
    `_PROBE_TIMEOUT`), from a throw-away ``python -c``; None when it returns."""
    try:
        done = subprocess.run([sys.executable, "-c", _PROBE, loader, path], stdin=subprocess.DEVNULL,
                              capture_output=True, timeout=_PROBE_TIMEOUT, check=False)
    except subprocess.TimeoutExpired:
        return f"{loader} did not finish within {_PROBE_TIMEOUT:g} s"
    if done.returncode >= 0:
        return None
    try:
        name = signal.Signals(-done.returncode).name
    except ValueError:
        name = f"signal {-done.returncode}"
    said = done.stderr.decode("utf-8", "replace")
    what = " ".join(said[said.rfind("terminate called"):].split()) if "terminate called" in said else ""
    return f"{loader} crashed the process ({name}{': ' + what if what else ''})"


def _load_file(client: Any, pybullet: Any, source: ModelSource, loader: str, tmp: str) -> tuple[tuple[int, ...], str]:
    """``loader`` (loadMJCF, loadSDF) on the file's own path (its meshes are relative to
    it), or on a temporary copy of its text when it has none or it is no regular file
    (standard input, ``<(cmd)``: a pipe can be read once); its bodies and what it printed.
    Raises `LoadFailed` on a crash or an error."""
    path = source.path
    if path is None or not os.path.isfile(path):
        path = os.path.join(tmp, "model.sdf" if loader == "loadSDF" else "model.xml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(source.text)
    return _load_path(client, pybullet, path, loader)


def _load_path(client: Any, pybullet: Any, path: str, loader: str) -> tuple[tuple[int, ...], str]:
    crashed = _crash_probe(loader, path)
    if crashed is not None:
        raise LoadFailed(f"PyBullet's {crashed}")
    with _captured_output() as printed:
        try:
            bodies = tuple(getattr(client, loader)(path))
            error = None
        except pybullet.error as exc:
            error = str(exc)
    if error is not None:
        raise LoadFailed(f"{error} {_importer_errors(printed[0])}".strip())
    return bodies, printed[0]


def _joint_infos(client: Any, body: int) -> list[tuple[int, str, int, str]]:
    """Each PyBullet joint: index, joint name, type, its child link's name."""
    out = []
    for index in range(client.getNumJoints(body)):
        info = client.getJointInfo(body, index)
        out.append((index, info[1].decode("utf-8"), info[2], info[12].decode("utf-8")))
    return out


def _check_size(client: Any, body: int) -> None:
    if client.getNumJoints(body) >= _MAX_LINKS:
        raise Unsupported(
            f"PyBullet cannot report the state of a body with 128 links or more (MAX_DEGREE_OF_FREEDOM): "
            f"this one has {client.getNumJoints(body)} below the root"
        )


def _finish(
    robot: Robot, client: Any, body: int, slots: list[tuple[str, int, float]], link_indices: dict[str, int],
    adaptations: list[Adaptation], *, relative_to_base: bool, base_joint: str | None,
    fixed_links: dict[str, np.ndarray] | None = None, base_com: np.ndarray | None = None,
) -> PybulletModel:
    """The model of a loaded body: inertial frames read back, Jacobian columns mapped."""
    fixed_links = fixed_links or {}
    missing = {
        link: "no PyBullet link of that name"
        for link in robot.named_links
        if link not in link_indices and link not in fixed_links
    }
    link_indices = {link: link_indices[link] for link in robot.link_names if link in link_indices}
    dyn = client.getDynamicsInfo(body, -1)
    base_inertial = _pose(dyn[3], dyn[4])
    inertials = [base_inertial]
    indices = [index for index in link_indices.values() if index >= 0]
    if indices:
        for state in client.getLinkStates(body, indices):
            inertials.append(_pose(state[2], state[3]))  # localInertialFramePosition/Orientation
    com_to_link = _inverse(np.array(inertials))
    if base_com is None:
        base_com = base_inertial
    jacobian_frames: tuple[str, ...] = ()
    base_dofs = 0
    if slots:  # calculateJacobian refuses a body without a moving joint ("[numDof] needs to be positive")
        zeros = [0.0] * len(slots)
        with _captured_output():  # its first call builds the inverse-dynamics tree, which prints warnings
            linear, _ = client.calculateJacobian(body, -1, [0.0, 0.0, 0.0], zeros, zeros, zeros)
        # 6 base columns first where the body is floating: not where the root is
        # massless (a "world" link without <inertial> is), which makes it fixed.
        base_dofs = len(linear[0]) - len(slots)
        jacobian_frames = ("world_aligned",)
        adaptations += [JACOBIAN_FROM_BASE_FRAME, JACOBIAN_POINT]
        if base_dofs and base_joint:
            adaptations.append(JACOBIAN_BASE_COLUMNS)
        elif base_dofs:
            adaptations.append(JACOBIAN_BASE_COLUMNS_DROPPED)
        if robot.mimics:
            adaptations.append(MIMIC_COLUMNS_FOLDED)
    columns = column_map(robot, {name: base_dofs + k for k, (name, _, _) in enumerate(slots)}, base_dofs + len(slots))
    return PybulletModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=missing,
        client=client,
        body=body,
        slots=slots,
        link_indices=link_indices,
        fixed_links=fixed_links,
        base_inertial=base_inertial,
        base_com=base_com,
        com_to_link=com_to_link,
        relative_to_base=relative_to_base,
        base_joint=base_joint,
        columns=columns,
        base_dofs=base_dofs,
        jacobian_frames=jacobian_frames,
        not_computed={} if jacobian_frames else {
            "jacobian": "pybullet: calculateJacobian refuses a body without a moving joint"},
    )


def _check_joints(robot: Robot, found: dict[str, tuple[int, int]], unknown: list[str], skip: set[str],
                  why: str) -> list[tuple[str, int, float]]:
    """The slots of fkref's moving joints (``found``: fkref joint -> PyBullet index and
    type), in PyBullet's order; `LoadFailed` where PyBullet lacks one or has another."""
    if unknown:
        raise LoadFailed(f"PyBullet has moving joints fkref does not know: {names(sorted(unknown))}")
    moving = [j for j in robot.joints if j.type is not JointType.FIXED and j.name not in skip]
    lacking = [j.name for j in moving if j.name not in found]
    if lacking:
        raise LoadFailed(f"PyBullet built no joint for {names(lacking)}{why}")
    for joint in moving:
        kind = found[joint.name][1]
        if _KINDS.get(joint.type) != kind:
            raise LoadFailed(f"PyBullet made {joint.type.value} joint {joint.name!r} of its type {kind}")
    offsets = {j.name: (j.default[0] if j.default and j.type in _KINDS else 0.0) for j in moving}
    return sorted(((name, index, offsets[name]) for name, (index, _) in found.items() if name in offsets),
                  key=lambda slot: slot[1])


def _load_mjcf(robot: Robot, source: ModelSource, pybullet: Any, client: Any) -> PybulletModel:
    """An MJCF file as ``loadMJCF`` builds it (`_mjcf_plan` says what it makes)."""
    if robot.floating_base:
        raise Unsupported("an MJCF model's root is its world body, which PyBullet cannot float")
    try:
        plan = _mjcf_plan(source.text)
    except ET.ParseError as exc:
        raise LoadFailed(one_line(f"ParseError: {exc}")) from None
    if plan.lacking:
        raise Unsupported("PyBullet's MJCF importer drops " + "; ".join(plan.lacking))
    if len(plan.top_bodies) > 1:
        raise Unsupported(
            f"PyBullet's MJCF importer makes one multibody per top-level body ({len(plan.top_bodies)} here: "
            f"{names(plan.top_bodies)}), which it cannot join into one model")
    with tempfile.TemporaryDirectory(prefix="fkref_pybullet_") as tmp:
        try:
            bodies, _ = _load_file(client, pybullet, source, "loadMJCF", tmp)
        except LoadFailed as exc:
            hint = (f" (joints limited without a range of their own: {names(plan.limited_without_range)}; it "
                    "reads no default class's range)") if plan.limited_without_range and "crashed" in str(exc) else ""
            raise LoadFailed(f"{exc}{hint}") from None
    if len(bodies) != len(plan.models):
        raise LoadFailed(f"PyBullet made {len(bodies)} bodies of {len(plan.models)} top-level bodies and geoms")
    world = np.eye(4)
    fixed_links = {robot.root_link: world}
    adaptations = [FILE_CRASH_PROBED, MJCF_WORLD]
    if not plan.top_bodies:  # the world body alone: nothing to load
        return PybulletModel(robot=robot, adaptations=adaptations, fixed_links=fixed_links,
                             not_computed={"jacobian": "pybullet: the model has no body below the world"})
    body = bodies[plan.models.index("body")]
    _check_size(client, body)
    base_name = client.getBodyInfo(body)[0].decode("utf-8")
    top = plan.links[plan.top_bodies[0]]
    if (base_name == top) == plan.world_root:  # the massless root it adds, else the top-level body itself
        raise LoadFailed(f"PyBullet's base is {base_name!r}, not {'a link of its own' if plan.world_root else top!r}")
    pybullet_links = {name: index for index, _, _, name in _joint_infos(client, body)}
    pybullet_links[base_name] = -1
    link_indices = {link: pybullet_links[name] for link, name in plan.links.items() if name in pybullet_links}
    found: dict[str, tuple[int, int]] = {}
    unknown: list[str] = []
    by_link = {link: joint for joint, link in plan.joint_links.items()}
    for index, name, kind, child in _joint_infos(client, body):
        if kind == _FIXED:
            continue
        joint = by_link.get(child)
        if joint is None or plan.joint_names.get(joint, name) != name:
            unknown.append(name)
        else:
            found[joint] = (index, kind)
    skip = {plan.free_joint} if plan.free_joint else set()
    includes = _mjcf_includes(source.text)
    why = f" (it never reads <include>: {includes} here)" if includes else ""
    slots = _check_joints(robot, found, unknown, skip, why)
    missing = [link for link in robot.named_links if link not in link_indices and link not in fixed_links]
    if missing:
        raise LoadFailed(f"PyBullet built no link for {names(missing)}{why}")
    adaptations += [LINK_FRAMES_FROM_COM, BASE_FROM_INERTIAL]
    if plan.unnamed:
        adaptations.append(MJCF_UNNAMED)
    if any(offset for _, _, offset in slots):
        adaptations.append(MJCF_REF_OFFSET)
    if plan.free_joint:
        adaptations.append(MJCF_FREE_BASE)
    position, quat_xyzw = client.getBasePositionAndOrientation(body)
    return _finish(robot, client, body, slots, link_indices, adaptations, relative_to_base=False,
                   base_joint=plan.free_joint, fixed_links=fixed_links, base_com=_pose(position, quat_xyzw))


def _load_sdf(robot: Robot, source: ModelSource, pybullet: Any, client: Any) -> PybulletModel:
    """An SDFormat file as ``loadSDF`` builds it: the model's own links and joints."""
    try:
        lacking, loops = _sdf_lacking(source.text)
    except ET.ParseError as exc:
        raise LoadFailed(one_line(f"ParseError: {exc}")) from None
    if lacking:
        raise Unsupported("PyBullet's SDF importer cannot read " + "; ".join(lacking))
    with tempfile.TemporaryDirectory(prefix="fkref_pybullet_") as tmp:
        try:
            bodies, _ = _load_file(client, pybullet, source, "loadSDF", tmp)
        except LoadFailed as exc:
            hint = (f" (links that are the child of two joints, a closed loop: {names(loops)})"
                    if loops and "crashed" in str(exc) else "")
            raise LoadFailed(f"{exc}{hint}") from None
    if len(bodies) != 1:
        raise Unsupported(f"PyBullet's SDF importer made {len(bodies)} multibodies of the file, which it cannot join")
    (body,) = bodies
    _check_size(client, body)
    base_name = client.getBodyInfo(body)[0].decode("utf-8")
    if base_name != robot.root_link:
        raise LoadFailed(f"PyBullet's base is {base_name!r}, fkref's root link {robot.root_link!r}")
    found: dict[str, tuple[int, int]] = {}
    unknown: list[str] = []
    link_indices = {base_name: -1}
    driven = set(robot.joint_names) | set(robot.mimics)
    for index, name, kind, child in _joint_infos(client, body):
        link_indices[child] = index
        if kind == _FIXED:
            continue
        if name in driven:
            found[name] = (index, kind)
        else:
            unknown.append(name)
    slots = _check_joints(robot, found, unknown, set(), "")
    missing = [link for link in robot.named_links if link not in link_indices]
    if missing:
        raise LoadFailed(f"PyBullet built no link for {names(missing)}")
    adaptations = [FILE_CRASH_PROBED, LINK_FRAMES_FROM_COM, BASE_FROM_INERTIAL]
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_RESET)
    if robot.mimics:
        adaptations.append(MIMIC_DRIVEN)
    return _finish(robot, client, body, slots, link_indices, adaptations, relative_to_base=not robot.floating_base,
                   base_joint=robot.floating_base)


def _load_urdf(robot: Robot, source: ModelSource, pybullet: Any, client: Any) -> PybulletModel:
    floating = sorted(j.name for j in robot.joints if j.type is JointType.FLOATING)
    if floating:
        raise Unsupported(
            f"floating joints are not supported by PyBullet (it creates a fixed joint instead): {names(floating)}"
        )
    planar = sorted(j.name for j in robot.joints if j.type is JointType.PLANAR)
    if planar:
        raise Unsupported(
            "planar joints cannot be set through PyBullet's API (resetJointState and resetJointStateMultiDof "
            f"leave them at 0): {names(planar)}"
        )
    try:
        urdf = prepare_urdf(source.text)
    except ET.ParseError as exc:
        raise LoadFailed(one_line(f"ParseError: {exc}")) from None
    with tempfile.TemporaryDirectory(prefix="fkref_pybullet_") as tmp:
        path = os.path.join(tmp, "model.urdf")
        with open(path, "w", encoding="utf-8") as f:
            f.write(urdf)
        with _captured_output() as printed:
            try:
                body = client.loadURDF(path, useFixedBase=not robot.floating_base)
                error = None
            except pybullet.error as exc:
                error = str(exc)
        if error is not None:
            raise LoadFailed(f"{error} {_errors(printed[0])}".strip()) from None
    adaptations = [GEOMETRY_STRIPPED, LINK_FRAMES_FROM_COM, BASE_FROM_INERTIAL]
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_RESET)
    if robot.mimics:
        adaptations.append(MIMIC_DRIVEN)
    _check_size(client, body)
    base_name = client.getBodyInfo(body)[0].decode("utf-8")
    if base_name != robot.root_link:
        raise LoadFailed(f"PyBullet's base is {base_name!r}, fkref's root link {robot.root_link!r}")
    driven = set(robot.joint_names) | set(robot.mimics)
    slots, link_indices = [], {robot.root_link: -1}
    for index, joint_name, kind, child in _joint_infos(client, body):
        link_indices[child] = index
        if kind == _FIXED:
            if joint_name in driven:
                raise LoadFailed(f"PyBullet made moving joint {joint_name!r} fixed")
            continue
        if joint_name not in driven:
            raise LoadFailed(f"PyBullet has a moving joint fkref does not know: {joint_name!r}")
        if kind not in (_REVOLUTE, _PRISMATIC):
            raise LoadFailed(f"PyBullet made joint {joint_name!r} of type {kind}, not revolute or prismatic")
        slots.append((joint_name, index, 0.0))
    return _finish(robot, client, body, slots, link_indices, adaptations, relative_to_base=not robot.floating_base,
                   base_joint=robot.floating_base)


class PybulletEngine(Engine):
    name = "pybullet"
    distribution = "pybullet"
    module = "pybullet"
    imports = ("pybullet", "pybullet_utils.bullet_client")
    extra = "pybullet"
    formats = ("urdf", "mjcf", "sdf")
    findings = FINDINGS + MJCF_SDF_FINDINGS
    findings_outside_corpus = (LINK_FRAME_FLOAT32,)
    # Its random models leave out floating joints (made fixed: edge/floating_inside),
    # planar joints (cannot be set: edge/planar_tilted) and non-unit axes (prismatic
    # motion not normalized: edge/axes). They have at most 8 links, far below 128.
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS),
        non_unit_axes=False,
    )
    driven = (
        "`loadURDF` (geometry stripped), `loadMJCF`, `loadSDF` (each file first loaded by a throw-away subprocess) "
        "into a private `BulletClient(DIRECT)`, `resetJointState`, `getLinkStates(computeForwardKinematics=True)` "
        "link frames; `calculateJacobian` per link and pose"
    )
    adapts = (
        "geometry stripped (URDF), base frame from its centre of mass and inertial pose, mimic joints driven by the "
        "adapter, floating base (and MJCF's top-level free joint) set through `resetBasePositionAndOrientation`; MJCF "
        "joints set to qpos - ref, unnamed bodies and joints found by PyBullet's own names; Jacobians at the joint "
        "pivot, rotated from the base's centre-of-mass frame, base columns and mimic columns mapped"
    )
    jacobians = ("world_aligned: `calculateJacobian` per link at the joint pivot, rotated from its base-COM world "
                 "into fkref's; floating base's (w, v) COM columns mapped (dropped where no fkref joint moves the "
                 "base), mimic columns folded")

    def notes(self, robot: Robot) -> list[str]:
        fmt = getattr(robot, "format", "urdf")
        floating = [j.name for j in robot.joints if j.type is JointType.FLOATING]
        planar = [j.name for j in robot.joints if j.type is JointType.PLANAR]
        notes = []
        notes += ignored_mimics(robot)
        if floating and fmt == "mjcf":
            notes.append(f"makes a top-level free joint its floating base ({names(floating)})")
        elif floating:
            notes.append(f"replaces floating joints by fixed joints ({names(floating)})")
        if planar:
            notes.append(f"cannot set planar joints through its API ({names(planar)})")
        long_prismatic = [
            j.name
            for j in robot.joints
            if j.type is JointType.PRISMATIC
            and j.axis_written is not None
            and abs(sum(v * v for v in j.axis_written) - 1) > 1e-9
        ]
        if long_prismatic:
            notes.append(f"moves prismatic joints by q * |axis|, not q: {names(long_prismatic)}")
        refs = [j.name for j in robot.joints if j.default and j.type in _KINDS and j.default[0] != 0.0]
        if refs:
            notes.append(f"never reads MJCF's ref: its coordinates are qpos - ref (the adapter maps them): {names(refs)}")
        if fmt == "mjcf":
            notes.append("parses MJCF numbers as float32 (errors ~1e-8 m), reads a body's pos and quat only and a "
                         "joint's type, pos and axis from the joint itself (of <default> only 'limited'); it drops a "
                         "joint without a type, a ball joint and a <frame> with the bodies below them")
        if fmt == "sdf":
            posed = [j.name for j in robot.joints if robot.link(j.child).auxiliary]
            if posed:
                notes.append(f"never reads <joint><pose>: its joint frames are the child links' ({names(posed)})")
            notes.append("takes every link <pose> in the model frame and every axis in the child link's frame "
                         "(no @relative_to, @expressed_in, <use_parent_model_frame>, @degrees, quat_xyzw)")
        if len(robot.link_names) > _MAX_LINKS:
            notes.append(f"cannot report the state of a body of {len(robot.link_names)} links (at most {_MAX_LINKS})")
        notes.append("gives link poses at the centre of mass; the adapter composes the "
                     + ("URDF link frames" if fmt == "urdf" else "link frames"))
        return notes

    def load(self, robot: Robot, source: ModelSource) -> PybulletModel:
        import pybullet
        from pybullet_utils import bullet_client

        loader = {"urdf": _load_urdf, "mjcf": _load_mjcf, "sdf": _load_sdf}.get(source.format)
        if loader is None:
            raise Unsupported(f"pybullet reads {', '.join(self.formats)}, not {source.format}")
        with _captured_output():  # it prints a banner on connecting
            client = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
        try:
            model = loader(robot, source, pybullet, client)
        except BaseException:
            _disconnect(client)
            raise
        weakref.finalize(model, _disconnect, client)
        return model
