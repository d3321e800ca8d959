"""What every format's loader shares: `PybulletModel` (the loaded body, driven and read),
PyBullet's joint types, its printed output captured (`captured_output`), a file loaded
behind the crash probe (`load_file`), the joints read back (`joint_infos`,
`check_joints`), and `finish`, which makes the `PybulletModel` of a loaded body."""

from __future__ import annotations

import contextlib
import os
import re
import signal
import subprocess
import sys
import tempfile
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fkref.engines.base import (
    MIMIC_COLUMNS_FOLDED,
    Adaptation,
    EngineModel,
    LoadFailed,
    Unsupported,
    column_map,
    names,
    one_line,
)
from fkref.model.elements import JointType
from fkref.model.joints import JOINT_KINDS
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import make_transform, quat_wxyz_to_matrix

__all__ = [
    "BASE_FROM_INERTIAL", "FILE_CRASH_PROBED", "FIXED", "FLOATING_BASE_RESET", "JACOBIAN_BASE_COLUMNS",
    "JACOBIAN_BASE_COLUMNS_DROPPED", "JACOBIAN_FROM_BASE_FRAME", "JACOBIAN_POINT", "KINDS", "LINK_FRAMES_FROM_COM",
    "MAX_LINKS", "PRISMATIC", "REVOLUTE", "PybulletModel", "captured_output", "check_joints", "check_size",
    "finish", "joint_infos", "load_file", "pose",
]

# getJointInfo's jointType values (pybullet.JOINT_*), without importing pybullet.
REVOLUTE, PRISMATIC, _SPHERICAL, FIXED = 0, 1, 2, 4
KINDS = {JointType.REVOLUTE: REVOLUTE, JointType.CONTINUOUS: REVOLUTE, JointType.PRISMATIC: PRISMATIC}


# A body's state message holds fewer than this many PyBullet links (the URDF's links but
# the root): PhysicsServerCommandProcessor fails every state request beyond it.
MAX_LINKS = 128  # MAX_DEGREE_OF_FREEDOM, examples/SharedMemory/SharedMemoryCommands.h
# How long the throw-away subprocess may take to load a file (`_crash_probe`).
_PROBE_TIMEOUT = 300.0


# calculateJacobian (processCalculateJacobianCommand) builds an inverse-dynamics tree with
# the base's centre of mass at the identity (btMultiBodyTreeCreator: "compute inverse
# dynamics in body-fixed frame") and gives it no base coordinates (left 0): its
# Jacobians are in the base's centre-of-mass axes, whatever the base pose.
JACOBIAN_FROM_BASE_FRAME = Adaptation(
    "jacobian_from_base_com_frame",
    "calculateJacobian's rows rotated from the base's centre-of-mass axes (where it puts its world) to fkref's world",
)
# Its tree's body origins are the joint pivots (m_dVector: pivot to centre of mass), so
# its localPosition is measured from the URDF link origin, in the centre-of-mass frame's
# axes (the base's from its centre of mass): not from the centre of mass its link poses use.
JACOBIAN_POINT = Adaptation(
    "jacobian_point_from_pivot",
    "calculateJacobian's localPosition given from the link's joint pivot (the URDF link origin: 0), the base's "
    "from its centre of mass",
)
# A floating base's 6 columns come first: angular then linear velocity of the base's
# centre of mass (its tree's floating joint: u[0:3] angular, u[3:6] linear velocity),
# both in the base's centre-of-mass axes.
JACOBIAN_BASE_COLUMNS = Adaptation(
    "jacobian_base_columns",
    "calculateJacobian's base columns (angular then linear velocity of the base's centre of mass, in its axes) "
    "mapped to the root origin's linear and angular velocity in world axes",
)
# An SDFormat body floats (its root has mass) and so may an MJCF top-level body without
# joints, though no fkref joint moves their base: its 6 columns are left out.
JACOBIAN_BASE_COLUMNS_DROPPED = Adaptation(
    "jacobian_base_columns_dropped",
    "calculateJacobian's 6 base columns dropped: PyBullet's base floats (it has mass), the model's does not",
)

