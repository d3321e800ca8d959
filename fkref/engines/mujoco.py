"""MuJoCo: URDF through MuJoCo's own importer, body frames from ``mj_kinematics``,
Jacobians from ``mj_jacBody``, the centre of mass from ``subtree_com`` and
``mj_jacSubtreeCom``.

How it is driven, and why:
- visual and collision geometry is stripped before import (meshes referenced through
  ``package://`` fail to load, and FK needs no geometry);
- the URDF's inertials are kept (the centre of mass is compared), changed only where
  MuJoCo's compiler rejects them, each change an adaptation that keeps every mass and
  centre-of-mass offset the URDF gives: an inertia tensor with an eigenvalue below
  ``mjEPS`` (1e-14; zero, or negative by rounding or by mistake, in many real URDFs) has those
  eigenvalues raised to 1e-12 kg m^2; MuJoCo's ``balanceinertia`` makes tensors that
  break A + B >= C isotropic; a moving body (one with a joint) needs mass and
  principal inertias of at least ``mjMINVAL`` (1e-15), itself or through a static
  descendant, so a massless moving link gets 1e-12 kg (and 1e-12 kg m^2) at its
  origin, which moves the centre of mass by at most 1e-12 kg times a lever arm over
  the robot's mass. Should MuJoCo still reject the inertials, they are all replaced by
  valid ones (unit mass, as before COM was compared) and no centre of mass is
  compared. Body frames (``xpos``, ``xquat``) do not depend on inertia;
- ``<compiler fusestatic="false"/>`` keeps fixed-joint children as bodies, so their
  link frames exist;
- MuJoCo makes mimic joints independent degrees of freedom: the adapter drives them,
  and folds their Jacobian columns into their masters' (`column_map`);
- a floating base is a free joint added to the root body through ``MjSpec``
  (quaternion ``w, x, y, z``; its velocity is the root origin's linear velocity in world
  axes and the angular velocity in the body's axes, rotated to world axes for fkref's
  columns); a planar joint becomes joints ``NAME_TX``, ``NAME_TY``, ``NAME_RZ`` (slides
  along the plane basis, then the hinge: fkref's ``NAME:x``, ``NAME:y``, ``NAME:theta``);
- Jacobians: ``mj_jacBody`` after ``mj_kinematics`` and ``mj_comPos``, per pose and per
  body: ``"world_aligned"`` only (MuJoCo's Jacobians are of a point, in world axes);
  the centre of mass is ``subtree_com`` of the world body, its Jacobian
  ``mj_jacSubtreeCom`` of the world body (every body).
Not adapted, so reported: a floating joint below the top of the tree is unsupported,
and so is a floating base under a root link named "world" (MuJoCo's world body); the
inertial of a link named "world" lands on the world body, counted at the origin.
The engine is imported by `MujocoEngine.load` only.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    COM_ENTRIES,
    GEOMETRY_STRIPPED,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    Unsupported,
    column_map,
    names,
    one_line,
    strip_geometry,
)
from fkref.engines.findings import load_findings
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import normalize_quaternion, quat_wxyz_to_matrix

__all__ = ["MujocoEngine", "prepare_urdf"]

_INERTIAL = '<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
_PLANAR_SUFFIXES = ("_TX", "_TY", "_RZ")
_WORLD = "world"  # a URDF link of this name is merged into MuJoCo's world body
_INERTIA_KEYS = ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")

# MuJoCo's compiler limits (user_model.cc, user_objects.cc, user_util.cc): a moving body
# needs mass and principal inertias >= mjMINVAL (itself or a static descendant); a full
# inertia tensor needs eigenvalues >= mjEPS = 1e-14. Below _EIG_REJECTED (a margin for
# the two eigen-solvers' rounding) an eigenvalue is raised to _EIG_FLOOR.
_MINVAL = 1e-15
_EIG_REJECTED = 1e-13
_EIG_FLOOR = 1e-12  # [kg m^2]
_TINY_MASS = 1e-12  # [kg], for a massless moving link
_TINY_INERTIA = 1e-12  # [kg m^2]

FINDINGS = load_findings(Path(__file__).with_suffix(".findings.toml"), "mujoco")
_FREE_JOINT_INSIDE = FINDINGS["FREE_JOINT_INSIDE"].message  # MuJoCo's compiler error for it

FUSESTATIC_DISABLED = Adaptation("fusestatic_disabled", "fusestatic disabled, so fixed-joint children keep their frames")
INERTIA_EIGENVALUES_RAISED = Adaptation(
    "inertia_eigenvalues_raised",
    f"inertia tensors MuJoCo rejects (an eigenvalue below 1e-14) get those eigenvalues raised to {_EIG_FLOOR:g} kg m^2 "
    "(masses and centres of mass kept)",
)
INERTIA_BALANCED = Adaptation(
    "balanceinertia", "MuJoCo's balanceinertia: inertia tensors breaking A + B >= C made isotropic (masses and centres "
    "of mass kept)",
)
MASSLESS_MOVING_WEIGHTED = Adaptation(
    "massless_moving_links_weighted",
    f"moving links without mass or inertia, which MuJoCo rejects, get {_TINY_MASS:g} kg and {_TINY_INERTIA:g} kg m^2 "
    "(centre of mass moved by at most that mass times a lever arm over the robot's mass)",
)
INERTIAS_REPLACED = Adaptation(
    "inertias_replaced",
    "inertias replaced by valid ones, as MuJoCo rejects the URDF's (body frames do not depend on them; "
    "no centre of mass compared)",
)
FREE_JOINT_VELOCITY = Adaptation(
    "free_joint_velocity_mapped",
    "free joint's angular velocity columns (body axes in MuJoCo) rotated to world axes: J = J_mujoco @ diag(I, R_root^T)",
)


MJCF_QPOS = Adaptation("mjcf_qpos", "MJCF compiled as written; fkref's values are MuJoCo's qpos")
BALL_VELOCITY = Adaptation(
    "ball_velocity_mapped",
    "ball and free joints' angular velocity columns (child axes in MuJoCo) rotated to the joint frame: J @ R(q)^T",
)


class _Unfixable(Exception):
    """The URDF's inertials are not in a form the adapter repairs (e.g. no ``<mass>``)."""


