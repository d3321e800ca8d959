"""Drake's adapter: the engine behaviours its adaptations rest on, checked through
pydrake's public API, so that a change in Drake shows here by name.

MJCF and SDFormat (``Parser.AddModels``): the models its parsers read right agree with
the reference (FK, Jacobians in the three frames, centre of mass; from a file and from
text without a path), through each mapping (unnamed MJCF bodies and joints, free and
ball joints, nested SDFormat models, closed loops cut, floating base); every MJCF and
SDFormat finding still reproduces on its minimal model (``fkref/corpus/models/drake_*``),
matched exactly as the corpus matches it; and what the findings rest on is shown
through pydrake's own API."""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np
import pytest

import fkref
from fkref import corpus
from fkref.engines import base, registry
from fkref.engines.registry import finding_for
from fkref.harness.runner import run_case
from fkref.readers.source import ModelSource, read_source

pytest.importorskip("pydrake")
from fkref.engines.drake.common import DrakeModel, drake_messages
from fkref.engines.drake.findings import MJCF_SDF_FINDINGS

_MIMIC = """<robot name="mimic">
  <link name="base"/><link name="master"/><link name="follower"/>
  <joint name="master_joint" type="revolute">
    <parent link="base"/><child link="master"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="follower_joint" type="revolute">
    <parent link="base"/><child link="follower"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
    <mimic joint="master_joint" multiplier="2"/>
  </joint>
</robot>"""


def _load(text: str, robot: fkref.Robot | None = None):
    robot = robot or fkref.parse_urdf(text)
    return robot, registry.get_engine("drake").load(robot, ModelSource(text.encode(), "<string>"))


def test_parser_warnings_are_collected_not_printed(capfd):
    model = corpus.get("panda")  # <safety_controller> tags: Drake warns once per joint
    before = logging.getLogger("drake").handlers[:]
    loaded = registry.get_engine("drake").load(model.load(), model.model_source)
    assert isinstance(loaded, DrakeModel)
    out, err = capfd.readouterr()
    assert (out, err) == ("", "")
    assert any("safety_controller" in m for m in loaded.parser_warnings), loaded.parser_warnings
    assert logging.getLogger("drake").handlers == before  # the collector is removed again


