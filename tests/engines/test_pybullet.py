"""PyBullet's own URDF link frame (getLinkState entries 4 and 5) is float32; what its
Jacobian adaptations rest on; and its MJCF and SDFormat paths.

`fkref.engines.pybullet.findings.LINK_FRAME_FLOAT32`: b3GetLinkState (PhysicsClientC_API.cpp)
computes ``worldLinkFramePosition/Orientation`` with b3Transform, which is float32 in
pybullet's build (no B3_USE_DOUBLE_PRECISION); the centre-of-mass pose it starts from is
float64. The adapter composes the link frame itself; this reproduces the finding through
PyBullet's public API on a two-link model.

MJCF and SDFormat (``loadMJCF``, ``loadSDF``): the models its importers read right agree
with the reference (FK and Jacobians, from a file and from text without a path); every
MJCF and SDFormat finding still reproduces on its minimal model
(``fkref/corpus/models/pybullet_*``), matched exactly as the corpus matches it; and what the
findings and adaptations rest on is shown through PyBullet's own API: ``ref`` never read,
a joint without a type dropped, numbers parsed as float32, a joint's ``<pose>`` never
read, and the crashes the adapter's subprocess probe turns into load failures.
"""

from __future__ import annotations

import os
import tempfile
from typing import Any

import numpy as np
import pytest

import fkref
from fkref import corpus
from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.engines.registry import finding_for, get_engine
from fkref.harness.runner import run_case
from fkref.readers.source import ModelSource, read_source

pybullet = pytest.importorskip("pybullet")

URDF = """<robot name="t"><link name="a"/><link name="b"/>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.1 0.2 0.3"/>
<axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint></robot>"""


def test_world_link_frame_is_float32() -> None:
    from pybullet_utils import bullet_client

    client = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "t.urdf")
        with open(path, "w") as f:
            f.write(URDF)
        body = client.loadURDF(path, useFixedBase=True)
    state = client.getLinkState(body, 0, computeForwardKinematics=True)
    com_position, link_frame_position = np.array(state[0]), np.array(state[4])
    # No inertial: the centre of mass is the link frame, exactly (0.1, 0.2, 0.3) in float64.
    assert np.abs(com_position - [0.1, 0.2, 0.3]).max() < 1e-15
    # Its own link frame is those numbers rounded to float32 (0.1 -> 0.10000000149011612).
    assert np.array_equal(link_frame_position, np.array([0.1, 0.2, 0.3], dtype=np.float32).astype(np.float64))
    assert np.abs(link_frame_position - [0.1, 0.2, 0.3]).max() > 1e-9


# A base whose centre of mass is off its origin and turned, a child whose centre of mass
# is off its link origin, and a floating base: what calculateJacobian's conventions (and
# the adapter's adaptations of them) turn on. No corpus robot has a turned base inertial.
_OFFSET_INERTIALS = """<robot name="offset_inertials">
  <link name="base"><inertial><origin xyz="0.1 -0.2 0.3" rpy="0.4 0.5 0.6"/><mass value="2"/>
    <inertia ixx="1" iyy="2" izz="3" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.3 0.1 -0.1" rpy="-0.3 0.2 1.0"/><mass value="1"/>
    <inertia ixx="1" iyy="2" izz="3" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="slide"><inertial><origin xyz="0.2 0 0" rpy="0 1 0"/><mass value="1"/>
    <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"/>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="slider" type="prismatic"><parent link="arm"/><child link="slide"/>
    <origin xyz="0.3 -0.1 0.2" rpy="0.5 0 0.3"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="revolute"><parent link="slide"/><child link="tip"/>
    <origin xyz="0.2 0.1 0" rpy="0 0 1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>"""


def _body(client, text: str, fixed: bool = True) -> int:
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "t.urdf")
        with open(path, "w") as f:
            f.write(text)
        return client.loadURDF(path, useFixedBase=fixed)


