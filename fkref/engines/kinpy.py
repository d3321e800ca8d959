"""kinpy: ``build_chain_from_urdf``, ``build_chain_from_mjcf``, ``build_chain_from_sdf``;
``Chain.forward_kinematics`` per pose.

How it is driven, and why:
- as its users do: ``kinpy.build_chain_from_urdf(text)``, ``build_chain_from_sdf(text)``
  (the urdf_parser_py SDF parser it carries: the top ``<model>``'s links and joints) or
  ``build_chain_from_mjcf(text, model_dir=the file's directory)`` (its own MJCF parser,
  a copy of dm_control's with an older schema, which keeps attributes as written: no
  MuJoCo compiler), then per pose ``chain.forward_kinematics({joint: value})``, which
  returns every link's ``Transform`` (position, quaternion w, x, y, z), made a matrix
  with ``Transform.matrix()``; float64 throughout (numpy and ``transformations``);
- MJCF: it names a body's frame ``<body>_frame``, whose link ``<body>`` is the body
  before its joints move it; each joint adds a frame ``<joint>_joint_frame`` whose link
  is ``<body>_child`` (``_child_child`` ...). The adapter reads a body from the frame
  its own ``build_serial_chain_from_mjcf`` resolves a body's name to, the last of its
  joints' frames (`MJCF_BODY_FRAME`); its poses are in the world frame, which it has no
  link for: the world body is the identity (`MJCF_WORLD_IDENTITY`). An unnamed joint
  is its "none" (fkref's ``joint#ID``);
- SDFormat: its root frame carries the root link's ``<pose>``, so its poses and its
  Jacobians' axes are the model frame's: the adapter re-expresses both in the root
  link's frame (`SDF_ROOT_FRAME`);
- mimic joints (URDF, SDFormat 1.11) are parsed but not followed: they are ordinary
  joint parameters, and the adapter drives them;
- it has no floating base: the adapter composes the base pose onto its link poses.
Jacobians ("world_aligned" only, the one frame it has): per link a
``kinpy.chain.SerialChain(chain, frame)`` (root to the link's frame: ``link + "_frame"``
for URDF and SDFormat, the resolved frame for MJCF; built once, what
``build_serial_chain_from_*`` builds without parsing the file again), then per pose
``SerialChain.jacobian(th)``: ``6 x n`` rows [linear; angular] in the root frame's axes
at the link's origin, for the path's joints, which the adapter maps to fkref's columns
(`column_map`: mimic joints folded into their masters'). It cannot build a serial chain
ending at the root frame (it searches the root's descendants only) and its
``calc_jacobian`` raises IndexError on a chain without a moving joint (``th[-0]`` of an
empty ``th``): those links have no joint column at all, so the adapter gives them the
empty ``(6, 0)`` joint Jacobian (zero columns). With a floating base the adapter turns
the columns into the world and adds the base's (the lever arm from the engine's own FK
of the link). No centre of mass.
Not adapted, so measured (each a finding, with its model): URDF: a missing ``<axis>``
defaults to (0, 0, 1), not the specification's (1, 0, 0); an ``<origin>`` under
``<link>`` (not URDF) moves that link. Prismatic (slide) motion is ``q * axis``, not
normalized. MJCF: ref ignored; a joint's pos puts its body at pos, several joints'
pos compounded; only quat of a body's orientations read (euler, axisangle, xyaxes,
zaxis ignored); ``<default>`` classes not applied; only the first body of
``<worldbody>`` read; unnamed joints share one value; its parser fails on a joint
without ``type=``, ``<frame>``, MuJoCo 3 attributes (actuatorfrcrange), unnamed bodies,
geoms without ``type=``, fromto capsules. SDFormat: as pytorch-kinematics' (the same
parser and builder, but a correct rpy): ``@relative_to``, joint poses,
``@expressed_in``, ``<use_parent_model_frame>`` and 1.4's model-frame axes ignored;
``<inertial>`` and ``<axis>`` required, continuous joints, nested models, joints to the
world and ``<world>`` fail. Its URDF parser rejects a ``<texture>`` without filename and
unknown transmissions, and a URDF without joints crashes it. Unsupported: planar, free
and ball joints (its joint map knows none of them).
The engine is imported by `KinpyEngine.load` and the model it returns only.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fkref.engines.base import (
    FLOATING_BASE_COMPOSED,
    FLOATING_BASE_JACOBIAN_COMPOSED,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    column_map,
    compose_floating_base,
    compose_floating_base_jacobians,
    ignored_mimics,
    names,
    one_line,
    require_joint_types,
)
from fkref.engines.findings import Finding, disagreements, each, with_floating_base
from fkref.engines.urdf_parser_py_sdf import sdf_load_failures, sdf_notes
from fkref.model.elements import JointType
from fkref.readers.mjcf.reader import mjcf_features
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["KinpyEngine"]

_UNSUPPORTED = PLANAR_AND_FLOATING

# MJCF: kinpy names a body's frame ``<body>_frame``, whose link ``<body>`` is the body's
# pose before its joints move it; each joint adds a frame whose link is ``<body>_child``
# (``_child_child`` ...): the body as its joints move it, which its own
# build_serial_chain_from_mjcf resolves a body's name to (mjcf.py).
MJCF_BODY_FRAME = Adaptation(
    "mjcf_body_after_its_joints",
    "each MJCF body read from the frame of its last joint (its <body>_child link), as kinpy's serial chains resolve "
    "a body; its link named after the body is the body before its joints move it",
)
MJCF_WORLD_IDENTITY = Adaptation(
    "mjcf_world_identity", "MJCF world body: the identity (its poses are in the world frame; it has no world link)"
)
# SDFormat: its chain's root frame carries the root link's <pose> (sdf.py: the root
# frame's joint offset), so its poses (and its Jacobians' axes) are the model frame's;
# fkref's are the root link's.
SDF_ROOT_FRAME = Adaptation(
    "sdf_root_link_frame", "SDFormat poses and Jacobian rows re-expressed in the root link's frame (its own are in "
    "the model frame)"
)

_KINPY = "kinpy 0.6.1"
_URDF_FINDINGS: tuple[Finding, ...] = (
    Finding("kinpy", "edge/floating_then_mimic", "unsupported", "floating joints are not supported", _KINPY,
            message="floating"),
    *with_floating_base(
        Finding("kinpy", "edge/floating_inside", "unsupported", "floating joints are not supported", _KINPY,
                message="floating")
    ),
    *with_floating_base(
        Finding("kinpy", "edge/planar_tilted", "unsupported", "planar joints are not supported", _KINPY,
                message="planar")
    ),
    # frame.py, Joint.__init__: a joint without axis gets [0, 0, 1]; Frame.get_transform:
    # prismatic is ``pos=theta * self.joint.axis`` (the revolute quaternion normalizes).
    *with_floating_base(
        Finding(
            "kinpy", "edge/axes", "disagree",
            "a missing <axis> defaults to (0, 0, 1), not the specification's (1, 0, 0) (l4, l5); and prismatic "
            "motion is q * axis, a non-unit axis is not normalized (l2, l3): the specification is right on both",
            _KINPY, links=("l2", "l3", "l4", "l5"),
        )
    ),
    # urdf.py, build_chain_from_urdf: the link's own <origin> (its parser reads one under
    # <link>) becomes Link.offset, which chain.py's _forward_kinematics applies to that
    # link's pose only; URDF has no link origin (urdfdom ignores the element).
    Finding(
        "kinpy", "edge/kinpy_link_origin", "disagree",
        "an <origin> under <link>, which URDF does not have, moves that link's frame (not its children): "
        "the specification (and urdfdom) ignore it",
        _KINPY, links=("offset_link",),
    ),
    Finding(
        "kinpy", "edge/pybullet_prismatic_axis", "disagree",
        "prismatic motion is q * axis: a non-unit axis is not normalized (the specification moves q metres)",
        _KINPY, links=("slider",),
    ),
    # Jacobians: each disagreement follows from an FK finding above; its Jacobian agrees
    # with finite differences of its own FK there (jacobian.py: the prismatic column is
    # the unnormalized axis, the link's own <origin> is the end point's offset).
    *with_floating_base(
        Finding(
            "kinpy", "edge/axes", "disagree",
            "follows from the FK finding: the prismatic column is the axis as written, not normalized (l2, l3), and "
            "a missing <axis> is (0, 0, 1) (l4, l5)",
            _KINPY, links=("l2 [world_aligned]", "l3 [world_aligned]", "l4 [world_aligned]", "l5 [world_aligned]"),
            quantity="jacobian",
        )
    ),
    Finding(
        "kinpy", "edge/kinpy_link_origin", "disagree",
        "follows from the FK finding: offset_link's Jacobian is taken at its <origin>-moved frame (0.5 m off j1's "
        "axis, so a linear column where the specification has none); tip is not moved, and agrees",
        _KINPY, links=("offset_link [world_aligned]",), quantity="jacobian",
    ),
    Finding(
        "kinpy", "edge/pybullet_prismatic_axis", "disagree",
        "follows from the FK finding: the prismatic column is the axis as written, (0, 0, 2), not the unit axis",
        _KINPY, links=("slider [world_aligned]",), quantity="jacobian",
    ),
    Finding("kinpy", "icub", "load_failed", "its parser rejects a <material><texture> without a filename", _KINPY,
            message="texture"),
    Finding("kinpy", "icub_reduced", "load_failed", "its parser rejects a <material><texture> without a filename",
            _KINPY, message="texture"),
    Finding("kinpy", "romeo_laas_small", "load_failed",
            "its parser rejects a <material><texture> without a filename", _KINPY, message="texture"),
    Finding("kinpy", "pr2", "load_failed",
            "its parser fails on a <transmission> it does not know (pr2_mechanism_model)", _KINPY,
            message="transmission"),
    Finding("kinpy", "quadrotor_base", "load_failed",
            "a URDF with no joint at all crashes build_chain_from_urdf (UnboundLocalError: no root link found)",
            _KINPY, message="UnboundLocalError"),
)





# MJCF: mjcf.py over its own parser (mjcf_parser, a copy of dm_control's with an older
# MuJoCo schema), which keeps attributes as written: no defaults applied, no compiler.
_MJCF_FINDINGS = (
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: a hinge's or slide's ref is ignored: it moves the body by qpos where MuJoCo moves it by qpos - ref, so "
        "at qpos0 = ref the body is turned (slid) by ref; the specification (MuJoCo) is right (mjcf.py, "
        "joint_to_joint reads the joint's pos and axis only)",
        "follows from the FK finding (ref ignored): the joints after a ref joint see its body turned or slid by ref",
        (
            ("edge/kinpy_mjcf_joint_ref", ("a", "b", "tip"), ("b", "tip")),
            ("edge/pybullet_mjcf_ref", ("a", "b", "c"), ("b", "c")),
        ),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: a joint's pos puts the frame of the body it moves at pos: its joint frame is Trans(pos) Rot(q), the "
        "body's children then Trans(-pos) (so they agree), where MuJoCo's body frame is Trans(pos) Rot(q) "
        "Trans(-pos); the specification (MuJoCo) is right (mjcf.py, joint_to_joint: offset=base * "
        "Transform(pos=joint.pos))",
        "follows from the FK finding (the body at its joint's pos): its Jacobian is taken at pos",
        (
            ("edge/kinpy_mjcf_joint_pos", ("a", "b"), ("a", "b")),
            ("edge/pybullet_mjcf_float32", ("a",), ("a",)),
        ),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: several joints in one body: each joint's pos is applied after the joints before it and undone only "
        "at the end (Trans(p1) R1 Trans(p2) R2 Trans(-p1 - p2)), where MuJoCo undoes each (Trans(p1) R1 Trans(-p1) "
        "Trans(p2) R2 Trans(-p2)), and the body is read at the last joint's pos; the specification (MuJoCo) is "
        "right (mjcf.py, add_composite_joint)",
        "follows from the FK finding (several joints' pos compounded): the bodies and lever arms after them are off",
        (
            ("edge/kinpy_mjcf_multi_joint", ("a", "b", "tip"), ("a", "b", "tip")),
            ("edge/pybullet_mjcf_multi_joint_pos", ("a", "b", "c"), ("a", "b", "c")),
        ),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: a body's euler, axisangle, xyaxes and zaxis are ignored (only quat is read), so such bodies are "
        "unrotated; the specification (MuJoCo) is right (mjcf.py, body_to_link: Transform(body.quat, body.pos))",
        "follows from the FK finding (orientations other than quat ignored): the axes after them turn the wrong way",
        (
            ("edge/kinpy_mjcf_orientations", ("by_axisangle", "by_euler", "by_quat", "by_xyaxes", "by_zaxis", "tip"),
             ("by_axisangle", "by_euler", "by_quat", "by_xyaxes", "by_zaxis", "tip")),
            ("edge/pybullet_mjcf_orientations", ("axisangle", "euler", "xyaxes", "zaxis"), ()),
        ),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: <default> classes are not applied (its parser keeps attributes as written): a joint's axis from a "
        "class (main, class=, childclass) is its own default 0 0 1, its pos 0; the specification (MuJoCo) is right",
        "follows from the FK finding (defaults not applied): each joint's column is about (along) z",
        (
            ("edge/kinpy_mjcf_defaults", ("base", "lower", "tip", "upper"), ("base", "lower", "tip", "upper")),
            ("edge/pybullet_mjcf_default_axis", ("a", "b", "c"), ("a", "b", "c")),
        ),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: a slide moves q * axis as written, not normalized (MuJoCo normalizes the axis: q metres); the "
        "specification (MuJoCo) is right (frame.py, get_transform: pos=theta * self.joint.axis)",
        "follows from the FK finding (slide axis not normalized): the slide's column is the axis as written",
        (
            ("edge/kinpy_mjcf_slide_axis", ("arm", "carriage", "tip"), ("arm", "carriage", "tip")),
            ("edge/pybullet_mjcf_slide_axis", ("b",), ("b",)),
        ),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: only the first body of <worldbody> and its subtree are read (its chain starts at worldbody.body[0]); "
        "by the specification every body under the world body is part of the model (mjcf.py, build_chain_from_mjcf)",
        "follows from the FK finding (only the first tree read): no Jacobian of the other trees",
        (
            ("edge/kinpy_mjcf_two_trees", ("second", "second_tip"), ("second", "second_tip")),
            ("edge/pybullet_mjcf_two_bodies", ("right",), ("right",)),
        ),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "MJCF: every unnamed joint is named 'none' (frame.py, Joint: name None -> 'none'), so unnamed joints take "
        "one value; by the specification each is its own (fkref names them joint#ID)",
        "follows from the FK finding (unnamed joints share one value): the later joints' bodies are elsewhere",
        (("edge/kinpy_mjcf_unnamed_joints", ("b", "tip"), ("b", "tip")),),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: a <joint> without type= is a KeyError (None): its parser fills in no default and "
        "mjcf.py's JOINT_TYPE_MAP[joint.type] has hinge and slide only; MuJoCo's default type is hinge (from "
        "<default> classes too)", "KeyError: None",
        ("dm_control/ball_in_cup", "dm_control/cartpole", "dm_control/cheetah", "dm_control/manipulator",
         "dm_control/reacher", "dm_control/stacker", "edge/drake_boundmass", "edge/drake_default_repeated",
         "edge/drake_empty_joint_name", "edge/drake_multi_joint", "edge/drake_zaxis_snap", "edge/drake_zero_mass",
         "edge/mjcf_angle_degree", "edge/mjcf_angle_radian", "edge/mjcf_include", "edge/mjcf_include_arm",
         "edge/mjcf_ref", "edge/pybullet_mjcf_default_hinge", "mjcf/double_pendulum", "mjcf/double_pendulum_continuous",
         "mjcf/double_pendulum_simple"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: its parser's schema has no <frame> element (MuJoCo 3's): KeyError", "<frame>",
        ("edge/drake_frame", "edge/mjcf_defaults", "edge/mjcf_eulerseq_extrinsic", "edge/mjcf_eulerseq_intrinsic",
         "edge/mjcf_eulerseq_mixed", "edge/mjcf_frames", "edge/mjcf_orientations", "edge/pybullet_mjcf_frame"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: its parser's schema predates MuJoCo 3's joint attribute actuatorfrcrange, which "
        "MuJoCo's URDF conversion writes on every joint with an effort limit", "'actuatorfrcrange' is not a valid",
        ("mjcf/TwoDofs", "mjcf/a1", "mjcf/alex_nub_hands", "mjcf/alex_sake_hands", "mjcf/alexander_v1.lowerBodyOnly",
         "mjcf/allegro_left_hand", "mjcf/allegro_right_hand", "mjcf/anymal-anymal_b_simple",
         "mjcf/anymal-anymal_c_simple", "mjcf/anymal-kinova", "mjcf/b1", "mjcf/b1-z1", "mjcf/baxter", "mjcf/bolt",
         "mjcf/borinot_flying_arm_2", "mjcf/centauro", "mjcf/finger_edu", "mjcf/g1_29dof_rev_1_0",
         "mjcf/g1_29dof_with_hand_rev_1_0", "mjcf/go1", "mjcf/go2", "mjcf/hextilt_flying_arm_5", "mjcf/human",
         "mjcf/hyq_no_sensors", "mjcf/icub", "mjcf/icub_reduced", "mjcf/kinova", "mjcf/laikago", "mjcf/panda",
         "mjcf/panda_collision", "mjcf/pr2", "mjcf/quadruped", "mjcf/romeo", "mjcf/romeo_laas_small",
         "mjcf/romeo_small", "mjcf/simple_humanoid", "mjcf/simple_humanoid_classical", "mjcf/so100", "mjcf/so101",
         "mjcf/solo", "mjcf/solo12", "mjcf/talos_full_v2", "mjcf/talos_full_v2_box", "mjcf/talos_left_arm",
         "mjcf/talos_reduced", "mjcf/talos_reduced_box", "mjcf/talos_reduced_corrected", "mjcf/tiago",
         "mjcf/tiago_dual", "mjcf/tiago_no_hand", "mjcf/tiago_pro", "mjcf/ur10_joint_limited_robot", "mjcf/ur10_robot",
         "mjcf/ur3_gripper", "mjcf/ur3_joint_limited_robot", "mjcf/ur3_robot", "mjcf/ur5_gripper",
         "mjcf/ur5_joint_limited_robot", "mjcf/ur5_robot", "mjcf/xarm7", "mjcf/z1"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: its parser's schema predates MuJoCo 3's <size memory>", "'memory' is not a valid",
        ("edge/mjcf_ignored",),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: its parser rejects a name with '/' (its namescope separator), which MuJoCo allows",
        "cannot contain a '/'", ("mjcf/iris", "mjcf/iris_simple"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: an unnamed body is a TypeError (mjcf.py: b.name + '_frame' with the name None); "
        "MuJoCo allows unnamed bodies", "unsupported operand type(s) for +: 'NoneType' and 'str'",
        ("edge/pybullet_mjcf_unnamed", "edge/pytorch_kinematics_unnamed_bodies"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: a <geom> without type= (MuJoCo's default: sphere, from <default> classes too) is a "
        "ValueError (mjcf.py, geoms_to_visuals)", "Invalid geometry type None", ("dm_control/hopper", "dm_control/walker"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: a capsule or cylinder sized by fromto and its radius alone is an IndexError "
        "(mjcf.py, geoms_to_visuals reads size[1]); MuJoCo takes the length from fromto", "index 1 is out of bounds",
        ("dm_control/acrobot", "dm_control/pendulum"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: its parser's schema lacks the sensors' objtype 'xbody' (a body's frame, which MuJoCo "
        "knows)", "'xbody' is not a valid namespace", ("dm_control/finger", "dm_control/swimmer"),
    ),
    *each(
        "kinpy", _KINPY,
        "load_failed", "MJCF: a <worldbody> without a body is an IndexError (its chain starts at worldbody.body[0]); "
        "MuJoCo's model is then the world body alone", "IndexError: list index out of range", ("dm_control/lqr",),
    ),
    *each(
        "kinpy", _KINPY,
        "unsupported", "free joints are not supported (its joint types: revolute, prismatic, fixed)",
        "floating joints are not supported",
        ("dm_control/dog", "dm_control/fish", "dm_control/humanoid", "dm_control/humanoid_CMU", "dm_control/quadruped",
         "edge/mjcf_free", "edge/mjcf_unnamed", "edge/pybullet_mjcf_free"),
    ),
    *each(
        "kinpy", _KINPY,
        "unsupported", "ball joints are not supported (its joint types: revolute, prismatic, fixed)",
        "ball joints are not supported",
        ("edge/mjcf_ball", "edge/mjcf_multi_joint", "edge/sdf_ball", "sdf/cassie_simple", "sdf/cassie_wo_gearbox_spring"),
    ),
)

# SDFormat: sdf.py over the urdf_parser_py SDF parser it carries: <sdf><model> with its
# <link>s (<pose>, a required <inertial>) and <joint>s (<parent>, <child>, a required
# <axis><xyz>); each joint's offset is the parent link's pose inverse times the child's,
# both read as model-frame poses, the axis in the child link's frame.
_SDF_FINDINGS = (
    *disagreements(
        "kinpy", _KINPY,
        "SDFormat 1.7: <pose relative_to> is ignored: every link's pose is read in the model frame; the "
        "specification is right (sdf.py: _convert_transform(link.pose) of the six numbers alone)",
        "follows from the FK finding (relative_to ignored): the link is elsewhere, and so is its lever arm",
        (("edge/kinpy_sdf_relative_to", ("hand",), ("hand",)), ("edge/pybullet_sdf_relative_to", ("tip",), ("tip",)),),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "SDFormat: a joint's <pose> is ignored: the joint frame is its child link's (the offset is the parent's pose "
        "inverse times the child's), so a joint posed in its child turns about, or slides along, the wrong line; the "
        "specification is right (sdf.py, _build_chain_recurse: offset=t_p.inverse() * t_c, j.pose unread)",
        "follows from the FK finding (joint poses ignored): the axes are at the child's origin and in its axes",
        (("edge/kinpy_sdf_joint_pose", ("slid", "swung"), ("slid", "swung")), ("edge/pybullet_sdf_joint_pose", ("arm",), ("arm",)),),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "SDFormat 1.7: <xyz expressed_in> is ignored: the axis is read in the joint frame (its child link's); the "
        "specification is right (sdf.py: axis=j.axis.xyz)",
        "follows from the FK finding (expressed_in ignored): the joint's column is about (along) the unturned axis",
        (("edge/kinpy_sdf_expressed_in", ("in_model", "in_parent"), ("in_model", "in_parent")), ("edge/pybullet_sdf_expressed_in", ("arm",), ("arm",)),),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "SDFormat 1.4: the axis is read in the child link's frame, not the model frame 1.4 specifies; the "
        "specification is right (sdf.py: axis=j.axis.xyz, the version unread)",
        "follows from the FK finding (1.4 axis in the child's frame): the joint's column is about the wrong axis",
        (("edge/kinpy_sdf_v14_axis", ("tilted",), ("tilted",)), ("edge/pybullet_sdf_v14_axis", ("arm",), ("arm",)),),
    ),
    *disagreements(
        "kinpy", _KINPY,
        "SDFormat 1.5: <use_parent_model_frame>true is ignored (parsed, never used): the axis is read in the child "
        "link's frame, not the model frame; the specification is right (sdf.py: axis=j.axis.xyz)",
        "follows from the FK finding (use_parent_model_frame ignored): the joint's column is about the wrong axis",
        (("edge/kinpy_sdf_use_parent_model_frame", ("model_frame_axis",), ("model_frame_axis",)), ("edge/pybullet_sdf_use_parent_model_frame", ("arm",), ("arm",)),),
    ),
    *sdf_load_failures("kinpy", _KINPY),
)

FINDINGS = _URDF_FINDINGS + _MJCF_FINDINGS + _SDF_FINDINGS


@dataclass
class KinpyModel(EngineModel):
    chain: Any = None  # kinpy.chain.Chain
    joint_order: list[str] = field(default_factory=list)  # its joint names
    # Per joint of joint_order, the fkref joint (or mimic joint) whose value it takes.
    joint_sources: list[str] = field(default_factory=list)
    # fkref link -> (its link in forward_kinematics' result, the frame a SerialChain to it
    # ends at); None for a link it has no frame for whose pose is the identity (MJCF's
    # world body: the frame its poses are in).
    links: dict[str, tuple[str, str] | None] = field(default_factory=dict)
    # (4, 4) left-multiplied onto its poses: SDFormat's model frame -> the root link's frame.
    root_inverse: np.ndarray | None = None
    # Per link: its SerialChain (None when no joint moves it), the chain's joints as
    # indices into joint_order, and M with J_fkref = J_kinpy @ M; built on first use.
    serial: dict[str, tuple[Any, np.ndarray, np.ndarray]] = field(default_factory=dict)

    @property
    def link_order(self) -> list[str]:
        """The fkref links it provides, in fkref's order."""
        return list(self.links)

    def _link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        """Every link's pose in the root link's (MJCF: the world's) frame, per pose."""
        out = {name: np.empty((batch_size, 4, 4)) for name in self.links}
        columns = [(name, values[source][:, 0]) for name, source in zip(self.joint_order, self.joint_sources)]
        keys = [(link, None if key is None else key[0]) for link, key in self.links.items()]
        chain = self.chain
        for b in range(batch_size):
            th = {name: float(column[b]) for name, column in columns}
            poses = chain.forward_kinematics(th)
            for link, key in keys:
                out[link][b] = np.eye(4) if key is None else poses[key].matrix()
        if self.root_inverse is not None:
            out = {link: self.root_inverse @ T for link, T in out.items()}
        return out

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        return compose_floating_base(self.robot, values, self._link_poses(values, batch_size))

    def _serial_chains(self) -> dict[str, tuple[Any, np.ndarray, np.ndarray]]:
        if not self.serial:
            from kinpy.chain import SerialChain

            index: dict[str, int] = {}
            for i, name in enumerate(self.joint_order):
                index.setdefault(name, i)
            fkref_name = dict(zip(self.joint_order, self.joint_sources))
            root = self.chain._root.name
            for link, key in self.links.items():
                serial, joints = None, []
                if key is not None and key[1] != root:
                    serial = SerialChain(self.chain, key[1])
                    joints = serial.get_joint_parameter_names()
                M = column_map(self.robot, {fkref_name.get(n, n): i for i, n in enumerate(joints)}, len(joints))
                self.serial[link] = (serial if joints else None, np.array([index[n] for n in joints], dtype=int), M)
        return self.serial

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        if frame != "world_aligned":
            raise ValueError(f"kinpy computes Jacobians in the root frame's axes only, not {frame!r}")
        th = np.zeros((batch_size, len(self.joint_order)))
        for i, source in enumerate(self.joint_sources):
            th[:, i] = values[source][:, 0]
        out = {}
        for link, (serial, idx, M) in self._serial_chains().items():
            J = np.zeros((batch_size, 6, len(idx)))
            if serial is not None:
                for b in range(batch_size):
                    J[b] = serial.jacobian(list(th[b, idx]))
            out[link] = J @ M
        if self.root_inverse is not None:  # rows from the model frame's axes into the root link's
            R = self.root_inverse[:3, :3]
            out = {link: np.concatenate([R @ J[:, :3], R @ J[:, 3:]], axis=1) for link, J in out.items()}
        if not self.robot.floating_base:
            return out
        positions = {link: T[:, :3, 3] for link, T in self._link_poses(values, batch_size).items()}
        return compose_floating_base_jacobians(self.robot, values, out, positions)