def _number(element: ET.Element | None, attribute: str) -> float:
    text = None if element is None else element.get(attribute)
    if text is None:
        raise _Unfixable(f"no {attribute}")
    try:
        return float(text)
    except ValueError:
        raise _Unfixable(f"{attribute}={text!r}") from None


def _fix_inertials(root: ET.Element, floating_root: str | None) -> tuple[list[Adaptation], dict[str, np.ndarray]]:
    """Make the URDF's inertials acceptable to MuJoCo's compiler, in place (module
    docstring): the adaptations applied, and each defined tensor's eigenvalues as MuJoCo
    will get them (ascending; to tell afterwards which ones ``balanceinertia`` changed)."""
    links = {link.get("name", ""): link for link in root.findall("link")}
    moving, static_children = set(), {name: [] for name in links}  # type: ignore[var-annotated]
    for joint in root.findall("joint"):
        parent, child = joint.find("parent"), joint.find("child")
        if parent is None or child is None:
            continue
        if joint.get("type") == "fixed":
            static_children.setdefault(parent.get("link", ""), []).append(child.get("link", ""))
        else:
            moving.add(child.get("link", ""))
    if floating_root is not None:
        moving.add(floating_root)
    used: list[Adaptation] = []
    eigenvalues: dict[str, np.ndarray] = {}
    valid: dict[str, bool] = {}
    for name, link in links.items():
        inertial = link.find("inertial")
        if inertial is None:
            valid[name] = False
            continue
        mass = _number(inertial.find("mass"), "value")
        if mass < 0:  # MuJoCo rejects it, and no small change makes it a mass
            raise _Unfixable(f"link {name!r}: mass {mass}")
        tensor_element = inertial.find("inertia")
        ixx, iyy, izz, ixy, ixz, iyz = (_number(tensor_element, k) for k in _INERTIA_KEYS)
        tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        if not tensor.any():  # MuJoCo's URDF importer: an all-zero tensor is undefined, principal inertias 0
            eig = np.zeros(3)
        else:
            eig, vectors = np.linalg.eigh(tensor)
            if eig[0] < _EIG_REJECTED:
                eig = np.maximum(eig, _EIG_FLOOR)
                tensor = (vectors * eig) @ vectors.T
                for key, value in zip(_INERTIA_KEYS, (tensor[0, 0], tensor[1, 1], tensor[2, 2],
                                                      tensor[0, 1], tensor[0, 2], tensor[1, 2])):
                    tensor_element.set(key, repr(float(value)))  # type: ignore[union-attr]
                if INERTIA_EIGENVALUES_RAISED not in used:
                    used.append(INERTIA_EIGENVALUES_RAISED)
            eigenvalues[name] = eig
        valid[name] = mass >= _MINVAL and bool(eig.min() >= _MINVAL)

    def carried(name: str) -> bool:  # MuJoCo's CheckBodyMassInertia: the body or a static descendant
        stack = [name]
        while stack:
            current = stack.pop()
            if valid.get(current, False):
                return True
            stack.extend(static_children.get(current, ()))
        return False

    for name in sorted(moving):
        if name not in links or name == _WORLD or carried(name):
            continue
        link = links[name]
        inertial = link.find("inertial")
        if inertial is None:
            inertial = ET.SubElement(link, "inertial")
            ET.SubElement(inertial, "mass", value="0")
            ET.SubElement(inertial, "inertia", {k: "0" for k in _INERTIA_KEYS})
        mass_element, tensor_element = inertial.find("mass"), inertial.find("inertia")
        if _number(mass_element, "value") < _MINVAL:
            mass_element.set("value", repr(_TINY_MASS))  # type: ignore[union-attr]
        if name not in eigenvalues or eigenvalues[name].min() < _MINVAL:
            for key in _INERTIA_KEYS:
                tensor_element.set(key, repr(_TINY_INERTIA) if key in ("ixx", "iyy", "izz") else "0")  # type: ignore[union-attr]
            eigenvalues[name] = np.full(3, _TINY_INERTIA)
        if MASSLESS_MOVING_WEIGHTED not in used:
            used.append(MASSLESS_MOVING_WEIGHTED)
    return used, eigenvalues


