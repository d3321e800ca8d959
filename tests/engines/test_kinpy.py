"""kinpy's adapter against the reference, driving the real engine on real files.

URDF: its Jacobians (``SerialChain.jacobian``, per link and per pose), and the two limits
of its API the adapter works around: no serial chain ends at the root link, and
``calc_jacobian`` raises IndexError on a chain without a moving joint (``th[-0]`` of an
empty ``th``); those links get the empty joint Jacobian.
MJCF and SDFormat: the models it reads right agree (FK and Jacobians: each MJCF body
read from its last joint's frame, as its own ``build_serial_chain_from_mjcf`` resolves a
body, the world body the identity; SDFormat poses and Jacobian rows re-expressed in the
root link's frame); includes resolve from the file's directory; every MJCF and SDFormat
finding still reproduces on its minimal model (``fkref/corpus/models/kinpy_*``,
``pytorch_kinematics_*``), matched exactly as the corpus matches it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fkref import corpus
from fkref.engines.base import LoadFailed
from fkref.engines.compare import compare_jacobians
from fkref.engines.kinpy import findings as kinpy_findings
from fkref.engines.kinpy import mjcf as kinpy_mjcf
from fkref.engines.kinpy.common import KinpyModel
from fkref.engines.registry import finding_for, get_engine
from fkref.harness.runner import run_case
from fkref.readers.source import ModelSource

kinpy = pytest.importorskip("kinpy")

_FIXED_THEN_REVOLUTE = """<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
<joint name="f" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0 1"/></joint>
<joint name="j" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"""


def test_no_serial_chain_to_the_root_and_no_jacobian_without_a_moving_joint() -> None:
    with pytest.raises(ValueError, match="Invalid end frame name"):
        kinpy.build_serial_chain_from_urdf(_FIXED_THEN_REVOLUTE, "a")
    fixed_only = kinpy.build_serial_chain_from_urdf(_FIXED_THEN_REVOLUTE, "b")
    assert fixed_only.get_joint_parameter_names() == []
    with pytest.raises(IndexError):
        fixed_only.jacobian([])
    J = kinpy.build_serial_chain_from_urdf(_FIXED_THEN_REVOLUTE, "c").jacobian([0.3])
    assert np.allclose(J[:, 0], [0, 0, 0, 0, 0, 1])


def _errors(name: str, floating: bool) -> dict[str, float]:
    """The worst ratio to kinpy's tolerance of every link's Jacobian, keyed like findings."""
    engine = get_engine("kinpy")
    entry = corpus.get(name)
    robot = entry.load()
    if floating:
        robot = robot.with_floating_base()
    model = engine.load(robot, entry.model_source)
    B = 4
    q = robot.random_configuration(rng=0, batch_size=B)
    values, _ = robot.joint_values(q, B)
    fk = robot.fk(q, batch_size=B)
    out = {}
    for frame in model.jacobian_frames:
        got = model.link_jacobians(values, B, frame)
        assert set(got) == set(robot.link_names) - set(model.missing_links)
        ref = robot.jacobians(q, frame, batch_size=B)
        dist = {link: np.linalg.norm(fk[link][:, :3, 3], axis=-1) for link in got}
        for link, err in compare_jacobians(ref, got, dist).items():
            out[f"{link} [{frame}]"] = float(err.ratio(engine.tolerance).max())
    return out


@pytest.mark.parametrize("name, floating", [("panda", False), ("panda", True), ("edge/mimic_chain", True)])
def test_jacobians_agree(name: str, floating: bool) -> None:
    errors = _errors(name, floating)
    assert errors and max(errors.values()) <= 1.0, errors


@pytest.mark.parametrize("name", ["edge/axes", "edge/kinpy_link_origin", "edge/pybullet_prismatic_axis"])
def test_jacobian_findings_are_exactly_the_links_recorded(name: str) -> None:
    (finding,) = [f for f in get_engine("kinpy").findings if f.robot == name and f.quantity == "jacobian"]
    errors = _errors(name, False)
    assert {key for key, ratio in errors.items() if ratio > 1.0} == set(finding.links)


# -- MJCF and SDFormat -------------------------------------------------------------------------
ENGINE = get_engine("kinpy")


def test_it_reads_three_formats() -> None:
    assert ENGINE.formats == ("urdf", "mjcf", "sdf")


def _assert_agrees(robot, source, name: str) -> None:
    results = run_case(robot, source, name, "kinpy", n_poses=16, find_reproducer=False)
    assert [str(r.status) for r in results] == ["agree", "agree", "unsupported"], [
        (r.reason, r.disagreeing_links) for r in results]
    assert all(r.max_position_error is not None and r.max_position_error < ENGINE.tolerance.position
               for r in results[:2])


# What its MJCF parser reads right: joints typed on them, at the body origin, without ref;
# bodies oriented by quat; one tree under the world body.
_READABLE_MJCF = """<mujoco model="readable">
  <worldbody>
    <body name="base" pos="0 0 0.3" quat="0.9 0.1 0.3 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <body name="arm" pos="0.3 0 0" quat="1 0 -1 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="pitch" type="hinge" axis="0 1 1"/>
        <body name="fixed_plate" pos="0 0.1 0">
          <body name="slider" pos="0.2 0 0">
            <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
            <joint name="slide" type="slide" axis="1 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>"""


