"""The adapters themselves: the contract, unavailable engines, adaptations, and the
engine behaviours found outside the per-robot comparison (with minimal reproducers)."""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import fkref
from fkref import corpus
from fkref.engines import base, registry
from fkref.readers.source import ModelSource


@pytest.mark.parametrize("name", list(registry.ENGINES))
def test_engine_reports_name_and_version(name):
    try:
        engine = registry.get_engine(name)
    except base.EngineUnavailable as exc:
        pytest.skip(str(exc))
    assert engine.name == name
    version = engine.version()
    assert version and version[0].isdigit(), version


def test_unknown_engine_lists_the_known_ones():
    with pytest.raises(base.EngineUnavailable) as info:
        registry.get_engine("bullet")
    assert str(info.value) == f"unknown engine 'bullet' (known: {', '.join(registry.ENGINES)})"


def test_engine_that_cannot_be_imported_is_unavailable(monkeypatch):
    monkeypatch.setitem(registry.ENGINES, "ghost", ("fkref.engines.no_such_engine_module", "GhostEngine"))
    with pytest.raises(base.EngineUnavailable) as info:
        registry.get_engine("ghost")
    assert "ghost is not available" in str(info.value) and "\n" not in str(info.value)
    status = registry.available_engines()["ghost"]
    assert isinstance(status, str) and "no_such_engine_module" in status


def test_one_line_condenses_engine_messages():
    assert base.one_line("Error: bad\n  inertia\n\tat body 3") == "Error: bad inertia at body 3"
    assert len(base.one_line("x" * 1000)) == 300


def test_load_failure_is_one_line_with_the_engine_message():
    model = corpus.get("quadrotor_base")  # no joint at all
    with pytest.raises(base.LoadFailed) as info:
        registry.get_engine("pytorch-kinematics").load(model.load(), model.model_source)
    assert "UnboundLocalError" in str(info.value) and "\n" not in str(info.value)


def test_mujoco_input_is_stripped_and_unfused():
    prepare_urdf = pytest.importorskip("fkref.engines.mujoco").prepare_urdf  # skipped without MuJoCo
    root = ET.fromstring(prepare_urdf(corpus.get("panda").urdf))
    assert not root.findall("link/visual") and not root.findall("link/collision")
    assert all(len(link.findall("inertial")) == 1 for link in root.findall("link"))
    compiler = root.find("mujoco/compiler")
    assert compiler is not None
    assert compiler.get("fusestatic") == "false"


def test_mujoco_adaptations_are_named():
    model = corpus.get("panda")
    names = [a.name for a in registry.get_engine("mujoco").load(model.load(), model.model_source).adaptations]
    assert names == ["geometry_stripped", "fusestatic_disabled", "mimic_driven_by_adapter", "mimic_columns_folded"]


def test_pinocchio_mimic_fallback_when_the_mimic_sorts_before_its_master():
    # Pinocchio's mimic=True fails ("The parent joint of the mimic joint is not in the
    # kinematic tree") when a mimic joint's name sorts before its master's among the
    # children of a link, whatever the document order: romeo.urdf's case. The adapter
    # then drives the mimic joints itself, and says so.
    text = corpus.get("edge/mimic_continuous").urdf.replace("wheel_mimic_joint", "a_mimic_joint")
    robot = fkref.parse_urdf(text)
    model = registry.get_engine("pinocchio").load(robot, ModelSource(text.encode(), "<string>"))
    adaptation, folded = model.adaptations
    assert (adaptation.name, folded.name) == ("mimic_driven_by_adapter", "mimic_columns_folded")
    assert "not in the kinematic tree" in adaptation.description
    q = {"wheel_joint": np.array([0.3, 2.0])}  # within +-pi, where the wrap finding is silent
    ref = robot.fk(q)
    got = model.fk(q)
    tol = registry.get_engine("pinocchio").tolerance
    for link in robot.link_names:
        assert fkref.position_error(got[link], ref[link]).max() <= tol.position
        assert fkref.rotation_error(got[link], ref[link]).max() <= tol.rotation


def test_yourdfpy_drops_small_updates_finding():
    # yourdfpy's STALE_UPDATE (fkref/engines/yourdfpy.findings.toml), through yourdfpy's public API on a fresh model: moving a
    # joint from 0 to 5e-9 rad leaves the link where it was (trimesh's add_edge treats
    # matrices within 1e-8 as unchanged). When this fails, yourdfpy or trimesh fixed it:
    # remove the finding.
    yourdfpy = pytest.importorskip("yourdfpy")
    finding = pytest.importorskip("fkref.engines.yourdfpy").STALE_UPDATE
    model = corpus.get(finding.robot)
    urdf = yourdfpy.URDF.load(io.BytesIO(model.urdf.encode()), load_meshes=False, build_collision_scene_graph=False)
    angle = 5e-9
    urdf.update_cfg({"rev_joint": angle})
    stale = urdf.get_transform("rev")
    expected = model.load().fk({"rev_joint": angle})["rev"]
    error = fkref.rotation_error(stale, expected)
    assert abs(error - angle) < 1e-15, f"{finding.summary}: error {error}, the finding has changed"

    # The adapter computes the joint transforms without the scene graph: it agrees.
    engine_model = registry.get_engine("yourdfpy").load(model.load(), model.model_source)
    engine_model.fk({"rev_joint": 0.0})
    got = engine_model.fk({"rev_joint": angle})["rev"]
    assert fkref.rotation_error(got, expected).max() < 1e-15