def test_coupler_constraints_are_not_kinematic():
    # Drake's parser turns <mimic> into a coupler constraint, which SetPositions does
    # not follow: the follower stays put when only the master moves. Why the adapter
    # drives mimic joints (adaptation "mimic_driven_by_adapter").
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(time_step=0.0)
    with drake_messages():
        Parser(plant).AddModelsFromString(_MIMIC, "urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    assert plant.num_constraints() == 1
    context = plant.CreateDefaultContext()
    q = np.zeros(plant.num_positions())
    q[plant.GetJointByName("master_joint").position_start()] = 0.5
    plant.SetPositions(context, q)  # type: ignore[arg-type]  # pydrake's stubs: ndarray[float64, ...] matches no array
    follower = plant.EvalBodyPoseInWorld(context, plant.GetBodyByName("follower"))
    assert np.allclose(follower.rotation().matrix(), np.eye(3))

    robot, loaded = _load(_MIMIC)
    assert "mimic_driven_by_adapter" in [a.name for a in loaded.adaptations]
    got = loaded.fk({"master_joint": 0.5})["follower"]
    assert fkref.rotation_error(got, robot.fk({"master_joint": 0.5})["follower"]).max() < 1e-12


@pytest.mark.parametrize("axis", [(0, 0, 1), (0, 0, -1), (1, 0, 0), (0.6, 0, 0.8), (-1.061, 0.57, -0.49)])
def test_planar_frame_has_the_reference_plane_axes(axis):
    # The adapter converts fkref's in-plane (x, y) into the axes of Drake's PlanarJoint
    # frame F; measured, those are fkref.spatial.plane_basis's, so the map is the
    # identity. When this fails, Drake chose other axes: the conversion still holds,
    # but the module docstring's "no adaptation is listed" does not.
    text = f"""<robot name="p"><link name="a"/><link name="b"/>
      <joint name="j" type="planar"><parent link="a"/><child link="b"/>
        <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 1.0"/><axis xyz="{' '.join(map(str, axis))}"/></joint></robot>"""
    robot, loaded = _load(text)
    [(_, _, _, xy)] = loaded.slots
    assert np.allclose(xy, np.eye(2), atol=1e-15), xy
    assert "planar_axes_converted" not in [a.name for a in loaded.adaptations]
    q = {"j": np.array([[0.3, -0.7, 2.0], [-1.0, 0.4, -3.0]])}
    got, ref = loaded.fk(q), robot.fk(q)
    assert max(fkref.position_error(got[k], ref[k]).max() for k in ref) < 1e-12


def test_floating_base_uses_drakes_quaternion_layout():
    model = corpus.get("edge/joint_types")
    robot = model.load().with_floating_base()
    loaded = registry.get_engine("drake").load(robot, model.model_source)
    assert isinstance(loaded, DrakeModel)
    [(name, _, idx, _)] = [s for s in loaded.slots if s[0] == robot.floating_base]
    joint = loaded.plant.GetJointByName(name)
    assert joint.type_name() == "quaternion_floating"
    start = joint.position_start()
    # fkref's (x, y, z, qw, qx, qy, qz) land on Drake's (qw, qx, qy, qz, x, y, z).
    assert idx == [start + 4, start + 5, start + 6, start, start + 1, start + 2, start + 3]


def _free_body_plant():
    from pydrake.multibody.plant import MultibodyPlant
    from pydrake.multibody.tree import QuaternionFloatingJoint, SpatialInertia

    plant = MultibodyPlant(time_step=0.0)
    body = plant.AddRigidBody("b", SpatialInertia.SolidSphereWithMass(1.0, 0.1))
    plant.AddJoint(QuaternionFloatingJoint("free", plant.world_frame(), body.body_frame()))
    plant.Finalize()
    return plant, body


def test_spatial_rows_and_free_velocity_are_angular_first():
    # Why the adapter swaps rows (SPATIAL_ROWS_SWAPPED) and the free flyer's columns
    # (FREE_VELOCITY_SWAPPED): Drake's spatial Jacobian is [w; v], and the quaternion
    # floating joint's v is (w_WB, v_WBo), both in world axes. A free body's Jacobian
    # at its origin in the world is then the identity, whatever its pose.
    from pydrake.math import RigidTransform, RollPitchYaw
    from pydrake.multibody.tree import JacobianWrtVariable

    plant, body = _free_body_plant()
    joint = plant.GetJointByName("free")
    assert [joint.velocity_suffix(i) for i in range(6)] == ["wx", "wy", "wz", "vx", "vy", "vz"]
    context = plant.CreateDefaultContext()
    # pydrake's stubs want an ndarray[float64, ...] (no array matches it) where pybind11 converts a list
    pose = RigidTransform(RollPitchYaw(0.3, -0.4, 1.2), [0.5, -1.0, 2.0])  # type: ignore[call-overload]
    plant.SetFreeBodyPose(context, body, pose)
    world = plant.world_frame()
    J = plant.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kV, body.body_frame(), np.zeros(3), world, world)
    assert np.allclose(J, np.eye(6), atol=1e-15)


def test_jacobians_and_com_match_the_reference_with_every_mapping():
    # Floating base (columns swapped), planar joint (Drake's F axes) and mimic joints
    # (folded), in the three frames.
    for name in ("edge/planar_tilted", "edge/mimic_chain"):
        model = corpus.get(name)
        robot = model.load().with_floating_base()
        loaded = registry.get_engine("drake").load(robot, model.model_source)
        assert {"spatial_rows_swapped", "free_velocity_swapped"} <= {a.name for a in loaded.adaptations}
        assert loaded.jacobian_frames == ("world_aligned", "local", "world")
        B = 4
        q = robot.random_configuration(rng=7, batch_size=B)
        values, _ = robot.joint_values(q, B)
        for frame in loaded.jacobian_frames:
            got, ref = loaded.link_jacobians(values, B, frame), robot.jacobians(q, frame, batch_size=B)
            assert max(np.abs(got[k] - ref[k]).max() for k in ref) < 1e-12, (name, frame)
        if robot.mass > 0:
            got = loaded.center_of_mass(values, B)
            assert np.abs(got["com"] - robot.center_of_mass(q, batch_size=B)).max() < 1e-12
            assert np.abs(got["com_jacobian"] - robot.center_of_mass_jacobian(q, batch_size=B)).max() < 1e-12


