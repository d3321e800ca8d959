"""`MujocoEngine`: what MuJoCo is to fkref (its formats, findings, notes on a model) and
which loader reads a model (`fkref.engines.mujoco.urdf`, `.mjcf`). How it is driven is
told in `fkref.engines.mujoco`."""

from __future__ import annotations

from fkref.engines.base import Engine, Support, names
from fkref.engines.mujoco.common import MujocoModel
from fkref.engines.mujoco.findings import FINDINGS
from fkref.engines.mujoco.mjcf import load_mjcf
from fkref.engines.mujoco.urdf import WORLD, load_urdf
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["MujocoEngine"]


class MujocoEngine(Engine):
    name = "mujoco"
    formats = ("urdf", "mjcf")
    distribution = "mujoco"
    module = "mujoco"
    extra = "mujoco"
    findings = FINDINGS.corpus
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out floating joints: free joints only at the top of the
    # tree (edge/floating_inside).
    # ... and centres of mass within 1e-6 m of their link's origin (COM_SAMEFRAME, findings.toml).
    support = Support(misreads=(JointType.FLOATING,), tiny_com_offsets=False)
    driven = "URDF importer through `MjSpec`, `mj_kinematics`, `xpos`/`xmat`; `mj_jacBody`; `subtree_com`, `mj_jacSubtreeCom`"
    adapts = ("geometry stripped, inertias MuJoCo rejects made valid (masses and COM kept), fusestatic disabled, mimic "
              "joints driven by the adapter (Jacobian columns folded), floating base as a free joint (its velocity mapped)")
    jacobians = ("world_aligned: `mj_jacBody` per body (world axes at the body origin); free-joint angular columns "
                 "from the body's axes, planar `_TX/_TY/_RZ` and mimic columns folded")
    center_of_mass = ("`subtree_com[0]`, `mj_jacSubtreeCom(0)` with the URDF's inertials (only what MuJoCo rejects "
                      "repaired: tiny eigenvalues raised, balanceinertia, 1e-12 kg on massless moving links)")

    def notes(self, robot: Robot) -> list[str]:
        if robot.format == "mjcf":  # its own format: read as written
            return []
        mimics = sorted(robot.mimics)
        fixed_children = [j.child for j in robot.joints if j.type is JointType.FIXED]
        floating_inside = [j.name for j in robot.joints if j.type is JointType.FLOATING]
        planar = [j.name for j in robot.joints if j.type is JointType.PLANAR]
        notes = []
        if fixed_children:
            notes.append(f"would fuse {len(fixed_children)} fixed links into their parents by default (fusestatic); "
                         "the adapter keeps them")
        if mimics:
            notes.append(f"makes {len(mimics)} mimic joint(s) independent degrees of freedom ({names(mimics)})")
        if floating_inside:
            notes.append(f"cannot load floating joints below the top of the tree ({names(floating_inside)})")
        if planar:
            notes.append(f"turns planar joints into three joints each ({names(planar)})")
        if any(link.name == WORLD and link.mass for link in robot.links):
            notes.append(f"puts the inertial of link {WORLD!r} on its world body, at the origin (its centre of mass is off)")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> MujocoModel:
        if source.format == "mjcf":
            return load_mjcf(robot, source)
        return load_urdf(robot, source)