def test_calculate_jacobian_point_is_the_joint_pivot_in_the_base_com_frame() -> None:
    # calculateJacobian's point is measured from the link's joint pivot (the URDF link
    # origin), not from its centre of mass, and its world is the base's centre-of-mass
    # frame: adaptations "jacobian_point_from_pivot" and "jacobian_from_base_com_frame".
    from pybullet_utils import bullet_client

    robot = fkref.parse_urdf(_OFFSET_INERTIALS)
    client = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
    body = _body(client, _OFFSET_INERTIALS)
    q = [0.4, 0.2, -0.7]
    R_root_com = np.array(client.getMatrixFromQuaternion(client.getDynamicsInfo(body, -1)[4])).reshape(3, 3)
    ref = robot.jacobians({"hinge": 0.4, "slider": 0.2, "wrist": -0.7}, "world_aligned")["slide"]
    linear, angular = client.calculateJacobian(body, 1, [0.0, 0.0, 0.0], q, [0.0] * 3, [0.0] * 3)
    assert np.abs(R_root_com @ np.array(linear) - ref[:3]).max() < 1e-12
    assert np.abs(R_root_com @ np.array(angular) - ref[3:]).max() < 1e-12
    assert np.abs(np.array(linear) - ref[:3]).max() > 1e-2  # not in the root's axes
    # The URDF link origin given in the centre-of-mass frame (0.2 m from it) is not it.
    state = client.getLinkState(body, 1)
    origin_in_com = -np.array(client.getMatrixFromQuaternion(state[3])).reshape(3, 3).T @ np.array(state[2])
    linear_origin, _ = client.calculateJacobian(body, 1, origin_in_com.tolist(), q, [0.0] * 3, [0.0] * 3)
    assert np.abs(R_root_com @ np.array(linear_origin) - ref[:3]).max() > 1e-2


def test_massless_world_root_makes_a_fixed_base() -> None:
    # A root link named "world" without <inertial> weighs 0 and a massless base is fixed:
    # useFixedBase=False gives no base columns (the ur5_robot+floating_base finding).
    from pybullet_utils import bullet_client

    client = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
    for root, columns in (("world", 1), ("world_", 7)):
        body = _body(client, URDF.replace('"a"', f'"{root}"'), fixed=False)
        assert client.getDynamicsInfo(body, -1)[0] == (0.0 if root == "world" else 1.0)
        linear, _ = client.calculateJacobian(body, 0, [0.0, 0.0, 0.0], [0.3], [0.0], [0.0])
        assert len(linear[0]) == columns


@pytest.mark.parametrize("floating", [False, True])
def test_adapter_jacobians_with_turned_base_inertial(floating: bool) -> None:
    robot = fkref.parse_urdf(_OFFSET_INERTIALS)
    robot = robot.with_floating_base() if floating else robot
    model = get_engine("pybullet").load(robot, ModelSource(_OFFSET_INERTIALS.encode(), "<string>"))
    assert model.jacobian_frames == ("world_aligned",)
    q = robot.random_configuration(rng=3, batch_size=5)
    values, _ = robot.joint_values(q, 5)
    got = model.link_jacobians(values, 5, "world_aligned")
    ref = robot.jacobians(q, "world_aligned", batch_size=5)
    assert set(got) == set(robot.link_names)
    for link in got:
        assert np.abs(got[link] - ref[link]).max() < 1e-12, link


# -- MJCF and SDFormat ---------------------------------------------------------------

from fkref.engines.base import LoadFailed  # after the importorskip
from fkref.engines.pybullet.common import PybulletModel, _crash_probe, captured_output, pose
from fkref.engines.pybullet.mjcf import _mjcf_plan

ENGINE = get_engine("pybullet")
TOL = ENGINE.tolerance
MODELS = str(EDGE_CASES_DIR)

# Read right by its MJCF importer: a top-level free joint on a body whose inertial is off
# its frame, joints with ref and pos, unnamed bodies and joints (float32-exact numbers).
MJCF_AGREEING = ["edge/pybullet_mjcf_free", "edge/pybullet_mjcf_ref", "edge/pybullet_mjcf_unnamed"]

