"""Meta-tests: fkref.testing.strategies draws what it promises (array-api-tests tests its own
helpers the same way), since every property test and the conformance suite rest on it."""

from __future__ import annotations

import math
from typing import cast

import numpy as np
import pytest
from hypothesis import Phase, find, given, settings
from hypothesis import strategies as st

from fkref.model.elements import JointType
from fkref.testing.strategies import MODES, as_batch, configurations, joint_values, urdf_models

_MOVING = (JointType.REVOLUTE, JointType.CONTINUOUS, JointType.PRISMATIC)


@given(model=urdf_models(max_links=5))
def test_models_parse_and_stay_within_the_size(model):
    assert 1 <= len(model.robot.links) <= 5
    assert model.robot.link_names[0] == "link0"


@pytest.mark.parametrize("types", [(JointType.REVOLUTE,), (JointType.PRISMATIC, JointType.FIXED), _MOVING])
@given(data=st.data())
def test_models_use_only_the_joint_types_asked_for(types, data):
    model = data.draw(urdf_models(max_links=6, joint_types=types))
    assert {j.type for j in model.robot.joints} <= set(types)


@given(model=urdf_models(max_links=6, mimic=False, missing_axes=False, non_unit_axes=False))
def test_options_leave_out_what_they_say(model):
    assert not model.robot.mimics
    for joint in model.robot.joints:
        if joint.type.has_axis:
            assert joint.axis_written is not None
            assert math.isclose(sum(v * v for v in joint.axis_written), 1.0)


@given(model=urdf_models(max_links=6, mimic_chains=False, mimic_of_continuous=False))
def test_mimic_options(model):
    robot = model.robot
    joints = {j.name: j for j in robot.joints}
    for name in robot.mimics:
        master = joints[name].mimic.joint
        assert master not in robot.mimics, "a mimic of a mimic"
        assert joints[master].type is not JointType.CONTINUOUS


@pytest.mark.slow(reason="a Hypothesis search")
def test_models_shrink_to_one_link():
    assert len(find(urdf_models(), lambda m: True).robot.links) == 1


@pytest.mark.full  # a Hypothesis search that shrinks for about 10 s
def test_a_two_joint_tree_is_reachable():
    found = find(urdf_models(max_links=4), lambda m: len(m.robot.joint_names) >= 2)
    assert len(found.robot.links) == 3  # shrunk to the smallest tree with two joints


@given(data=st.data())
def test_configurations_are_accepted_by_fk(data):
    robot = data.draw(urdf_models(max_links=5)).robot
    configs = data.draw(st.lists(configurations(robot), min_size=1, max_size=3))
    poses = robot.fk(as_batch(configs), batch_size=len(configs))
    assert poses.array.shape == (len(configs), len(robot.link_names), 4, 4)
    assert np.all(np.isfinite(poses.array))


@pytest.mark.parametrize("mode", ["uniform", "limits", "near_zero", "zero"])
@given(data=st.data())
def test_scalar_values_stay_within_limits(mode, data):
    robot = data.draw(urdf_models(max_links=5, joint_types=(JointType.REVOLUTE, JointType.PRISMATIC))).robot
    for coord in robot.coordinates:
        value = data.draw(joint_values(coord, mode))
        assert coord.limits.lower - 1e-12 <= value <= coord.limits.upper + 1e-12, (coord, value)


@pytest.mark.slow(reason="a Hypothesis search")
def test_large_mode_drives_continuous_joints_beyond_pi():
    robot = find(urdf_models(max_links=2, joint_types=(JointType.CONTINUOUS,)), lambda m: len(m.robot.joints) == 1).robot
    [coord] = robot.coordinates
    large = cast(st.SearchStrategy[float], joint_values(coord, "large"))  # a continuous joint's value is a float
    assert abs(find(large, lambda v: abs(v) > 10 * math.pi)) > 10 * math.pi


@pytest.mark.full  # a Hypothesis search that shrinks for about 10 s
def test_default_configurations_shrink_to_zero():
    robot = find(urdf_models(max_links=3, joint_types=_MOVING), lambda m: len(m.robot.joint_names) == 2).robot
    q = find(configurations(robot), lambda q: True)
    assert all(v == 0.0 for v in q.values())
    assert MODES[0] == "zero"


def test_as_batch_stacks_in_order():
    batch = as_batch([{"a": 1.0, "b": (1.0, 2.0, 3.0)}, {"a": 2.0, "b": (4.0, 5.0, 6.0)}])
    np.testing.assert_array_equal(batch["a"], [1.0, 2.0])
    assert batch["b"].shape == (2, 3)
    assert as_batch([]) == {}


@given(data=st.data())
def test_without_tiny_com_offsets_a_centre_of_mass_is_at_its_origin_or_clear_of_it(data):
    model = data.draw(urdf_models(max_links=4, inertials=True, tiny_com_offsets=False))
    for link in model.robot.links:
        if link.inertial_origin is not None:
            offset = max(abs(v) for v in link.inertial_origin.xyz)
            assert offset == 0.0 or offset >= 1e-5, offset


@given(data=st.data())
def test_without_far_links_no_prismatic_joint_follows_a_continuous_one(data):
    model = data.draw(urdf_models(max_links=6, far_links=False))
    joints = {j.name: j for j in model.robot.joints}

    def follows_continuous(name: str) -> bool:
        joint = joints[name]
        if joint.mimic is None:
            return joint.type is JointType.CONTINUOUS
        return joint.type is JointType.CONTINUOUS or follows_continuous(joint.mimic.joint)

    for joint in joints.values():
        if joint.type is JointType.PRISMATIC and joint.mimic is not None:
            assert not follows_continuous(joint.mimic.joint), model.urdf


def test_with_far_links_a_prismatic_joint_may_follow_a_continuous_one():
    def prismatic_after_continuous(m) -> bool:
        joints = {j.name: j for j in m.robot.joints}
        return any(j.type is JointType.PRISMATIC and j.mimic is not None
                   and joints[j.mimic.joint].type is JointType.CONTINUOUS for j in joints.values())

    found = find(urdf_models(max_links=3, joint_types=(JointType.CONTINUOUS, JointType.PRISMATIC)),
                 prismatic_after_continuous, settings=settings(phases=[Phase.generate], database=None, max_examples=2000))
    assert "mimic" in found.urdf