def _prepare(urdf: str, floating_root: str | None, keep_inertials: bool) -> tuple[str, list[Adaptation], dict[str, np.ndarray]]:
    if keep_inertials:
        root = strip_geometry(urdf)
        used, eigenvalues = _fix_inertials(root, floating_root)
    else:
        root = strip_geometry(urdf, ("visual", "collision", "inertial"))
        for link in root.iter("link"):
            link.append(ET.fromstring(_INERTIAL))
        used, eigenvalues = [INERTIAS_REPLACED], {}
    for element in root.findall("mujoco"):
        root.remove(element)
    balance = ' balanceinertia="true"' if keep_inertials else ""
    root.append(ET.fromstring(f'<mujoco><compiler fusestatic="false" discardvisual="true"{balance}/></mujoco>'))
    return ET.tostring(root, encoding="unicode"), used, eigenvalues


def prepare_urdf(urdf: str, floating_root: str | None = None, keep_inertials: bool = True) -> str:
    """The URDF as the adapter feeds it to MuJoCo (see the module docstring);
    ``floating_root`` is the root link when a free joint will be added to it."""
    return _prepare(urdf, floating_root, keep_inertials)[0]


def _balanced(model: Any, eigenvalues: Mapping[str, np.ndarray]) -> bool:
    """Whether ``balanceinertia`` changed any tensor: principal inertias differ from the
    URDF's (ascending both; MuJoCo's eigen-solver agrees to far better than 1e-6)."""
    import mujoco

    for name, eig in eigenvalues.items():
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
        if bid > 0 and not np.allclose(np.sort(model.body_inertia[bid]), eig, rtol=1e-6, atol=1e-15):
            return True
    return False


