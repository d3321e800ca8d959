"""Closed-form cases derived by hand, against the reference FK.

Tolerance: CLOSED_FORM (a few float64 operations on values of order 1).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import fkref
from tests.tolerances import CLOSED_FORM


def Rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def assert_pose(T: np.ndarray, R: np.ndarray, p) -> None:
    np.testing.assert_allclose(T[:3, :3], R, atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(T[:3, 3], p, atol=CLOSED_FORM, rtol=0)
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


def chain(joints: list[str], n_links: int) -> fkref.Robot:
    links = "".join(f'<link name="l{i}"/>' for i in range(n_links))
    return fkref.parse_urdf(f'<robot name="t">{links}{"".join(joints)}</robot>', source="chain.urdf")


def joint(name, kind, parent, child, xyz="0 0 0", rpy="0 0 0", axis=None, extra=""):
    axis_xml = "" if axis is None else f'<axis xyz="{axis}"/>'
    limit = '<limit lower="-10" upper="10" effort="1" velocity="1"/>' if kind in ("revolute", "prismatic") else ""
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/>{axis_xml}{limit}{extra}</joint>'
    )


@pytest.mark.parametrize("q1, q2", [(0.0, 0.0), (0.3, -1.1), (math.pi, 0.5), (-2.0, 2.5)])
def test_planar_2r(q1, q2):
    l1, l2 = 0.7, 0.4
    robot = chain(
        [
            joint("j1", "revolute", "l0", "l1", axis="0 0 1"),
            joint("j2", "revolute", "l1", "l2", xyz=f"{l1} 0 0", axis="0 0 1"),
            joint("tip", "fixed", "l2", "l3", xyz=f"{l2} 0 0"),
        ],
        4,
    )
    T = robot.fk({"j1": q1, "j2": q2})
    p_tip = [l1 * math.cos(q1) + l2 * math.cos(q1 + q2), l1 * math.sin(q1) + l2 * math.sin(q1 + q2), 0]
    assert_pose(T["l3"], Rz(q1 + q2), p_tip)
    assert_pose(T["l2"], Rz(q1 + q2), [l1 * math.cos(q1), l1 * math.sin(q1), 0])


def test_planar_3r():
    lengths = (0.5, 0.3, 0.2)
    q = (0.4, -0.9, 1.3)
    robot = chain(
        [
            joint("j1", "continuous", "l0", "l1", axis="0 0 1"),
            joint("j2", "continuous", "l1", "l2", xyz=f"{lengths[0]} 0 0", axis="0 0 1"),
            joint("j3", "continuous", "l2", "l3", xyz=f"{lengths[1]} 0 0", axis="0 0 1"),
            joint("tip", "fixed", "l3", "l4", xyz=f"{lengths[2]} 0 0"),
        ],
        5,
    )
    T = robot.fk(dict(zip(["j1", "j2", "j3"], q)))
    a = np.cumsum(q)
    p = [sum(L * math.cos(t) for L, t in zip(lengths, a)), sum(L * math.sin(t) for L, t in zip(lengths, a)), 0]
    assert_pose(T["l4"], Rz(a[-1]), p)


def test_prismatic_revolute_chain():
    L = 0.6
    robot = chain(
        [
            joint("slide", "prismatic", "l0", "l1", axis="1 0 0"),
            joint("turn", "revolute", "l1", "l2", axis="0 0 1"),
            joint("tip", "fixed", "l2", "l3", xyz=f"{L} 0 0"),
        ],
        4,
    )
    d, q = 1.5, 0.8
    T = robot.fk({"slide": d, "turn": q})
    assert_pose(T["l3"], Rz(q), [d + L * math.cos(q), L * math.sin(q), 0])


def test_floating_base_moves_the_whole_tree():
    robot = chain([joint("j1", "revolute", "l0", "l1", xyz="0 0 1", axis="0 1 0")], 2).with_floating_base()
    assert robot.joint_names == ("root_joint", "j1")
    # Root rotated by 90 degrees about z: quaternion (cos 45, 0, 0, sin 45), at (1, 2, 3).
    h = math.sqrt(0.5)
    q1 = 0.3
    T = robot.fk({"root_joint": [1.0, 2.0, 3.0, h, 0.0, 0.0, h], "j1": q1})
    assert T.frame == "world"
    assert_pose(T["l0"], Rz(math.pi / 2), [1, 2, 3])
    assert_pose(T["l1"], Rz(math.pi / 2) @ Ry(q1), [1, 2, 4])


@pytest.mark.parametrize("scale", [2.0, 1e200, 1e-200])  # squares of 1e+-200 over/underflow
@pytest.mark.parametrize("method", ["plain", "numpy", "fast"])
def test_floating_quaternion_is_normalized(scale, method):
    robot = chain([], 1).with_floating_base()
    T = robot.fk({"root_joint": [0, 0, 0, scale, 0, 0, scale]}, method=method)  # (1, 0, 0, 1)/sqrt2 scaled
    assert_pose(T["l0"], Rz(math.pi / 2), [0, 0, 0])


def test_planar_joint_with_tilted_axis():
    # Normal +y: the basis is the image of (x, y) under the smallest rotation z -> y, a
    # rotation by -90 degrees about x: e1 = +x, e2 = -z (and e1 x e2 = +y, the normal).
    robot = chain([joint("p", "planar", "l0", "l1", xyz="0 0 0.5", axis="0 2 0")], 2)
    x, y, theta = 0.3, -0.2, 0.7
    T = robot.fk({"p": [x, y, theta]})
    assert_pose(T["l1"], Ry(theta), [x, 0, 0.5 - y])


def test_mimic_with_multiplier_and_offset():
    mimic = '<mimic joint="j1" multiplier="2.0" offset="0.5"/>'
    robot = chain(
        [
            joint("j1", "revolute", "l0", "l1", axis="0 0 1"),
            joint("j2", "revolute", "l1", "l2", xyz="1 0 0", axis="0 0 1", extra=mimic),
            joint("j3", "prismatic", "l2", "l3", axis="1 0 0", extra='<mimic joint="j2" multiplier="-1"/>'),
        ],
        4,
    )
    assert robot.joint_names == ("j1",)
    q1 = 0.3
    q2 = 2.0 * q1 + 0.5
    q3 = -q2  # a chain of mimics: j3 follows j2, which follows j1
    T = robot.fk({"j1": q1})
    assert_pose(T["l2"], Rz(q1 + q2), [math.cos(q1), math.sin(q1), 0])
    p3 = np.array([math.cos(q1), math.sin(q1), 0]) + Rz(q1 + q2) @ [q3, 0, 0]
    assert_pose(T["l3"], Rz(q1 + q2), p3)


def test_non_unit_axis_is_normalized():
    robot = chain(
        [
            joint("r", "revolute", "l0", "l1", axis="0 0 3"),
            joint("s", "prismatic", "l1", "l2", axis="0 0 2"),
        ],
        3,
    )
    T = robot.fk({"r": 0.4, "s": 0.25})
    assert_pose(T["l1"], Rz(0.4), [0, 0, 0])
    assert_pose(T["l2"], Rz(0.4), [0, 0, 0.25])  # metres along the unit axis, not 0.5


def test_missing_axis_is_x():
    robot = chain([joint("r", "revolute", "l0", "l1"), joint("s", "prismatic", "l1", "l2")], 3)
    T = robot.fk({"r": 0.9, "s": 0.5})
    assert_pose(T["l1"], Rx(0.9), [0, 0, 0])
    assert_pose(T["l2"], Rx(0.9), [0.5, 0, 0])


@pytest.mark.parametrize(
    "rpy",
    [(0.1, 0.2, 0.3), (0.0, math.pi / 2, 0.0), (0.4, -math.pi / 2, -0.7), (math.pi, 0.0, math.pi / 2)],
)
def test_origin_rpy_is_fixed_axis_roll_pitch_yaw(rpy):
    r, p, y = rpy
    robot = chain([joint("f", "fixed", "l0", "l1", xyz="1 2 3", rpy=f"{r!r} {p!r} {y!r}")], 2)
    assert_pose(robot.fk()["l1"], Rz(y) @ Ry(p) @ Rx(r), [1, 2, 3])


def test_missing_origin_is_identity():
    robot = fkref.parse_urdf(
        '<robot name="t"><link name="a"/><link name="b"/>'
        '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>'
    )
    assert_pose(robot.fk()["b"], np.eye(3), [0, 0, 0])


def test_batched_values_give_batched_poses():
    robot = chain([joint("j1", "revolute", "l0", "l1", xyz="1 0 0", axis="0 0 1")], 2)
    angles = np.array([0.0, 0.5, 1.0])
    T = robot.fk({"j1": angles})
    assert T["l1"].shape == (3, 4, 4)
    assert T.array.shape == (3, 2, 4, 4)
    for i, a in enumerate(angles):
        assert_pose(T["l1"][i], Rz(a), [1, 0, 0])


def test_com_position_from_inertial_origin():
    robot = fkref.parse_urdf(
        '<robot name="t"><link name="a"/><link name="b"><inertial><origin xyz="0.5 0 0"/>'
        '<mass value="1"/></inertial></link>'
        '<joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>'
    )
    com = robot.com_positions({"j": math.pi / 2})
    assert set(com) == {"b"}
    np.testing.assert_allclose(com["b"], [0, 0.5, 0], atol=CLOSED_FORM)