# What its SDF importer reads right: link poses in the model frame, turned, no joint
# poses (each joint frame is its child's), an inertial off its link frame, a link without
# one (1 kg at its origin), a continuous joint, an oblique hinge axis.
SDF_TEXT = """<?xml version="1.0"?>
<sdf version="1.7">
  <model name="pybullet_sdf_reads_right">
    <link name="base"><pose>0.1 0.2 0.3 0.4 0.5 0.6</pose>
      <inertial><pose>0.1 -0.2 0.05 0.3 0.2 0.1</pose><mass>2</mass>
        <inertia><ixx>1</ixx><iyy>1</iyy><izz>1</izz><ixy>0</ixy><ixz>0</ixz><iyz>0</iyz></inertia></inertial>
    </link>
    <link name="upper"><pose>0.5 0.1 0.3 -0.3 0.2 0.9</pose></link>
    <link name="slider"><pose>0.8 -0.1 0.5 0.1 -0.6 0.2</pose>
      <inertial><pose>0.05 0 0 0 0 0.4</pose><mass>1</mass>
        <inertia><ixx>1</ixx><iyy>1</iyy><izz>1</izz><ixy>0</ixy><ixz>0</ixz><iyz>0</iyz></inertia></inertial>
    </link>
    <link name="wheel"><pose>1.0 0.2 0.4 0.7 0.1 -0.5</pose></link>
    <link name="tip"><pose>1.2 0.2 0.4 0 0 0</pose></link>
    <joint name="shoulder" type="revolute">
      <parent>base</parent><child>upper</child>
      <axis><xyz>0 0.6 0.8</xyz><limit><lower>-2</lower><upper>2</upper></limit></axis>
    </joint>
    <joint name="rail" type="prismatic">
      <parent>upper</parent><child>slider</child>
      <axis><xyz>1 0 0</xyz><limit><lower>-0.5</lower><upper>0.5</upper></limit></axis>
    </joint>
    <joint name="spin" type="continuous">
      <parent>slider</parent><child>wheel</child>
      <axis><xyz>0 1 0</xyz></axis>
    </joint>
    <joint name="mount" type="fixed">
      <parent>wheel</parent><child>tip</child>
    </joint>
  </model>
</sdf>"""

# The same kind of MJCF, handed over as text without a path (standard input).
MJCF_TEXT = """<mujoco model="pybullet_mjcf_text">
  <compiler angle="radian"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="a" pos="0 0 0.5" quat="0.5 0.5 0.5 0.5">
      <inertial pos="0.125 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge" type="hinge" axis="0 0 1" ref="0.25"/>
      <body name="b" pos="0.5 0 0">
        <inertial pos="0 0.25 0" quat="0.5 -0.5 0.5 0.5" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="slide" type="slide" axis="0 1 0"/>
        <joint name="wrist" type="hinge" axis="1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>"""


def _assert_agrees(robot: fkref.Robot, model: PybulletModel, batch: int = 8) -> None:
    q = robot.random_configuration(rng=5, batch_size=batch)
    values, _ = robot.joint_values(q, batch)
    ref = robot.fk(q, batch_size=batch)
    got = model.link_poses(values, batch)
    assert set(got) == set(robot.named_links)
    for link in got:
        assert np.abs(got[link] - ref[link]).max() < TOL.position, link
    if model.jacobian_frames:
        jref = robot.jacobians(q, "world_aligned", batch_size=batch)
        jgot = model.link_jacobians(values, batch, "world_aligned")
        for link in jgot:
            assert np.abs(jgot[link] - jref[link]).max() < TOL.position, link


@pytest.mark.parametrize("name", MJCF_AGREEING)
def test_mjcf_models_it_reads_right_agree(name: str) -> None:
    m = corpus.get(name)
    for result in run_case(m.load(), m.model_source, name, "pybullet", n_poses=32, find_reproducer=False):
        expected = "unsupported" if result.quantity == "com" else "agree"
        assert str(result.status) == expected, (result.quantity, result.reason, result.disagreeing_links)
        assert result.max_position_error is None or result.max_position_error < TOL.position


