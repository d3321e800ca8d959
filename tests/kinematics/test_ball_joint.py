"""The ball joint (MJCF's and SDFormat's): a quaternion ``(qw, qx, qy, qz)``, a pure
rotation about the joint frame's origin, angular velocity ``(wx, wy, wz)`` in the joint
frame. URDF has no such type, so every robot here is built as `fkref.Robot` directly:
closed forms, the three FK paths against each other, Jacobians against finite
differences (the helpers of tests/kinematics/test_jacobian.py), recovery from poses, and the
URDF parser's refusal.

Tolerances: CLOSED_FORM, CONSISTENCY, RECOVERY (tests/tolerances.py); the FK paths
agree to SAME_FK; finite differences as tests/kinematics/test_jacobian.py states them.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import fkref
from fkref.errors import ConfigurationError, URDFStructureError, URDFSyntaxError
from fkref.model.elements import Joint, JointType, Limits, Link, Mimic, Origin
from fkref.model.joints import KernelCode
from fkref.readers.urdf.reader import URDF_JOINT_TYPES
from fkref.spatial import make_transform, quat_wxyz_to_matrix
from fkref.testing.strategies import as_batch, configurations, urdf_models
from tests.kinematics.test_jacobian import FINITE_DIFFERENCE, FRAMES, close, expected, hat
from tests.tolerances import CLOSED_FORM, CONSISTENCY, RECOVERY

# The three FK paths on chains of <= 7 links, values of order 1: the same float64
# operations in other orders, a few ulp of lever arms of a few metres.
SAME_FK = 1e-14
METHODS = ("plain", "numpy", "compiled")
ORIGIN = Origin(xyz=(0.4, -1.2, 0.7), rpy=(0.3, -1.1, 2.5))


def ball_robot(origin: Origin = ORIGIN, **joint: object) -> fkref.Robot:
    return fkref.Robot("r", (Link("a"), Link("b")), (Joint("j", JointType.BALL, "a", "b", origin=origin, **joint),))  # type: ignore[arg-type]


def mixed_chain() -> fkref.Robot:
    """Ball joints among every other type, one on a side branch."""
    names = ("base", "l1", "l2", "l3", "l4", "l5", "l6", "side")
    joints = (
        Joint("rev", JointType.REVOLUTE, "base", "l1", Origin((0.1, 0.0, 0.3), (0.0, 0.2, 0.0)),
              axis=(0.0, 0.0, 1.0), limits=Limits(-2.0, 2.0)),
        Joint("ball1", JointType.BALL, "l1", "l2", Origin((0.0, 0.5, 0.0), (0.4, -0.3, 1.0))),
        Joint("slide", JointType.PRISMATIC, "l2", "l3", Origin((0.2, 0.0, 0.1), (0.0, 0.0, 0.7)),
              axis=(0.6, 0.0, 0.8), limits=Limits(-0.5, 1.0)),
        Joint("weld", JointType.FIXED, "l3", "l4", Origin((0.0, -0.3, 0.2), (1.2, 0.0, -0.4))),
        Joint("free", JointType.FLOATING, "l4", "l5", Origin((0.3, 0.3, 0.0), (0.0, 0.9, 0.0))),
        Joint("ball2", JointType.BALL, "l5", "l6", Origin((0.0, 0.0, 0.6), (-0.5, 0.1, 0.2))),
        Joint("ball3", JointType.BALL, "l2", "side", Origin((-0.4, 0.1, 0.0), (0.0, 0.0, -2.0))),
    )
    return fkref.Robot("mixed", tuple(Link(n) for n in names), joints)


def random_quaternions(rng: np.random.Generator, n: int) -> np.ndarray:
    """Unnormalized, of every magnitude the scaled normalization must handle."""
    q = rng.normal(size=(n, 4))
    return q * 10.0 ** rng.uniform(-150, 150, (n, 1))


# -- the table's entry -------------------------------------------------------------------
def test_the_entry_follows_floatings_rotation_part():
    kind = JointType.BALL.kind
    assert (kind.nq, kind.nv, kind.neutral, kind.shape) == (4, 3, (1.0, 0.0, 0.0, 0.0), (4,))
    assert kind.velocity_suffixes == JointType.FLOATING.kind.velocity_suffixes[3:]
    assert not (kind.has_axis or kind.reads_limit or kind.bounded or kind.mimic or kind.periodic)
    assert kind.window is None and kind.kernel is KernelCode.BALL and kind.numpy_step == "generic"
    edges = kind.edge_values(Limits(-1.0, 1.0))
    np.testing.assert_array_equal(edges, np.tile([1.0, 0.0, 0.0, 0.0], (len(edges), 1)))


def test_samples_are_unit_quaternions_uniform_over_so3():
    q = JointType.BALL.kind.sample(Limits(), np.random.default_rng(3), 20000)
    assert q.shape == (20000, 4)
    close(np.linalg.norm(q, axis=-1), 1.0, CLOSED_FORM)
    # Uniform over S^3 (so over SO(3)): E[q q^T] = I / 4; a biased sampler (uniform in a
    # box, or Euler angles) is off by several 0.01. Standard error here ~0.002.
    close(q.T @ q / len(q), np.eye(4) / 4, 0.01)


def test_a_robot_counts_and_names_its_coordinates():
    robot = mixed_chain()
    assert robot.joint_names == ("rev", "ball1", "slide", "free", "ball2", "ball3")
    assert robot.nq == 1 + 4 + 1 + 7 + 4 + 4 and robot.nv == 1 + 3 + 1 + 6 + 3 + 3
    assert robot.velocity_names[1:4] == ("ball1:wx", "ball1:wy", "ball1:wz")
    assert robot.neutral_configuration()["ball2"].tolist() == [1.0, 0.0, 0.0, 0.0]


# -- FK ------------------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
def test_fk_is_the_origin_then_the_quaternions_rotation(method):
    robot = ball_robot()
    q = random_quaternions(np.random.default_rng(0), 50)
    expected_T = ORIGIN.matrix @ make_transform(quat_wxyz_to_matrix(q), np.zeros((50, 3)))
    close(robot.fk({"j": q}, method=method)["b"], expected_T, CLOSED_FORM)
    for quat in q[:5]:  # unbatched too
        close(robot.fk({"j": quat}, method=method)["b"], ORIGIN.matrix @ make_transform(quat_wxyz_to_matrix(quat),
                                                                                         np.zeros(3)), CLOSED_FORM)
    # Neutral: the child's frame is the joint frame; the origin never moves.
    close(robot.fk(method=method)["b"], ORIGIN.matrix, CLOSED_FORM)
    close(robot.fk({"j": q}, method=method)["b"][:, :3, 3], np.tile(ORIGIN.xyz, (50, 1)), CLOSED_FORM)


def test_the_axis_and_limits_mean_nothing():
    q = {"j": random_quaternions(np.random.default_rng(1), 8)}
    plain = ball_robot().fk(q)["b"]
    other = ball_robot(axis=(0.0, 0.6, 0.8), limits=Limits(-0.1, 0.1)).fk(q)["b"]
    np.testing.assert_array_equal(plain, other)


@pytest.mark.parametrize("root", [None, "l3", "l6", "side"])
@pytest.mark.parametrize("floating_base", [False, True])
def test_the_three_fk_paths_agree_on_a_mixed_chain(root, floating_base):
    robot = mixed_chain()
    if root is not None:
        robot = robot.reroot(root)  # ball joints walked backwards: their inverse
    if floating_base:
        robot = robot.with_floating_base()
    q = robot.random_configuration(rng=4, batch_size=64)
    rng = np.random.default_rng(5)
    for name in ("ball1", "ball2", "ball3"):
        q[name] = random_quaternions(rng, 64)
    poses = {method: robot.fk(q, method=method).array for method in METHODS}
    close(poses["numpy"], poses["plain"], SAME_FK)
    close(poses["compiled"], poses["plain"], SAME_FK)


def test_rerooting_keeps_every_relative_pose():
    robot = mixed_chain()
    q = robot.random_configuration(rng=6)
    poses = robot.fk(q)
    rerooted = robot.reroot("l6").fk(q)
    T_l6_inv = np.linalg.inv(poses["l6"])
    for link in robot.link_names:
        close(rerooted[link], T_l6_inv @ poses[link], CONSISTENCY)


def test_a_zero_quaternion_is_the_floating_joints_error():
    robot = ball_robot()
    floating = fkref.Robot("r", (Link("a"), Link("b")), (Joint("j", JointType.FLOATING, "a", "b"),))
    with pytest.raises(ConfigurationError) as floating_error:
        floating.fk({"j": [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0]})
    for method in METHODS:
        with pytest.raises(ConfigurationError) as ball_error:
            robot.fk({"j": [0.0, 0.0, 0.0, 0.0]}, method=method)
        assert str(ball_error.value) == str(floating_error.value)
        assert str(ball_error.value) == ("<string>: joint 'j': quaternion (qw, qx, qy, qz) is zero: "
                                         "it has no rotation (the identity is 1, 0, 0, 0)")
        # One zero row of a batch is enough; tiny ones are not zero.
        with pytest.raises(ConfigurationError, match="is zero"):
            robot.fk({"j": [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]]}, method=method)
        close(robot.fk({"j": [0.0, 1e-300, 0.0, 0.0]}, method=method)["b"],
              ORIGIN.matrix @ make_transform(np.diag([1.0, -1.0, -1.0]), np.zeros(3)), CLOSED_FORM)


def test_ball_joints_neither_mimic_nor_are_mimicked():
    links = tuple(Link(f"l{i}") for i in range(3))
    with pytest.raises(URDFStructureError, match=r"a ball joint cannot mimic \(only revolute, continuous, prismatic"):
        fkref.Robot("t", links, (Joint("m", JointType.REVOLUTE, "l0", "l1", limits=Limits(-1.0, 1.0)),
                                 Joint("f", JointType.BALL, "l1", "l2", mimic=Mimic("m"))))
    with pytest.raises(URDFStructureError, match=r"cannot follow a ball joint \(only revolute, continuous, prismatic"):
        fkref.Robot("t", links, (Joint("m", JointType.BALL, "l0", "l1"),
                                 Joint("f", JointType.REVOLUTE, "l1", "l2", mimic=Mimic("m"))))


# -- URDF has no ball joint ---------------------------------------------------------------
def test_urdf_rejects_a_ball_joint_as_any_unknown_type():
    text = ('<robot name="t"><link name="a"/><link name="b"/><joint name="j" type="ball">'
            '<parent link="a"/><child link="b"/></joint></robot>')
    with pytest.raises(URDFSyntaxError) as error:
        fkref.parse_urdf(text, source="ball.urdf")
    assert str(error.value) == (
        "ball.urdf: <joint name='j'>: unknown joint type 'ball' (existing: 'revolute', 'continuous', "
        "'prismatic', 'fixed', 'floating', 'planar')"
    )
    assert len(URDF_JOINT_TYPES) == 6 and JointType.BALL not in URDF_JOINT_TYPES


# -- Jacobians -------------------------------------------------------------------------------
def test_jacobian_columns_are_the_joint_frames_axes():
    robot = ball_robot()
    R_J = ORIGIN.matrix[:3, :3]
    q = {"j": [0.3, -0.2, 0.9, 0.1]}
    # At the child's origin (the joint frame's): no linear velocity; omega = R_J w.
    close(robot.jacobian(q, "b"), np.vstack([np.zeros((3, 3)), R_J]), CLOSED_FORM)
    # A point of the child moves at w x (R_J R(q) point).
    point = np.array([0.5, -0.1, 0.2])
    r = robot.fk(q)["b"][:3, :3] @ point
    close(robot.jacobian(q, "b", point=point), np.vstack([-hat(r) @ R_J, R_J]), CLOSED_FORM)
    # In the child's axes the angular columns are R(q)^T, whatever the origin.
    R_q = quat_wxyz_to_matrix(np.array(q["j"]))
    close(robot.jacobian(q, "b", frame="local")[3:], R_q.T, CLOSED_FORM)
    assert np.all(robot.jacobian(q, "a") == 0.0)


@st.composite
def ball_robots(draw: st.DrawFn) -> fkref.Robot:
    """A random URDF tree (URDF's types, mimics included) with some joints made ball
    joints (never a mimic or a mimic's master), maybe re-rooted, maybe on a floating base."""
    robot = draw(urdf_models(max_links=6, joint_types=URDF_JOINT_TYPES)).robot
    masters = {m.master for m in robot.mimics.values()}
    free = [i for i, j in enumerate(robot.joints) if j.mimic is None and j.name not in masters]
    chosen = draw(st.lists(st.sampled_from(free), min_size=1, unique=True)) if free else []
    joints = list(robot.joints)
    for i in chosen:
        joints[i] = replace(joints[i], type=JointType.BALL, limits=Limits())
    root = draw(st.sampled_from(robot.link_names)) if draw(st.booleans()) else robot.root_link
    base = "root_joint" if draw(st.booleans()) else None
    return fkref.Robot(robot.name, robot.links, tuple(joints), source=robot.source, root=root, floating_base=base)


@given(data=st.data())
def test_jacobian_matches_finite_differences(data):
    robot = data.draw(ball_robots())
    q = data.draw(configurations(robot))
    link = data.draw(st.sampled_from(robot.link_names))
    point = data.draw(st.tuples(*[st.floats(-1.0, 1.0, allow_nan=False)] * 3))
    for frame in FRAMES:
        J = robot.jacobian(q, link, frame=frame, point=point)
        assert J.shape == (6, robot.nv)
        close(J, expected(robot, q, link, frame, point), FINITE_DIFFERENCE)


@given(data=st.data(), batch=st.integers(1, 3))
def test_every_link_at_once_equals_one_link_at_a_time(data, batch):
    robot = data.draw(ball_robots())
    q = as_batch([data.draw(configurations(robot)) for _ in range(batch)])
    for frame in FRAMES:
        every = robot.jacobians(q, frame=frame, batch_size=batch)
        assert set(every) == set(robot.link_names)
        for link, J in every.items():
            close(J, robot.jacobian(q, link, frame=frame, batch_size=batch), CONSISTENCY)


def test_jacobians_on_the_mixed_chain():
    # The fixed chain of every type, each link, against finite differences and each other.
    for robot in (mixed_chain(), mixed_chain().reroot("l6").with_floating_base()):
        q = {name: np.asarray(v) for name, v in robot.random_configuration(rng=7).items()}
        for frame in FRAMES:
            every = robot.jacobians(q, frame=frame)
            for link in robot.link_names:
                J = robot.jacobian(q, link, frame=frame)
                close(every[link], J, CONSISTENCY)
                close(J, expected(robot, q, link, frame, (0.0, 0.0, 0.0)), FINITE_DIFFERENCE)


# -- back from poses --------------------------------------------------------------------------
def test_generalized_coordinates_recover_the_quaternion_up_to_sign():
    robot = mixed_chain()
    q = robot.random_configuration(rng=8, batch_size=32)
    rng = np.random.default_rng(9)
    for name in ("ball1", "ball2", "ball3"):
        q[name] = random_quaternions(rng, 32)
    poses = robot.fk(q)
    recovered = robot.generalized_coordinates(poses)
    for name in ("ball1", "ball2", "ball3"):
        unit = q[name] / np.max(np.abs(q[name]), axis=-1, keepdims=True)
        unit /= np.linalg.norm(unit, axis=-1, keepdims=True)
        assert np.all(recovered[name][:, 0] >= 0.0)  # the projection's sign: qw >= 0
        close(recovered[name], np.where(unit[:, :1] < 0, -unit, unit), RECOVERY)
    close(robot.fk(recovered).array, poses.array, RECOVERY)
    residuals = robot.constraint_residuals(poses)
    for name in ("ball1", "ball2", "ball3"):
        close(residuals[name].position, 0.0, RECOVERY)
        close(residuals[name].rotation, 0.0, RECOVERY)


def test_a_dislocated_ball_joint_shows_as_a_position_residual():
    robot = ball_robot()
    q = {"j": [0.2, 0.9, -0.3, 0.4]}
    poses = {name: np.array(T) for name, T in robot.fk(q).items()}
    poses["b"][:3, 3] += [0.0, 0.03, -0.04]  # any rotation is a ball joint's; a shift is not
    residual = robot.constraint_residuals(poses)["j"]
    assert residual.position == pytest.approx(0.05, abs=CLOSED_FORM)
    assert residual.rotation == pytest.approx(0.0, abs=RECOVERY)
    recovered = robot.generalized_coordinates(poses)["j"]
    R = Rotation.from_matrix(quat_wxyz_to_matrix(recovered)).as_matrix()
    close(R, quat_wxyz_to_matrix(np.array(q["j"])), RECOVERY)
