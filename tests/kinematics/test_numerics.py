"""Numerical extremes and API misuse: long mimic chains, huge and tiny quaternions,
huge and inverted limits, bad arguments, and models whose FK overflows.

Tolerance: CLOSED_FORM for a few float64 operations; 1e-9 where a pose is the product
of 5000 joints (rounding grows with the chain).
"""

from __future__ import annotations

import math
import warnings
from fractions import Fraction
from typing import cast

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import fkref
from fkref.errors import ConfigurationError, NonFiniteError, URDFStructureError
from fkref.kinematics.finite import check_finite
from fkref.kinematics.frames import LinkPoses
from fkref.model import config
from fkref.model.config import CONTINUOUS_RANGE, HUGE_LIMIT, UNBOUNDED_TRANSLATION, Coordinate, scalar_range
from fkref.model.elements import Joint, JointType, Limits, Link
from fkref.spatial import normalize_quaternion, quat_wxyz_to_matrix
from fkref.testing.strategies import joint_values
from tests.tolerances import CLOSED_FORM, SINCOS

METHODS = ("plain", "numpy", "fast")


def Rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def urdf(joints: list[str], n_links: int, source: str = "t.urdf") -> fkref.Robot:
    links = "".join(f'<link name="l{i}"/>' for i in range(n_links))
    return fkref.parse_urdf(f'<robot name="t">{links}{"".join(joints)}</robot>', source=source)


def joint(name, kind, parent, child, xyz="0 0 0", axis="0 0 1", limit="-1 1", extra=""):
    lo, hi = limit.split()
    limit_xml = f'<limit lower="{lo}" upper="{hi}"/>' if kind in ("revolute", "prismatic") else ""
    axis_xml = f'<axis xyz="{axis}"/>' if kind not in ("fixed", "floating") else ""
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}"/>{axis_xml}{limit_xml}{extra}</joint>'
    )


def mimic_chain(n: int, multiplier: float = 1.0, offset: float = 0.0, kind: str = "revolute") -> fkref.Robot:
    """``n`` joints about z in a row, joint k mimicking joint k - 1."""
    joints = [joint("j0", "revolute", "l0", "l1")]
    for k in range(1, n):
        m = f'<mimic joint="j{k - 1}" multiplier="{multiplier!r}" offset="{offset!r}"/>'
        joints.append(joint(f"j{k}", kind, f"l{k}", f"l{k + 1}", extra=m))
    return urdf(joints, n + 1, "chain.urdf")


def robot_with_limits(kind: JointType, lower, upper) -> fkref.Robot:
    # Built from the model directly: the parser may reject what these tests need.
    j = Joint("j", kind, "a", "b", axis=(0.0, 0.0, 1.0), limits=Limits(lower, upper))
    return fkref.Robot("t", (Link("a"), Link("b")), (j,), source="limits.urdf")


# -- 1. long mimic chains ------------------------------------------------------------


@pytest.mark.slow(reason="a 5 000-joint model")
def test_five_thousand_chained_mimics_resolve_to_the_first_joint():
    n, o = 5000, 1e-4
    robot = mimic_chain(n, offset=o)
    assert robot.joint_names == ("j0",)
    assert list(robot.mimics) == [f"j{k}" for k in range(1, n)]  # document order
    last = robot.mimics[f"j{n - 1}"]
    assert last.master == "j0" and last.multiplier == 1.0
    assert math.isclose(last.offset, (n - 1) * o, rel_tol=1e-12)
    q = 0.2
    # Joint k turns by q + k o about z, so link n turns by n q + o n (n - 1) / 2.
    angle = n * q + o * n * (n - 1) / 2
    expected = np.eye(4)
    expected[:3, :3] = Rz(angle)
    poses = {m: robot.fk({"j0": q}, method=m)[f"l{n}"] for m in METHODS}
    for m in METHODS:
        np.testing.assert_allclose(poses[m], expected, atol=1e-9, rtol=0, err_msg=m)
    recovered = robot.generalized_coordinates(robot.fk({"j0": q}))
    assert math.isclose(float(recovered["j0"]), q, abs_tol=1e-9)


