"""iDynTree's adapter: the engine behaviours its Jacobian and centre-of-mass mappings
rest on, checked through its public API, so that a change in iDynTree shows here by name."""

from __future__ import annotations

import numpy as np
import pytest

import fkref
from fkref.engines import registry
from fkref.readers.source import ModelSource

pytest.importorskip("idyntree")

# The root is massless and fixed to the next link, so iDynTree's parser makes it an
# additional frame of that link (not a link), and setFloatingBase takes that frame: the
# base velocity iDynTree's Jacobians expect is the frame's, in each representation.
_FRAME_BASE = """<robot name="frame_base">
  <link name="root"/>
  <link name="body"><inertial><origin xyz="0.1 0.2 0.3"/><mass value="2"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.4 0 0"/><mass value="1"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="tip"/>
  <joint name="root_fixed" type="fixed"><parent link="root"/><child link="body"/>
    <origin xyz="0.3 -0.2 0.5" rpy="0.4 -0.7 1.1"/></joint>
  <joint name="j1" type="revolute"><parent link="body"/><child link="arm"/>
    <origin xyz="0.1 0.2 0" rpy="0.2 0.1 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="arm"/><child link="tip"/>
    <origin xyz="0.5 0 0.1" rpy="0 0.3 0"/><axis xyz="1 0 0"/>
    <mimic joint="j1" multiplier="-1.5" offset="0.2"/></joint>
</robot>"""


def _load(floating: bool):
    robot = fkref.parse_urdf(_FRAME_BASE)
    robot = robot.with_floating_base() if floating else robot
    return robot, registry.get_engine("idyntree").load(robot, ModelSource(_FRAME_BASE.encode(), "<string>"))


def test_root_is_an_additional_frame_used_as_floating_base():
    _, loaded = _load(floating=True)
    model = loaded.kindyn.model()
    assert not model.isLinkNameUsed("root") and model.isFrameNameUsed("root")
    assert loaded.kindyn.getFloatingBase() == "root"


@pytest.mark.parametrize("floating", [False, True], ids=["fixed", "floating"])
def test_jacobians_and_com_match_the_reference(floating):
    # Base columns dropped (fixed) or mapped per representation (floating), the mimic
    # joint's column folded into its master's.
    robot, loaded = _load(floating)
    names = {a.name for a in loaded.adaptations}
    assert ("base_velocity_mapped" if floating else "base_columns_dropped") in names
    assert "mimic_columns_folded" in names
    B = 6
    q = robot.random_configuration(rng=5, batch_size=B)
    values, _ = robot.joint_values(q, B)
    for frame in loaded.jacobian_frames:
        got, ref = loaded.link_jacobians(values, B, frame), robot.jacobians(q, frame, batch_size=B)
        assert set(got) == set(robot.link_names)
        assert max(np.abs(got[k] - ref[k]).max() for k in ref) < 1e-12, frame
    got = loaded.center_of_mass(values, B)
    assert np.abs(got["com"] - robot.center_of_mass(q, batch_size=B)).max() < 1e-12
    assert np.abs(got["com_jacobian"] - robot.center_of_mass_jacobian(q, batch_size=B)).max() < 1e-12


def test_mixed_base_velocity_is_the_references():
    # Why MIXED needs no base map: its base velocity is the base origin's velocity and
    # the angular velocity, both in world axes (fkref's floating-base coordinates), so a
    # link's base block is [[I, -(p_link - p_base) x], [0, I]] in world axes.
    import idyntree.bindings as idt

    _, loaded = _load(floating=True)
    kd = loaded.kindyn
    world_H_base = idt.Transform(idt.Rotation.RPY(0.3, -0.2, 0.9), idt.Position(0.5, -1.0, 2.0))
    kd.setRobotState(world_H_base, np.array([0.4, -0.6]), np.zeros(6), np.zeros(2), np.array([0.0, 0.0, -9.81]))
    kd.setFrameVelocityRepresentation(idt.MIXED_REPRESENTATION)
    J = idt.MatrixDynSize(6, 8)
    index = kd.model().getFrameIndex("tip")
    assert kd.getFrameFreeFloatingJacobian(index, J)
    H = kd.getWorldTransform(index).asHomogeneousTransform()
    d = H.toNumPy()[:3, 3] - np.array([0.5, -1.0, 2.0])
    skew = np.array([[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]])
    expected = np.block([[np.eye(3), -skew], [np.zeros((3, 3)), np.eye(3)]])
    assert np.allclose(J.toNumPy()[:, :6], expected, atol=1e-12)