def _mjcf_frame(chain: Any, body: str) -> Any:
    """The frame kinpy's ``build_serial_chain_from_mjcf`` resolves a body to (mjcf.py,
    ``_resolve_body_serial_frame_name``): the body's own frame ``<body>_frame``, holding
    its pose before its joints move it, then down its joints' frames to the last (whose
    link is ``<body>_child``, ``<body>_child_child`` ... : the body as its joints move it)."""
    frame = chain.find_frame(body + "_frame")
    if frame is None:
        return None
    while len(frame.children) == 1 and frame.children[0].joint.joint_type != "fixed":
        frame = frame.children[0]
    return frame


# Deeper paths get no Jacobian: every link's serial-chain Jacobian costs O(depth^2) in
# Python per pose (1.4 s per pose on the 241-link edge/deep_chain, 6 minutes a case).
_JACOBIAN_DEPTH_LIMIT = 150


def _depth(robot: Robot) -> int:
    parent = {j.child: j.parent for j in robot.joints}
    deepest = 0
    for link in robot.link_names:
        n = 0
        while link in parent:
            link, n = parent[link], n + 1
        deepest = max(deepest, n)
    return deepest


# MJCF: fkref names an unnamed joint ``joint#ID`` (`fkref.readers.mjcf.reader`); kinpy's Joint names
# it "none". Its world body is no frame there: its poses are in that body's frame.
_UNNAMED_JOINT = re.compile(r"joint#[0-9]+")
_WORLD = "world"  # fkref.readers.mjcf.reader.WORLD