def test_mjcf_adaptations_are_listed() -> None:
    for name, adaptation in [("edge/pybullet_mjcf_free", "mjcf_free_joint_as_base"),
                             ("edge/pybullet_mjcf_ref", "mjcf_ref_offset"),
                             ("edge/pybullet_mjcf_unnamed", "mjcf_unnamed_by_creation_order")]:
        m = corpus.get(name)
        model = ENGINE.load(m.load(), m.model_source)
        assert adaptation in {a.name for a in model.adaptations}, name
        assert "import_crash_probed" in {a.name for a in model.adaptations}


@pytest.mark.parametrize(("text", "fmt"), [(MJCF_TEXT, "mjcf"), (SDF_TEXT, "sdf")])
@pytest.mark.parametrize("floating", [False, True])
def test_text_without_a_path_agrees(text: str, fmt: str, floating: bool) -> None:
    # Standard input has no path: the adapter writes the text to a temporary file.
    source = ModelSource(text.encode(), "<stdin>", fmt)
    robot = source.load()
    if floating and fmt == "mjcf":  # MJCF's world body cannot float: refused before any engine
        with pytest.raises(fkref.ConfigurationError, match="the root is the world"):
            robot.with_floating_base()
        return
    robot = robot.with_floating_base() if floating else robot
    model = ENGINE.load(robot, source)
    assert isinstance(model, PybulletModel)
    assert model.jacobian_frames == ("world_aligned",)
    if fmt == "sdf":  # its root has mass: PyBullet's SDF body floats, driven or not
        assert model.base_dofs == 6
    _assert_agrees(robot, model)


def _minimal_models() -> list[str]:
    return sorted({f.robot for f in ENGINE.findings if f.robot.startswith(("edge/pybullet_mjcf", "edge/pybullet_sdf"))})


@pytest.mark.parametrize("name", _minimal_models())
def test_each_mjcf_and_sdf_finding_reproduces_on_its_minimal_model(name: str) -> None:
    m = corpus.get(name)
    quantities = ("fk", "jacobian", "com")
    findings = {q: finding_for("pybullet", name, q) for q in quantities}
    assert any(findings.values())
    for result in run_case(m.load(), m.model_source, name, "pybullet", n_poses=16, find_reproducer=False,
                           findings=findings):
        finding = findings[result.quantity]
        if finding is None:
            assert str(result.status) in ("agree", "unsupported"), (result.quantity, result.reason)
            assert str(result.status) == "agree" or "computes no" in result.reason or "refuses" in result.reason
        else:
            assert result.finding is not None and result.finding["match"] == "explained", (
                result.quantity, result.finding, result.reason, result.disagreeing_links)


def _pybullet() -> Any:
    from pybullet_utils import bullet_client

    with captured_output():
        return bullet_client.BulletClient(connection_mode=pybullet.DIRECT)


def _write(tmp: str, name: str, text: str) -> str:
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def test_mjcf_ref_is_never_read() -> None:
    # PyBullet's coordinate 0 is the file's pose, which is MuJoCo's qpos = ref (the
    # premise of adaptation mjcf_ref_offset); fkref at qpos 0 turns the body by -ref.
    text = MJCF_TEXT.replace(' ref="0.25"', ' ref="0.5"')
    robot = ModelSource(text.encode(), "<text>", "mjcf").load()
    client = _pybullet()
    with tempfile.TemporaryDirectory() as tmp:
        with captured_output():
            (_, body) = client.loadMJCF(_write(tmp, "m.xml", text))
    hinge = next(i for i in range(client.getNumJoints(body)) if client.getJointInfo(body, i)[1] == b"hinge")
    child = client.getJointInfo(body, hinge)[12].decode()
    link = next(i for i in range(client.getNumJoints(body)) if client.getJointInfo(body, i)[12] == b"a")
    client.resetJointState(body, hinge, 0.0)
    state = client.getLinkState(body, link, computeForwardKinematics=True)
    T_com = pose(state[0], state[1]) @ np.linalg.inv(pose(state[2], state[3]))
    at_ref = robot.fk({"hinge": 0.5, "slide": 0.0, "wrist": 0.0})["a"]
    at_zero = robot.fk({"hinge": 0.0, "slide": 0.0, "wrist": 0.0})["a"]
    assert child.startswith("link")  # the joint's own link; the body hangs from it
    assert np.abs(T_com - at_ref).max() < 1e-12
    assert np.abs(T_com - at_zero).max() > 0.1