LINK_FRAMES_FROM_COM = Adaptation(
    "link_frames_from_com",
    "link frames composed in float64 from PyBullet's centre-of-mass "
    "poses and local inertial frames (its own worldLinkFrame entries are float32)",
)
BASE_FROM_INERTIAL = Adaptation(
    "base_from_inertial",
    "base frame converted from PyBullet's base centre of mass with the base's local inertial pose",
)
FLOATING_BASE_RESET = Adaptation(
    "floating_base_reset",
    "floating base set with resetBasePositionAndOrientation (centre of mass "
    "placed so that the root frame takes the pose)",
)
# MJCF and SDFormat.
FILE_CRASH_PROBED = Adaptation(
    "import_crash_probed",
    "the file loaded once by a throw-away subprocess first (PyBullet's MJCF and SDFormat importers crash on some "
    "valid files)",
)


@contextlib.contextmanager
def captured_output() -> Iterator[list[str]]:
    """What C code prints on file descriptors 1 and 2 meanwhile (PyBullet's importer
    reports its errors and warnings there, not in the exception): the list gets it."""
    out: list[str] = []
    sys.stdout.flush()
    sys.stderr.flush()
    with tempfile.TemporaryFile(mode="w+b") as sink:
        saved = [os.dup(1), os.dup(2)]
        try:
            os.dup2(sink.fileno(), 1)
            os.dup2(sink.fileno(), 2)
            yield out
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            sink.seek(0)
            out.append(sink.read().decode("utf-8", "replace"))


_MESSAGE = re.compile(r"b3(Error|Warning)\[[^\]]*\]:\s*")


def _importer_errors(printed: str) -> str:
    """The MJCF and SDFormat importers' ``b3Error`` messages, condensed to one line."""
    pieces = _MESSAGE.split(printed)
    # pieces: text before the first message, then (kind, text) pairs
    errors = [" ".join(text.split()) for kind, text in zip(pieces[1::2], pieces[2::2]) if kind == "Error"]
    return one_line(" ".join(e for e in errors if e))


def pose(position: Any, quat_xyzw: Any) -> np.ndarray:
    x, y, z, w = quat_xyzw
    return make_transform(quat_wxyz_to_matrix(np.array([w, x, y, z])), np.asarray(position, dtype=np.float64))


def _matrix_to_quat_xyzw(R: np.ndarray) -> tuple[float, float, float, float]:
    from fkref.spatial import matrix_to_quat_wxyz

    w, x, y, z = matrix_to_quat_wxyz(R)
    return float(x), float(y), float(z), float(w)


