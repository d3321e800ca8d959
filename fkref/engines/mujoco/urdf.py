"""URDF: MuJoCo's own importer through ``MjSpec``, fed the URDF as `prepare_urdf` makes it
(geometry stripped, the inertials MuJoCo rejects repaired, fusestatic disabled); a
floating base a free joint added to the root body."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np

from fkref.engines.base import (
    COM_ENTRIES,
    GEOMETRY_STRIPPED,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    Adaptation,
    LoadFailed,
    Unsupported,
    column_map,
    one_line,
    strip_geometry,
)
from fkref.engines.mujoco.common import MujocoModel
from fkref.engines.mujoco.findings import FINDINGS
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["WORLD", "load_urdf", "prepare_urdf"]

_INERTIAL = '<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
_PLANAR_SUFFIXES = ("_TX", "_TY", "_RZ")
WORLD = "world"  # a URDF link of this name is merged into MuJoCo's world body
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
        if name not in links or name == WORLD or carried(name):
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


def _refused_as_written(urdf: str, floating_base: str | None) -> str:
    """MuJoCo's own error on the URDF as written, but for its geometry (meshes are not
    read here; inertias MuJoCo would compute from it are not at stake), or "" when it
    compiles: what a model author meets, said in MuJoCo's words."""
    import mujoco

    root = strip_geometry(urdf)
    for element in root.findall("mujoco"):
        root.remove(element)
    root.append(ET.fromstring('<mujoco><compiler fusestatic="false" discardvisual="true"/></mujoco>'))
    try:
        spec = mujoco.MjSpec.from_string(ET.tostring(root, encoding="unicode"))
        if floating_base:
            spec.worldbody.first_body().add_freejoint(name=floating_base)
        spec.compile()
    except Exception as exc:  # noqa: BLE001 - MuJoCo raises ValueError with the compiler's text
        return f"MuJoCo refuses the file as written: {one_line(exc, 300)}"
    return ""


def load_urdf(robot: Robot, source: ModelSource) -> MujocoModel:
    """The URDF as `prepare_urdf` makes it, through MuJoCo's importer (``MjSpec``)."""
    import mujoco

    urdf = source.text
    if robot.floating_base and robot.root_link == WORLD:
        raise Unsupported(f"root link {WORLD!r} becomes MuJoCo's world body, which cannot take a floating base")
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
    repairs = [*used, *balanced]  # what changed the file's inertials
    refused = _refused_as_written(urdf, robot.floating_base) if repairs else ""
    repairs = [replace(a, refused=refused) for a in repairs] if refused else repairs
    adaptations = [GEOMETRY_STRIPPED, *repairs, FUSESTATIC_DISABLED]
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
        com_entries=() if INERTIAS_REPLACED.name in {a.name for a in adaptations} else COM_ENTRIES,
        model=model,
        data=mujoco.MjData(model),
        slots=slots,
        body_ids=body_ids,
        velocity_map=column_map(robot, engine_columns, model.nv),
        free_joint=free_joint,
    )
