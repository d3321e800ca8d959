"""pytorch-kinematics' adapter against the reference, driving the real engine on real files.

URDF: its Jacobians (batched ``SerialChain.jacobian``, one serial chain per link); the
serial chain the adapter builds from the path's frames is the one ``SerialChain(chain,
link)`` builds; and what its API needs: a float64 dtype (its default float32 fails on a
float64 chain).
MJCF and SDFormat: the models it reads right agree (FK and Jacobians, within its
float32-origin tolerance: through MuJoCo's compiler for MJCF, includes from the file's
directory and from text without a path; SDFormat re-expressed in the root link's
frame); its MJCF build is ``build_chain_from_mjcf`` with the joint-type map keyed by int,
without which it fails on every joint (the outside-corpus finding); its serial chains are
its own on both formats; every MJCF and SDFormat finding still reproduces on its minimal
model (``fkref/corpus/models/kinpy_*``, ``pytorch_kinematics_*``), matched exactly as the
corpus matches it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fkref import corpus
from fkref.corpus import EDGE_CASES_DIR
from fkref.engines.compare import compare_jacobians
from fkref.engines.pytorch_kinematics import findings as pk_findings
from fkref.engines.pytorch_kinematics.common import PytorchKinematicsModel
from fkref.engines.registry import finding_for, get_engine
from fkref.harness.runner import run_case
from fkref.readers.source import ModelSource

pk = pytest.importorskip("pytorch_kinematics")
torch = pytest.importorskip("torch")


def _load(name: str, floating: bool = False):
    entry = corpus.get(name)
    robot = entry.load()
    if floating:
        robot = robot.with_floating_base()
    return robot, get_engine("pytorch-kinematics").load(robot, entry.model_source)


def test_path_serial_chain_is_the_engines_own() -> None:
    robot, model = _load("panda")
    th = torch.from_numpy(np.random.default_rng(0).uniform(-1, 1, (3, 9)))
    for link in ("panda_link4", "panda_hand_tcp", "panda_leftfinger"):
        own = pk.SerialChain(model.chain, link, dtype=torch.float64)
        ours = model._serial_chain(link)
        assert own.get_joint_parameter_names() == ours.get_joint_parameter_names()
        n = len(own.get_joint_parameter_names())
        assert torch.equal(own.jacobian(th[:, :n]), ours.jacobian(th[:, :n]))
    with pytest.raises(RuntimeError, match="expected scalar type Double"):
        pk.SerialChain(model.chain, "panda_link4").jacobian(th[:, :4])


def _errors(name: str, floating: bool) -> dict[str, float]:
    """The worst ratio to the engine's tolerance of every link's Jacobian, keyed like findings."""
    robot, model = _load(name, floating)
    tolerance = get_engine("pytorch-kinematics").tolerance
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
            out[f"{link} [{frame}]"] = float(err.ratio(tolerance).max())
    return out


@pytest.mark.parametrize("name, floating", [("panda", False), ("panda", True), ("edge/mimic_chain", True)])
def test_jacobians_agree(name: str, floating: bool) -> None:
    errors = _errors(name, floating)
    assert errors and max(errors.values()) <= 1.0, errors


@pytest.mark.parametrize("name", ["edge/axes", "edge/kinpy_link_origin"])
def test_jacobian_findings_are_exactly_the_links_recorded(name: str) -> None:
    engine = get_engine("pytorch-kinematics")
    (finding,) = [f for f in engine.findings if f.robot == name and f.quantity == "jacobian"]
    errors = _errors(name, False)
    assert {key for key, ratio in errors.items() if ratio > 1.0} == set(finding.links)


def test_no_jacobian_for_a_path_too_deep_for_its_serial_chain() -> None:
    robot, model = _load("edge/deep_chain")
    assert model.jacobian_frames == ()
    assert any("too deep" in note for note in get_engine("pytorch-kinematics").notes(robot))


# -- MJCF and SDFormat -------------------------------------------------------------------------
ENGINE = get_engine("pytorch-kinematics")


def test_it_reads_three_formats() -> None:
    assert ENGINE.formats == ("urdf", "mjcf", "sdf")


def _agrees(name: str) -> list:
    m = corpus.get(name)
    results = run_case(m.load(), m.model_source, name, "pytorch-kinematics", n_poses=16, find_reproducer=False)
    for result in results:
        if result.quantity == "com":
            assert str(result.status) == "unsupported"
            continue
        assert str(result.status) == "agree", (result.quantity, result.reason, result.disagreeing_links)
        assert result.max_position_error is not None and result.max_position_error <= ENGINE.tolerance.position
    return results


# MJCF models its reader (through MuJoCo's compiler: defaults, frames, degrees, eulerseq,
# every orientation form, includes from the file's directory) reads as MuJoCo does.
@pytest.mark.parametrize("name", [
    "mjcf/panda", "mjcf/talos_reduced", "dm_control/reacher", "edge/mjcf_orientations", "edge/mjcf_eulerseq_mixed",
    "edge/mjcf_include", "edge/kinpy_mjcf_defaults", "edge/kinpy_mjcf_orientations", "edge/kinpy_mjcf_two_trees",
])
def test_mjcf_models_it_reads_right_agree(name: str) -> None:
    (fk, *_) = _agrees(name)
    assert "mjcf_joint_types_by_int" in {a["name"] for a in fk.adaptations}


_PITCH_ONLY_SDF = """<sdf version="1.7"><model name="pitch_only">
  <link name="base"><pose>0.1 0.2 0.5 0 0.3 0</pose>{I}</link>
  <link name="arm"><pose>0.4 0.2 0.5 0 -0.6 0</pose>{I}</link>
  <link name="hand"><pose>0.7 0.2 0.6 0 0.2 0</pose>{I}</link>
  <joint name="shoulder" type="revolute"><parent>base</parent><child>arm</child>
    <axis><xyz>0 1 1</xyz><limit><lower>-2</lower><upper>2</upper></limit></axis></joint>
  <joint name="slide" type="prismatic"><parent>arm</parent><child>hand</child>
    <axis><xyz>1 0 0</xyz><limit><lower>-0.5</lower><upper>0.5</upper></limit></axis></joint>
