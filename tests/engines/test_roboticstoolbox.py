"""Robotics Toolbox's adapter: the behaviours its Jacobian findings and adaptations rest on.

Its jacob0/jacobe are the Jacobians of its own kinematics: where its link poses are
wrong (an axis off x, y and z: the oblique-axis finding) its Jacobians are the
derivatives of those wrong poses, which is why the Jacobian findings follow the FK ones.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from fkref import corpus
from fkref.engines import registry

pytest.importorskip("roboticstoolbox")


def _load(name: str, floating_base: bool = False):
    entry = corpus.get(name)
    robot = entry.load()
    robot = robot.with_floating_base() if floating_base else robot
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return robot, registry.get_engine("roboticstoolbox").load(robot, entry.model_source)


def _finite_differences(robot, model, q, frame: str, h: float = 1e-6) -> dict[str, np.ndarray]:
    """The Jacobian of the engine's own link poses, by central differences."""
    out = {link: np.zeros((6, robot.nv)) for link in robot.link_names}
    for k, name in enumerate(robot.velocity_names):
        plus, minus = dict(q), dict(q)
        plus[name], minus[name] = q[name] + h, q[name] - h
        Tp, Tm = model.fk(plus), model.fk(minus)
        for link in out:
            R = (Tp[link][0, :3, :3] + Tm[link][0, :3, :3]) / 2
            W = (Tp[link][0, :3, :3] - Tm[link][0, :3, :3]) / (2 * h) @ R.T
            v = (Tp[link][0, :3, 3] - Tm[link][0, :3, 3]) / (2 * h)
            w = np.array([W[2, 1], W[0, 2], W[1, 0]])
            out[link][:, k] = np.concatenate([v, w]) if frame == "world_aligned" else np.concatenate([R.T @ v, R.T @ w])
    return out


@pytest.mark.parametrize("frame", ["world_aligned", "local"])
def test_jacobians_follow_its_own_oblique_axis_kinematics(frame: str) -> None:
    robot, model = _load("edge/roboticstoolbox_oblique_axis")
    q = {name: np.float64(v) for name, v in zip(robot.joint_names, (0.7, 0.3))}
    values, _ = robot.joint_values(q, 1)
    got = model.link_jacobians(values, 1, frame)
    ref = robot.jacobians(q, frame)
    own = _finite_differences(robot, model, q, frame)
    for link in robot.link_names:
        assert np.abs(got[link][0] - own[link]).max() < 1e-8, link  # its Jacobian is its FK's derivative
    wrong = {link for link in robot.link_names if np.abs(got[link][0] - ref[link]).max() > 1e-9}
    assert wrong == {"hinge", "slider"}  # "bracket" is turned in place by its fixed joint: no column moves it


def test_no_jacobian_with_a_floating_base() -> None:
    _, model = _load("panda", floating_base=True)
    assert model.jacobian_frames == ()
    _, model = _load("panda")
    assert model.jacobian_frames == ("world_aligned", "local")
    assert model.com_entries == ()