def test_massless_link_with_inertia_weighs_one_kg():
    # The finding on bolt and edge/drake_massless_inertia: a link of mass 0 with a
    # non-zero <inertia> is non-physical to Drake's parser, which warns and substitutes
    # a 1 kg sphere (ParseSpatialInertia's "plausible dummy mass").
    model = corpus.get("edge/drake_massless_inertia")
    robot = model.load()
    loaded = registry.get_engine("drake").load(robot, model.model_source)
    assert isinstance(loaded, DrakeModel)
    assert any("mass > 0" in m for m in loaded.parser_warnings), loaded.parser_warnings
    tip = loaded.plant.GetBodyByName("tip")
    assert tip.default_mass() == pytest.approx(1.0)
    assert robot.link("tip").mass == 0.0
    values, _ = robot.joint_values({"hinge": 0.0}, None)
    assert loaded.center_of_mass(values, 1)["com"][0] == pytest.approx([0.5, 0.0, 0.0])
    assert robot.center_of_mass({"hinge": 0.0}) == pytest.approx([0.25, 0.0, 0.0])


_WORLD_MASS = """<robot name="world_mass">
  <link name="world"><inertial><origin xyz="1 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="world"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
</robot>"""


def test_world_link_inertial_is_ignored():
    # The finding on edge/mujoco_world_link_mass: Drake's world body takes no mass, so
    # the parser drops the <inertial> of a link named "world" (with a warning) and the
    # centre of mass is the arm's alone.
    robot, loaded = _load(_WORLD_MASS)
    assert any('"world" link' in m and "<inertial>" in m for m in loaded.parser_warnings), loaded.parser_warnings
    assert loaded.plant.CalcTotalMass(loaded.context) == pytest.approx(1.0)
    values, _ = robot.joint_values({"shoulder": 0.0}, None)
    assert loaded.center_of_mass(values, 1)["com"][0] == pytest.approx([0.5, 0.0, 0.0])
    assert robot.center_of_mass({"shoulder": 0.0}) == pytest.approx([2.5 / 3, 0.0, 0.0])


# -- MJCF and SDFormat ----------------------------------------------------------------------
ENGINE = registry.get_engine("drake")
TOL = ENGINE.tolerance
MODELS = corpus.EDGE_CASES_DIR


def _drake_plant(path: Path):
    """Drake's own plant of a model file, its parser's warnings collected, not finalized."""
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(time_step=0.0)
    with drake_messages() as messages:
        Parser(plant).AddModels(path)
    return plant, messages


def _assert_agrees(robot: fkref.Robot, model, batch: int = 6, com: bool = True) -> None:
    """FK, the Jacobians in every frame and the centre of mass, within Drake's tolerance."""
    q = robot.random_configuration(rng=11, batch_size=batch)
    values, _ = robot.joint_values(q, batch)
    ref, got = robot.fk(q, batch_size=batch), model.link_poses(values, batch)
    assert set(got) == set(robot.named_links)
    for link in got:
        assert fkref.position_error(got[link], ref[link]).max() < TOL.position, link
        assert fkref.rotation_error(got[link], ref[link]).max() < TOL.rotation, link
    assert model.jacobian_frames == ("world_aligned", "local", "world")
    for frame in model.jacobian_frames:
        jref, jgot = robot.jacobians(q, frame, batch_size=batch), model.link_jacobians(values, batch, frame)
        for link in jgot:
            assert np.abs(jgot[link] - jref[link]).max() < TOL.position, (link, frame)
    if com:
        assert model.com_entries == ("com", "com_jacobian")
        mass = model.center_of_mass(values, batch)
        assert np.abs(mass["com"] - robot.center_of_mass(q, batch_size=batch)).max() < TOL.position
        assert np.abs(mass["com_jacobian"] - robot.center_of_mass_jacobian(q, batch_size=batch)).max() < TOL.position


def test_it_reads_three_formats():
    assert ENGINE.formats == ("urdf", "mjcf", "sdf")