def _mjcf_links(robot: Robot, chain: Any,
                adaptations: list[Adaptation]) -> tuple[dict[str, tuple[str, str] | None], dict[str, str]]:
    """fkref's links of an MJCF model that kinpy has (each body's link as its joints move
    it and that frame, `_mjcf_frame`; the world body the identity, None), and kinpy's name
    of each joint."""
    links: dict[str, tuple[str, str] | None] = {}
    for link in robot.named_links:
        frame = None if link == _WORLD else _mjcf_frame(chain, link)
        if link == _WORLD or frame is not None:
            links[link] = None if frame is None else (frame.link.name, frame.name)
    adaptations += [MJCF_BODY_FRAME, MJCF_WORLD_IDENTITY]
    joints = {name: "none" if _UNNAMED_JOINT.fullmatch(name) else name for name in (*robot.joint_names, *robot.mimics)}
    return links, joints





class KinpyEngine(Engine):
    name = "kinpy"
    formats = ("urdf", "mjcf", "sdf")
    distribution = "kinpy"
    module = "kinpy"
    imports = ("kinpy", "kinpy.chain")
    extra = "kinpy"
    findings = FINDINGS
    # Its random models leave out planar and floating joints (unsupported), missing axes
    # (+z there) and non-unit axes (prismatic not normalized): edge/axes.
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS),
        missing_axes=False, non_unit_axes=False,
    )
    driven = (
        "`build_chain_from_urdf`, `build_chain_from_mjcf(model_dir=...)`, `build_chain_from_sdf`, "
        "`Chain.forward_kinematics` per pose; Jacobians: a `SerialChain` per link, `SerialChain.jacobian` per pose"
    )
    adapts = (
        "mimic joints driven by the adapter (Jacobian columns folded), floating base composed (Jacobians too); MJCF: "
        "each body read after its joints (its `<body>_child` link), the world body the identity; SDFormat: poses and "
        "Jacobian rows re-expressed in the root link's frame"
    )
    jacobians = (
        "world_aligned: a `SerialChain` per link, `SerialChain.jacobian` (root axes, at the link origin); columns "
        "mapped from its joint names, mimic columns folded, floating base composed"
    )

    def notes(self, robot: Robot) -> list[str]:
        long_prismatic = [
            j.name for j in robot.joints
            if j.type is JointType.PRISMATIC and j.axis_written is not None
            and abs(math.sqrt(sum(v * v for v in j.axis_written)) - 1) > 1e-9
        ]
        lacking = [j.name for j in robot.joints if j.type in _UNSUPPORTED]
        notes = []
        if robot.format == "urdf":
            missing_axis = [j.name for j in robot.joints if j.type.has_axis and j.axis_written is None]
            if missing_axis:
                notes.append(f"reads the missing <axis> of {names(missing_axis)} as +z, not the specification's +x")
        if long_prismatic:
            notes.append(f"moves prismatic joints by q * axis, not normalized: {names(long_prismatic)}")
        if robot.format == "urdf":
            notes += ignored_mimics(robot)
            if not robot.joints:
                notes.append("crashes on a URDF with no joint at all")
        elif robot.format == "mjcf":
            facts = mjcf_features(robot)
            if facts["ref"]:
                notes.append(f"ignores the ref of {names(facts['ref'])}: moves by qpos, not qpos - ref")
            if facts["pos"]:
                notes.append(f"puts the bodies of {names(facts['pos'])} at their joint's pos")
            if facts["several"]:
                notes.append(f"compounds the pos of several joints in one body ({names(facts['several'])})")
            if facts["unnamed_bodies"]:
                notes.append(f"fails on unnamed bodies ({names(facts['unnamed_bodies'])})")
            if len(facts["unnamed_joints"]) > 1:
                notes.append(f"gives the unnamed joints {names(facts['unnamed_joints'])} one value ('none')")
            if len(facts["trees"]) > 1:
                notes.append(f"reads only the first body of <worldbody>, not {names(facts['trees'][1:])}")
            notes.append("reads no <default> classes, no orientation but quat, no <frame>, no joint without type=")
        elif robot.format == "sdf":
            notes += sdf_notes(robot)
        if lacking:
            notes.append(f"does not support planar, floating or ball joints ({names(lacking)})")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> KinpyModel:
        require_joint_types(robot, self.name, _UNSUPPORTED)
        import kinpy

        try:
            if source.format == "mjcf":  # includes and assets relative to the file's directory
                model_dir = os.path.dirname(source.path) if source.path else ""
                chain = kinpy.build_chain_from_mjcf(source.text, model_dir=model_dir)
            elif source.format == "sdf":
                chain = kinpy.build_chain_from_sdf(source.text)
            else:
                chain = kinpy.build_chain_from_urdf(source.text)
            frames = list(chain)
            joint_order = list(chain.get_joint_parameter_names())
            root_pose = chain.forward_kinematics(dict.fromkeys(joint_order, 0.0))[chain._root.link.name].matrix()
        except Exception as exc:  # noqa: BLE001 - its parsers raise many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        adaptations: list[Adaptation] = []
        root_inverse = None
        if source.format == "mjcf":
            links, joint_names = _mjcf_links(robot, chain, adaptations)
        else:
            in_chain = {frame.link.name for frame in frames}
            links = {link: (link, link + "_frame") for link in robot.named_links if link in in_chain}
            joint_names = {name: name for name in (*robot.joint_names, *robot.mimics)}
            if source.format == "sdf":
                root_inverse = np.linalg.inv(root_pose)
                adaptations.append(SDF_ROOT_FRAME)
        by_kinpy_name: dict[str, list[str]] = {}
        for name in (*robot.joint_names, *robot.mimics):
            by_kinpy_name.setdefault(joint_names[name], []).append(name)
        unknown = [n for n in joint_order if n not in by_kinpy_name]
        if unknown:
            raise LoadFailed(f"kinpy chain has joints fkref does not know: {names(unknown)}")
        sources = [by_kinpy_name[n][0] for n in joint_order]
        if robot.mimics:
            adaptations.append(MIMIC_DRIVEN)
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_COMPOSED)
        if any(name in robot.mimics for name in sources):
            adaptations.append(MIMIC_COLUMNS_FOLDED)
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_JACOBIAN_COMPOSED)
        depth = _depth(robot)
        missing = {link: "no link of that name in the chain" for link in robot.named_links if link not in links}
        return KinpyModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            chain=chain,
            joint_order=joint_order,
            joint_sources=sources,
            links=links,
            root_inverse=root_inverse,
            jacobian_frames=("world_aligned",) if depth <= _JACOBIAN_DEPTH_LIMIT else (),
            not_computed={} if depth <= _JACOBIAN_DEPTH_LIMIT else {
                "jacobian": f"kinpy: not computed on a path of {depth} links (its Jacobian is O(depth^2) Python "
                            f"per link: 1.4 s per pose on edge/deep_chain; the adapter stops at "
                            f"{_JACOBIAN_DEPTH_LIMIT})"},
        )