def test_mjcf_it_reads_right_agrees(tmp_path: Path) -> None:
    path = tmp_path / "readable.xml"
    path.write_text(_READABLE_MJCF)
    source = ModelSource(path.read_bytes(), str(path), "mjcf", str(path))
    robot = source.load()
    model = ENGINE.load(robot, source)
    assert isinstance(model, KinpyModel)
    assert {a.name for a in model.adaptations} == {"mjcf_body_after_its_joints", "mjcf_world_identity"}
    assert model.links["arm"] == ("arm_child", "pitch_joint_frame") and model.links["world"] is None
    _assert_agrees(robot, source, "readable")


def test_the_link_named_after_a_body_is_the_body_before_its_joints_move_it() -> None:
    chain = kinpy.build_chain_from_mjcf(_READABLE_MJCF)
    still, moved = (chain.forward_kinematics({"yaw": q, "pitch": 0.0, "slide": 0.0}) for q in (0.0, 1.0))
    assert np.allclose(still["base"].matrix(), moved["base"].matrix())
    assert not np.allclose(still["base_child"].matrix(), moved["base_child"].matrix())
    # The frame its serial chains resolve the body to: the adapter's.
    for body in ("base", "arm", "fixed_plate", "slider"):
        serial = kinpy.build_serial_chain_from_mjcf(_READABLE_MJCF, body)
        assert serial._serial_frames[-1].name == kinpy_mjcf._mjcf_frame(chain, body).name


def test_mjcf_includes_resolve_from_the_files_directory() -> None:
    # Without model_dir its parser cannot open the include; with it, it reads on to the
    # joints without type= (a finding).
    m = corpus.get("edge/mjcf_include")
    with pytest.raises(FileNotFoundError):
        kinpy.build_chain_from_mjcf(m.model_source.text)
    with pytest.raises(LoadFailed, match="KeyError: None"):
        ENGINE.load(m.load(), m.model_source)


@pytest.mark.parametrize("name", ["dm_control/point_mass", "edge/pytorch_kinematics_sdf_rpy"])
def test_corpus_models_it_reads_right_agree(name: str) -> None:
    # point_mass: two slides in one body at its origin; the SDFormat model's root link is
    # pitched, so its poses and Jacobian rows are re-expressed in that link's frame.
    m = corpus.get(name)
    _assert_agrees(m.load(), m.model_source, name)


def _minimal_models() -> list[str]:
    return sorted({f.robot for f in ENGINE.findings
                   if f.robot.startswith(("edge/kinpy_mjcf_", "edge/kinpy_sdf_", "edge/pytorch_kinematics_"))})


@pytest.mark.parametrize("name", _minimal_models())
def test_each_mjcf_and_sdf_finding_reproduces_on_its_minimal_model(name: str) -> None:
    m = corpus.get(name)
    findings = {q: finding_for("kinpy", name, q) for q in ("fk", "jacobian", "com")}
    assert any(findings.values())
    for result in run_case(m.load(), m.model_source, name, "kinpy", n_poses=16, find_reproducer=False,
                           findings=findings):
        finding = findings[result.quantity]
        if finding is None:
            assert str(result.status) in ("agree", "unsupported"), (result.quantity, result.reason)
        else:
            assert result.finding is not None and result.finding["match"] == "explained", (
                result.quantity, result.finding, result.reason, result.disagreeing_links)


def test_every_mjcf_and_sdf_finding_names_a_registered_model() -> None:
    registered = {m.name for m in corpus.registry()}
    missing = sorted({f.robot for f in kinpy_findings.MJCF_FINDINGS + kinpy_findings.SDF_FINDINGS} - registered)
    assert not missing, missing


def test_notes_follow_the_format() -> None:
    notes = ENGINE.notes(corpus.get("edge/kinpy_mjcf_two_trees").load())
    assert any("only the first body of <worldbody>, not second" in n for n in notes)
    assert not any("missing <axis>" in n for n in notes)
    assert any("ignores the <pose> of the joints" in n for n in ENGINE.notes(corpus.get("edge/kinpy_sdf_joint_pose").load()))
