"""`PytorchKinematicsEngine`: what pytorch-kinematics is to fkref (its formats, findings,
tolerance, notes on a model) and which loader reads a model
(`fkref.engines.pytorch_kinematics.urdf`, `.sdf`, `.mjcf`). How it is driven is told in
`fkref.engines.pytorch_kinematics`."""

from __future__ import annotations

from collections.abc import Mapping

from fkref.engines.base import PLANAR_AND_FLOATING, Engine, Support, ignored_mimics, names
from fkref.engines.pytorch_kinematics.common import SERIAL_DEPTH_LIMIT, PytorchKinematicsModel
from fkref.engines.pytorch_kinematics.findings import FINDINGS
from fkref.engines.pytorch_kinematics.mjcf import load_mjcf
from fkref.engines.pytorch_kinematics.sdf import load_sdf
from fkref.engines.pytorch_kinematics.urdf import load_urdf
from fkref.engines.tolerances import Tolerance
from fkref.engines.urdf_parser_py_sdf import sdf_notes
from fkref.readers.mjcf.reader import mjcf_features
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["PytorchKinematicsEngine"]


def _path(parent: Mapping[str, str], link: str) -> list[str]:
    """The links from the root to ``link``, by the URDF's parent of each link."""
    path = [link]
    while path[-1] in parent:
        path.append(parent[path[-1]])
    return path[::-1]


class PytorchKinematicsEngine(Engine):
    name = "pytorch-kinematics"
    formats = ("urdf", "mjcf", "sdf")
    distribution = "pytorch-kinematics"
    module = "pytorch_kinematics"
    imports = ("torch", "pytorch_kinematics", "pytorch_kinematics.mjcf", "pytorch_kinematics.transforms")
    extra = "pytorch-kinematics"
    findings = FINDINGS.corpus
    findings_outside_corpus = FINDINGS.outside_corpus
    rules = FINDINGS.rules
    # Its joint origins are built in float32 at parse time (even after .to(float64)):
    # measured up to 3e-7 m and 5e-7 rad on example-robot-data; float32 epsilon is 1.2e-7.
    # A float32 rotation (e.g. sin(pi) = -8.7e-8) moves a point 115 m away by 1e-5 m, so
    # the position bound also grows with distance: 1e-6 m per m, 8 float32 epsilons.
    tolerance = Tolerance(
        1e-5, 1e-5, "joint origins built in float32 (eps 1.2e-7): measured up to 5e-7", position_relative=1e-6
    )
    # Its random models leave out planar and floating joints (unsupported) and missing
    # axes (+z there: edge/axes).
    support = Support(lacks=PLANAR_AND_FLOATING, missing_axes=False)
    driven = (
        "`build_chain_from_urdf` (URDF), `build_chain_from_sdf` (SDFormat), `build_chain_from_mjcf`'s steps on MuJoCo's "
        "`MjModel.from_xml_path` (MJCF), `.to(float64)`, batched `forward_kinematics`; Jacobians: a float64 "
        "`SerialChain` per link, batched `SerialChain.jacobian`"
    )
    adapts = (
        "mimic joints driven by the adapter (Jacobian columns folded), floating base composed (Jacobians too); MJCF: "
        "its joint-type map keyed by int (MuJoCo 4); SDFormat: poses re-expressed in the root link's frame"
    )
    jacobians = (
        "world_aligned: a `SerialChain` per link, `SerialChain.jacobian` (root axes, at the link origin); columns "
        "mapped from its joint names, mimic columns folded, floating base composed"
    )

    def notes(self, robot: Robot) -> list[str]:
        notes = []
        if robot.format == "urdf":
            missing_axis = [j.name for j in robot.joints if j.type.has_axis and j.axis_written is None]
            if missing_axis:
                notes.append(f"reads the missing <axis> of {names(missing_axis)} as +z, not the specification's +x")
            notes += ignored_mimics(robot)
            if not robot.joints:
                notes.append("crashes on a URDF with no joint at all")
        elif robot.format == "mjcf":
            facts = mjcf_features(robot)
            if facts["ref"]:
                notes.append(f"ignores the ref of {names(facts['ref'])}: moves by qpos, not qpos - ref")
            if facts["pos"]:
                notes.append(f"moves the bodies of {names(facts['pos'])} and their children by the joint's pos")
            if facts["several"]:
                notes.append(f"does not support several joints in one body ({names(facts['several'])})")
            if len(facts["unnamed_bodies"]) > 1:
                notes.append(f"names the unnamed bodies {names(facts['unnamed_bodies'])} all '': it reports none")
            if len(facts["unnamed_joints"]) > 1:
                notes.append(f"gives the unnamed joints {names(facts['unnamed_joints'])} one parameter, ''")
        elif robot.format == "sdf":
            notes += sdf_notes(robot)
            if any(j.origin.rpy[0] != j.origin.rpy[2] for j in robot.joints):
                notes.append("builds a <pose>'s rotation Rz(roll) Ry(pitch) Rx(yaw): roll and yaw swapped")
        notes += self.support.notes(robot, self.formats)
        notes.append("builds joint origins in float32: expect errors around 1e-7 m")
        parent = {j.child: j.parent for j in robot.joints}
        depth = max((len(_path(parent, link)) for link in robot.link_names), default=0)
        if depth > SERIAL_DEPTH_LIMIT:
            notes.append(f"computes no Jacobian here: a path of {depth} links is too deep for its SerialChain")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> PytorchKinematicsModel:
        self.support.check(robot, self.name)
        if source.format == "mjcf":
            return load_mjcf(robot, source)
        if source.format == "sdf":
            return load_sdf(robot, source)
        return load_urdf(robot, source)
