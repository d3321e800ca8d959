"""A model against its own past (`fkref.snapshot`, ``fkref snapshot``, ``check --against``):
what every engine agrees on (a longer forearm, a moved centre of mass) still fails
against the golden file, named by what moved and by how much."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from hypothesis import given

from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.snapshot import TOLERANCE, SnapshotError, compare, read_snapshot, render, snapshot
from fkref.testing.strategies import urdf_models
from tests.conftest import run_cli

ARM = """<robot name="arm">
  <link name="base"/>
  <link name="forearm"><inertial><origin xyz="0.1 0 0"/><mass value="1.5"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="hand"/>
  <joint name="elbow" type="revolute"><parent link="base"/><child link="forearm"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="fixed"><parent link="forearm"/><child link="hand"/><origin xyz="0.25 0 0"/></joint>
</robot>"""


def _write(tmp_path: Path, text: str = ARM) -> Path:
    path = tmp_path / "arm.urdf"
    path.write_text(text)
    return path


def _differences(tmp_path: Path, capsys, changed: str) -> tuple[int, str]:
    model = _write(tmp_path)
    assert run_cli(capsys, "snapshot", str(model), "--out", str(tmp_path / "arm.golden.json"))[0] == 0
    model.write_text(changed)
    code, out, _ = run_cli(capsys, "check", str(model), "--against", str(tmp_path / "arm.golden.json"),
                           "--engines", "pinocchio", "--poses", "2")
    return code, out


def test_a_model_unchanged_is_within_its_golden_file(tmp_path, capsys):
    code, out = _differences(tmp_path, capsys, ARM)
    assert code == 0 and "no difference beyond 1e-09" in out, out


@pytest.mark.parametrize("change, named", [
    (('xyz="0.25 0 0"', 'xyz="2.5 0 0"'), ["joint wrist xyz", "link hand at neutral"]),  # a forearm 10x longer
    (('<mass value="1.5"/>', '<mass value="1.6"/>'), ["link forearm mass"]),
    (('<origin xyz="0.1 0 0"/>', '<origin xyz="0.1139 0 0"/>'), ["link forearm com"]),  # 1.39 cm
    (('<axis xyz="0 1 0"/>', '<axis xyz="0 -1 0"/>'), ["joint elbow axis", "link hand at lower limits"]),
    (('lower="-2"', 'lower="-1"'), ["joint elbow limits"]),
    (('type="fixed"', 'type="continuous"'), ["joint wrist type"]),
])
def test_what_every_engine_agrees_on_still_fails_against_the_golden_file(tmp_path, capsys, change, named):
    code, out = _differences(tmp_path, capsys, ARM.replace(*change))
    assert code == 1, out
    assert "every engine that loads this model agrees" in out  # the engines cannot see it...
    for what in named:  # ...the golden file names it
        assert f"  {what}: " in out, (what, out)
    assert "difference" in next(line for line in out.splitlines() if line.startswith("Verdict:"))


def test_update_writes_the_golden_file_anew_and_then_it_holds(tmp_path, capsys):
    code, out = _differences(tmp_path, capsys, ARM.replace('<mass value="1.5"/>', '<mass value="2"/>'))
    assert code == 1
    model, golden = tmp_path / "arm.urdf", tmp_path / "arm.golden.json"
    code, out, _ = run_cli(capsys, "check", str(model), "--against", str(golden), "--update", "--engines",
                           "pinocchio", "--poses", "2")
    assert code == 0 and "written anew (--update)" in out
    assert json.loads(golden.read_text())["links"]["forearm"]["mass"] == 2.0
    code, _, _ = run_cli(capsys, "check", str(model), "--against", str(golden), "--engines", "pinocchio", "--poses", "2")
    assert code == 0


def test_the_golden_file_is_deterministic_sorted_and_one_line_per_entry(tmp_path, capsys):
    model = _write(tmp_path)
    _, first, _ = run_cli(capsys, "snapshot", str(model))
    _, second, _ = run_cli(capsys, "snapshot", str(model))
    assert first == second and json.loads(first)["schema"] == "fkref-snapshot"
    lines = first.splitlines()
    assert sum(line.strip().startswith('"elbow"') for line in lines) == 1  # one line per joint
    # a line per joint, per link, and per link at each of the 5 configurations, and a few more
    joints, links = 2, 3
    assert len(lines) == 8 + (joints + 2) + (links + 2) + 2 + 5 * (links + 2), len(lines)


@pytest.mark.parametrize("text, problem", [("{", "not a golden file (JSON)"), ('{"schema": "x"}', "not a golden file"),
                                           ('{"schema": "fkref-snapshot", "schema_version": 99}', "version 99")])
def test_a_bad_golden_file_is_one_line(tmp_path, capsys, text, problem):
    model = _write(tmp_path)
    (tmp_path / "g.json").write_text(text)
    code, _, err = run_cli(capsys, "check", str(model), "--against", str(tmp_path / "g.json"), "--engines", "pinocchio",
                           "--poses", "2")
    assert code == 2 and problem in err and err.count("\n") == 1, err
    with pytest.raises(SnapshotError):
        read_snapshot(tmp_path / "g.json")


def test_usage_errors_and_an_input_never_overwritten(tmp_path, capsys):
    model = _write(tmp_path)
    assert run_cli(capsys, "check", str(model), "--update")[0] == 2
    assert "no such file" in run_cli(capsys, "check", str(model), "--against", str(tmp_path / "none.json"))[2]
    code, _, err = run_cli(capsys, "snapshot", str(model), "--out", str(model))
    assert code == 2 and "the model" in err and model.read_text() == ARM


@given(model=urdf_models(max_links=5, inertials=True))
def test_a_models_own_snapshot_has_no_difference_and_any_joint_moved_is_named(model):
    robot = model.robot
    data = json.loads(render(snapshot(robot, "m.urdf")))  # through its text, as a file would be
    assert compare(data, snapshot(robot, "m.urdf")) == []
    if robot.joints:
        moved = json.loads(render(snapshot(robot, "m.urdf")))
        name = robot.joints[0].name
        moved["joints"][name]["xyz"][0] += 1e-6
        found = compare(data, moved)
        assert [d.what for d in found] == [f"joint {name} xyz"] and math.isclose(found[0].amount, 1e-6, rel_tol=1e-3)
        assert found[0].amount > TOLERANCE


def test_the_plugin_compares_a_model_with_the_golden_file_beside_it(tmp_path):
    from fkref.testing import assert_engines_agree

    model = _write(tmp_path)
    golden = tmp_path / "arm.urdf.golden.json"
    golden.write_text(render(snapshot(__import__("fkref").load_urdf(model), str(model))))
    assert_engines_agree(model, engines=["pinocchio"], poses=2, against=golden)
    model.write_text(ARM.replace('xyz="0.25 0 0"', 'xyz="2.5 0 0"'))
    with pytest.raises(AssertionError, match="joint wrist xyz"):
        assert_engines_agree(model, engines=["pinocchio"], poses=2, against=golden)
    assert EDGE_CASES_DIR.is_dir()
