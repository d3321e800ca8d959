"""The table of joint types (fkref.model.joints): each entry consistent with itself, and the
parts of fkref that look it up (parser, mimics, configurations, the three FK paths);
per-joint default values (`Joint.default`, `Coordinate.default`) and auxiliary links.
Types URDF lacks (ball) are built as `fkref.Robot` directly where a test reads URDF.

Tolerance: CLOSED_FORM (a few float64 operations on values of order 1).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fkref
from fkref.errors import ConfigurationError, ModelError, URDFStructureError, URDFSyntaxError
from fkref.kinematics import compiled
from fkref.model import config
from fkref.model.config import Coordinate
from fkref.model.elements import Joint, JointType, Limits, Link, Mimic, Origin
from fkref.model.joints import JOINT_KINDS, N_EDGE_CASES, JointKind, KernelCode
from fkref.readers.urdf.reader import URDF_JOINT_TYPES
from fkref.spatial import make_transform
from fkref.testing.strategies import MODES, joint_values
from tests.tolerances import CLOSED_FORM

KINDS = list(JOINT_KINDS.values())
ids = [k.type.value for k in KINDS]
URDF_KINDS = [k for k in KINDS if k.type in URDF_JOINT_TYPES]
urdf_ids = [k.type.value for k in URDF_KINDS]


def limits_for(kind: JointKind) -> Limits:
    return Limits(-1.0, 2.0, 10.0, 1.0) if kind.bounded else Limits()


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


AXES = [unit(a) for a in ((1, 0, 0), (0, 0, 1), (0, 0, -1), (0.3, -0.5, 0.8))]


def test_every_type_has_one_entry():
    assert set(JOINT_KINDS) == set(JointType)
    for joint_type, kind in JOINT_KINDS.items():
        assert kind.type is joint_type
        assert joint_type.kind is kind


@pytest.mark.parametrize("kind", KINDS, ids=ids)
def test_sizes_are_consistent(kind):
    assert len(kind.neutral) == kind.nq
    assert kind.shape == (() if kind.nq == 1 else (kind.nq,))
    assert 0 <= kind.nv <= 6 and (kind.nv == 0) == (kind.nq == 0)
    names = kind.velocity_names("j")
    assert len(names) == kind.nv and len(set(names)) == kind.nv
    if kind.nq == 1:
        assert names == ("j",)  # a one-coordinate joint's velocity is named as the joint
    # The public names delegate to the table.
    assert kind.type.nq == kind.nq and kind.type.nv == kind.nv and kind.type.has_axis == kind.has_axis
    assert Coordinate("j", kind.type, Limits()).nq == kind.nq
    assert Joint("j", kind.type, "a", "b").nq == kind.nq


def test_velocity_names_follow_the_documented_convention():
    assert JointType.PLANAR.kind.velocity_names("base") == ("base:x", "base:y", "base:theta")
    assert JointType.FLOATING.kind.velocity_names("f") == ("f:vx", "f:vy", "f:vz", "f:wx", "f:wy", "f:wz")
    assert JointType.BALL.kind.velocity_names("b") == ("b:wx", "b:wy", "b:wz")  # floating's angular ones
    assert JointType.FIXED.kind.velocity_names("f") == ()


def test_urdf_has_its_six_types_and_no_more():
    assert [t.value for t in URDF_JOINT_TYPES] == ["revolute", "continuous", "prismatic", "fixed", "floating", "planar"]
    assert set(JointType) - set(URDF_JOINT_TYPES) == {JointType.BALL}


@pytest.mark.parametrize("kind", KINDS, ids=ids)
def test_flags_are_consistent(kind):
    assert not kind.mimic or kind.nq == 1  # mimic copies one value
    assert not kind.bounded or kind.reads_limit
    assert not kind.periodic or kind.nq == 1
    assert (kind.window is None) == (kind.nq != 1)
    assert kind.numpy_step in ("fixed", "revolute", "prismatic", "generic")
    assert kind.problem(np.array(kind.neutral)[None]) is None


@pytest.mark.parametrize("kind", KINDS, ids=ids)
def test_samplers_give_the_configuration_shapes(kind):
    limits = limits_for(kind)
    rng = np.random.default_rng(0)
    assert kind.sample(limits, rng, 11).shape == (11,) + kind.shape
    assert kind.sample(limits, rng, 0).shape == (0,) + kind.shape
    edges = kind.edge_values(limits)
    assert edges.shape == (N_EDGE_CASES,) + kind.shape and edges.dtype == np.float64
    np.testing.assert_array_equal(edges[0], np.reshape(kind.neutral, kind.shape))  # row 0: neutral
    if kind.window is not None:
        lo, hi = kind.window(limits)
        assert lo <= hi
        assert np.all((kind.sample(limits, rng, 100) >= lo) & (kind.sample(limits, rng, 100) <= hi))


@settings(max_examples=60, deadline=None)
@given(data=st.data(), kind=st.sampled_from([k for k in KINDS if k.nq]), mode=st.sampled_from(MODES))
def test_strategies_give_the_configuration_shapes(data, kind, mode):
    coord = Coordinate("j", kind.type, limits_for(kind))
    value = np.asarray(data.draw(joint_values(coord, mode)), dtype=np.float64)
    assert value.shape == kind.shape and np.all(np.isfinite(value))
    assert kind.problem(value.reshape(1, -1)) is None
    if mode == "zero":
        np.testing.assert_array_equal(value, np.reshape(kind.neutral, kind.shape))
    if kind.window is not None and not (mode == "large" and kind.periodic and not kind.bounded):
        lo, hi = kind.window(coord.limits)
        assert lo <= value <= hi


@pytest.mark.parametrize("kind", KINDS, ids=ids)
@pytest.mark.parametrize("axis", AXES, ids=["x", "z", "-z", "tilted"])
def test_motion_of_neutral_is_the_identity(kind, axis):
    R, p = kind.motion(axis, np.tile(np.array(kind.neutral), (3, 1)))
    assert R.shape == (3, 3, 3) and p.shape == (3, 3)
    np.testing.assert_allclose(R, np.broadcast_to(np.eye(3), (3, 3, 3)), atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(p, 0.0, atol=CLOSED_FORM)


@pytest.mark.parametrize("kind", KINDS, ids=ids)
@pytest.mark.parametrize("axis", AXES, ids=["x", "z", "-z", "tilted"])
def test_projection_recovers_the_coordinates(kind, axis):
    q = kind.sample(limits_for(kind), np.random.default_rng(1), 50).reshape(50, kind.nq)
    R, p = kind.motion(axis, q)
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=CLOSED_FORM)
    recovered = kind.project(axis, R, p)
    assert recovered.shape == q.shape
    if kind.type in (JointType.FLOATING, JointType.BALL):
        # The projection returns qw >= 0: the sample's quaternion up to sign, normalized.
        start = kind.nq - 4
        quat = q[:, start:] / np.linalg.norm(q[:, start:], axis=-1, keepdims=True)
        q = np.concatenate([q[:, :start], np.where(quat[:, :1] < 0, -quat, quat)], axis=-1)
    np.testing.assert_allclose(recovered, q, atol=CLOSED_FORM, rtol=0)
    R2, p2 = kind.motion(axis, recovered)
    np.testing.assert_allclose(R2, R, atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(p2, p, atol=CLOSED_FORM, rtol=0)


def test_kernel_codes_are_distinct_and_each_has_a_branch():
    assert len({int(c) for c in KernelCode}) == len(KernelCode)
    assert {int(c) for c in KernelCode} == set(compiled.BRANCHES)
    # Types sharing a branch must share the maths: the plain path's motion.
    for code in KernelCode:
        motions = {k.motion for k in KINDS if k.kernel is code}
        assert len(motions) <= 1, code


def urdf_with(joint_type: JointType, extra: str) -> str:
    return (
        '<robot name="t"><link name="a"/><link name="b"/>'
        f'<joint name="j" type="{joint_type.value}"><parent link="a"/><child link="b"/>'
        f'<origin xyz="0.1 -0.2 0.3" rpy="0.4 -0.5 0.6"/>{extra}</joint></robot>'
    )


def one_joint_robot(joint_type: JointType) -> fkref.Robot:
    """``urdf_with(joint_type)`` with a tilted axis and limits; built directly for a type URDF lacks."""
    if joint_type in URDF_JOINT_TYPES:
        return fkref.parse_urdf(
            urdf_with(joint_type, '<axis xyz="0.3 -0.5 0.8"/><limit lower="-1" upper="2" effort="1" velocity="1"/>')
        )
    joint = Joint("j", joint_type, "a", "b", origin=Origin((0.1, -0.2, 0.3), (0.4, -0.5, 0.6)),
                  axis=tuple(unit((0.3, -0.5, 0.8))), limits=Limits(-1.0, 2.0, 1.0, 1.0))
    return fkref.Robot("t", (Link("a"), Link("b")), (joint,))


@pytest.mark.parametrize("kind", URDF_KINDS, ids=urdf_ids)
def test_parser_reads_axis_and_limit_as_the_table_says(kind):
    limit = '<limit lower="-0.5" upper="0.7" effort="3" velocity="4"/>'
    joint = fkref.parse_urdf(urdf_with(kind.type, '<axis xyz="0 2 0"/>' + limit)).joint("j")
    assert joint.axis == ((0.0, 1.0, 0.0) if kind.has_axis else (1.0, 0.0, 0.0))
    expected = Limits()
    if kind.reads_limit:
        expected = Limits(-0.5, 0.7, 3.0, 4.0) if kind.bounded else Limits(None, None, 3.0, 4.0)
    assert joint.limits == expected
    if kind.bounded:
        with pytest.raises(URDFSyntaxError, match="needs a <limit>"):
            fkref.parse_urdf(urdf_with(kind.type, ""))
    else:
        assert fkref.parse_urdf(urdf_with(kind.type, "")).joint("j").limits == Limits()


@pytest.mark.parametrize("kind", [k for k in URDF_KINDS if k.nq], ids=[k.type.value for k in URDF_KINDS if k.nq])
def test_mimic_is_allowed_as_the_table_says(kind):
    links = "".join(f'<link name="l{i}"/>' for i in range(3))
    limit = '<limit lower="-1" upper="1" effort="1" velocity="1"/>'
    text = (
        f'<robot name="t">{links}'
        f'<joint name="m" type="revolute"><parent link="l0"/><child link="l1"/>{limit}</joint>'
        f'<joint name="f" type="{kind.type.value}"><parent link="l1"/><child link="l2"/>{limit}'
        '<mimic joint="m"/></joint></robot>'
    )
    if kind.mimic:
        assert fkref.parse_urdf(text).mimics["f"].master == "m"
    else:
        with pytest.raises(URDFStructureError, match="only revolute, continuous, prismatic"):
            fkref.parse_urdf(text)



@pytest.mark.parametrize("kind", KINDS, ids=ids)
def test_three_fk_paths_follow_the_table(kind):
    # One joint, origin and tilted axis: each path equals origin @ the table's motion.
    robot = one_joint_robot(kind.type)
    joint = robot.joint("j")
    q = robot.random_configuration(rng=2, batch_size=6)
    values = q["j"].reshape(6, kind.nq) if kind.nq else np.zeros((6, 0))
    R, p = kind.motion(np.array(joint.axis), values)
    expected = joint.origin.matrix @ make_transform(R, p)
    for method in ("plain", "numpy", "compiled"):
        np.testing.assert_allclose(robot.fk(q, batch_size=6, method=method)["b"], expected, atol=CLOSED_FORM, rtol=0)
    reversed_robot = robot.reroot("b")  # walked backwards: the generic steps
    for method in ("plain", "numpy", "compiled"):
        T = reversed_robot.fk(q, batch_size=6, method=method)["a"]
        np.testing.assert_allclose(T, np.linalg.inv(expected), atol=CLOSED_FORM, rtol=0)


def test_configuration_checks_values_with_the_table():
    robot = fkref.parse_urdf(urdf_with(JointType.FLOATING, ""))
    with pytest.raises(fkref.ConfigurationError, match=r"joint 'j': quaternion .* is zero"):
        robot.fk({"j": [0, 0, 0, 0, 0, 0, 0]})
    with pytest.raises(fkref.ConfigurationError, match=r"value of shape \(3,\), expected \(7,\) or \(B, 7\)"):
        robot.fk({"j": [0, 0, 0]})
    assert robot.neutral_configuration()["j"].tolist() == list(JointType.FLOATING.kind.neutral)
    ball = one_joint_robot(JointType.BALL)
    with pytest.raises(fkref.ConfigurationError, match=r"value of shape \(7,\), expected \(4,\) or \(B, 4\)"):
        ball.fk({"j": [0, 0, 0, 1, 0, 0, 0]})
    assert ball.neutral_configuration()["j"].tolist() == [1.0, 0.0, 0.0, 0.0]


# -- per-joint default values ---------------------------------------------------------------
BALL_DEFAULT = (0.5, -0.5, 0.5, 0.5)
COORDS = (
    Coordinate("r", JointType.REVOLUTE, Limits(-1.0, 2.0), default=(0.25,)),
    Coordinate("c", JointType.CONTINUOUS, Limits()),  # no default: the type's neutral value
    Coordinate("f", JointType.FLOATING, Limits(), default=(1.0, 2.0, 3.0, 0.0, 1.0, 0.0, 0.0)),
    Coordinate("b", JointType.BALL, Limits(), default=BALL_DEFAULT),
)


def test_neutral_configuration_is_each_joints_default():
    q = config.neutral(COORDS)
    assert q["r"].shape == () and float(q["r"]) == 0.25
    assert float(q["c"]) == 0.0
    assert q["f"].tolist() == [1.0, 2.0, 3.0, 0.0, 1.0, 0.0, 0.0]
    assert q["b"].tolist() == list(BALL_DEFAULT)
    batched = config.neutral(COORDS, batch_size=3)
    assert batched["r"].tolist() == [0.25] * 3 and batched["b"].shape == (3, 4)
    np.testing.assert_array_equal(batched["b"], np.tile(BALL_DEFAULT, (3, 1)))


def test_a_left_out_joint_takes_its_default():
    full, batch_shape = config.normalize(COORDS, {"c": [0.1, 0.2]}, "t")
    assert batch_shape == (2,)
    np.testing.assert_array_equal(full["r"], [[0.25], [0.25]])
    np.testing.assert_array_equal(full["c"], [[0.1], [0.2]])
    np.testing.assert_array_equal(full["b"], np.tile(BALL_DEFAULT, (2, 1)))
    # A given value wins over the default.
    full, _ = config.normalize(COORDS, {"r": -0.5, "b": [1.0, 0.0, 0.0, 0.0]}, "t")
    assert full["r"].tolist() == [[-0.5]] and full["b"].tolist() == [[1.0, 0.0, 0.0, 0.0]]
    vector = config.to_vector(COORDS, {}, "t")
    assert vector.tolist() == [0.25, 0.0, 1.0, 2.0, 3.0, 0.0, 1.0, 0.0, 0.0, *BALL_DEFAULT]


def test_edge_cases_take_the_default_in_the_neutral_row_only():
    edges = config.edge_cases(COORDS)
    without = config.edge_cases(tuple(Coordinate(c.name, c.type, c.limits) for c in COORDS))
    for c in COORDS:
        assert edges[c.name].shape == (N_EDGE_CASES,) + c.kind.shape
        np.testing.assert_array_equal(edges[c.name][1:], without[c.name][1:])  # the limit and large-angle rows
    assert edges["r"][0] == 0.25 and edges["c"][0] == 0.0
    assert edges["b"][0].tolist() == list(BALL_DEFAULT) and without["b"][0].tolist() == [1.0, 0.0, 0.0, 0.0]
    assert edges["f"][0].tolist() == [1.0, 2.0, 3.0, 0.0, 1.0, 0.0, 0.0]


def test_a_joint_carries_its_default():
    joint = Joint("j", JointType.BALL, "a", "b", default=[0, 1, 0, 0])  # type: ignore[arg-type]  # a list on purpose
    assert joint.default == (0.0, 1.0, 0.0, 0.0) and isinstance(joint.default, tuple)
    hash(joint)  # a list would have made the joint unhashable
    assert Joint("j", JointType.REVOLUTE, "a", "b").default is None
    assert Joint("j", JointType.REVOLUTE, "a", "b",
                 default=np.array([0.3])).default == (0.3,)  # type: ignore[arg-type]  # an array on purpose
    assert Joint("j", JointType.FIXED, "a", "b", default=()).default == ()


@pytest.mark.parametrize(
    "joint_type, default, match",
    [
        (JointType.REVOLUTE, 0.3, r"joint 'j' \(revolute\): default 0.3 is not a tuple of 1 numbers"),
        (JointType.REVOLUTE, (0.1, 0.2), r"joint 'j' \(revolute\): default has 2 values, a revolute joint takes 1"),
        (JointType.BALL, (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0), r"default has 7 values, a ball joint takes 4"),
        (JointType.BALL, (0.0, 0.0, 0.0, 0.0), r"joint 'j' \(ball\): default: quaternion .* is zero"),
        (JointType.FLOATING, (1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0), r"default: quaternion .* is zero"),
        (JointType.PRISMATIC, (float("nan"),), r"default \(nan,\) is not finite"),
        (JointType.PRISMATIC, ("0.1",), r"default \('0.1',\) is not 1 real numbers"),
        (JointType.PRISMATIC, (True,), r"is not 1 real numbers"),
    ],
)
def test_a_wrong_default_is_one_line_naming_the_joint(joint_type, default, match):
    with pytest.raises(ModelError, match=match):
        Joint("j", joint_type, "a", "b", default=default)
    if isinstance(default, tuple):
        with pytest.raises(ConfigurationError, match=match):
            Coordinate("j", joint_type, Limits(), default=default)


def test_a_mimic_joint_has_no_default():
    with pytest.raises(ModelError, match=r"joint 'f': a mimic joint takes its value from joint 'm': it has no default"):
        Joint("f", JointType.REVOLUTE, "a", "b", mimic=Mimic("m"), default=(0.1,))


def test_a_link_is_not_auxiliary_unless_a_reader_says_so():
    assert Link("a").auxiliary is False
    assert Link("a", auxiliary=True).auxiliary is True
    robot = fkref.Robot("t", (Link("a"), Link("b", auxiliary=True)), (Joint("j", JointType.FIXED, "a", "b"),))
    assert robot.link_names == ("a", "b")  # FK computes it like any link
