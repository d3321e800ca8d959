"""MuJoCo: URDF through MuJoCo's own importer, body frames from ``mj_kinematics``.

How it is driven, and why:
- visual and collision geometry is stripped before import (meshes referenced through
  ``package://`` fail to load, and FK needs no geometry);
- every link's inertial is replaced by a valid one (unit mass, small diagonal inertia):
  many real URDFs fail MuJoCo's inertia checks, and body frames (``xpos``, ``xquat``)
  do not depend on inertia (``xipos`` does, and is never compared);
- ``<compiler fusestatic="false"/>`` keeps fixed-joint children as bodies, so their
  link frames exist;
- MuJoCo makes mimic joints independent degrees of freedom: the adapter drives them;
- a floating base is a free joint added to the root body through ``MjSpec``
  (quaternion ``w, x, y, z``); a planar joint becomes joints ``NAME_TX``, ``NAME_TY``,
  ``NAME_RZ``.
Not adapted, so reported: a floating joint below the top of the tree is unsupported,
and so is a floating base under a root link named "world" (MuJoCo's world body).
The engine is imported by `MujocoEngine.load` only.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import fkref
from fkref.model import JointType
from fkref.robots.registry import FLOATING_BASE_SUFFIX
from fkref.source import ModelSource
from fkref.spatial import normalize_quaternion

from .base import (
    GEOMETRY_STRIPPED,
    MIMIC_DRIVEN,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Unsupported,
    names,
    one_line,
    strip_geometry,
)
from .findings import Finding, with_floating_base

__all__ = ["MujocoEngine"]

_INERTIAL = '<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
_PLANAR_SUFFIXES = ("_TX", "_TY", "_RZ")
_WORLD = "world"  # a URDF link of this name is merged into MuJoCo's world body


def prepare_urdf(urdf: str) -> str:
    """The URDF as the adapter feeds it to MuJoCo (see the module docstring)."""
    root = strip_geometry(urdf, ("visual", "collision", "inertial"))
    for link in root.iter("link"):
        link.append(ET.fromstring(_INERTIAL))
    for element in root.findall("mujoco"):
        root.remove(element)
    root.append(ET.fromstring('<mujoco><compiler fusestatic="false" discardvisual="true"/></mujoco>'))
    return ET.tostring(root, encoding="unicode")


ADAPTATIONS = [
    GEOMETRY_STRIPPED,
    Adaptation("inertias_replaced", "inertias replaced by valid ones (body frames do not depend on them)"),
    Adaptation("fusestatic_disabled", "fusestatic disabled, so fixed-joint children keep their frames"),
]


_MUJOCO = "mujoco 4.0.1"
FINDINGS = (
    *with_floating_base(
        Finding(
            "mujoco", "edge/floating_inside", "unsupported",
            "a free joint is only allowed at the top of the tree", _MUJOCO, message="free joint can only be used on top level",
        )
    ),
    Finding(
        "mujoco", "edge/floating_then_mimic", "unsupported",
        "a free joint is only allowed at the top of the tree", _MUJOCO, message="free joint can only be used on top level",
    ),
    Finding(
        "mujoco", "ur5_robot" + FLOATING_BASE_SUFFIX, "unsupported",
        "a root link named 'world' becomes MuJoCo's world body, which cannot float", _MUJOCO, message="world body",
    ),
)


@dataclass
class MujocoModel(EngineModel):
    model: Any = None  # mujoco.MjModel
    data: Any = None  # mujoco.MjData
    # (canonical joint name, type, qpos addresses) for every joint the adapter sets.
    slots: list[tuple[str, JointType, list[int]]] = field(default_factory=list)
    body_ids: dict[str, int] = field(default_factory=dict)

    def to_engine(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """Canonical values to ``qpos`` rows, ``(B, model.nq)``."""
        qpos = np.tile(self.model.qpos0, (batch_size, 1))
        for name, kind, adr in self.slots:
            v = values[name]
            if kind is JointType.FLOATING:
                qpos[:, adr[0] : adr[0] + 3] = v[:, :3]
                qpos[:, adr[0] + 3 : adr[0] + 7] = normalize_quaternion(v[:, 3:7])
            else:  # one qpos per coordinate: scalar joints, and planar's TX, TY, RZ
                for k, a in enumerate(adr):
                    qpos[:, a] = v[:, k]
        return qpos

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import mujoco

        qpos = self.to_engine(values, batch_size)
        ids = np.array(list(self.body_ids.values()), dtype=int)
        T = np.zeros((batch_size, len(ids), 4, 4))
        T[:, :, 3, 3] = 1.0
        m, d = self.model, self.data
        for b in range(batch_size):
            d.qpos[:] = qpos[b]
            mujoco.mj_kinematics(m, d)
            T[b, :, :3, :3] = d.xmat[ids].reshape(-1, 3, 3)
            T[b, :, :3, 3] = d.xpos[ids]
        return {name: T[:, i] for i, name in enumerate(self.body_ids)}


class MujocoEngine(Engine):
    name = "mujoco"
    distribution = "mujoco"
    module = "mujoco"
    extra = "mujoco"
    findings = FINDINGS
    # Its random models leave out floating joints: free joints only at the top of the
    # tree (edge/floating_inside).
    random_models = dict(
        joint_types=(JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS, JointType.PLANAR),
    )
    driven = "URDF importer through `MjSpec`, `mj_kinematics`, `xpos`/`xmat`"
    adapts = "geometry stripped, inertias replaced, fusestatic disabled, mimic joints driven by the adapter, floating base as a free joint"

    def notes(self, robot: fkref.Robot) -> list[str]:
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
        return notes

    def load(self, robot: fkref.Robot, source: ModelSource) -> MujocoModel:
        import mujoco

        urdf = source.text
        if robot.floating_base and robot.root_link == _WORLD:
            raise Unsupported(f"root link {_WORLD!r} becomes MuJoCo's world body, which cannot take a floating base")
        adaptations = list(ADAPTATIONS)
        try:
            spec = mujoco.MjSpec.from_string(prepare_urdf(urdf))
            if robot.floating_base:
                root_body = spec.worldbody.first_body()
                root_body.add_freejoint(name=robot.floating_base)
                adaptations.append(Adaptation("floating_base_freejoint", "floating base: a free joint added to the root body"))
            model = spec.compile()
        except Exception as exc:  # noqa: BLE001 - MuJoCo raises ValueError with the compiler's text
            message = one_line(exc)
            if "free joint can only be used on top level" in message:
                raise Unsupported(f"floating joint below the top of the tree: {message}") from None
            raise LoadFailed(message) from None
        types = {j.name: j.type for j in robot.joints}
        if robot.floating_base:
            types[robot.floating_base] = JointType.FLOATING
        driven = list(robot.joint_names)
        if robot.mimics:
            driven += list(robot.mimics)
            adaptations.append(MIMIC_DRIVEN)
        slots = []
        for name in driven:
            kind = types[name]
            mj_names = [name + s for s in _PLANAR_SUFFIXES] if kind is JointType.PLANAR else [name]
            adr = []
            for mj_name in mj_names:
                jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, mj_name)
                if jid < 0:
                    raise LoadFailed(f"MuJoCo model has no joint {mj_name!r}")
                adr.append(int(model.jnt_qposadr[jid]))
            slots.append((name, kind, adr))
        body_ids, missing = {}, {}
        for link in robot.link_names:
            bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, link)
            if bid >= 0:
                body_ids[link] = bid
            else:
                missing[link] = "no MuJoCo body of that name"
        return MujocoModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            model=model,
            data=mujoco.MjData(model),
            slots=slots,
            body_ids=body_ids,
        )