@dataclass
class MujocoModel(EngineModel):
    model: Any = None  # mujoco.MjModel
    data: Any = None  # mujoco.MjData
    # (canonical joint name, type, qpos addresses) for every joint the adapter sets.
    slots: list[tuple[str, JointType, list[int]]] = field(default_factory=list)
    body_ids: dict[str, int] = field(default_factory=dict)
    # J_fkref = J_mujoco @ velocity_map, but for the free joint's angular columns, which
    # are in the root body's axes: (its first dof, its body, fkref's first column).
    velocity_map: np.ndarray | None = None
    free_joint: tuple[int, int, int] | None = None
    # Ball joints (MJCF): angular velocity in the child's axes in MuJoCo, in the joint
    # frame in fkref: (first dof, first qpos, fkref's first column); R from the quaternion.
    ball_joints: list[tuple[int, int, int]] = field(default_factory=list)

    def to_engine(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        """Canonical values to ``qpos`` rows, ``(B, model.nq)``."""
        qpos = np.tile(self.model.qpos0, (batch_size, 1))
        for name, kind, adr in self.slots:
            v = values[name]
            if kind is JointType.FLOATING:
                qpos[:, adr[0] : adr[0] + 3] = v[:, :3]
                qpos[:, adr[0] + 3 : adr[0] + 7] = normalize_quaternion(v[:, 3:7])
            elif kind is JointType.BALL:
                qpos[:, adr[0] : adr[0] + 4] = normalize_quaternion(v)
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

    def _columns(self, J: np.ndarray, R_root: np.ndarray | None, qpos: np.ndarray) -> np.ndarray:
        """MuJoCo's ``(B, ..., rows, model.nv)`` as fkref's columns ``(B, ..., rows, robot.nv)``."""
        assert self.velocity_map is not None
        out = J @ self.velocity_map
        lead = (1,) * (J.ndim - 3) + (3, 3)
        if self.free_joint is not None and R_root is not None:
            dof, _, col = self.free_joint
            # qvel[dof + 3 : dof + 6] = R^T w_world: J_fkref[:, w] = J_mujoco[:, w_body] @ R^T.
            Rt = np.swapaxes(R_root, -1, -2).reshape((R_root.shape[0],) + lead)
            out[..., col + 3 : col + 6] = J[..., dof + 3 : dof + 6] @ Rt
        for dof, adr, col in self.ball_joints:  # w_child = R(q)^T w_joint
            Rt = np.swapaxes(quat_wxyz_to_matrix(qpos[:, adr : adr + 4]), -1, -2).reshape((qpos.shape[0],) + lead)
            out[..., col : col + 3] = J[..., dof : dof + 3] @ Rt
        return out

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        import mujoco

        if frame not in self.jacobian_frames:
            raise ValueError(f"MuJoCo computes Jacobians in {self.jacobian_frames}, not {frame!r}")
        qpos = self.to_engine(values, batch_size)
        ids = list(self.body_ids.values())
        m, d = self.model, self.data
        J = np.zeros((batch_size, len(ids), 6, m.nv))
        root = self.free_joint[1] if self.free_joint is not None else None
        R_root = np.zeros((batch_size, 3, 3)) if root is not None else None
        for b in range(batch_size):
            d.qpos[:] = qpos[b]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)  # cdof and subtree_com, which mj_jac reads
            for k, bid in enumerate(ids):
                mujoco.mj_jacBody(m, d, J[b, k, :3], J[b, k, 3:], bid)
            if R_root is not None:
                R_root[b] = d.xmat[root].reshape(3, 3)
        out = self._columns(J, R_root, qpos)
        return {name: out[:, i] for i, name in enumerate(self.body_ids)}

    def center_of_mass(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import mujoco

        qpos = self.to_engine(values, batch_size)
        m, d = self.model, self.data
        com = np.zeros((batch_size, 3))
        J = np.zeros((batch_size, 3, m.nv))
        root = self.free_joint[1] if self.free_joint is not None else None
        R_root = np.zeros((batch_size, 3, 3)) if root is not None else None
        for b in range(batch_size):
            d.qpos[:] = qpos[b]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            com[b] = d.subtree_com[0]  # the world body's subtree: every body
            mujoco.mj_jacSubtreeCom(m, d, J[b], 0)
            if R_root is not None:
                R_root[b] = d.xmat[root].reshape(3, 3)
        out = {"com": com, "com_jacobian": self._columns(J, R_root, qpos)}
        return {key: out[key] for key in self.com_entries}


def _mjcf_id(model: Any, kind: Any, name: str, prefix: str) -> int:
    """MuJoCo's id of a body or joint fkref names ``name``: by name, or fkref's name of
    an unnamed one, ``PREFIX#ID`` (`fkref.readers.mjcf.reader`); -1 when there is none."""
    import mujoco

    i = mujoco.mj_name2id(model, kind, name)
    if i >= 0:
        return int(i)
    head, _, number = name.partition("#")
    return int(number) if head == prefix and number.isdigit() else -1


def _load_mjcf(robot: Robot, source: ModelSource) -> MujocoModel:
    """An MJCF file as MuJoCo compiles it, unchanged: fkref's values are its qpos."""
    import mujoco

    try:  # from its path when it has one: includes and assets are relative to it
        model = mujoco.MjModel.from_xml_path(source.path) if source.path else mujoco.MjModel.from_xml_string(source.text)
    except Exception as exc:  # noqa: BLE001 - MuJoCo raises ValueError with the compiler's text
        raise LoadFailed(one_line(exc)) from None
    kinds = {c.name: c.type for c in robot.coordinates}
    slots, engine_columns, rotated = [], {}, []
    columns = {name: i for i, name in enumerate(robot.velocity_names)}
    for name in robot.joint_names:
        jid = _mjcf_id(model, mujoco.mjtObj.mjOBJ_JOINT, name, "joint")
        if jid < 0 or jid >= model.njnt:
            raise LoadFailed(f"MuJoCo model has no joint {name!r}")
        kind, adr, dof = kinds[name], int(model.jnt_qposadr[jid]), int(model.jnt_dofadr[jid])
        velocity_names = kind.kind.velocity_names(name)
        for k, velocity in enumerate(velocity_names):
            engine_columns[velocity] = dof + k
        if kind is JointType.BALL:  # angular velocity in the child's axes
            rotated.append((dof, adr, columns[velocity_names[0]]))
        elif kind is JointType.FLOATING:  # linear in world axes, as fkref's; angular in the body's
            rotated.append((dof + 3, adr + 3, columns[velocity_names[3]]))
        slots.append((name, kind, [adr + k for k in range(kind.nq)]))
    body_ids, missing = {}, {}
    for link in robot.named_links:
        bid = _mjcf_id(model, mujoco.mjtObj.mjOBJ_BODY, link, "body")
        if 0 <= bid < model.nbody:
            body_ids[link] = bid
        else:
            missing[link] = "no MuJoCo body of that name"
    adaptations = [MJCF_QPOS] + ([BALL_VELOCITY] if rotated else [])
    geometric = [w for w in robot.warnings if w.code == "mass_from_geometry"]
    not_computed = {"com": "MuJoCo takes the mass of bodies without <inertial> from their geoms, which fkref does not "
                           "read"} if geometric else {}
    return MujocoModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=missing,
        jacobian_frames=("world_aligned",),
        com_entries=() if geometric else COM_ENTRIES,
        not_computed=not_computed,
        model=model,
        data=mujoco.MjData(model),
        slots=slots,
        body_ids=body_ids,
        velocity_map=column_map(robot, engine_columns, model.nv),
        ball_joints=rotated,
    )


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
    support = Support(misreads=(JointType.FLOATING,))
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
        if any(link.name == _WORLD and link.mass for link in robot.links):
            notes.append(f"puts the inertial of link {_WORLD!r} on its world body, at the origin (its centre of mass is off)")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> MujocoModel:
        if source.format == "mjcf":
            return _load_mjcf(robot, source)
        import mujoco

        urdf = source.text
        if robot.floating_base and robot.root_link == _WORLD:
            raise Unsupported(f"root link {_WORLD!r} becomes MuJoCo's world body, which cannot take a floating base")
        floating_root = robot.root_link if robot.floating_base else None

        def compile_(keep_inertials: bool) -> tuple[Any, list[Adaptation], dict[str, np.ndarray]]:
            text, used, eigenvalues = _prepare(urdf, floating_root, keep_inertials)
            spec = mujoco.MjSpec.from_string(text)
            if robot.floating_base:
                spec.worldbody.first_body().add_freejoint(name=robot.floating_base)
            return spec.compile(), used, eigenvalues

        try:
            try:
                model, used, eigenvalues = compile_(keep_inertials=True)
            except Exception as exc:  # MuJoCo raises ValueError with the compiler's text
                if _FREE_JOINT_INSIDE in one_line(exc):
                    raise
                # Inertials the adapter does not repair: replaced, as the adapter loaded every
                # model before it compared centres of mass (so whatever loaded then loads now).
                model, used, eigenvalues = compile_(keep_inertials=False)
        except Exception as exc:  # noqa: BLE001
            message = one_line(exc)
            if _FREE_JOINT_INSIDE in message:
                raise Unsupported(f"floating joint below the top of the tree: {message}") from None
            raise LoadFailed(message) from None
        balanced = [INERTIA_BALANCED] if eigenvalues and _balanced(model, eigenvalues) else []
        adaptations = [GEOMETRY_STRIPPED, *used, *balanced, FUSESTATIC_DISABLED]
        if robot.floating_base:
            adaptations.append(Adaptation("floating_base_freejoint", "floating base: a free joint added to the root body"))
        types = {j.name: j.type for j in robot.joints}
        if robot.floating_base:
            types[robot.floating_base] = JointType.FLOATING
        driven = list(robot.joint_names)
        if robot.mimics:
            driven += list(robot.mimics)
            adaptations.append(MIMIC_DRIVEN)
        slots = []
        engine_columns: dict[str, int] = {}  # fkref velocity name (or mimic joint) -> MuJoCo dof
        free_joint = None
        fkref_columns = {name: i for i, name in enumerate(robot.velocity_names)}
        for name in driven:
            kind = types[name]
            mj_names = [name + s for s in _PLANAR_SUFFIXES] if kind is JointType.PLANAR else [name]
            # fkref's velocity coordinates of each MuJoCo joint, in order (a mimic joint: its own name).
            velocity_names = [name] if name in robot.mimics else list(kind.kind.velocity_names(name))
            adr = []
            for i, mj_name in enumerate(mj_names):
                jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, mj_name)
                if jid < 0:
                    raise LoadFailed(f"MuJoCo model has no joint {mj_name!r}")
                adr.append(int(model.jnt_qposadr[jid]))
                dof = int(model.jnt_dofadr[jid])
                if kind is JointType.FLOATING:
                    free_joint = (dof, int(model.jnt_bodyid[jid]), fkref_columns[velocity_names[0]])
                    for k in range(3):  # linear velocity of the body origin, world axes: as fkref's
                        engine_columns[velocity_names[k]] = dof + k
                elif kind is JointType.PLANAR:
                    engine_columns[velocity_names[i]] = dof
                else:
                    engine_columns[velocity_names[0]] = dof
            slots.append((name, kind, adr))
        body_ids, missing = {}, {}
        for link in robot.link_names:
            bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, link)
            if bid >= 0:
                body_ids[link] = bid
            else:
                missing[link] = "no MuJoCo body of that name"
        if robot.mimics:
            adaptations.append(MIMIC_COLUMNS_FOLDED)
        if free_joint is not None:
            adaptations.append(FREE_JOINT_VELOCITY)
        return MujocoModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            jacobian_frames=("world_aligned",),
            com_entries=() if INERTIAS_REPLACED in adaptations else COM_ENTRIES,
            model=model,
            data=mujoco.MjData(model),
            slots=slots,
            body_ids=body_ids,
            velocity_map=column_map(robot, engine_columns, model.nv),
            free_joint=free_joint,
        )