def test_many_masters_each_with_followers_recover_their_values():
    # Half the joints masters, half followers: the follower lookup was per master.
    n = 400
    joints = []
    for k in range(n):
        extra = f'<mimic joint="j{k - 1}" multiplier="-1"/>' if k % 2 else ""
        joints.append(joint(f"j{k}", "continuous", f"l{k}", f"l{k + 1}", extra=extra))
    robot = urdf(joints, n + 1)
    q = {f"j{k}": 0.005 * k for k in range(0, n, 2)}  # within (-pi, pi]: -1 keeps turns ambiguous
    recovered = robot.generalized_coordinates(robot.fk(q))
    for name, value in q.items():
        assert math.isclose(float(recovered[name]), value, abs_tol=1e-9), name


@pytest.mark.parametrize(
    "mimics, cycle",
    [
        ({"j1": "j1"}, "j1 -> j1"),
        ({"j1": "j2", "j2": "j1"}, "j1 -> j2 -> j1"),
        # A tail leading into the cycle: the message shows the cycle only.
        ({"j1": "j2", "j2": "j3", "j3": "j4", "j4": "j2"}, "j2 -> j3 -> j4 -> j2"),
    ],
)
def test_mimic_cycle_message(mimics, cycle):
    joints = [joint("j0", "revolute", "l0", "l1")]
    for k in range(1, 5):
        extra = f'<mimic joint="{mimics[f"j{k}"]}"/>' if f"j{k}" in mimics else ""
        joints.append(joint(f"j{k}", "revolute", f"l{k}", f"l{k + 1}", extra=extra))
    with pytest.raises(URDFStructureError) as info:
        urdf(joints, 6, "cycle.urdf")
    message = str(info.value)
    assert message == f"cycle.urdf: mimic cycle {cycle} (a mimic must end at an independent joint)"


def test_a_long_mimic_cycle_is_found_without_recursion():
    n = 3000
    joints = [joint(f"j{k}", "revolute", f"l{k}", f"l{k + 1}", extra=f'<mimic joint="j{(k + 1) % n}"/>') for k in range(n)]
    with pytest.raises(URDFStructureError, match=r"^chain\.urdf: mimic cycle j0 -> j1 -> j2 -> .* -> j2999 -> j0 \("):
        urdf(joints, n + 1, "chain.urdf")


@pytest.mark.parametrize("multiplier, offset", [(1e200, 0.0), (1.0, 1e308), (-1e200, 1.0)])
def test_mimic_chain_that_overflows_is_rejected_at_the_joint_where_it_overflows(multiplier, offset):
    with pytest.raises(URDFStructureError) as info:
        mimic_chain(4, multiplier=multiplier, offset=offset)
    message = str(info.value)
    # j1's own multiplier and offset are finite; j2's composition is the first to overflow.
    assert message.startswith("chain.urdf: <joint name='j2'> <mimic joint='j1'>: the mimic chain from 'j0' overflows")
    assert "\n" not in message


def test_mimic_chain_whose_product_stays_finite_loads():
    joints = [
        joint("j0", "revolute", "l0", "l1"),
        joint("j1", "revolute", "l1", "l2", extra='<mimic joint="j0" multiplier="1e200"/>'),
        joint("j2", "prismatic", "l2", "l3", extra='<mimic joint="j1" multiplier="1e-200"/>'),
    ]
    robot = urdf(joints, 4)
    assert math.isclose(robot.mimics["j2"].multiplier, 1.0, rel_tol=1e-12)


# -- 2. quaternions of any magnitude -------------------------------------------------