@dataclass
class PybulletModel(EngineModel):
    client: Any = None  # pybullet_utils.bullet_client.BulletClient, private to this model
    body: int = -1  # -1: no PyBullet body (an MJCF model of the world body alone)
    # (fkref joint, PyBullet joint index, what is subtracted from its value: MJCF's ref),
    # in PyBullet's joint order.
    slots: list[tuple[str, int, float]] = field(default_factory=list)
    link_indices: dict[str, int] = field(default_factory=dict)  # fkref link -> PyBullet link index, -1 the base
    fixed_links: dict[str, np.ndarray] = field(default_factory=dict)  # fkref links PyBullet has not: constant poses
    base_inertial: np.ndarray = field(default_factory=lambda: np.eye(4))  # T_base_com of PyBullet's base
    # The base's centre of mass in fkref's frame when no fkref joint drives the base.
    base_com: np.ndarray = field(default_factory=lambda: np.eye(4))
    com_to_link: np.ndarray = field(default_factory=lambda: np.eye(4)[None])  # (1 + links, 4, 4): T_link_com^-1
    relative_to_base: bool = True  # poses in the base frame (a fixed URDF root, SDFormat), else PyBullet's world
    base_joint: str | None = None  # the fkref floating joint PyBullet's base stands for
    # calculateJacobian's columns (floating base first, then `slots`) -> fkref's (`column_map`)
    columns: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    base_dofs: int = 0  # calculateJacobian's base columns: 6 for a floating body, else 0

    def _set_base(self, v: np.ndarray) -> None:
        T_world_base = make_transform(quat_wxyz_to_matrix(v[3:7]), v[:3])
        T_world_com = T_world_base @ self.base_inertial
        self.client.resetBasePositionAndOrientation(
            self.body, T_world_com[:3, 3].tolist(), _matrix_to_quat_xyzw(T_world_com[:3, :3])
        )

    def _pybullet_links(self) -> list[int]:
        return [index for index in self.link_indices.values() if index >= 0]

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        out = {link: np.broadcast_to(T, (batch_size, 4, 4)).copy() for link, T in self.fixed_links.items()}
        if self.body < 0:
            return out
        c, body = self.client, self.body
        indices = self._pybullet_links()
        n = 1 + len(indices)  # the base, then the links
        position = np.empty((batch_size, n, 3))
        quat_xyzw = np.empty((batch_size, n, 4))
        for b in range(batch_size):
            if self.base_joint:
                self._set_base(values[self.base_joint][b])
            for name, index, offset in self.slots:
                c.resetJointState(body, index, float(values[name][b, 0]) - offset)
            position[b, 0], quat_xyzw[b, 0] = c.getBasePositionAndOrientation(body)
            if indices:
                for k, state in enumerate(c.getLinkStates(body, indices, computeForwardKinematics=True), 1):
                    position[b, k], quat_xyzw[b, k] = state[0], state[1]  # centre of mass, float64
        # T_world_link = T_world_com @ T_link_com^-1, in float64 (PyBullet's own
        # worldLinkFramePosition/Orientation is the same product in float32).
        T_world_com = make_transform(quat_wxyz_to_matrix(quat_xyzw[..., [3, 0, 1, 2]]), position)
        T = T_world_com @ self.com_to_link
        if self.relative_to_base:
            T = _inverse(T[:, :1]) @ T
        column = {index: k for k, index in enumerate(indices, 1)} | {-1: 0}
        out.update({link: T[:, column[index]] for link, index in self.link_indices.items()})
        return out

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        """``calculateJacobian`` per link and pose, in its one frame (world_aligned)."""
        if frame != "world_aligned":
            raise ValueError(f"PyBullet computes Jacobians in world_aligned only, not {frame!r}")
        c, body, robot = self.client, self.body, self.robot
        links = self.link_indices
        # The point is measured from the link's joint pivot, its link origin (0); the
        # base has no pivot: from its centre of mass, so the base frame's origin is given
        # in the base's centre-of-mass frame (`JACOBIAN_POINT`).
        points = {link: [0.0, 0.0, 0.0] for link in links}
        for link, index in links.items():
            if index < 0:
                points[link] = self.com_to_link[0, :3, 3].tolist()
        J = {link: np.empty((batch_size, 6, self.columns.shape[0])) for link in links}
        zeros = [0.0] * len(self.slots)
        for b in range(batch_size):
            q = [float(values[name][b, 0]) - offset for name, _, offset in self.slots]
            for link, index in links.items():
                J[link][b, :3], J[link][b, 3:] = c.calculateJacobian(body, index, points[link], q, zeros, zeros)
        # Its world is the base's centre-of-mass frame (`JACOBIAN_FROM_BASE_FRAME`).
        T_world_com = np.broadcast_to(self.base_com, (batch_size, 4, 4))
        M = np.broadcast_to(self.columns, (batch_size, *self.columns.shape)).copy()
        if self.base_joint:
            v = values[self.base_joint]
            T_world_com = make_transform(quat_wxyz_to_matrix(v[:, 3:7]), v[:, :3]) @ self.base_inertial
            if self.base_dofs:
                # Its base columns, (wx, wy, wz, vx, vy, vz) of the base's centre of mass in
                # its axes, from fkref's (vx, vy, vz, wx, wy, wz) of the base origin in world
                # axes (`JACOBIAN_BASE_COLUMNS`): w_c = R^T w, v_c = R^T (v + w x r), r = com - origin.
                col = robot.velocity_names.index(JOINT_KINDS[JointType.FLOATING].velocity_names(self.base_joint)[0])
                Rt = np.swapaxes(T_world_com[:, :3, :3], -1, -2)
                r = T_world_com[:, :3, 3] - v[:, :3]
                M[:, 0:3, col + 3 : col + 6] = Rt
                M[:, 3:6, col : col + 3] = Rt
                M[:, 3:6, col + 3 : col + 6] = -Rt @ _skew(r)
        R = T_world_com[:, :3, :3]
        out = {link: np.zeros((batch_size, 6, robot.nv)) for link in self.fixed_links}
        for link, Je in J.items():
            Jm = Je @ M
            out[link] = np.concatenate([R @ Jm[:, :3], R @ Jm[:, 3:]], axis=1)
        return out


