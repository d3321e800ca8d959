"""The reference Jacobians and centre of mass (fkref.kinematics.jacobian), checked without any engine:
closed forms derived by hand, central finite differences of the FK on SE(3), the
adjoint relations between the three frames, and Hypothesis over random trees (every
joint type, mimics, re-rooted, with and without a floating base, batched).

Finite differences: column k is ``(log(T(q + h e_k) T(q)^-1) - log(T(q - h e_k) T(q)^-1)) / 2h``,
the world (spatial) twist of the link, with ``q +- h e_k`` the velocity coordinate k
mapped to a configuration increment: ``+-h`` on a one-coordinate joint or a planar
coordinate, and for a floating joint ``(p, R) -> (p +- h e_i, R)`` or
``(p, exp(+-h [e_i]) R)`` (a twist in its joint frame, as the convention says); for a
ball joint ``R -> exp(+-h [e_i]) R`` alike. Random trees are URDF's (its six types);
tests/model/test_ball_joint.py reuses these helpers on trees with ball joints.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import cast

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import fkref
from fkref.errors import ConfigurationError, UnknownNameError
from fkref.model.elements import JointType, Link, Origin
from fkref.readers.urdf.reader import URDF_JOINT_TYPES
from fkref.testing.strategies import as_batch, configurations, urdf_models

# -- tolerances -----------------------------------------------------------------------
# Closed forms: a handful of float64 operations on values of order 1, a few ulp each.
CLOSED = 1e-12
# The same quantity computed two ways in float64 (batched vs unbatched, one frame from
# another by an adjoint, the COM Jacobian from link Jacobians) on generated trees of
# <= 6 links, origins <= 1 m per axis, prismatic travel <= 3 m: lever arms <= ~30 m,
# rounding ~1e-14 per entry, far below this.
CONSISTENCY = 1e-10
# Central differences with step H: truncation error h^2/6 |f'''| (f''' ~ lever arm times
# mimic multiplier^3 <= 8, so <= ~2e-11 here), rounding error eps |T| / h ~ 2.2e-16 *
# 30 / 1e-6 ~ 7e-9 (FK poses and their logs are exact to a few ulp of the lever arm).
# H = 1e-6 balances the two near the float64 optimum (eps^(1/3) ~ 6e-6) for these
# magnitudes; 1e-7 leaves an order of magnitude over the rounding estimate (the worst
# seen over 400 random examples was 4e-9), while a
# wrong column (a sign, a frame, a missing mimic term) is off by O(h^0) = O(1).
H = 1e-6
FINITE_DIFFERENCE = 1e-7

FRAMES = ("world_aligned", "local", "world")
models = urdf_models(max_links=6, joint_types=URDF_JOINT_TYPES)
_point = st.tuples(*[st.floats(-1.0, 1.0, allow_nan=False)] * 3)


# -- independent helpers (no fkref.kinematics.jacobian) ------------------------------------------
def hat(w: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def se3_log(T: np.ndarray) -> np.ndarray:
    """``[v; w]`` with ``T = exp([v; w]^)``: the rotation vector, then ``V(w)^-1 t``."""
    w = Rotation.from_matrix(T[:3, :3]).as_rotvec()
    theta = float(np.linalg.norm(w))
    W = hat(w)
    if theta < 1e-4:  # series of (1 - theta sin / (2 (1 - cos))) / theta^2
        c = 1.0 / 12.0 + theta**2 / 720.0
    else:
        c = (1.0 - theta * math.sin(theta) / (2.0 * (1.0 - math.cos(theta)))) / theta**2
    V_inv = np.eye(3) - 0.5 * W + c * W @ W
    return np.concatenate([V_inv @ T[:3, 3], w])


def inverse(T: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return out


def velocity_layout(robot: fkref.Robot) -> list[tuple[str, JointType, int]]:
    """Per velocity coordinate: (joint, its type, index within the joint)."""
    return [(c.name, c.type, i) for c in robot.coordinates for i in range(c.type.nv)]


def turned(quat_wxyz: np.ndarray, i: int, h: float) -> list[float]:
    """The rotation ``exp(h [e_i]) R(quat)``, as a quaternion scalar first."""
    w, x, y, z = quat_wxyz
    R = Rotation.from_rotvec(h * np.eye(3)[i]) * Rotation.from_quat([x, y, z, w])
    x, y, z, w = R.as_quat()
    return [w, x, y, z]


def displaced(robot: fkref.Robot, q: dict, k: int, h: float) -> dict[str, np.ndarray]:
    """The configuration ``q`` moved by ``h`` along velocity coordinate ``k``."""
    full = {n: np.array(v, dtype=np.float64) for n, v in robot.neutral_configuration().items()}
    full.update({n: np.array(v, dtype=np.float64) for n, v in q.items()})
    name, joint_type, i = velocity_layout(robot)[k]
    v = full[name].copy()
    if joint_type is JointType.FLOATING:
        if i < 3:
            v[i] += h  # linear velocity of the child origin in the joint frame
        else:  # angular velocity in the joint frame: R -> exp(h [e]) R
            v[3:] = turned(v[3:], i - 3, h)
    elif joint_type is JointType.BALL:  # angular velocity in the joint frame, as floating's
        v[:] = turned(v, i, h)
    elif v.ndim == 0:
        v = v + h
    else:
        v[i] += h  # planar: its coordinates directly
    full[name] = v
    return full


def fd_world_twists(robot: fkref.Robot, q: dict, link: str, h: float = H) -> np.ndarray:
    """``(6, nv)``: central differences of ``log(T(q') T(q)^-1)``, the link's world twists."""
    nv = len(velocity_layout(robot))
    if nv == 0:
        return np.zeros((6, 0))
    configs = [displaced(robot, q, k, s) for k in range(nv) for s in (h, -h)]
    T = robot.fk(as_batch(cast(list[dict[str, object]], configs)))[link]  # as_batch's dict is invariant
    T0_inv = inverse(robot.fk(q)[link])
    logs = np.array([se3_log(T[j] @ T0_inv) for j in range(2 * nv)])
    return ((logs[0::2] - logs[1::2]) / (2 * h)).T


def world_to_local(J_world: np.ndarray, T: np.ndarray) -> np.ndarray:
    """``Ad(T^-1)``: ``[R^T (v + w x p); R^T w]``."""
    R, p = T[:3, :3], T[:3, 3]
    v, w = J_world[:3], J_world[3:]
    return np.concatenate([R.T @ (v + np.cross(w.T, p).T), R.T @ w])


def world_to_aligned(J_world: np.ndarray, T: np.ndarray, point) -> np.ndarray:
    """The velocity of the world point ``x + R point``: ``v + w x p_point``; and ``w``."""
    p = T[:3, 3] + T[:3, :3] @ np.asarray(point, dtype=np.float64)
    v, w = J_world[:3], J_world[3:]
    return np.concatenate([v + np.cross(w.T, p).T, w])


def expected(robot: fkref.Robot, q: dict, link: str, frame: str, point) -> np.ndarray:
    Jw = fd_world_twists(robot, q, link)
    T = robot.fk(q)[link]
    if frame == "world":
        return Jw
    aligned = world_to_aligned(Jw, T, point)
    if frame == "local":  # the point's velocity and the angular velocity in the link's axes
        R = T[:3, :3]
        return np.vstack([R.T @ aligned[:3], R.T @ aligned[3:]])
    return aligned


def close(a, b, tol: float) -> None:
    np.testing.assert_allclose(a, b, atol=tol, rtol=0)


def chain(body: str) -> fkref.Robot:
    return fkref.parse_urdf(f'<robot name="t">{body}</robot>', source="jac.urdf")


def links(*names: str) -> str:
    return "".join(f'<link name="{n}"/>' for n in names)


def joint(name, jtype, parent, child, xyz="0 0 0", rpy="0 0 0", axis="0 0 1", extra="") -> str:
    limit = '<limit lower="-3" upper="3" effort="1" velocity="1"/>' if jtype in ("revolute", "prismatic") else ""
    return (
        f'<joint name="{name}" type="{jtype}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>{limit}{extra}</joint>'
    )


def two_r(l1: float = 1.0, l2: float = 0.7, mimic: str = "") -> fkref.Robot:
    return chain(
        links("base", "upper", "fore", "tip")
        + joint("j1", "revolute", "base", "upper")
        + joint("j2", "revolute", "upper", "fore", xyz=f"{l1} 0 0", extra=mimic)
        + joint("tip_joint", "fixed", "fore", "tip", xyz=f"{l2} 0 0")
    )


# -- names ----------------------------------------------------------------------------
def test_velocity_names_of_one_coordinate_joints_are_the_joint_names():
    robot = two_r()
    assert robot.velocity_names == robot.joint_names == ("j1", "j2")
    assert robot.nv == 2


def test_velocity_names_of_floating_and_planar_joints():
    robot = chain(
        links("a", "b", "c") + joint("p", "planar", "a", "b") + joint("f", "floating", "b", "c")
    ).with_floating_base()
    assert robot.velocity_names == (
        ("root_joint:vx", "root_joint:vy", "root_joint:vz", "root_joint:wx", "root_joint:wy", "root_joint:wz")
        + ("p:x", "p:y", "p:theta")
        + ("f:vx", "f:vy", "f:vz", "f:wx", "f:wy", "f:wz")
    )
    assert robot.nv == 15 and robot.nq == 17


# -- closed forms ---------------------------------------------------------------------
@pytest.mark.parametrize("q1, q2", [(0.0, 0.0), (0.3, 0.5), (-2.0, 2.9)])
def test_planar_2r_arm(q1, q2):
    l1, l2 = 1.0, 0.7
    robot = two_r(l1, l2)
    q = {"j1": q1, "j2": q2}
    s1, c1, s12, c12 = math.sin(q1), math.cos(q1), math.sin(q1 + q2), math.cos(q1 + q2)
    x, y = l1 * c1 + l2 * c12, l1 * s1 + l2 * s12
    aligned = np.array(
        [[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12], [0, 0], [0, 0], [0, 0], [1, 1]]
    )
    close(robot.jacobian(q, "tip"), aligned, CLOSED)
    # The same tip as a point fixed in the forearm.
    close(robot.jacobian(q, "fore", point=[l2, 0, 0]), aligned, CLOSED)
    # LOCAL: the tip's axes are turned by q1 + q2 about z.
    Rt = np.array([[c12, s12, 0], [-s12, c12, 0], [0, 0, 1]])
    local = np.vstack([Rt @ aligned[:3], Rt @ aligned[3:]])
    close(robot.jacobian(q, "tip", frame="local"), local, CLOSED)
    # WORLD: the velocity of the point at the origin, v - w x p = v + (y, -x, 0) per unit w.
    world = aligned.copy()
    world[0] += y
    world[1] -= x
    close(robot.jacobian(q, "tip", frame="world"), world, CLOSED)
    close(robot.jacobian(q, "tip", frame="world"), robot.jacobian(q, "fore", frame="world", point=[3, -2, 1]), CLOSED)
    # The base does not move; the upper arm moves with j1 only.
    close(robot.jacobian(q, "base"), np.zeros((6, 2)), 0.0)
    close(robot.jacobian(q, "upper")[:, 1], np.zeros(6), 0.0)


def test_prismatic_column_is_its_axis_in_the_world():
    # A revolute joint about z turns a prismatic joint whose origin is tilted.
    robot = chain(
        links("a", "b", "c")
        + joint("r", "revolute", "a", "b")
        + joint("p", "prismatic", "b", "c", xyz="0.5 0 0", rpy="0.4 0 0", axis="0 1 0")
    )
    q1 = 0.8
    Rz = Rotation.from_euler("z", q1).as_matrix()
    Rx = Rotation.from_euler("x", 0.4).as_matrix()
    for d in (0.0, 1.3):
        J = robot.jacobian({"r": q1, "p": d}, "c")
        close(J[:, 1], np.concatenate([Rz @ Rx @ [0, 1, 0], np.zeros(3)]), CLOSED)
        # Sliding moves the link, not its axes: LOCAL is the axis in the link's frame.
        close(robot.jacobian({"r": q1, "p": d}, "c", frame="local")[:, 1], [0, 1, 0, 0, 0, 0], CLOSED)


def test_mimic_adds_to_its_masters_column():
    l1, l2, a = 1.0, 0.7, -1.5
    robot = two_r(l1, l2, mimic=f'<mimic joint="j1" multiplier="{a}" offset="0.2"/>')
    assert robot.velocity_names == ("j1",)
    q1 = 0.4
    q2 = a * q1 + 0.2
    free = two_r(l1, l2)
    for frame in FRAMES:
        J_free = free.jacobian({"j1": q1, "j2": q2}, "tip", frame=frame)
        close(robot.jacobian({"j1": q1}, "tip", frame=frame)[:, 0], J_free[:, 0] + a * J_free[:, 1], CLOSED)


def test_floating_base_blocks():
    robot = two_r().with_floating_base()
    p_base = np.array([0.3, -1.0, 2.0])
    R = Rotation.from_rotvec([0.2, -0.5, 0.9])
    x, y, z, w = R.as_quat()
    q: fkref.Configuration = {"root_joint": [*p_base, w, x, y, z], "j1": 0.4, "j2": -0.3}
    R = R.as_matrix()
    J = robot.jacobian(q, "base")
    close(J, np.hstack([np.eye(6), np.zeros((6, 2))]), CLOSED)  # the joint frame is the world
    Rt = np.kron(np.eye(2), R.T)
    close(robot.jacobian(q, "base", frame="local")[:, :6], Rt, CLOSED)
    # Another link at p: turning the base about w moves it at w x (p - p_base).
    p_tip = robot.fk(q)["tip"][:3, 3]
    block = np.eye(6)
    block[:3, 3:] = -hat(p_tip - p_base)
    close(robot.jacobian(q, "tip")[:, :6], block, CLOSED)
    # The arm's columns are the fixed-base ones rotated into the world.
    J_arm = two_r().jacobian({"j1": 0.4, "j2": -0.3}, "tip")
    close(robot.jacobian(q, "tip")[:, 6:], np.vstack([R @ J_arm[:3], R @ J_arm[3:]]), CLOSED)


def test_floating_joint_in_the_tree_moves_in_its_joint_frame():
    robot = chain(links("a", "b") + joint("f", "floating", "a", "b", xyz="1 2 3", rpy="0.3 -0.2 1.1"))
    R_J = Rotation.from_euler("xyz", [0.3, -0.2, 1.1]).as_matrix()  # URDF rpy: fixed axes x, y, z
    M = Rotation.from_rotvec([0.5, 0.1, -0.4])
    x, y, z, w = M.as_quat()
    q = {"f": [0.2, 0.3, -0.1, w, x, y, z]}
    close(robot.jacobian(q, "b"), np.kron(np.eye(2), R_J), CLOSED)


def test_planar_joint_columns():
    robot = chain(links("a", "b") + joint("p", "planar", "a", "b", xyz="1 0 0", axis="0 0 1"))
    q = {"p": [0.4, -0.2, 0.7]}
    J = robot.jacobian(q, "b", point=[0.5, 0, 0])
    c, s = math.cos(0.7), math.sin(0.7)
    close(J, np.array([[1, 0, -0.5 * s], [0, 1, 0.5 * c], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 1]]), CLOSED)


def test_reversed_edge_has_the_opposite_sign():
    robot = two_r()
    q = {"j1": 0.3, "j2": 0.5}
    rerooted = robot.reroot("tip")
    assert set(rerooted.velocity_names) == {"j1", "j2"}
    # Seen from the tip, the base turns about the tip-side axis the other way.
    J = rerooted.jacobian(q, "base", frame="local")
    J_tip = robot.jacobian(q, "tip", frame="local")
    T_tip_base = inverse(robot.fk(q)["tip"])
    for k, name in enumerate(rerooted.velocity_names):
        # base relative to tip, in base axes: -Ad(T_base_tip) (tip relative to base)
        col = -world_to_local(J_tip[:, [robot.velocity_names.index(name)]], T_tip_base)[:, 0]
        close(J[:, k], col, CLOSED)


# -- errors ---------------------------------------------------------------------------
def test_unknown_link_and_frame_name_what_exists():
    robot = two_r()
    with pytest.raises(UnknownNameError, match="'tip'"):
        robot.jacobian({}, "tipp")
    with pytest.raises(ConfigurationError, match="world_aligned"):
        robot.jacobian({}, "tip", frame="LOCAL_WORLD_ALIGNED")
    with pytest.raises(ConfigurationError, match="point"):
        robot.jacobian({}, "tip", point=[1.0, 2.0])


def test_zero_mass_has_no_center_of_mass():
    robot = two_r()
    assert robot.mass == 0.0
    with pytest.raises(ConfigurationError, match="mass"):
        robot.center_of_mass({})
    with pytest.raises(ConfigurationError, match="mass"):
        robot.center_of_mass_jacobian({})


# -- centre of mass, closed form --------------------------------------------------------
def test_center_of_mass_of_the_2r_arm():
    robot = fkref.parse_urdf(
        '<robot name="t">'
        '<link name="base"/>'
        '<link name="upper"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>'
        '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'
        '<link name="fore"><inertial><origin xyz="0.35 0 0"/><mass value="1"/>'
        '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'
        + joint("j1", "revolute", "base", "upper")
        + joint("j2", "revolute", "upper", "fore", xyz="1 0 0")
        + "</robot>"
    )
    assert robot.mass == 3.0
    q1, q2 = 0.3, 0.5
    s1, c1, s12, c12 = math.sin(q1), math.cos(q1), math.sin(q1 + q2), math.cos(q1 + q2)
    com = (2 * np.array([0.5 * c1, 0.5 * s1, 0]) + np.array([c1 + 0.35 * c12, s1 + 0.35 * s12, 0])) / 3
    close(robot.center_of_mass({"j1": q1, "j2": q2}), com, CLOSED)
    J = np.array([[-(2 * 0.5 * s1 + s1 + 0.35 * s12), -0.35 * s12], [2 * 0.5 * c1 + c1 + 0.35 * c12, 0.35 * c12], [0, 0]]) / 3
    close(robot.center_of_mass_jacobian({"j1": q1, "j2": q2}), J, CLOSED)


# -- properties over random trees --------------------------------------------------------
@st.composite
def robots(draw, floating=True, reroot=True):
    robot = draw(models).robot
    if reroot and draw(st.booleans()):
        robot = robot.reroot(draw(st.sampled_from(robot.link_names)))
    if floating and draw(st.booleans()):
        robot = robot.with_floating_base()
    return robot


@given(data=st.data())
def test_matches_finite_differences(data):
    robot = data.draw(robots())
    q = data.draw(configurations(robot))
    link = data.draw(st.sampled_from(robot.link_names))
    point = data.draw(_point)
    for frame in FRAMES:
        J = robot.jacobian(q, link, frame=frame, point=point)
        assert J.shape == (6, robot.nv) and J.dtype == np.float64
        close(J, expected(robot, q, link, frame, point), FINITE_DIFFERENCE)


@given(data=st.data())
def test_frames_are_related_by_adjoints(data):
    robot = data.draw(robots())
    q = data.draw(configurations(robot))
    link = data.draw(st.sampled_from(robot.link_names))
    point = np.array(data.draw(_point))
    T = robot.fk(q)[link]
    R = T[:3, :3]
    world = robot.jacobian(q, link, frame="world")
    local = robot.jacobian(q, link, frame="local")
    aligned = robot.jacobian(q, link)
    close(local, world_to_local(world, T), CONSISTENCY)
    close(aligned, np.vstack([R @ local[:3], R @ local[3:]]), CONSISTENCY)
    close(aligned, world_to_aligned(world, T, np.zeros(3)), CONSISTENCY)
    # A point: its velocity is the origin's plus w x (R point); "world" does not change.
    shifted = aligned.copy()
    shifted[:3] += np.cross(aligned[3:].T, R @ point).T
    close(robot.jacobian(q, link, point=point), shifted, CONSISTENCY)
    close(robot.jacobian(q, link, frame="world", point=point), world, CONSISTENCY)
    local_at_point = robot.jacobian(q, link, frame="local", point=point)
    close(local_at_point, np.vstack([R.T @ shifted[:3], R.T @ shifted[3:]]), CONSISTENCY)


@given(data=st.data(), batch=st.integers(1, 4))
def test_batched_equals_unbatched(data, batch):
    robot = data.draw(robots())
    configs = [data.draw(configurations(robot)) for _ in range(batch)]
    link = data.draw(st.sampled_from(robot.link_names))
    point = data.draw(_point)
    for frame in FRAMES:
        J = robot.jacobian(as_batch(configs), link, frame=frame, point=point, batch_size=batch)
        assert J.shape == (batch, 6, robot.nv)
        for b, q in enumerate(configs):
            close(J[b], robot.jacobian(q, link, frame=frame, point=point), CONSISTENCY)


@given(data=st.data(), batch=st.integers(1, 4))
def test_every_link_at_once_equals_one_link_at_a_time(data, batch):
    # Robot.jacobians (one FK pass, the compiled assembly) against Robot.jacobian per link.
    robot = data.draw(robots())
    q = as_batch([data.draw(configurations(robot)) for _ in range(batch)])
    for frame in FRAMES:
        every = robot.jacobians(q, frame=frame, batch_size=batch)
        assert set(every) == set(robot.link_names)
        for link, J in every.items():
            assert J.shape == (batch, 6, robot.nv)
            close(J, robot.jacobian(q, link, frame=frame, batch_size=batch), CONSISTENCY)
    some = robot.link_names[-1:]
    assert set(robot.jacobians(q, links=some, batch_size=batch)) == set(some)


@given(data=st.data())
def test_rerooted_jacobian_is_the_relative_twist(data):
    # Rooted at K, link L moves relative to K: in L's axes that is L's local Jacobian
    # minus K's carried to L (the original robot), column by column by name.
    robot = data.draw(models).robot
    q = data.draw(configurations(robot))
    new_root = data.draw(st.sampled_from(robot.link_names))
    link = data.draw(st.sampled_from(robot.link_names))
    rerooted = robot.reroot(new_root)
    poses = robot.fk(q)
    T_L_K = inverse(poses[link]) @ poses[new_root]
    relative = robot.jacobian(q, link, frame="local") - world_to_local(
        robot.jacobian(q, new_root, frame="local"), inverse(T_L_K)
    )
    J = rerooted.jacobian(q, link, frame="local")
    order = [robot.velocity_names.index(name) for name in rerooted.velocity_names]
    close(J, relative[:, order], CONSISTENCY)


@st.composite
def massive_robots(draw):
    """A random robot whose links carry random masses at random points (some none)."""
    robot = draw(robots())
    masses = [draw(st.one_of(st.none(), st.floats(0.1, 10.0))) for _ in robot.links]
    if all(m is None for m in masses):
        masses[0] = 1.0
    new_links = tuple(
        link if m is None else replace(link, mass=m, inertial_origin=Origin(draw(_point), (0.0, 0.0, 0.0)))
        for link, m in zip(robot.links, masses)
    )
    return fkref.Robot(
        robot.name, new_links, robot.joints, source=robot.source, root=robot.root_link, floating_base=robot.floating_base
    )


@given(data=st.data())
def test_center_of_mass_and_its_jacobian(data):
    robot = data.draw(massive_robots())
    q = data.draw(configurations(robot))
    weighed: list[tuple[Link, float, Origin]] = []  # each link with a mass: it, its mass, its centre of mass
    for link in robot.links:
        if link.mass is not None:
            assert link.inertial_origin is not None
            weighed.append((link, link.mass, link.inertial_origin))
    assert robot.mass == pytest.approx(sum(mass for _, mass, _ in weighed), rel=1e-15)
    positions = robot.com_positions(q)
    com = sum(mass * positions[link.name] for link, mass, _ in weighed) / robot.mass
    close(robot.center_of_mass(q), com, CONSISTENCY)
    # The mass-weighted mean of the link Jacobians at each centre.
    J = sum(mass * robot.jacobian(q, link.name, point=centre.xyz)[:3] for link, mass, centre in weighed)
    close(robot.center_of_mass_jacobian(q), J / robot.mass, CONSISTENCY)
    # Finite differences of the centre of mass itself.
    nv = robot.nv
    if nv:
        configs = [displaced(robot, q, k, s) for k in range(nv) for s in (H, -H)]
        c = robot.center_of_mass(as_batch(cast(list[dict[str, object]], configs)))  # as_batch's dict is invariant
        close(robot.center_of_mass_jacobian(q), ((c[0::2] - c[1::2]) / (2 * H)).T, FINITE_DIFFERENCE)


@given(data=st.data(), batch=st.integers(1, 4))
def test_center_of_mass_batched_equals_unbatched(data, batch):
    robot = data.draw(massive_robots())
    configs = [data.draw(configurations(robot)) for _ in range(batch)]
    com = robot.center_of_mass(as_batch(configs), batch_size=batch)
    J = robot.center_of_mass_jacobian(as_batch(configs), batch_size=batch)
    assert com.shape == (batch, 3) and J.shape == (batch, 3, robot.nv)
    for b, q in enumerate(configs):
        close(com[b], robot.center_of_mass(q), CONSISTENCY)
        close(J[b], robot.center_of_mass_jacobian(q), CONSISTENCY)
