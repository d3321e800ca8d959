"""`Robot.fk`'s options for callers that reuse memory (``out=``) or want a few links
(``links=``), and the threads policy (`fkref.kinematics.threads`): each must give exactly what the
plain call gives, on every path and on both sides of the policy's threshold."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fkref import corpus
from fkref.errors import ConfigurationError, UnknownNameError
from fkref.kinematics import threads
from fkref.testing.strategies import as_batch, configurations, urdf_models

METHODS = ("compiled", "numpy", "plain")


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_links_subset_equals_the_full_poses(data):
    robot = data.draw(urdf_models(max_links=8)).robot
    if data.draw(st.booleans()):
        robot = robot.with_floating_base()
    if data.draw(st.booleans()):  # some joints walked backwards
        robot = robot.reroot(data.draw(st.sampled_from(robot.link_names)))
    q = as_batch([data.draw(configurations(robot)) for _ in range(3)])
    wanted = data.draw(st.lists(st.sampled_from(robot.link_names), min_size=1, max_size=5))
    method = data.draw(st.sampled_from(METHODS))
    full = robot.fk(q, 3, method=method)  # batch_size 3: also when the tree has no joint
    part = robot.fk(q, 3, method=method, links=wanted)
    assert part.link_names == tuple(wanted)
    assert part.array.shape == (3, len(wanted), 4, 4)
    for i, link in enumerate(wanted):  # the same arithmetic on the same path: equal, not close
        np.testing.assert_array_equal(part.array[:, i], full[link])


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("links", [None, ["panda_hand", "panda_link0"]])
def test_out_is_written_in_place_and_returned(method, links):
    robot = corpus.get("panda").load()
    q = robot.random_configuration(rng=0, batch_size=7)
    expected = robot.fk(q, method=method, links=links).array
    out = np.full(expected.shape, np.nan)
    poses = robot.fk(q, method=method, links=links, out=out)
    assert poses.array is out
    np.testing.assert_array_equal(out, expected)
    # Unbatched values, unbatched out (against the same call without it: NumPy's
    # arithmetic may round a batch of one differently from a batch of seven).
    q2 = {k: v[2] for k, v in q.items()}
    one = np.full(expected.shape[1:], np.nan)
    assert robot.fk(q2, method=method, links=links, out=one).array is one
    np.testing.assert_array_equal(one, robot.fk(q2, method=method, links=links).array)


@pytest.mark.parametrize("bad, problem", [
    (np.empty((7, 13, 4, 4), np.float32), "float64 array of shape (7, 13, 4, 4), got float32"),
    (np.empty((6, 13, 4, 4)), "got float64 array of shape (6, 13, 4, 4)"),
    (np.empty((7, 4, 4, 13)).transpose(0, 3, 1, 2), "C-contiguous"),
    ([[0.0]], "got list"),
])
def test_a_wrong_out_is_a_clear_error(bad, problem):
    robot = corpus.get("panda").load()
    with pytest.raises(ConfigurationError, match="out must be") as err:
        robot.fk(robot.random_configuration(rng=0, batch_size=7), out=bad)
    assert problem in str(err.value)


def test_an_unknown_link_lists_the_links():
    robot = corpus.get("panda").load()
    with pytest.raises(UnknownNameError, match="no link 'panda_link9'.*panda_link"):
        robot.fk(links=["panda_link0", "panda_link9"])
    with pytest.raises(ConfigurationError, match="sequence of link names"):
        robot.fk(links="panda_hand")


@pytest.mark.parametrize("name", ["panda", "talos_reduced", "edge/joint_types", "edge/floating_inside"])
def test_one_thread_and_every_thread_give_identical_results(name, monkeypatch):
    """Both sides of the threads policy run the same per-pose code: equal bit for bit."""
    robot = corpus.get(name).load()
    q = robot.random_configuration(rng=1, batch_size=300)
    results = []
    for threshold in (1 << 62, 0):  # never parallel, always parallel
        monkeypatch.setattr(threads, "PARALLEL_MIN_WORK", threshold)
        com, J_com = robot.center_of_mass_and_jacobian(q) if robot.mass > 0 else (np.zeros(3), np.zeros(3))
        results.append((robot.fk(q).array, robot.jacobians(q), com, J_com))
    (T1, J1, c1, Jc1), (T2, J2, c2, Jc2) = results
    np.testing.assert_array_equal(T1, T2)
    np.testing.assert_array_equal(c1, c2)
    np.testing.assert_array_equal(Jc1, Jc2)
    assert J1.keys() == J2.keys()
    for key in J1:
        np.testing.assert_array_equal(J1[key], J2[key])


def test_the_policy_keeps_small_calls_on_one_thread(monkeypatch):
    monkeypatch.setattr(threads, "PARALLEL_MIN_WORK", 1000)
    import numba

    many = numba.get_num_threads() > 1
    assert threads.parallel_worth_it(999) is False
    assert threads.parallel_worth_it(1000) is many


def test_a_robot_pickles_after_its_caches_are_built():
    """The per-robot caches (link index, compiled plans, Jacobian structure) stay plain
    data: a robot can still be sent to another process."""
    import pickle

    robot = corpus.get("panda").load()
    q = robot.random_configuration(rng=0, batch_size=3)
    expected = robot.fk(q, links=["panda_hand"]).array
    robot.jacobians(q)
    copy = pickle.loads(pickle.dumps(robot))
    np.testing.assert_array_equal(copy.fk(q, links=["panda_hand"]).array, expected)
    assert copy.link_index == robot.link_index
