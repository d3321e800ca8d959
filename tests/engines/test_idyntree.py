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


# A 1 kg point with 1e-3 kg m^2 of inertia, turned about z and slid out along x by `slide`:
# its centre of mass is Rz(turn) (slide, 0, 0), so its COM Jacobian is known exactly.
_FAR = """<robot name="far"><link name="base"/>
  <joint name="turn" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
  <link name="arm"/>
  <joint name="slide" type="prismatic"><parent link="arm"/><child link="tip"/><axis xyz="1 0 0"/>
    <limit lower="-1000" upper="1000" effort="1" velocity="1"/></joint>
  <link name="tip"><inertial><mass value="1"/>
    <inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>"""


@pytest.mark.parametrize("base_x", [0.0, 1e4])
def test_com_jacobian_loses_digits_far_from_the_base(base_x: float) -> None:
    # The finding COM_JACOBIAN_FAR_FROM_BASE (outside the corpus: the full tier's random
    # models found it), through iDynTree's API: getCenterOfMassJacobian inverts the locked
    # inertia about the base, so its error grows with the distance from the base (not from
    # the world's origin), while the reference stays at float64 rounding.
    import idyntree.bindings as idt

    from fkref.engines.idyntree import FINDINGS as IDYNTREE_FINDINGS

    assert IDYNTREE_FINDINGS["COM_JACOBIAN_FAR_FROM_BASE"].quantity == "com"
    loader = idt.ModelLoader()
    assert loader.loadModelFromString(_FAR)
    kd = idt.KinDynComputations()
    assert kd.loadRobotModel(loader.model()) and kd.setFloatingBase("base")
    assert kd.setFrameVelocityRepresentation(idt.MIXED_REPRESENTATION)
    robot, turn, errors = fkref.parse_urdf(_FAR), 0.3, {}
    for slide in (1.0, 10.0, 100.0):
        world_H_base = idt.Transform(idt.Rotation.Identity(), idt.Position(base_x, 0.0, 0.0))
        kd.setRobotState(world_H_base, np.array([turn, slide]), np.zeros(6), np.zeros(2), np.array([0.0, 0.0, -9.81]))
        J = idt.MatrixDynSize(3, 8)
        assert kd.getCenterOfMassJacobian(J)
        exact = np.array([[-slide * np.sin(turn), np.cos(turn)], [slide * np.cos(turn), np.sin(turn)], [0.0, 0.0]])
        errors[slide] = np.abs(J.toNumPy()[:, 6:] - exact).max()
        ref = robot.center_of_mass_jacobian({"turn": turn, "slide": slide})
        assert np.abs(ref - exact).max() <= 4 * slide * np.finfo(float).eps  # the reference: rounding
    assert errors[1.0] < 1e-11  # ...close to the base it is fine,
    assert errors[10.0] > 1e-10 and errors[100.0] > 1e3 * errors[10.0] / 10  # ...far out it is not
    assert registry.get_engine("idyntree").random_models.get("far_links") is False  # its random models stay near
