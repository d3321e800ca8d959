"""`DrakeEngine`: what Drake is to fkref (its formats, findings, notes on a model) and
which loader reads a model (`fkref.engines.drake.urdf`, `.sdf`, `.mjcf`). How it is
driven is told in `fkref.engines.drake`."""

from __future__ import annotations

from fkref.engines.base import Engine, Support, Unsupported, names
from fkref.engines.drake.common import WORLD, DrakeModel
from fkref.engines.drake.findings import FINDINGS
from fkref.engines.drake.mjcf import load_mjcf
from fkref.engines.drake.sdf import load_sdf
from fkref.engines.drake.urdf import load_urdf
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["DrakeEngine"]


class DrakeEngine(Engine):
    name = "drake"
    distribution = "drake"
    module = "pydrake"
    imports = ("pydrake.multibody.parsing", "pydrake.multibody.plant", "pydrake.multibody.tree", "pydrake.math")
    extra = "drake"
    formats = ("urdf", "mjcf", "sdf")
    findings = FINDINGS.corpus
    rules = FINDINGS.rules
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out floating joints: its URDF parser drops them
    # (edge/floating_inside).
    # Its URDF parser drops floating joints (a finding): left out of its random models.
    support = Support(misreads=(JointType.FLOATING,))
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
    center_of_mass = ("`CalcCenterOfMassPositionInWorld`, `CalcJacobianCenterOfMassTranslationalVelocity`; none for "
                      "MJCF bodies whose mass comes from geoms")

    def notes(self, robot: Robot) -> list[str]:
        mimics = sorted(robot.mimics)
        mimic_on_fixed = [j.name for j in robot.joints if j.mimic is not None and j.type is JointType.FIXED]
        floating = [j.name for j in robot.joints if j.type is JointType.FLOATING]
        balls = [j.name for j in robot.joints if j.type is JointType.BALL]
        notes = []
        if mimic_on_fixed:
            notes.append(f"fails to load a <mimic> on a fixed joint ({names(mimic_on_fixed)})")
        if floating and all(link.name != WORLD for link in robot.links):  # a URDF's: MJCF and SDFormat have world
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
        if robot.floating_base and robot.root_link == WORLD:
            notes.append(f"cannot float a root link named {WORLD!r} (it is Drake's world body)")
        world = next((link for link in robot.links if link.name == WORLD), None)
        if world is not None and world.mass:
            notes.append(f"ignores the <inertial> of link {WORLD!r} (its world body has no mass): its centre of mass "
                         "is off")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> DrakeModel:
        if robot.floating_base and robot.root_link == WORLD:
            raise Unsupported(f"root link {WORLD!r} is Drake's world body, which cannot take a floating base")
        if source.format == "mjcf":
            return load_mjcf(robot, source)
        if source.format == "sdf":
            return load_sdf(robot, source)
        return load_urdf(robot, source)