def _skew(v: np.ndarray) -> np.ndarray:
    """``(B, 3)`` -> ``(B, 3, 3)``: ``skew(v) @ x = v x x``."""
    S = np.zeros(v.shape[:-1] + (3, 3))
    S[..., 0, 1], S[..., 0, 2], S[..., 1, 2] = -v[..., 2], v[..., 1], -v[..., 0]
    return S - np.swapaxes(S, -1, -2)


def _inverse(T: np.ndarray) -> np.ndarray:
    R = np.swapaxes(T[..., :3, :3], -1, -2)
    return make_transform(R, -(R @ T[..., :3, 3:])[..., 0])


_PROBE = "import sys, pybullet\npybullet.connect(pybullet.DIRECT)\ngetattr(pybullet, sys.argv[1])(sys.argv[2])\n"


def _crash_probe(loader: str, path: str) -> str | None:
    """Why ``pybullet.<loader>(path)`` kills a process (a signal, or no end within
    `_PROBE_TIMEOUT`), from a throw-away ``python -c``; None when it returns."""
    try:
        done = subprocess.run([sys.executable, "-c", _PROBE, loader, path], stdin=subprocess.DEVNULL,
                              capture_output=True, timeout=_PROBE_TIMEOUT, check=False)
    except subprocess.TimeoutExpired:
        return f"{loader} did not finish within {_PROBE_TIMEOUT:g} s"
    if done.returncode >= 0:
        return None
    try:
        name = signal.Signals(-done.returncode).name
    except ValueError:
        name = f"signal {-done.returncode}"
    said = done.stderr.decode("utf-8", "replace")
    what = " ".join(said[said.rfind("terminate called"):].split()) if "terminate called" in said else ""
    return f"{loader} crashed the process ({name}{': ' + what if what else ''})"