# Models its MJCF and SDFormat parsers read as the formats say: every quantity agrees.
AGREEING = [
    "edge/mjcf_angle_degree", "edge/mjcf_angle_radian", "edge/mjcf_ball", "edge/mjcf_ref", "edge/mjcf_include",
    "edge/sdf_nested", "edge/sdf_ball", "edge/sdf_world_joint", "edge/sdf_joint_pose", "edge/sdf_closed_loop",
    "edge/drake_sdf_include_part", "sdf/cassie_v2",
]


@pytest.mark.parametrize("name", AGREEING)
def test_mjcf_and_sdf_models_it_reads_right_agree(name):
    m = corpus.get(name)
    for result in run_case(m.load(), m.model_source, name, "drake", n_poses=16, find_reproducer=False):
        assert str(result.status) == "agree", (result.quantity, result.reason, result.disagreeing_links)
        assert result.max_position_error is not None and result.max_position_error < TOL.position


@pytest.mark.parametrize("name", ["edge/sdf_nested", "edge/sdf_ball", "edge/drake_sdf_include_part"])
def test_sdf_with_a_floating_base_agrees(name):
    # The QuaternionFloatingJoint the adapter adds (its (w, v) columns swapped), on top of
    # nested instances and ball joints.
    m = corpus.get(name)
    robot = m.load().with_floating_base()
    model = ENGINE.load(robot, m.model_source)
    names = {a.name for a in model.adaptations}
    assert {"floating_base_quaternion_joint", "free_velocity_swapped"} <= names and "root_welded" not in names
    _assert_agrees(robot, model)


def test_text_without_a_path_is_read_from_its_text():
    # Standard input: no path, so AddModelsFromString (MJCF "xml", SDFormat "sdf").
    for path in (MODELS / "mjcf_ball.xml", MODELS / "sdf_nested.sdf"):
        text = path.read_bytes()
        source = ModelSource(text, "<stdin>", "mjcf" if path.suffix == ".xml" else "sdf")
        robot = source.load()
        _assert_agrees(robot, ENGINE.load(robot, source))


_UNNAMED = """<mujoco model="unnamed">
  <compiler angle="radian"/>
  <worldbody>
    <body name="two">
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint axis="0 0 1"/>
      <joint axis="0 1 0"/>
      <body pos="0.3 0 0">
        <inertial pos="0 0.1 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint axis="1 0 0" pos="0 0 0.1"/>
        <body pos="0 0.2 0"/>
      </body>
    </body>
    <body pos="1 0 0" quat="0.8 0 0.6 0">
      <freejoint/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="hand" pos="0 0 0.2">
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.01 0.01 0.01"/>
        <joint name="wrist" type="ball"/>
      </body>
    </body>
  </worldbody>
</mujoco>"""


def test_unnamed_mjcf_bodies_and_joints_are_matched_to_drakes_names(tmp_path):
    # "two" has two joints at its parent's origin (where Drake's placement of the first is
    # right), so Drake's dummy body two0 shifts its numbering of the unnamed bodies:
    # MuJoCo's body 2 is Drake's body3, its unnamed joint "two-body3"; the free joint is
    # Drake's floating joint named after its body.
    path = tmp_path / "unnamed.xml"
    path.write_text(_UNNAMED)
    source = read_source(path)
    robot = source.load()
    assert robot.named_links == ("world", "two", "body#2", "body#3", "body#4", "hand")
    model = ENGINE.load(robot, source)
    assert isinstance(model, DrakeModel)
    plant = model.plant
    from pydrake.multibody.tree import BodyIndex

    drake_names = {link: plant.get_body(BodyIndex(i)).name() for link, i in model.body_indices.items()}
    assert drake_names == {"world": "world", "two": "two", "body#2": "body3", "body#3": "body4",
                           "body#4": "body5", "hand": "hand"}
    joints = {name: plant.GetJointByName(name) for name in ("world-two0", "two0-two", "two-body3", "body5")}
    assert joints["body5"].type_name() == "quaternion_floating"
    slots = {name: idx for name, _, idx, _ in model.slots}
    assert slots["joint#0"] == [joints["world-two0"].position_start()]
    assert slots["joint#2"] == [joints["two-body3"].position_start()]
    assert "mjcf_names_matched" in {a.name for a in model.adaptations}
    assert {"ball_rpy_positions", "free_velocity_swapped"} <= {a.name for a in model.adaptations}
    _assert_agrees(robot, model)


