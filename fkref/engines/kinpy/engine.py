"""`KinpyEngine`: what kinpy is to fkref (its formats, findings, notes on a model) and
which loader reads a model (`fkref.engines.kinpy.urdf`, `.sdf`, `.mjcf`). How it is
driven is told in `fkref.engines.kinpy`."""

from __future__ import annotations

import math

from fkref.engines.base import PLANAR_AND_FLOATING, Engine, Support, ignored_mimics, names
from fkref.engines.kinpy.common import KinpyModel
from fkref.engines.kinpy.findings import FINDINGS
from fkref.engines.kinpy.mjcf import load_mjcf
from fkref.engines.kinpy.sdf import load_sdf
from fkref.engines.kinpy.urdf import load_urdf
from fkref.engines.urdf_parser_py_sdf import sdf_notes
from fkref.model.elements import JointType
from fkref.readers.mjcf.reader import mjcf_features
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["KinpyEngine"]


class KinpyEngine(Engine):
    name = "kinpy"
    formats = ("urdf", "mjcf", "sdf")
    distribution = "kinpy"
    module = "kinpy"
    imports = ("kinpy", "kinpy.chain")
    extra = "kinpy"
    findings = FINDINGS.corpus
    findings_outside_corpus = FINDINGS.outside_corpus
    rules = FINDINGS.rules
    # Its random models leave out planar and floating joints (unsupported), missing axes
    # (+z there) and non-unit axes (prismatic not normalized): edge/axes.
    support = Support(lacks=PLANAR_AND_FLOATING, missing_axes=False, non_unit_axes=False)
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
        notes += self.support.notes(robot, self.formats)
        return notes

    def load(self, robot: Robot, source: ModelSource) -> KinpyModel:
        self.support.check(robot, self.name)
        if source.format == "mjcf":
            return load_mjcf(robot, source)
        if source.format == "sdf":
            return load_sdf(robot, source)
        return load_urdf(robot, source)