</model></sdf>""".replace("{I}", "<inertial><mass>1</mass><inertia><ixx>1</ixx><ixy>0</ixy><ixz>0</ixz><iyy>1</iyy>"
                                 "<iyz>0</iyz><izz>1</izz></inertia></inertial>")


def test_sdf_it_reads_right_agrees_in_the_root_links_frame(tmp_path: Path) -> None:
    # Poses pitched only (its roll and yaw are swapped: a finding), the root link posed:
    # its own poses are in the model frame, re-expressed in the root link's.
    path = tmp_path / "pitch_only.sdf"
    path.write_text(_PITCH_ONLY_SDF)
    source = ModelSource(path.read_bytes(), str(path), "sdf", str(path))
    robot = source.load()
    model = ENGINE.load(robot, source)
    assert [a.name for a in model.adaptations] == ["sdf_root_link_frame"]
    results = run_case(robot, source, "pitch_only", "pytorch-kinematics", n_poses=16, find_reproducer=False)
    assert [str(r.status) for r in results] == ["agree", "agree", "unsupported"], [r.reason for r in results]
    own = pk.build_chain_from_sdf(_PITCH_ONLY_SDF).forward_kinematics(torch.zeros(1, 2))["base"].get_matrix()[0]
    assert np.allclose(own[:3, 3].numpy(), [0.1, 0.2, 0.5], atol=1e-7)  # the model frame's


def test_mjcf_from_text_without_a_path() -> None:
    path = EDGE_CASES_DIR / "kinpy_mjcf_orientations.xml"
    source = ModelSource(path.read_bytes(), "<stdin>", "mjcf")
    robot = source.load()
    model = ENGINE.load(robot, source)
    q = robot.random_configuration(rng=1, batch_size=3)
    ref, got = robot.fk(q, batch_size=3), model.fk(q, batch_size=3)
    assert set(got) == set(robot.named_links)
    assert max(np.abs(got[link] - ref[link]).max() for link in got) < ENGINE.tolerance.position


def test_its_mjcf_build_is_build_chain_from_mjcf_with_the_joint_types_keyed_by_int(monkeypatch) -> None:
    import pytorch_kinematics.mjcf as pk_mjcf

    path = EDGE_CASES_DIR / "kinpy_mjcf_orientations.xml"
    m = corpus.get("edge/kinpy_mjcf_orientations")
    loaded = ENGINE.load(m.load(), m.model_source)
    assert isinstance(loaded, PytorchKinematicsModel)
    ours = loaded.chain
    monkeypatch.setattr(pk_mjcf, "JOINT_TYPE_MAP", {int(k): v for k, v in pk_mjcf.JOINT_TYPE_MAP.items()})
    own = pk.build_chain_from_mjcf(path.read_text()).to(dtype=torch.float64)
    assert own.get_frame_names(exclude_fixed=False) == ours.get_frame_names(exclude_fixed=False)
    assert own.get_joint_parameter_names() == ours.get_joint_parameter_names()
    th = torch.from_numpy(np.random.default_rng(0).uniform(-1, 1, (4, own.n_joints)))
    a, b = own.forward_kinematics(th), ours.forward_kinematics(th)
    assert all(torch.equal(a[name].get_matrix(), b[name].get_matrix()) for name in a)


def test_outside_corpus_finding_its_mjcf_reader_fails_on_every_joint_with_mujoco_4() -> None:
    # MJCF_JOINT_TYPE_KEYERROR: build_chain_from_mjcf as it is, on a model with a hinge.
    (finding,) = ENGINE.findings_outside_corpus
    assert finding.status == "outside_corpus" and "KeyError" in finding.summary
    text = (EDGE_CASES_DIR / "kinpy_mjcf_joint_ref.xml").read_text()
    with pytest.raises(KeyError):
        pk.build_chain_from_mjcf(text)


@pytest.mark.parametrize("name, link", [("edge/pytorch_kinematics_unnamed_bodies", "tip"),
                                        ("edge/kinpy_sdf_relative_to", "hand")])
def test_path_serial_chain_is_the_engines_own_on_mjcf_and_sdf(name: str, link: str) -> None:
    # Its SerialChain resets the root's offsets (SDFormat: the root link's pose) and finds
    # each frame of the path by name (unnamed MJCF bodies: the first frame named "").
    m = corpus.get(name)
    model = ENGINE.load(m.load(), m.model_source)
    assert isinstance(model, PytorchKinematicsModel)
    own = pk.SerialChain(model.chain, link, dtype=torch.float64)
    ours = model._serial_chain(link)
    n = len(own.get_joint_parameter_names())
    th = torch.from_numpy(np.random.default_rng(0).uniform(-1, 1, (3, n)))
    assert own.get_joint_parameter_names() == ours.get_joint_parameter_names()
    assert torch.equal(own.jacobian(th), ours.jacobian(th))


def test_unnamed_mjcf_bodies_share_one_frame_name() -> None:
    m = corpus.get("edge/pytorch_kinematics_unnamed_bodies")
    model = ENGINE.load(m.load(), m.model_source)
    assert set(model.missing_links) == {"body#1", "body#3"}
    assert all("2 frames named ''" in why for why in model.missing_links.values())


def test_notes_follow_the_format() -> None:
    mjcf = corpus.get("edge/kinpy_mjcf_joint_ref").load()
    notes = ENGINE.notes(mjcf)
    assert any("ignores the ref of hinge_ref, slide_ref" in n for n in notes)
    assert not any("missing <axis>" in n for n in notes)  # MJCF's missing axis is z, as its
    assert any("pos" in n for n in ENGINE.notes(corpus.get("edge/kinpy_mjcf_joint_pos").load()))
    assert any("roll and yaw" in n for n in ENGINE.notes(corpus.get("edge/pytorch_kinematics_sdf_rpy").load()))


def _minimal_models() -> list[str]:
    return sorted({f.robot for f in ENGINE.findings
                   if f.robot.startswith(("edge/kinpy_mjcf_", "edge/kinpy_sdf_", "edge/pytorch_kinematics_"))})


@pytest.mark.parametrize("name", _minimal_models())
def test_each_mjcf_and_sdf_finding_reproduces_on_its_minimal_model(name: str) -> None:
    m = corpus.get(name)
    findings = {q: finding_for("pytorch-kinematics", name, q) for q in ("fk", "jacobian", "com")}
    assert any(findings.values())
    for result in run_case(m.load(), m.model_source, name, "pytorch-kinematics", n_poses=16,
                           find_reproducer=False, findings=findings):
        finding = findings[result.quantity]
        if finding is None:
            assert str(result.status) in ("agree", "unsupported"), (result.quantity, result.reason)
        else:
            assert result.finding is not None and result.finding["match"] == "explained", (
                result.quantity, result.finding, result.reason, result.disagreeing_links)


def test_every_mjcf_and_sdf_finding_names_a_registered_model() -> None:
    registered = {m.name for m in corpus.registry()}
    missing = sorted({f.robot for f in pk_findings.MJCF_FINDINGS + pk_findings.SDF_FINDINGS} - registered)
    assert not missing, missing
