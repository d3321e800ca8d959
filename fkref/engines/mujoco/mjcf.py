"""MJCF: the file as MuJoCo compiles it, unchanged (fkref's values are its qpos); ball
joints' angular velocity mapped to the joint frame (`BALL_VELOCITY`)."""

from __future__ import annotations

from typing import Any

from fkref.engines.base import COM_ENTRIES, Adaptation, LoadFailed, column_map, one_line
from fkref.engines.mujoco.common import MujocoModel
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["BALL_VELOCITY", "MJCF_QPOS", "load_mjcf"]

MJCF_QPOS = Adaptation("mjcf_qpos", "MJCF compiled as written; fkref's values are MuJoCo's qpos")
BALL_VELOCITY = Adaptation(
    "ball_velocity_mapped",
    "ball and free joints' angular velocity columns (child axes in MuJoCo) rotated to the joint frame: J @ R(q)^T",
)


def _mjcf_id(model: Any, kind: Any, name: str, prefix: str) -> int:
    """MuJoCo's id of a body or joint fkref names ``name``: by name, or fkref's name of
    an unnamed one, ``PREFIX#ID`` (`fkref.readers.mjcf.reader`); -1 when there is none."""
    import mujoco

    i = mujoco.mj_name2id(model, kind, name)
    if i >= 0:
        return int(i)
    head, _, number = name.partition("#")
    return int(number) if head == prefix and number.isdigit() else -1


def load_mjcf(robot: Robot, source: ModelSource) -> MujocoModel:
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