def test_ball_joint_is_roll_pitch_yaw_with_the_joint_frames_angular_velocity():
    # Why the adapter converts ball quaternions (BALL_RPY) and keeps their velocity
    # columns: BallRpyJoint's positions are roll, pitch, yaw and its velocity w_FM in F,
    # fkref's ball velocity. Gimbal lock (pitch pi/2) included: Drake's conversion keeps R.
    m = corpus.get("edge/mjcf_ball")
    robot = m.load()
    model = ENGINE.load(robot, m.model_source)
    assert isinstance(model, DrakeModel)
    balls = [(name, idx) for name, kind, idx, _ in model.slots if kind is fkref.JointType.BALL]
    assert balls
    for name, _ in balls:
        joint = model.plant.GetJointByName(name)
        assert joint.type_name() == "ball_rpy"
        assert [joint.velocity_suffix(i) for i in range(3)] == ["wx", "wy", "wz"]
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    q = {name: np.array([[c, 0.0, s, 0.0], [0.5, 0.5, 0.5, 0.5], [1.0, 0.0, 0.0, 0.0]]) for name, _ in balls}
    values, _ = robot.joint_values(q, 3)
    got, ref = model.link_poses(values, 3), robot.fk(q, batch_size=3)
    assert max(fkref.rotation_error(got[k], ref[k]).max() for k in got) < 1e-12
    assert max(fkref.position_error(got[k], ref[k]).max() for k in got) < 1e-12


def test_mass_from_geoms_means_no_center_of_mass():
    m = corpus.get("edge/mjcf_ignored")
    model = ENGINE.load(m.load(), m.model_source)
    assert model.com_entries == () and "geoms" in model.not_computed["com"]


def test_sdf_joints_live_in_their_child_links_model_instance():
    # Why joints are looked up in their child's instance (SDF_JOINT_INSTANCES): the top
    # model's "shoulder" moves the nested model's "arm::upper", and Drake files it there.
    plant, _ = _drake_plant(MODELS / "sdf_nested.sdf")
    arm = plant.GetModelInstanceByName("nested::arm")
    assert plant.HasJointNamed("shoulder", arm)
    assert not plant.HasJointNamed("shoulder", plant.GetModelInstanceByName("nested"))
    m = corpus.get("edge/sdf_nested")
    assert "sdf_joints_in_child_instance" in {a.name for a in ENGINE.load(m.load(), m.model_source).adaptations}


def test_closed_loops_are_cut_as_fkref_cuts_them():
    # Drake refuses loops (Finalize), and its RemoveJoint refuses Cassie's plant (joint
    # springs are force elements): the adapter gives Drake the text without the joints
    # fkref leaves out.
    plant, _ = _drake_plant(Path(corpus.get("sdf/cassie_v2").path))
    with pytest.raises(RuntimeError, match="loops"):
        plant.Finalize()
    plant, _ = _drake_plant(Path(corpus.get("sdf/cassie_v2").path))
    with pytest.raises(RuntimeError, match="force elements"):
        plant.RemoveJoint(plant.GetJointByName("left-pitch-rod-joint"))  # one fkref leaves out
    for name in ("edge/sdf_closed_loop", "sdf/cassie_v2"):
        m = corpus.get(name)
        robot = m.load()
        model = ENGINE.load(robot, m.model_source)
        assert "closed_loops_cut" in {a.name for a in model.adaptations}
        _assert_agrees(robot, model, batch=3)


# -- the findings ----------------------------------------------------------------------------
def _minimal_models() -> list[str]:
    return sorted({f.robot for f in ENGINE.findings if f.robot.startswith("edge/drake_")
                   and f.robot != "edge/drake_massless_inertia"})


@pytest.mark.parametrize("name", _minimal_models())
def test_each_mjcf_and_sdf_finding_reproduces_on_its_minimal_model(name):
    m = corpus.get(name)
    quantities = ("fk", "jacobian", "com")
    findings = {q: finding_for("drake", name, q) for q in quantities}
    assert any(findings.values())
    for result in run_case(m.load(), m.model_source, name, "drake", n_poses=16, find_reproducer=False,
                           findings=findings):
        finding = findings[result.quantity]
        if finding is None:
            assert str(result.status) == "agree", (result.quantity, result.reason)
        else:
            assert result.finding is not None and result.finding["match"] == "explained", (
                result.quantity, result.finding, result.reason, result.disagreeing_links)


