"""The SDFormat parser kinpy and pytorch-kinematics both carry (a copy of
urdf_parser_py's ``sdf.py``, with each its own ``sdf.py`` chain builder): what it fails to
load, found once for both, and what its reader does with a model, in plain words
(`sdf_notes`)."""

from __future__ import annotations

from fkref.engines.base import names
from fkref.engines.findings import Finding, each
from fkref.model.elements import JointType
from fkref.robot import Robot

__all__ = ["sdf_load_failures", "sdf_notes"]


def sdf_load_failures(engine: str, seen_with: str) -> tuple[Finding, ...]:
    """The corpus's SDFormat models its parser (or the chain builder after it) rejects."""
    return (
        *each(
            engine, seen_with, "load_failed", "SDFormat: its parser requires an <inertial> (with <inertia>) in "
            "every link: the specification makes both optional (a link without weighs 1 kg); urdf_parser_py/sdf.py: "
            "Element('inertial', Inertial) required", "Required element not set in XML: inertia",
            ("edge/drake_sdf_include", "edge/drake_sdf_include_part", "edge/drake_sdf_subnormal",
             "edge/pybullet_sdf_inertial_without_inertia", "edge/sdf_axis_expressed_in", "edge/sdf_closed_loop",
             "edge/sdf_include", "edge/sdf_include_part", "edge/sdf_joint_pose", "edge/sdf_nested",
             "edge/sdf_quat_not_unit", "edge/sdf_relative_to", "edge/sdf_v14_axis_model_frame",
             "edge/sdf_v16_use_parent_model_frame"),
        ),
        *each(
            engine, seen_with, "load_failed", "SDFormat 1.9: a <pose rotation_format=\"quat_xyzw\"> (seven numbers) "
            "is an AssertionError: its parser reads every <pose> as six numbers, x y z roll pitch yaw, no attribute "
            "read (so @degrees is ignored too)", "Invalid vector length", ("edge/pybullet_sdf_pose_formats",),
        ),
        *each(
            engine, seen_with, "load_failed", "SDFormat: its parser requires <mesh><filename> (URDF's element) where "
            "SDFormat's mesh has <uri>", "Required element not set in XML: filename",
            ("sdf/cassie_reduced", "sdf/cassie_v2"),
        ),
        *each(
            engine, seen_with, "load_failed", "SDFormat: its parser requires an <axis> of every joint, fixed ones "
            "too; the specification requires none of a fixed joint", "Required element not set in XML: axis",
            ("edge/kinpy_sdf_fixed_joint",),
        ),
        *each(
            engine, seen_with, "load_failed", "SDFormat: a continuous joint is a KeyError (sdf.py's JOINT_TYPE_MAP "
            "has revolute, prismatic and fixed); continuous is an SDFormat joint type", "KeyError: 'continuous'",
            ("edge/kinpy_sdf_continuous",),
        ),
        *each(
            engine, seen_with, "load_failed", "SDFormat: nested models are not read (its parser knows the top "
            "model's <link> and <joint> only), so a joint to a nested model's link is a KeyError",
            "KeyError: 'arm::upper'", ("edge/kinpy_sdf_nested",),
        ),
        *each(
            engine, seen_with, "load_failed", "SDFormat: a joint whose parent is 'world' is a KeyError (the parent "
            "is looked up among the links)", "KeyError: 'world'", ("edge/kinpy_sdf_world_joint",),
        ),
        *each(
            engine, seen_with, "load_failed", "SDFormat: a model in a <world> is not read (its parser knows "
            "<sdf><model> only: 'Unknown tag world', then sdf.model is None)",
            "'NoneType' object has no attribute 'link_map'", ("edge/sdf_world_joint",),
        ),
    )


def sdf_notes(robot: Robot) -> list[str]:
    """What its SDFormat reader does with ``robot``, read off fkref's model of it (`fkref.readers.sdf.reader`:
    a joint with a <pose> leads into the auxiliary link ``<joint>#frame``)."""
    posed = [j.name for j in robot.joints if robot.link(j.child).auxiliary]
    notes = []
    if posed:
        notes.append(f"ignores the <pose> of the joints {names(posed)}: their frames are their children's")
    continuous = [j.name for j in robot.joints if j.type is JointType.CONTINUOUS]
    if continuous:
        notes.append(f"fails on continuous joints ({names(continuous)})")
    nested = [link for link in robot.named_links if "::" in link]
    if nested:
        notes.append(f"reads no nested models (their links {names(nested)})")
    if robot.root_link == "world":
        notes.append("fails on a joint to the world")
    notes.append("ignores @relative_to, @expressed_in, <use_parent_model_frame> and 1.4's model-frame axes")
    return notes
