"""What a pose sample exercises (`fkref.harness.coverage`): joints that no pose moves
within their range, and the links they leave motionless."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

import fkref
from fkref.harness.coverage import Unexercised, unexercised
from fkref.harness.runner import poses_for
from fkref.model.elements import JointType
from fkref.testing.strategies import urdf_models

_LIMIT = '<limit lower="{lo}" upper="{hi}" effort="1" velocity="1"/>'


def _joint(name: str, parent: str, child: str, kind: str = "revolute", limits: tuple[float, float] = (-1, 1),
           extra: str = "") -> str:
    limit = _LIMIT.format(lo=limits[0], hi=limits[1]) if kind in ("revolute", "prismatic") else ""
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<axis xyz="0 0 1"/>{limit}{extra}</joint>')


def _robot(*joints: str) -> fkref.Robot:
    links = sorted({part.split('"')[1] for j in joints for part in j.split("link=")[1:]})
    return fkref.parse_urdf(f'<robot name="r">{"".join(f"<link name={n!r}/>" for n in links)}{"".join(joints)}</robot>')


def _sampled(robot: fkref.Robot, n: int = 16) -> Unexercised:
    q, total = poses_for(robot, n, 0)
    return unexercised(robot, q, total)


def test_a_range_that_is_one_point_is_never_exercised_nor_is_what_only_it_moves():
    robot = _robot(_joint("locked", "base", "a", limits=(0.5, 0.5)), _joint("weld", "a", "b", "fixed"),
                   _joint("free", "b", "c"), _joint("other", "base", "d"))
    found = _sampled(robot)
    assert found.joints == ("locked",)
    assert found.links == ("a", "b")  # c moves with `free`, d with `other`; base is the root
    assert "joint 'locked' never moved within its range" in found.sentence() and "'a', 'b'" in found.sentence()


def test_a_range_that_excludes_zero_still_counts_only_values_within_it():
    # The neutral pose puts the joint at 0, outside [0.5, 0.5]: that is not a motion the model allows.
    robot = _robot(_joint("locked", "base", "a", limits=(0.5, 0.5)))
    q, total = poses_for(robot, 16, 0)
    assert len(set(q["locked"].tolist())) == 2
    assert _sampled(robot).joints == ("locked",)


def test_a_mimic_with_multiplier_zero_or_of_a_still_master_is_never_exercised():
    robot = _robot(_joint("master", "base", "a"), _joint("zero", "base", "b", extra='<mimic joint="master" multiplier="0"/>'),
                   _joint("locked", "base", "c", limits=(0.2, 0.2)),
                   _joint("follower", "base", "d", extra='<mimic joint="locked" multiplier="2"/>'),
                   _joint("moving", "base", "e", extra='<mimic joint="master" multiplier="-1"/>'))
    found = _sampled(robot)
    assert set(found.joints) == {"zero", "locked", "follower"}
    assert set(found.links) == {"b", "c", "d"}


def test_continuous_prismatic_and_floating_joints_are_exercised():
    robot = _robot(_joint("spin", "base", "a", "continuous"), _joint("slide", "a", "b", "prismatic"),
                   _joint("wide", "b", "c", limits=(-1e300, 1e300)))
    assert not _sampled(robot)
    floating = _sampled(_robot(_joint("locked", "base", "a", limits=(0, 0))).with_floating_base())
    assert floating.joints == ("locked",) and floating.links == ()  # the base moves it


def test_the_json_form_round_trips():
    found = Unexercised(("j",), ("l",), 261)
    assert Unexercised.from_json(found.to_json()) == found
    assert not Unexercised((), (), 261) and found


@given(model=urdf_models(max_links=6))
def test_random_models_name_exactly_the_joints_whose_range_is_one_point(model):
    robot = model.robot
    found = _sampled(robot, 8)
    point = {j.name for j in robot.joints if j.mimic is None and j.type.kind.bounded
             and j.limits.lower == j.limits.upper}
    point |= {name for name, m in robot.mimics.items() if m.multiplier == 0 or m.master in point}
    assert set(found.joints) == point, model.urdf
    parent = {j.child: j for j in robot.joints}
    for link in found.links:  # each named link: only fixed or still joints between it and the root
        joint = parent.get(link)
        while joint is not None:
            assert joint.type is JointType.FIXED or joint.name in point, (link, model.urdf)
            joint = parent.get(joint.parent)


@given(st.integers(2, 64))
def test_any_sample_size_of_a_locked_joint_names_it(n):
    assert _sampled(_robot(_joint("locked", "base", "a", limits=(0.1, 0.1))), n).joints == ("locked",)