@pytest.mark.parametrize("scale", [1e200, 1e-200, 1e300, 1e-300, 1.0])
@pytest.mark.parametrize("method", METHODS)
def test_floating_quaternion_of_any_magnitude(scale, method):
    # As the floating base, and as a floating joint inside the tree (the compiled kernel).
    robot = urdf([joint("f", "floating", "l0", "l1", xyz="0 0 1")], 2).with_floating_base()
    quat = [scale, scale, 0.0, 0.0]  # (1, 1, 0, 0) / sqrt2: a quarter turn about x
    T = robot.fk({"root_joint": [1.0, 2.0, 3.0] + quat, "f": [0.0, 0.0, 0.0] + quat}, method=method)
    np.testing.assert_allclose(T["l0"][:3, :3], Rx(math.pi / 2), atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(T["l0"][:3, 3], [1, 2, 3], atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(T["l1"][:3, :3], Rx(math.pi), atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(T["l1"][:3, 3], [1, 1, 3], atol=CLOSED_FORM, rtol=0)


def test_normalize_quaternion_is_batched_and_scale_free():
    rng = np.random.default_rng(0)
    q = rng.normal(size=(2, 3, 4))
    unit = q / np.linalg.norm(q, axis=-1, keepdims=True)
    for scale in (1e-300, 1e-150, 1.0, 1e150, 1e300):
        out = normalize_quaternion(q * scale)
        assert out.shape == (2, 3, 4)
        np.testing.assert_allclose(out, unit, atol=CLOSED_FORM, rtol=0)
    # Components of very different magnitudes: the tiny one is lost, not the rest.
    np.testing.assert_allclose(normalize_quaternion(np.array([1e300, 0.0, 1e-300, 1e300])),
                               [h := math.sqrt(0.5), 0, 0, h])
    np.testing.assert_allclose(quat_wxyz_to_matrix(np.array([1e-200, 0, 0, 0])), np.eye(3), atol=0)


@pytest.mark.parametrize(
    "q, match",
    [([0.0, 0.0, 0.0, 0.0], "is zero"), ([[1, 0, 0, 0], [0, 0, 0, 0]], "is zero"),
     ([np.nan, 0, 0, 1], "not finite"), ([np.inf, 0, 0, 1], "not finite"), ([1, 0, 0], r"shape \(3,\)")],
)
def test_normalize_quaternion_rejects_what_has_no_rotation(q, match):
    with pytest.raises(ConfigurationError, match=match):
        normalize_quaternion(q)


def test_zero_quaternion_is_a_configuration_error_and_a_tiny_one_is_not():
    robot = urdf([], 1, "base.urdf").with_floating_base()
    with pytest.raises(ConfigurationError, match=r"^base\.urdf: joint 'root_joint': quaternion .* is zero"):
        robot.fk({"root_joint": [0, 0, 0, 0, 0, 0, 0]})
    with pytest.raises(ConfigurationError, match="is zero"):
        robot.fk({"root_joint": [[0, 0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0]]})
    for method in METHODS:
        T = robot.fk({"root_joint": [0, 0, 0, 0, 0, 0, 1e-200]}, method=method)
        np.testing.assert_allclose(T["l0"][:3, :3], Rz(math.pi), atol=CLOSED_FORM, rtol=0)


# -- 3. huge and inverted limits -----------------------------------------------------

w_rot, w_lin = CONTINUOUS_RANGE, UNBOUNDED_TRANSLATION


@pytest.mark.parametrize(
    "kind, lower, upper, expected",
    [
        (JointType.REVOLUTE, -1.0, 2.0, (-1.0, 2.0)),
        (JointType.REVOLUTE, -HUGE_LIMIT, HUGE_LIMIT, (-HUGE_LIMIT, HUGE_LIMIT)),  # at the limit: kept
        (JointType.REVOLUTE, -1e308, 1e308, (-w_rot, w_rot)),
        (JointType.PRISMATIC, -1e308, 1e308, (-w_lin, w_lin)),
        (JointType.PRISMATIC, 0.0, 1e308, (0.0, w_lin)),
        (JointType.PRISMATIC, -1e308, 0.5, (-w_lin, 0.5)),
        (JointType.PRISMATIC, -0.5, 1e308, (-0.5, w_lin)),
        (JointType.REVOLUTE, 5.0, 1e20, (5.0, 5.0 + w_rot)),
        (JointType.REVOLUTE, -1e20, -5.0, (-5.0 - w_rot, -5.0)),
        (JointType.REVOLUTE, 1e20, 1e30, (-w_rot, w_rot)),  # both huge, same side
        (JointType.PRISMATIC, -1e30, -1e20, (-w_lin, w_lin)),
        (JointType.REVOLUTE, 1.0, -1.0, (-1.0, 1.0)),  # inverted: min to max
        (JointType.REVOLUTE, 5.0, -1e20, (-w_rot, w_rot)),  # inverted: [-1e20, 5], cut at 5
        (JointType.PRISMATIC, 3.0, 2.0, (2.0, 3.0)),
        (JointType.REVOLUTE, -math.inf, 0.5, (-w_rot, 0.5)),
        (JointType.REVOLUTE, math.nan, math.nan, (-w_rot, w_rot)),
        (JointType.CONTINUOUS, None, None, (-w_rot, w_rot)),
        (JointType.PRISMATIC, None, None, (-w_lin, w_lin)),
    ],
)
def test_scalar_range(kind, lower, upper, expected):
    assert scalar_range(Coordinate("j", kind, Limits(lower, upper))) == pytest.approx(expected, abs=0)


def test_huge_limits_are_sampled_like_unlimited_ones():
    robot = urdf(
        [
            joint("r", "revolute", "l0", "l1", limit="-1e308 1e308"),
            joint("p", "prismatic", "l1", "l2", axis="1 0 0", limit="0 1.7976931348623157e308"),
        ],
        3,
        "huge.urdf",
    )
    q = robot.random_configuration(rng=1, batch_size=500)
    assert np.all(np.abs(q["r"]) <= w_rot) and np.ptp(q["r"]) > w_rot  # spread over the window
    assert np.all((q["p"] >= 0.0) & (q["p"] <= w_lin))
    assert np.all(np.isfinite(robot.fk(q).array))
    edge = robot.edge_configurations()
    np.testing.assert_array_equal(edge["r"][:3], [0.0, -w_rot, w_rot])
    np.testing.assert_array_equal(edge["p"][:3], [0.0, 0.0, w_lin])
    check_finite(robot, robot.fk(edge))


def test_inverted_limits_are_sampled_between_min_and_max():
    robot = robot_with_limits(JointType.REVOLUTE, 0.5, -0.25)
    q = robot.random_configuration(rng=2, batch_size=200)["j"]
    assert np.all((q >= -0.25) & (q <= 0.5))
    np.testing.assert_array_equal(robot.edge_configurations()["j"][:3], [0.0, -0.25, 0.5])


def test_ordinary_limits_are_the_edge_cases():
    robot = robot_with_limits(JointType.PRISMATIC, -0.3, 0.7)
    np.testing.assert_array_equal(robot.edge_configurations()["j"], [0.0, -0.3, 0.7, 0.0, 0.0])


@given(data=st.data())
def test_strategies_draw_huge_limits_within_the_window(data):
    coord = Coordinate("j", JointType.PRISMATIC, Limits(-1e308, 1e308))
    mode = data.draw(st.sampled_from(["zero", "uniform", "limits", "near_zero", "large"]))
    value = data.draw(joint_values(coord, mode))
    assert -w_lin <= value <= w_lin


# -- 4. misuse of the library API ----------------------------------------------------


@pytest.fixture(scope="module")
def arm() -> fkref.Robot:
    return urdf([joint("j1", "revolute", "l0", "l1"), joint("j2", "prismatic", "l1", "l2", axis="1 0 0")], 3, "arm.urdf")


BAD_BATCH_SIZES = [(-1, "negative"), (2.5, "must be an int"), ("3", "must be an int"), (True, "must be an int"),
                   (2.0, "must be an int"), (np.bool_(True), "must be an int"), (np.int64(-2), "negative")]


@pytest.mark.parametrize("batch_size, match", BAD_BATCH_SIZES)
@pytest.mark.parametrize(
    "call",
    [
        lambda r, b: r.fk({"j1": 0.1}, batch_size=b),
        lambda r, b: r.fk(batch_size=b, method="plain"),
        lambda r, b: r.random_configuration(0, batch_size=b),
        lambda r, b: r.neutral_configuration(batch_size=b),
        lambda r, b: r.joint_values({}, batch_size=b),
        lambda r, b: config.normalize(r.coordinates, {}, r.source, b),
    ],
    ids=["fk", "fk-plain", "random_configuration", "neutral_configuration", "joint_values", "normalize"],
)
def test_bad_batch_size(arm, call, batch_size, match):
    with pytest.raises(ConfigurationError, match=rf"^arm\.urdf: batch_size .*{match}"):
        call(arm, batch_size)


def test_numpy_and_zero_batch_sizes(arm):
    for method in METHODS:
        assert arm.fk({"j1": [0.1, 0.2, 0.3]}, batch_size=np.int64(3), method=method).array.shape == (3, 3, 4, 4)
        assert arm.fk(batch_size=np.int32(0), method=method).array.shape == (0, 3, 4, 4)
    assert arm.random_configuration(0, batch_size=np.uint8(4))["j1"].shape == (4,)
    assert arm.neutral_configuration(batch_size=np.int16(2))["j2"].shape == (2,)


@pytest.mark.parametrize(
    "value, match",
    [
        (10**400, "too large for a float64"),
        ([0.1, 10**400], "too large for a float64"),
        (-(10**400), "too large for a float64"),
        (1 + 2j, "is complex"),
        (np.array([0.1 + 0j, 0.2]), "is complex"),
        (object(), "is not numeric"),
        (None, "is not numeric"),
        ("0.5", "is not numeric"),
        ([0.1, [0.2, 0.3]], "is not numeric"),
        (True, "is boolean"),
        ([0.1, "x"], "is not numeric"),
    ],
)
def test_bad_joint_values(arm, value, match):
    with pytest.raises(ConfigurationError, match=rf"^arm\.urdf: joint 'j1': value .*{match}"):
        arm.fk({"j1": value})


def test_exact_numbers_of_other_types_are_accepted(arm):
    expected = arm.fk({"j1": 0.5, "j2": 0.25}).array
    np.testing.assert_array_equal(arm.fk({"j1": Fraction(1, 2), "j2": np.float32(0.25)}).array, expected)
    np.testing.assert_array_equal(arm.fk({"j1": [Fraction(1, 2)], "j2": [2**70 / 2**72]}).array[0], expected)
    np.testing.assert_array_equal(arm.fk({"j1": 2**70}).array, arm.fk({"j1": float(2**70)}).array)  # beyond int64


def test_torch_tensors(arm):
    torch = pytest.importorskip("torch")
    with pytest.raises(ConfigurationError, match=r"^arm\.urdf: joint 'j1': value is a tensor that requires grad: call \.detach\(\)"):
        arm.fk({"j1": torch.tensor(0.5, requires_grad=True)})
    with pytest.raises(ConfigurationError, match=r"call \.detach\(\)"):
        arm.fk({"j1": [torch.tensor(0.5, requires_grad=True)]})
    T = arm.fk({"j1": torch.tensor([0.5, 0.25], dtype=torch.float64)})
    np.testing.assert_array_equal(T.array[1], arm.fk({"j1": 0.25}).array)


def test_bad_rng_and_vector(arm):
    with pytest.raises(ConfigurationError, match=r"^arm\.urdf: rng 'seed' is not a seed"):
        arm.random_configuration("seed")
    with pytest.raises(ConfigurationError, match=r"^arm\.urdf: configuration vector: value .* is complex"):
        arm.vector_to_configuration(np.array([1j, 0.0]))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("method", ["generalized_coordinates", "constraint_residuals"])
def test_poses_must_be_finite(arm, method, bad):
    poses = dict(arm.fk({"j1": [0.1, 0.2]}))
    poses["l1"] = poses["l1"].copy()
    poses["l1"][1, 0, 3] = bad
    with pytest.raises(ConfigurationError, match=r"^arm\.urdf: pose of link 'l1' is not finite"):
        getattr(arm, method)(poses)


@pytest.mark.parametrize("method", ["generalized_coordinates", "constraint_residuals"])
def test_poses_must_share_one_batch_shape(arm, method):
    batched = arm.fk({"j1": [0.1, 0.2]})
    with pytest.raises(ConfigurationError, match=r"^arm\.urdf: pose of link 'l1' has shape \(4, 4\) but link 'l0' \(2, 4, 4\)"):
        getattr(arm, method)({**batched, "l1": batched["l1"][0]})
    with pytest.raises(ConfigurationError, match=r"^arm\.urdf: poses must map every link name"):
        getattr(arm, method)(batched.array)
    with pytest.raises(ConfigurationError, match=r"^arm\.urdf: pose of link 'l2': value .* is complex"):
        getattr(arm, method)({**batched, "l2": batched["l2"] + 0j})


# -- 5. models of finite numbers whose FK overflows ----------------------------------


def two_huge_origins() -> fkref.Robot:
    return urdf(
        [
            joint("a", "fixed", "l0", "l1", xyz="1.5e308 0 0"),
            joint("b", "fixed", "l1", "l2", xyz="1.5e308 0 0"),
            joint("c", "revolute", "l2", "l3"),
        ],
        4,
        "huge_origins.urdf",
    )


@pytest.mark.parametrize("method", METHODS)
def test_two_huge_origins_overflow_at_the_second(method):
    robot = two_huge_origins()
    with pytest.raises(NonFiniteError) as info:
        check_finite(robot, robot.fk(batch_size=3, method=method))
    assert str(info.value).startswith(
        "huge_origins.urdf: FK overflows float64 (inf or NaN) at joint 'b' (fixed, child link 'l2') "
        "on 3 of 3 poses (first: pose 0): "
    )
    assert "\n" not in str(info.value)


def test_overflow_of_an_unbatched_pose_and_of_a_joint_walked_backwards():
    robot = two_huge_origins()
    with pytest.raises(NonFiniteError, match=r"at joint 'b' \(fixed, child link 'l2'\) on 1 of 1 poses \(first: pose 0\)"):
        check_finite(robot, robot.fk())
    rerooted = robot.reroot("l3")  # l3 -> l2 -> l1 (finite, -1.5e308) -> l0 (-inf)
    with pytest.raises(NonFiniteError, match=r"at joint 'a' \(fixed, walked backwards, child link 'l0'\)"):
        check_finite(rerooted, rerooted.fk())


@pytest.mark.parametrize("kind", ["prismatic", "revolute"])
@pytest.mark.parametrize("method", METHODS)
def test_huge_mimic_multiplier_overflows_on_some_poses(kind, method):
    # j2 = 1e200 * j1: a prismatic j2 moves by inf, a revolute one turns by inf (NaN).
    robot = urdf(
        [
            joint("j1", "revolute", "l0", "l1"),
            joint("j2", kind, "l1", "l2", axis="1 0 0", extra='<mimic joint="j1" multiplier="1e200"/>'),
            joint("tip", "fixed", "l2", "l3", xyz="0 1 0"),
        ],
        4,
        "mimic.urdf",
    )
    q = {"j1": [0.0, 1e110, 0.5, 1e109, -1e110]}
    with pytest.raises(NonFiniteError) as info:
        check_finite(robot, robot.fk(q, method=method))
    message = str(info.value)
    assert f"at joint 'j2' ({kind}, child link 'l2') on 3 of 5 poses (first: pose 1)" in message
    check_finite(robot, robot.fk({"j1": [0.0, 0.5, 1e100]}, method=method))  # 1e300: finite


def test_overflowing_fk_does_not_warn():
    robot = two_huge_origins()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for method in METHODS:
            assert not np.all(np.isfinite(robot.fk(batch_size=2, method=method).array))


def test_non_finite_floating_base_is_named():
    robot = urdf([joint("j", "revolute", "l0", "l1")], 2, "base.urdf").with_floating_base()
    array = robot.fk(batch_size=4).array.copy()
    array[2, robot.link_names.index("l0"), 0, 3] = np.inf
    with pytest.raises(NonFiniteError, match=r"at the floating base 'root_joint' \(root link 'l0'\) on 1 of 4 poses \(first: pose 2\)"):
        check_finite(robot, LinkPoses(array, robot.link_names, robot.frame))


def test_finite_poses_pass():
    robot = mimic_chain(50, multiplier=-1.0)
    # check_finite is annotated -> None: the cast lets the test still assert what it returns.
    assert cast(object, check_finite(robot, robot.fk(robot.random_configuration(0, 16)))) is None


def _angles_for_sincos() -> np.ndarray:
    from fkref.kinematics.compiled import SINCOS_LIMIT

    rng = np.random.default_rng(7)
    k = np.arange(-2000, 2001) * (np.pi / 2)  # where the reduction cancels most
    return np.concatenate([
        rng.uniform(-4, 4, 20_000), rng.uniform(-SINCOS_LIMIT, SINCOS_LIMIT, 5_000), rng.uniform(-1e3, 1e3, 5_000),
        k, np.nextafter(k, np.inf), np.nextafter(k, -np.inf), [0.0, -0.0, 1e-300, -1e-300, 5e-324],
        [np.pi / 4, -np.pi / 4, np.nextafter(np.pi / 4, 1), SINCOS_LIMIT, -SINCOS_LIMIT],
    ])


def test_the_kernels_sin_and_cos_agree_with_the_c_librarys():
    """The compiled FK's own sin and cos (written for SIMD), across the range it reduces."""
    from fkref.kinematics.compiled import _sincos

    angles = _angles_for_sincos()
    ours = np.array([_sincos(float(t)) for t in angles])
    np.testing.assert_allclose(ours[:, 0], [math.sin(t) for t in angles], atol=SINCOS, rtol=0)
    np.testing.assert_allclose(ours[:, 1], [math.cos(t) for t in angles], atol=SINCOS, rtol=0)


@pytest.mark.parametrize("method", ["compiled", "numpy", "plain"])
def test_a_revolute_joint_at_angles_beyond_the_kernels_reduction(method):
    """Angles past `SINCOS_LIMIT` take the C library's sin and cos, one lane at a time,
    among ordinary angles in the same block of poses."""
    from fkref.kinematics.compiled import SINCOS_LIMIT

    robot = fkref.parse_urdf(
        '<robot name="t"><link name="a"/><link name="b"/><joint name="j" type="continuous"><parent link="a"/>'
        '<child link="b"/><axis xyz="0 0 1"/></joint></robot>', source="one_joint.urdf")
    angles = np.array([0.3, SINCOS_LIMIT * 1.5, -1e10, 2.0, 1e15, SINCOS_LIMIT, -SINCOS_LIMIT * 1.0000001] * 5)
    T = robot.fk({"j": angles}, method=method)["b"]
    np.testing.assert_allclose(T[:, 0, 0], np.cos(angles), atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(T[:, 1, 0], np.sin(angles), atol=CLOSED_FORM, rtol=0)
    np.testing.assert_allclose(T[:, 0, 1], -np.sin(angles), atol=CLOSED_FORM, rtol=0)
