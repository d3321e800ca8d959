"""`PybulletEngine`: what PyBullet is to fkref (its formats, findings, notes on a
model), the private client a model gets, and which loader reads a model
(`fkref.engines.pybullet.urdf`, `.sdf`, `.mjcf`). How it is driven is told in
`fkref.engines.pybullet`."""

from __future__ import annotations

import weakref
from typing import Any

from fkref.engines.base import Engine, Support, Unsupported, ignored_mimics, names
from fkref.engines.pybullet.common import KINDS, MAX_LINKS, PybulletModel, captured_output
from fkref.engines.pybullet.findings import FINDINGS
from fkref.engines.pybullet.mjcf import load_mjcf
from fkref.engines.pybullet.sdf import load_sdf
from fkref.engines.pybullet.urdf import load_urdf
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["PybulletEngine"]


def _disconnect(client: Any) -> None:
    """Ends a model's private client (also at exit, before pybullet's module is torn
    down: BulletClient.__del__ then fails on ``except pybullet.error``)."""
    if client._client >= 0:
        client.disconnect()
        client._client = -1


class PybulletEngine(Engine):
    name = "pybullet"
    distribution = "pybullet"
    module = "pybullet"
    imports = ("pybullet", "pybullet_utils.bullet_client")
    extra = "pybullet"
    formats = ("urdf", "mjcf", "sdf")
    findings = FINDINGS.corpus
    rules = FINDINGS.rules
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out floating joints (made fixed: edge/floating_inside),
    # planar joints (cannot be set: edge/planar_tilted) and non-unit axes (prismatic
    # motion not normalized: edge/axes). They have at most 8 links, far below 128.
    support = Support(misreads=(JointType.PLANAR, JointType.FLOATING), non_unit_axes=False)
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
        refs = [j.name for j in robot.joints if j.default and j.type in KINDS and j.default[0] != 0.0]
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
        if len(robot.link_names) > MAX_LINKS:
            notes.append(f"cannot report the state of a body of {len(robot.link_names)} links (at most {MAX_LINKS})")
        notes.append("gives link poses at the centre of mass; the adapter composes the "
                     + ("URDF link frames" if fmt == "urdf" else "link frames"))
        return notes

    def load(self, robot: Robot, source: ModelSource) -> PybulletModel:
        import pybullet
        from pybullet_utils import bullet_client

        loader = {"urdf": load_urdf, "mjcf": load_mjcf, "sdf": load_sdf}.get(source.format)
        if loader is None:
            raise Unsupported(f"pybullet reads {', '.join(self.formats)}, not {source.format}")
        with captured_output():  # it prints a banner on connecting
            client = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
        try:
            model = loader(robot, source, pybullet, client)
        except BaseException:
            _disconnect(client)
            raise
        weakref.finalize(model, _disconnect, client)
        return model
