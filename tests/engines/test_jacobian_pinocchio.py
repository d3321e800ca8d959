"""A first engine cross-check of the reference Jacobians: Pinocchio's
``computeFrameJacobian`` in its three reference frames, on every fixed-base robot of the
corpus made of revolute, continuous, prismatic and fixed joints (issue 12 asks the
harness to do this for every engine; until then, this test holds the reference to one).

LOCAL is fkref's "local", WORLD its "world", LOCAL_WORLD_ALIGNED its "world_aligned".
Pinocchio is built with ``mimic=False``, so each mimic joint has a column of its own:
fkref adds it to its master's column times the multiplier, which the test's column map
does too.
"""

from __future__ import annotations

import numpy as np
import pytest

from fkref import corpus
from fkref.model.elements import JointType

pin = pytest.importorskip("pinocchio")

# Both float64 through the same chain of products: agreement is ~1e-15 per unit of
# lever arm; 1e-9 (the engines' FK tolerance) leaves the same margin.
TOLERANCE = 1e-9
_FRAMES = {"local": "LOCAL", "world": "WORLD", "world_aligned": "LOCAL_WORLD_ALIGNED"}
_SIMPLE = {JointType.REVOLUTE, JointType.CONTINUOUS, JointType.PRISMATIC, JointType.FIXED}
# Models without a degree of freedom crash Pinocchio's getFrameJacobian (the
# NO_DOF_JACOBIAN finding, asserted below); the 241-link chain is slow per link here;
# Pinocchio's adapter reads URDF only.
MODELS = [m for m in corpus.select(valid_only=True)
          if set(m.joint_types) <= {t.value for t in _SIMPLE} and m.dof and "edge/deep_chain" != m.name
          and m.format == "urdf"]


def _pinocchio(robot, text):
    model = pin.buildModelFromXML(text, False)
    return model, model.createData()


def _configuration(robot, model, q):
    """fkref's values (mimic joints included) as Pinocchio's q: continuous as (cos, sin)."""
    values, _ = robot.joint_values(q)
    q_pin = pin.neutral(model)
    for joint in robot.joints:
        if joint.type is JointType.FIXED or not model.existJointName(joint.name):
            continue
        idx = model.joints[model.getJointId(joint.name)].idx_q
        v = float(values[joint.name][0, 0])
        if joint.type is JointType.CONTINUOUS:
            q_pin[idx], q_pin[idx + 1] = np.cos(v), np.sin(v)
        else:
            q_pin[idx] = v
    return q_pin


def _column_map(robot, model) -> np.ndarray:
    """(pinocchio nv, fkref nv): fkref's columns from Pinocchio's."""
    columns = {name: i for i, name in enumerate(robot.velocity_names)}
    M = np.zeros((model.nv, robot.nv))
    for joint in robot.joints:
        if joint.type is JointType.FIXED:
            continue
        idx_v = model.joints[model.getJointId(joint.name)].idx_v
        if joint.name in robot.mimics:
            source = robot.mimics[joint.name]
            M[idx_v, columns[source.master]] += source.multiplier
        else:
            M[idx_v, columns[joint.name]] = 1.0
    return M


@pytest.mark.slow(reason="the largest models' Jacobians")
@pytest.mark.parametrize("model_entry", MODELS, ids=lambda m: m.name)
def test_jacobians_match_pinocchio(model_entry):
    robot = model_entry.load()
    model, data = _pinocchio(robot, model_entry.urdf)
    M = _column_map(robot, model)
    configurations = [robot.neutral_configuration(), *[robot.random_configuration(rng=s) for s in range(3)]]
    for q in configurations:
        q_pin = _configuration(robot, model, q)
        pin.computeJointJacobians(model, data, q_pin)
        pin.updateFramePlacements(model, data)
        for link in robot.link_names:
            # A missing name would index past Pinocchio's frames (it crashes there); the
            # FK suite already requires every link as a BODY frame.
            assert model.existFrame(link, pin.FrameType.BODY), link
            frame_id = model.getFrameId(link, pin.FrameType.BODY)
            for ours, theirs in _FRAMES.items():
                J_pin = pin.getFrameJacobian(model, data, frame_id, getattr(pin.ReferenceFrame, theirs))
                J_pin = np.asarray(J_pin).reshape(6, model.nv) @ M
                J_ref = robot.jacobian(q, link, frame=ours)
                error = float(np.max(np.abs(J_ref - J_pin))) if J_ref.size else 0.0
                assert error <= TOLERANCE, f"{model_entry.name} {link} {ours}: off by {error:.3g}"


def test_pinocchio_frame_jacobian_crashes_without_a_degree_of_freedom():
    # The finding NO_DOF_JACOBIAN (fkref/engines/pinocchio.findings.toml), reproduced in a child
    # process since it kills the interpreter. When this fails, Pinocchio was fixed.
    import subprocess
    import sys

    from fkref.engines.pinocchio import NO_DOF_JACOBIAN

    probe = (
        "import pinocchio as pin\n"
        "from fkref import corpus\n"
        f"m = pin.buildModelFromXML(corpus.get({NO_DOF_JACOBIAN.robot!r}).urdf, False)\n"
        "d = m.createData()\n"
        "pin.computeJointJacobians(m, d, pin.neutral(m))\n"
        "pin.getFrameJacobian(m, d, m.nframes - 1, pin.ReferenceFrame.LOCAL)\n"
        "print('no crash')\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120)
    assert done.returncode == -11, f"{NO_DOF_JACOBIAN.summary}: now exits {done.returncode}: {done.stdout}"
