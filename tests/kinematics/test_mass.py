"""The centre of mass's two paths (`fkref.kinematics.mass`): the compiled one, on a tree with the
fixed links folded into their parents, against the NumPy one on every link.

The maths of both is validated against closed forms and finite differences in
tests/kinematics/test_jacobian.py; here they are held equal to each other on random trees,
re-rooted, floating, with mimic joints, over batches that cross the kernel's chunks."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import fkref
from fkref.kinematics import mass
from fkref.model.elements import JointType, Link, Origin
from fkref.testing.strategies import as_batch, configurations

from .test_ball_joint import ball_robots, mixed_chain
from .test_jacobian import massive_robots

# Both paths sum the same float64 products in another order.
SAME = 1e-12


@given(data=st.data(), batch=st.sampled_from([1, 3, 64, 130]))
def test_compiled_equals_numpy(data, batch):
    robot = data.draw(massive_robots())
    configs = [data.draw(configurations(robot)) for _ in range(min(batch, 3))]
    q = as_batch(configs * (batch // len(configs)) + configs[: batch % len(configs)])
    com, J = robot.center_of_mass_and_jacobian(q, batch_size=batch)
    com_np, J_np = mass.center_of_mass_and_jacobian(robot, q, batch_size=batch, method="numpy")
    assert com.shape == (batch, 3) and J.shape == (batch, 3, robot.nv)
    np.testing.assert_allclose(com, com_np, rtol=0, atol=SAME)
    np.testing.assert_allclose(J, J_np, rtol=0, atol=SAME)


def _weighed(robot: fkref.Robot) -> fkref.Robot:
    """``robot`` with a mass on every link, off its origin."""
    links = tuple(replace(link, mass=1.0 + i, inertial_origin=Origin((0.1 * i, -0.05, 0.2)))
                  for i, link in enumerate(robot.links))
    return fkref.Robot(robot.name, links, robot.joints, root=robot.root_link, floating_base=robot.floating_base)


@given(data=st.data())
def test_compiled_equals_numpy_with_ball_joints(data):
    robot = _weighed(data.draw(ball_robots()))
    q = as_batch([data.draw(configurations(robot)) for _ in range(3)])
    com, J = robot.center_of_mass_and_jacobian(q, batch_size=3)
    com_np, J_np = mass.center_of_mass_and_jacobian(robot, q, batch_size=3, method="numpy")
    np.testing.assert_allclose(com, com_np, rtol=0, atol=SAME)
    np.testing.assert_allclose(J, J_np, rtol=0, atol=SAME)


def test_mixed_chain_compiled_equals_numpy():
    robot = _weighed(mixed_chain())
    q = robot.random_configuration(rng=0, batch_size=70)
    com, J = robot.center_of_mass_and_jacobian(q, batch_size=70)
    com_np, J_np = mass.center_of_mass_and_jacobian(robot, q, batch_size=70, method="numpy")
    np.testing.assert_allclose(com, com_np, rtol=0, atol=SAME)
    np.testing.assert_allclose(J, J_np, rtol=0, atol=SAME)


def _chain() -> fkref.Robot:
    """base -(fixed)- a -(revolute z)- b -(fixed, offset)- tip: the tip's mass is folded into b."""
    links = (Link("base", Origin(), 1.0), Link("a", Origin((0.1, 0, 0)), 2.0),
             Link("b"), Link("tip", Origin((0.0, 0.5, 0)), 3.0))
    joints = (fkref.Joint("f1", JointType.FIXED, "base", "a", Origin((1.0, 0, 0))),
              fkref.Joint("j", JointType.REVOLUTE, "a", "b", Origin((0, 0, 0.2)), (0.0, 0.0, 1.0),
                          fkref.Limits(-3.0, 3.0)),
              fkref.Joint("f2", JointType.FIXED, "b", "tip", Origin((1.0, 0, 0), (0, 0, np.pi / 2))))
    return fkref.Robot("chain", links, joints)


def test_fixed_links_are_folded_into_their_parents():
    robot = _chain()
    assert robot._folded_mass.fk.n_links == 2  # base (with a) and b (with tip)
    t = 0.7
    com, J = robot.center_of_mass_and_jacobian({"j": t})
    # tip's centre: b at (1, 0, 0.2) turned by t, then (1, 0, 0) and a quarter turn, then (0, 0.5, 0).
    c, s = np.cos(t), np.sin(t)
    tip_in_b = np.array([1.0 - 0.5, 0.0, 0.0])  # the quarter turn takes y to -x
    tip = np.array([1.0, 0.0, 0.2]) + np.array([c * tip_in_b[0], s * tip_in_b[0], 0.0])
    expected = (1.0 * np.zeros(3) + 2.0 * np.array([1.1, 0, 0]) + 3.0 * tip) / 6.0
    np.testing.assert_allclose(com, expected, rtol=0, atol=1e-15)
    # Only the tip moves: d tip / dt = z x (tip - axis point), times its share of the mass.
    np.testing.assert_allclose(J[:, 0], 3.0 / 6.0 * np.cross([0, 0, 1.0], tip - [1.0, 0, 0.2]), rtol=0, atol=1e-15)


def test_rerooted_folding_keeps_the_parent_of_a_reversed_joint():
    robot = _chain().reroot("tip")
    q = {"j": 0.3}
    com, J = robot.center_of_mass_and_jacobian(q)
    com_np, J_np = mass.center_of_mass_and_jacobian(robot, q, method="numpy")
    np.testing.assert_allclose(com, com_np, rtol=0, atol=SAME)
    np.testing.assert_allclose(J, J_np, rtol=0, atol=SAME)


def test_unknown_method():
    with pytest.raises(fkref.ConfigurationError, match="method 'fast'"):
        mass.center_of_mass_and_jacobian(_chain(), method="fast")