def load_file(client: Any, pybullet: Any, source: ModelSource, loader: str, tmp: str) -> tuple[tuple[int, ...], str]:
    """``loader`` (loadMJCF, loadSDF) on the file's own path (its meshes are relative to
    it), or on a temporary copy of its text when it has none or it is no regular file
    (standard input, ``<(cmd)``: a pipe can be read once); its bodies and what it printed.
    Raises `LoadFailed` on a crash or an error."""
    path = source.path
    if path is None or not os.path.isfile(path):
        path = os.path.join(tmp, "model.sdf" if loader == "loadSDF" else "model.xml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(source.text)
    return _load_path(client, pybullet, path, loader)


def _load_path(client: Any, pybullet: Any, path: str, loader: str) -> tuple[tuple[int, ...], str]:
    crashed = _crash_probe(loader, path)
    if crashed is not None:
        raise LoadFailed(f"PyBullet's {crashed}")
    with captured_output() as printed:
        try:
            bodies = tuple(getattr(client, loader)(path))
            error = None
        except pybullet.error as exc:
            error = str(exc)
    if error is not None:
        raise LoadFailed(f"{error} {_importer_errors(printed[0])}".strip())
    return bodies, printed[0]


def joint_infos(client: Any, body: int) -> list[tuple[int, str, int, str]]:
    """Each PyBullet joint: index, joint name, type, its child link's name."""
    out = []
    for index in range(client.getNumJoints(body)):
        info = client.getJointInfo(body, index)
        out.append((index, info[1].decode("utf-8"), info[2], info[12].decode("utf-8")))
    return out


def check_size(client: Any, body: int) -> None:
    if client.getNumJoints(body) >= MAX_LINKS:
        raise Unsupported(
            f"PyBullet cannot report the state of a body with 128 links or more (MAX_DEGREE_OF_FREEDOM): "
            f"this one has {client.getNumJoints(body)} below the root"
        )


def finish(
    robot: Robot, client: Any, body: int, slots: list[tuple[str, int, float]], link_indices: dict[str, int],
    adaptations: list[Adaptation], *, relative_to_base: bool, base_joint: str | None,
    fixed_links: dict[str, np.ndarray] | None = None, base_com: np.ndarray | None = None,
) -> PybulletModel:
    """The model of a loaded body: inertial frames read back, Jacobian columns mapped."""
    fixed_links = fixed_links or {}
    missing = {
        link: "no PyBullet link of that name"
        for link in robot.named_links
        if link not in link_indices and link not in fixed_links
    }
    link_indices = {link: link_indices[link] for link in robot.link_names if link in link_indices}
    dyn = client.getDynamicsInfo(body, -1)
    base_inertial = pose(dyn[3], dyn[4])
    inertials = [base_inertial]
    indices = [index for index in link_indices.values() if index >= 0]
    if indices:
        for state in client.getLinkStates(body, indices):
            inertials.append(pose(state[2], state[3]))  # localInertialFramePosition/Orientation
    com_to_link = _inverse(np.array(inertials))
    if base_com is None:
        base_com = base_inertial
    jacobian_frames: tuple[str, ...] = ()
    base_dofs = 0
    if slots:  # calculateJacobian refuses a body without a moving joint ("[numDof] needs to be positive")
        zeros = [0.0] * len(slots)
        with captured_output():  # its first call builds the inverse-dynamics tree, which prints warnings
            linear, _ = client.calculateJacobian(body, -1, [0.0, 0.0, 0.0], zeros, zeros, zeros)
        # 6 base columns first where the body is floating: not where the root is
        # massless (a "world" link without <inertial> is), which makes it fixed.
        base_dofs = len(linear[0]) - len(slots)
        jacobian_frames = ("world_aligned",)
        adaptations += [JACOBIAN_FROM_BASE_FRAME, JACOBIAN_POINT]
        if base_dofs and base_joint:
            adaptations.append(JACOBIAN_BASE_COLUMNS)
        elif base_dofs:
            adaptations.append(JACOBIAN_BASE_COLUMNS_DROPPED)
        if robot.mimics:
            adaptations.append(MIMIC_COLUMNS_FOLDED)
    columns = column_map(robot, {name: base_dofs + k for k, (name, _, _) in enumerate(slots)}, base_dofs + len(slots))
    return PybulletModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=missing,
        client=client,
        body=body,
        slots=slots,
        link_indices=link_indices,
        fixed_links=fixed_links,
        base_inertial=base_inertial,
        base_com=base_com,
        com_to_link=com_to_link,
        relative_to_base=relative_to_base,
        base_joint=base_joint,
        columns=columns,
        base_dofs=base_dofs,
        jacobian_frames=jacobian_frames,
        not_computed={} if jacobian_frames else {
            "jacobian": "pybullet: calculateJacobian refuses a body without a moving joint"},
    )


def check_joints(robot: Robot, found: dict[str, tuple[int, int]], unknown: list[str], skip: set[str],
                  why: str) -> list[tuple[str, int, float]]:
    """The slots of fkref's moving joints (``found``: fkref joint -> PyBullet index and
    type), in PyBullet's order; `LoadFailed` where PyBullet lacks one or has another."""
    if unknown:
        raise LoadFailed(f"PyBullet has moving joints fkref does not know: {names(sorted(unknown))}")
    moving = [j for j in robot.joints if j.type is not JointType.FIXED and j.name not in skip]
    lacking = [j.name for j in moving if j.name not in found]
    if lacking:
        raise LoadFailed(f"PyBullet built no joint for {names(lacking)}{why}")
    for joint in moving:
        kind = found[joint.name][1]
        if KINDS.get(joint.type) != kind:
            raise LoadFailed(f"PyBullet made {joint.type.value} joint {joint.name!r} of its type {kind}")
    offsets = {j.name: (j.default[0] if j.default and j.type in KINDS else 0.0) for j in moving}
    return sorted(((name, index, offsets[name]) for name, (index, _) in found.items() if name in offsets),
                  key=lambda slot: slot[1])
