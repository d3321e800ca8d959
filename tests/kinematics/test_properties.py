"""Properties of the reference over random trees and random poses (Hypothesis).

Tolerances from tests/tolerances.py: CONSISTENCY for two evaluations of the same
kinematics, RECOVERY where joint values are recovered from poses.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import fkref
from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.model import config as fkref_config
from fkref.model.config import CONTINUOUS_RANGE, HUGE_LIMIT, UNBOUNDED_TRANSLATION, Coordinate, scalar_range
from fkref.model.elements import JointType
from fkref.spatial import plane_basis
from fkref.testing.strategies import as_batch, configurations, urdf_models
from tests.tolerances import CONSISTENCY, RECOVERY

models = urdf_models(max_links=8)


def hat(w: np.ndarray) -> np.ndarray:
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def motion_by_exponential(joint: fkref.Joint, value) -> np.ndarray:
    """``M(q)`` built independently of fkref.kinematics.fk: matrix exponentials and SciPy rotations."""
    n = np.array(joint.axis)
    M = np.eye(4)
    if joint.type in (JointType.REVOLUTE, JointType.CONTINUOUS):
        M[:3, :3] = scipy.linalg.expm(hat(n * value))
    elif joint.type is JointType.PRISMATIC:
        M[:3, 3] = n * value
    elif joint.type is JointType.PLANAR:
        e1, e2 = plane_basis(n)
        M[:3, :3] = scipy.linalg.expm(hat(n * value[2]))
        M[:3, 3] = value[0] * e1 + value[1] * e2
    elif joint.type is JointType.FLOATING:
        w, x, y, z = value[3:]
        M[:3, :3] = Rotation.from_quat([x, y, z, w]).as_matrix()
        M[:3, 3] = value[:3]
    return M


def origin_by_elementary_rotations(joint: fkref.Joint) -> np.ndarray:
    r, p, y = joint.origin.rpy
    T = np.eye(4)
    T[:3, :3] = (
        Rotation.from_euler("z", y).as_matrix() @ Rotation.from_euler("y", p).as_matrix() @ Rotation.from_euler("x", r).as_matrix()
    )
    T[:3, 3] = joint.origin.xyz
    return T


def close(a, b, tol=CONSISTENCY) -> None:
    np.testing.assert_allclose(a, b, atol=tol, rtol=0)


@given(data=st.data())
def test_rotations_are_orthonormal_with_det_one(data):
    model = data.draw(models)
    T = model.robot.fk(data.draw(configurations(model.robot))).array
    R = T[..., :3, :3]
    close(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape))
    close(np.linalg.det(R), np.ones(R.shape[:-2]))
    np.testing.assert_array_equal(T[..., 3, :], np.broadcast_to([0, 0, 0, 1], T.shape[:-2] + (4,)))


@given(data=st.data(), batch=st.integers(1, 5))
def test_batched_fk_equals_pose_by_pose(data, batch):
    model = data.draw(models)
    configs = [data.draw(configurations(model.robot)) for _ in range(batch)]
    batched = model.robot.fk(as_batch(configs), batch_size=batch)
    for i, q in enumerate(configs):
        single = model.robot.fk(q)
        assert single.array.shape == batched.array.shape[1:]
        close(batched.array[i], single.array)


@given(data=st.data())
def test_link_pose_is_parent_pose_times_origin_times_motion(data):
    model = data.draw(models)
    robot = model.robot
    q = data.draw(configurations(robot))
    T = robot.fk(q)
    values, _ = robot.joint_values(q)
    for joint in robot.joints:
        value = values[joint.name][0] if joint.name in values else None  # fixed: no value
        if value is not None and value.shape == (1,):
            value = value[0]
        expected = T[joint.parent] @ origin_by_elementary_rotations(joint) @ motion_by_exponential(joint, value)
        close(T[joint.child], expected)


@given(data=st.data())
def test_points_round_trip_local_world_local(data):
    model = data.draw(models)
    robot = model.robot
    T = robot.fk(data.draw(configurations(robot)))
    link = data.draw(st.sampled_from(robot.link_names))
    p_link = np.array(data.draw(st.tuples(*[st.floats(-2, 2)] * 3)))
    p_world = T.point_to_world(link, p_link)
    close(p_world, T[link][:3, :3] @ p_link + T[link][:3, 3])  # p = x + R p_bar
    close(T.point_from_world(link, p_world), p_link)
    v_world = T.direction_to_world(link, p_link)
    close(np.linalg.norm(v_world), np.linalg.norm(p_link))
    close(T.direction_from_world(link, v_world), p_link)


@given(data=st.data())
def test_relative_pose_between_links(data):
    model = data.draw(models)
    robot = model.robot
    T = robot.fk(data.draw(configurations(robot)))
    a, b = data.draw(st.sampled_from(robot.link_names)), data.draw(st.sampled_from(robot.link_names))
    T_b_a = T.relative(a, b)
    close(T[b] @ T_b_a, T[a])


@given(data=st.data())
def test_rerooting_leaves_relative_poses_unchanged(data):
    model = data.draw(models)
    robot = model.robot
    new_root = data.draw(st.sampled_from(robot.link_names))
    rerooted = robot.reroot(new_root)
    assert rerooted.root_link == new_root
    assert set(rerooted.joint_names) == set(robot.joint_names)
    q = data.draw(configurations(robot))
    T_old, T_new = robot.fk(q), rerooted.fk(q)
    close(T_new[new_root], np.eye(4))
    for link in robot.link_names:
        close(T_new[link], T_old.relative(link, new_root))


@given(data=st.data())
def test_maximal_generalized_maximal_round_trips(data):
    model = data.draw(models)
    robot = model.robot.with_floating_base() if data.draw(st.booleans()) else model.robot
    q = data.draw(configurations(robot))
    poses = robot.maximal_coordinates(q)
    recovered = robot.generalized_coordinates(poses)
    assert set(recovered) == set(robot.joint_names)
    close(robot.fk(recovered).array, poses.array, RECOVERY)


@given(data=st.data())
def test_generalized_coordinates_recovered_within_limits(data):
    # Revolute and prismatic values within limits (|q| <= 3 < pi) come back exactly.
    model = data.draw(urdf_models(joint_types=[JointType.REVOLUTE, JointType.PRISMATIC, JointType.FIXED]))
    robot = model.robot
    q = data.draw(configurations(robot, modes=["uniform", "limits", "zero"]))
    recovered = robot.generalized_coordinates(robot.fk(q))
    for name in robot.joint_names:
        close(recovered[name], q[name], RECOVERY)


@given(data=st.data())
def test_constraint_residual_is_zero_for_fk_output(data):
    model = data.draw(models)
    robot = model.robot
    q = data.draw(configurations(robot))
    for name, residual in robot.constraint_residuals(robot.fk(q)).items():
        assert residual.position <= CONSISTENCY, name
        assert residual.rotation <= RECOVERY, name


@given(data=st.data(), size=st.floats(1e-4, 0.5))
def test_constraint_residual_measures_a_dislocation(data, size):
    model = data.draw(models)
    robot = model.robot
    movable = [j for j in robot.joints if j.type is not JointType.FLOATING and j.mimic is None]
    assume(movable)
    joint = data.draw(st.sampled_from(movable))
    q = data.draw(configurations(robot))
    poses = dict(robot.fk(q))
    n = np.array(joint.axis)
    # A displacement the joint cannot absorb: across the axis for a prismatic joint,
    # along the normal for a planar one, any direction otherwise. The axis is the same
    # in the joint's and the child's frame, so u is taken in the child's frame.
    u = np.array(data.draw(st.tuples(*[st.floats(-1, 1)] * 3)))
    if joint.type is JointType.PRISMATIC:
        u = u - (u @ n) * n
    elif joint.type is JointType.PLANAR:
        u = n
    assume(np.linalg.norm(u) > 0.1)
    T_child = poses[joint.child].copy()
    d = T_child[:3, :3] @ (size * u / np.linalg.norm(u))
    T_child[:3, 3] += d
    residual = robot.constraint_residuals({**poses, joint.child: T_child})[joint.name]
    assert math.isclose(float(residual.position), size, rel_tol=1e-6), (joint, residual)

    # A rotation about an axis across the joint's: no joint but a floating one absorbs it.
    u_rot = np.cross(n, u) if np.linalg.norm(np.cross(n, u)) > 0.1 else np.cross(n, [1.0, 0.0, 0.0])
    if np.linalg.norm(u_rot) < 0.1:
        u_rot = np.cross(n, [0.0, 1.0, 0.0])
    u_rot /= np.linalg.norm(u_rot)
    T_rot = poses[joint.child].copy()
    T_rot[:3, :3] = T_rot[:3, :3] @ Rotation.from_rotvec(size * u_rot).as_matrix()
    residual = robot.constraint_residuals({**poses, joint.child: T_rot})[joint.name]
    assert float(residual.rotation) >= size * (1 - 1e-6), (joint, residual)


@given(data=st.data())
def test_configuration_vector_round_trips(data):
    model = data.draw(models)
    robot = model.robot.with_floating_base()
    q = data.draw(configurations(robot))
    v = robot.configuration_to_vector(q)
    assert v.shape == (robot.nq,)
    back = robot.vector_to_configuration(v)
    assert list(back) == list(robot.joint_names)
    for name in robot.joint_names:
        close(back[name], q[name], 0.0)


@given(data=st.data(), batch=st.integers(1, 4))
def test_random_configurations_are_within_limits(data, batch):
    model = data.draw(models)
    robot = model.robot
    q = robot.random_configuration(data.draw(st.integers(0, 2**32 - 1)), batch)
    for coord in robot.coordinates:
        value = q[coord.name]
        assert value.shape == (batch,) + ((coord.nq,) if coord.nq > 1 else ())
        if coord.limits.lower is not None:
            # Generated limits are ordinary ones, so the sampling window is exactly them.
            assert scalar_range(coord) == (coord.limits.lower, coord.limits.upper)
            assert np.all(value >= coord.limits.lower) and np.all(value <= coord.limits.upper)
    robot.fk(q)  # a random configuration is a valid input


_bound = st.one_of(
    st.none(),
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-2 * HUGE_LIMIT, 2 * HUGE_LIMIT),
    st.sampled_from([HUGE_LIMIT, -HUGE_LIMIT, 1e308, -1e308, 0.0]),
)


@given(
    kind=st.sampled_from([JointType.REVOLUTE, JointType.CONTINUOUS, JointType.PRISMATIC]),
    lower=_bound,
    upper=_bound,
    seed=st.integers(0, 2**32 - 1),
)
def test_sampling_window_is_finite_and_within_usable_limits(kind, lower, upper, seed):
    coord = Coordinate("j", kind, fkref.Limits(lower, upper))
    lo, hi = scalar_range(coord)
    assert math.isfinite(lo) and math.isfinite(hi) and lo <= hi
    w = UNBOUNDED_TRANSLATION if kind is JointType.PRISMATIC else CONTINUOUS_RANGE
    if lower is not None and upper is not None and lower > upper:
        lower, upper = upper, lower
    low_ok, up_ok = (b is not None and abs(b) <= HUGE_LIMIT for b in (lower, upper))
    if low_ok and up_ok:
        assert (lo, hi) == (lower, upper)
    elif low_ok or up_ok:
        # Within the usable bound, holding the allowed value nearest 0, w to 2 w wide.
        nearest = max(lower, 0.0) if low_ok else min(upper, 0.0)
        assert (lo >= lower) if low_ok else (hi <= upper)
        assert lo <= nearest <= hi and w * (1 - 1e-12) <= hi - lo <= 2 * w  # (rounding of L + w)
    else:
        assert (lo, hi) == (-w, w)
    values = fkref_config.random((coord,), seed, batch_size=8)["j"]
    assert np.all((values >= lo) & (values <= hi))
    edge = fkref_config.edge_cases((coord,))["j"]
    if lower is not None or upper is not None:
        assert (edge[1], edge[2]) == (lo, hi)


@given(data=st.data(), exponent=st.integers(-300, 300), batch=st.integers(1, 3))
def test_quaternion_scale_does_not_change_fk(data, exponent, batch):
    # Every path normalizes by scaling first: 1e-300 and 1e300 times a quaternion agree.
    model = data.draw(models)
    robot = model.robot.with_floating_base()
    q = as_batch([data.draw(configurations(robot)) for _ in range(batch)])
    scaled = dict(q)
    scaled["root_joint"] = q["root_joint"].copy()
    scaled["root_joint"][:, 3:] *= 10.0**exponent
    for name, c in zip(robot.joint_names, robot.coordinates):
        if c.type is JointType.FLOATING and name != "root_joint":
            scaled[name] = q[name].copy()
            scaled[name][:, 3:] *= 10.0**exponent
    reference = robot.fk(q, batch_size=batch, method="plain").array
    for method in ("plain", "numpy", "compiled"):
        close(robot.fk(scaled, batch_size=batch, method=method).array, reference)


@given(data=st.data(), batch=st.integers(1, 5))
def test_compiled_and_numpy_paths_equal_plain_path(data, batch):
    # fkref.kinematics.compiled and fkref.kinematics.fk_numpy reorganize fkref.kinematics.fk for speed; the plain one is the oracle.
    model = data.draw(models)
    robot = model.robot
    if data.draw(st.booleans()):
        robot = robot.reroot(data.draw(st.sampled_from(robot.link_names)))  # backwards joints
    if data.draw(st.booleans()):
        robot = robot.with_floating_base()
    q = as_batch([data.draw(configurations(robot)) for _ in range(batch)])
    plain = robot.fk(q, batch_size=batch, method="plain").array
    close(robot.fk(q, batch_size=batch, method="compiled").array, plain)  # numba
    close(robot.fk(q, batch_size=batch, method="numpy").array, plain)


def test_fast_is_an_alias_of_compiled():
    robot = fkref.load_urdf(EDGE_CASES_DIR / "joint_types.urdf").with_floating_base()
    q = robot.random_configuration(rng=5, batch_size=4)
    compiled = robot.fk(q, method="compiled").array
    np.testing.assert_array_equal(robot.fk(q, method="fast").array, compiled)
    np.testing.assert_array_equal(robot.fk(q).array, compiled)  # the default
    with pytest.raises(fkref.ConfigurationError, match="expected 'compiled', 'numpy' or 'plain'"):
        robot.fk(q, method="blas")


def test_numpy_path_chunks_large_batches(monkeypatch):
    import fkref.kinematics.fk_numpy

    monkeypatch.setattr(fkref.kinematics.fk_numpy, "CHUNK", 7)  # several chunks and a ragged last one
    robot = fkref.load_urdf(EDGE_CASES_DIR / "joint_types.urdf").with_floating_base()
    q = robot.random_configuration(rng=3, batch_size=30)
    close(robot.fk(q, method="numpy").array, robot.fk(q, method="plain").array)


def test_compiled_path_is_in_use():
    from fkref.kinematics import compiled

    assert compiled.AVAILABLE, "numba is a dependency: without it fk falls back to the NumPy path"