def test_every_mjcf_and_sdf_finding_names_a_registered_model():
    registered = {m.name for m in corpus.registry()}
    missing = sorted({f.robot for f in MJCF_SDF_FINDINGS} - registered)
    assert not missing, missing


def test_a_frame_is_dropped_with_what_it_holds():
    plant, messages = _drake_plant(MODELS / "drake_frame.xml")
    assert any("'frame'" in m and "unsupported" in m for m in messages), messages
    assert not plant.HasBodyNamed("in_frame")


def test_the_joints_of_a_body_but_the_last_sit_at_the_parents_frame():
    # ParseBody's dummy body: "first" joins the world to tip0, its frame on the world body
    # at the world's origin (MuJoCo: at tip's origin, 1 m along x).
    plant, _ = _drake_plant(MODELS / "drake_multi_joint.xml")
    first = plant.GetJointByName("first")
    assert first.parent_body().name() == "world" and first.child_body().name() == "tip0"
    assert np.allclose(first.frame_on_parent().GetFixedPoseInBodyFrame().translation(), 0.0)
    assert plant.GetJointByName("second").parent_body().name() == "tip0"


def test_a_second_top_level_default_replaces_mains_joint_defaults():
    plant, _ = _drake_plant(MODELS / "drake_default_repeated.xml")
    hinge = plant.GetJointByName("hinge")
    assert np.allclose(hinge.revolute_axis(), [0.0, 0.0, 1.0])  # MuJoCo: (0, 1, 0) from the first <default>
    assert hinge.default_positions() == pytest.approx([0.5])  # the second's ref is kept


def test_a_zaxis_near_z_is_not_snapped():
    import mujoco

    plant, _ = _drake_plant(MODELS / "drake_zaxis_snap.xml")
    plant.Finalize()
    X = plant.EvalBodyPoseInWorld(plant.CreateDefaultContext(), plant.GetBodyByName("nearly_up"))
    R = X.rotation().matrix()
    assert np.arctan2(R[0, 2], R[2, 2]) == pytest.approx(1e-8, rel=1e-6)  # about y, taking z to (1e-8, 0, 1)
    m = mujoco.MjModel.from_xml_path(str(MODELS / "drake_zaxis_snap.xml"))  # MuJoCo snaps it, as fkref
    assert np.array_equal(m.body_quat[1], [1.0, 0.0, 0.0, 0.0])


def test_boundmass_is_ignored():
    plant, messages = _drake_plant(MODELS / "drake_boundmass.xml")
    assert any("boundmass" in m for m in messages), messages
    assert plant.GetBodyByName("light").default_mass() == pytest.approx(0.1)
    assert corpus.get("edge/drake_boundmass").load().link("light").mass == 1.0


@pytest.mark.parametrize(("file", "condition"), [("drake_zero_mass.xml", "'mass > 0' failed"),
                                                ("drake_empty_joint_name.xml", "!name_.empty()")])
def test_failed_assertions_are_raised_as_system_exit(file, condition):
    # pydrake turns a failed DRAKE_DEMAND into SystemExit (a C++ program aborts): the
    # adapter reports a failed load instead of letting the worker exit.
    with pytest.raises(SystemExit, match="Failure at"):
        _drake_plant(MODELS / file)
    source = read_source(MODELS / file)
    with pytest.raises(base.LoadFailed, match=condition):
        ENGINE.load(source.load(), source)


def test_a_relative_include_resolves_from_the_working_directory_only(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(RuntimeError, match="Unable to find uri"):
        _drake_plant(MODELS / "drake_sdf_include.sdf")
    monkeypatch.chdir(MODELS)
    plant, _ = _drake_plant(MODELS / "drake_sdf_include.sdf")
    assert plant.HasBodyNamed("tip", plant.GetModelInstanceByName("drake_sdf_include::finger"))
    assert os.getcwd() == str(MODELS)


def test_a_subnormal_number_fails_the_sdf_load():
    with pytest.raises(RuntimeError, match="Error reading element <pose>"):
        _drake_plant(MODELS / "drake_sdf_subnormal.sdf")
    assert corpus.get("edge/drake_sdf_subnormal").load().fk()["tip"][0, 3] == 1e-310