def test_mjcf_joint_without_type_makes_no_joint() -> None:
    client = _pybullet()
    with captured_output() as printed:
        bodies = client.loadMJCF(os.path.join(MODELS, "pybullet_mjcf_default_hinge.xml"))
    (body,) = bodies
    assert client.getNumJoints(body) == 0  # its massless root link alone: 'arm' and 'tip' dropped
    assert client.getBodyInfo(body)[0] == b"link0_1"
    assert "expected 'type' attribute for joint" in printed[0]
    assert "multiple root links" in printed[0]


def test_mjcf_numbers_are_parsed_as_float32() -> None:
    # The same joint origin read by its URDF importer (float64) and its MJCF one (float32).
    client = _pybullet()
    mjcf = """<mujoco><worldbody><body name="b" pos="0 0 0.6">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/><joint name="j" type="hinge" axis="0 1 0"/>
      </body></worldbody></mujoco>"""
    urdf = URDF.replace('xyz="0.1 0.2 0.3"', 'xyz="0 0 0.6"')
    with tempfile.TemporaryDirectory() as tmp:
        with captured_output():
            (m,) = client.loadMJCF(_write(tmp, "m.xml", mjcf))
            u = client.loadURDF(_write(tmp, "u.urdf", urdf), useFixedBase=True)
    assert client.getJointInfo(u, 0)[14][2] == 0.6
    assert client.getJointInfo(m, 0)[14][2] == float(np.float32(0.6)) != 0.6


def test_sdf_joint_pose_is_never_read() -> None:
    # Its joint frame is the child's frame: the joint's <pose> -0.25 0 0 does not move it.
    client = _pybullet()
    with captured_output():
        (body,) = client.loadSDF(os.path.join(MODELS, "pybullet_sdf_joint_pose.sdf"))
    assert np.abs(np.array(client.getJointInfo(body, 0)[14]) - [0.5, 0.0, 0.25]).max() < 1e-15


@pytest.mark.parametrize(("loader", "model", "crash"), [
    ("loadMJCF", "pybullet_mjcf_limited_no_range.xml", "SIGABRT: terminate called after throwing an instance of "
                                                       "'std::logic_error'"),
    ("loadSDF", "sdf_closed_loop.sdf", "SIGSEGV"),
])
def test_crashes_are_probed_in_a_subprocess(loader: str, model: str, crash: str) -> None:
    path = os.path.join(MODELS, model)
    said = _crash_probe(loader, path)
    assert said is not None and crash in said
    source = read_source(path)
    with pytest.raises(LoadFailed, match="crashed the process"):
        ENGINE.load(source.load(), source)
    assert _crash_probe(loader, os.path.join(MODELS, "pybullet_mjcf_ref.xml"
                                                     if loader == "loadMJCF" else "pybullet_sdf_joint_pose.sdf")) is None


def test_mjcf_plan_replays_pybullet_names() -> None:
    path = os.path.join(MODELS, "pybullet_mjcf_unnamed.xml")
    plan = _mjcf_plan(read_source(path).text)
    client = _pybullet()
    with captured_output():
        (body,) = client.loadMJCF(path)
    links = {client.getJointInfo(body, i)[12].decode() for i in range(client.getNumJoints(body))}
    assert plan.world_root and plan.models == ["body"]
    assert set(plan.links) == {"body#1", "body#2", "body#3", "named_body"}
    assert set(plan.links.values()) <= links
    assert set(plan.joint_links) == {"joint#0", "named", "joint#2"}
    assert set(plan.joint_links.values()) <= links
