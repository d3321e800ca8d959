"""The shared error metrics, and the rotation helpers they rest on.

Tolerance: METRIC, a few ulp at every angle, including near 0 and near pi.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from fkref import position_error, rotation_error
from fkref.spatial import (
    angle_about_axis,
    axis_angle_to_matrix,
    matrix_to_quat_wxyz,
    quat_wxyz_to_matrix,
    rotation_angle,
)
from tests.tolerances import CLOSED_FORM, METRIC

ANGLES = [0.0, 1e-15, 1e-12, 1e-8, 1e-4, 0.5, 2.0, math.pi - 1e-4, math.pi - 1e-8, math.pi - 1e-12, math.pi]


@pytest.mark.parametrize("angle", ANGLES)
@pytest.mark.parametrize("axis", [(1.0, 0.0, 0.0), (0.0, 0.6, 0.8), (0.48, -0.6, 0.64)])
def test_rotation_error_is_accurate_near_zero_and_pi(angle, axis):
    R = axis_angle_to_matrix(np.array(axis), np.array(angle))
    err = rotation_error(np.eye(3), R)
    assert abs(err - angle) <= METRIC, (angle, err - angle)


def test_arccos_of_the_trace_would_fail_this_test():
    # Why the metric is not arccos((tr R - 1) / 2): at 1e-8 rad that formula gives 0.
    R = axis_angle_to_matrix(np.array([0.0, 0.0, 1.0]), np.array(1e-8))
    naive = math.acos(min(1.0, (np.trace(R) - 1) / 2))
    assert abs(naive - 1e-8) > 1e-9
    assert abs(rotation_error(np.eye(3), R) - 1e-8) <= METRIC


@given(st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: np.linalg.norm(v) > 0.1), st.floats(0, math.pi))
def test_rotation_error_is_symmetric_and_left_invariant(axis, angle):
    n = np.array(axis) / np.linalg.norm(axis)
    R_a = Rotation.from_rotvec([0.3, -0.2, 0.9]).as_matrix()
    R_b = R_a @ axis_angle_to_matrix(n, np.array(angle))
    assert abs(rotation_error(R_a, R_b) - angle) <= 1e-13
    assert abs(rotation_error(R_b, R_a) - angle) <= 1e-13


def test_position_error_is_euclidean():
    T_a, T_b = np.eye(4), np.eye(4)
    T_b[:3, 3] = [3.0, 4.0, 12.0]
    assert position_error(T_a, T_b) == 13.0
    batch = np.stack([T_a, T_b])
    np.testing.assert_array_equal(position_error(batch, np.broadcast_to(T_a, (2, 4, 4))), [0.0, 13.0])


@given(st.tuples(*[st.floats(-1, 1)] * 4).filter(lambda v: np.linalg.norm(v) > 0.1))
def test_quaternion_round_trip_and_scipy_agreement(q):
    q = np.array(q) / np.linalg.norm(q)
    R = quat_wxyz_to_matrix(q)
    np.testing.assert_allclose(R, Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix(), atol=CLOSED_FORM)
    back = matrix_to_quat_wxyz(R)
    assert back[0] >= 0
    # q and -q are the same rotation; with w = 0 both signs satisfy w >= 0.
    assert min(np.abs(back - q).max(), np.abs(back + q).max()) <= 1e-12


@pytest.mark.parametrize("angle", [-3.0, -1e-9, 0.0, 1e-9, 1.0, math.pi - 1e-9])
def test_angle_about_axis_recovers_the_angle(angle):
    n = np.array([0.0, 0.6, 0.8])
    assert abs(angle_about_axis(axis_angle_to_matrix(n, np.array(angle)), n) - angle) <= METRIC * 10


def test_rotation_angle_batched():
    angles = np.array(ANGLES)
    R = axis_angle_to_matrix(np.array([0.0, 0.0, 1.0]), angles)
    np.testing.assert_allclose(rotation_angle(R), angles, atol=METRIC, rtol=0)


@pytest.mark.parametrize("tilt", [0.0, 1e-12, 1e-9, 1e-6, 1e-3])
def test_plane_basis_spans_the_plane_near_minus_z(tilt):
    # The planar joint's plane: e1, e2 orthonormal and both normal to the axis, even a
    # hair away from -z (a special case there once tilted the plane by the tilt itself).
    from fkref.spatial import plane_basis

    n = np.array([0.0, tilt, -1.0]) / np.hypot(tilt, 1.0)
    e1, e2 = plane_basis(n)
    assert abs(e1 @ n) < 1e-15 and abs(e2 @ n) < 1e-15
    assert abs(e1 @ e2) < 1e-15 and np.isclose(e1 @ e1, 1.0) and np.isclose(e2 @ e2, 1.0)
    np.testing.assert_allclose(np.cross(e1, e2), n, atol=1e-15)
