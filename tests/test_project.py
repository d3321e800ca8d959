"""The project file, fkref.toml (`fkref.project`): [check] options where the command line
says nothing, and [[accept]]ed engine behaviours that pass even under strict, each with
its reason; a bad file is one line and exit 2."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.project import ProjectError, find_project, load_project
from tests.conftest import run_cli

LEG = EDGE_CASES_DIR / "pytransform3d_limits_exclude_zero.urdf"  # pytransform3d's CLIPS_TO_LIMITS
ACCEPT = """
[[accept]]
engine = "pytransform3d"
rule = "CLIPS_TO_LIMITS"
reason = "our controllers never command outside the limits"
{models}
"""


def _project(tmp_path: Path, text: str) -> Path:
    (tmp_path / ".git").mkdir()  # a repository's root: the search stops here
    (tmp_path / "urdf").mkdir()
    shutil.copy(LEG, tmp_path / "urdf" / "leg.urdf")
    (tmp_path / "fkref.toml").write_text(text)
    return tmp_path


def _verdict(out: str) -> str:
    return next(line for line in out.splitlines() if line.startswith("Verdict:"))


def test_an_accepted_behaviour_passes_under_strict_and_the_verdict_gives_the_reason(tmp_path, capsys, monkeypatch):
    root = _project(tmp_path, '[check]\nengines = ["pytransform3d"]\nposes = 4\nstrict = true\n'
                    + ACCEPT.format(models='models = ["urdf/*.urdf"]'))
    monkeypatch.chdir(root / "urdf")  # found in a folder above
    code, out, _ = run_cli(capsys, "check", "leg.urdf")
    assert code == 0, out
    assert "accepted: our controllers never command outside the limits" in _verdict(out)
    assert str(root / "fkref.toml") in _verdict(out) and "4 random + 5 edge-case poses" in out  # [check] poses
    code, out, _ = run_cli(capsys, "check", "leg.urdf", "--no-config", "--engines", "pytransform3d", "--strict")
    assert code == 1 and "accepted" not in out


@pytest.mark.parametrize("models, accepted", [('models = ["other/*.urdf"]', False), ('models = ["leg.urdf"]', True),
                                              ("", True)])
def test_an_acceptance_holds_for_the_models_its_globs_name(tmp_path, capsys, monkeypatch, models, accepted):
    root = _project(tmp_path, "[check]\nstrict = true\n" + ACCEPT.format(models=models))
    monkeypatch.chdir(root)
    code, out, _ = run_cli(capsys, "check", "urdf/leg.urdf", "--engines", "pytransform3d", "--poses", "4")
    assert code == (0 if accepted else 1), out


def test_the_command_line_wins_over_the_project_file(tmp_path, capsys, monkeypatch):
    root = _project(tmp_path, '[check]\nengines = ["no_such_engine_is_fine_here"]\n')
    monkeypatch.chdir(root)
    code, _, err = run_cli(capsys, "check", "urdf/leg.urdf", "--engines", "pytransform3d")
    assert code == 2 and "unknown engine 'no_such_engine_is_fine_here'" in err  # the file is still checked whole
    (root / "fkref.toml").write_text('[check]\nengines = ["pinocchio"]\nposes = 3\n')
    code, out, _ = run_cli(capsys, "check", "urdf/leg.urdf", "--engines", "pytransform3d", "--poses", "2")
    assert "2 random + 5" in out and "pytransform3d" in out and "pinocchio " not in out


@pytest.mark.parametrize("text, problem", [
    ("[check]\nposes = 'many'\n", "[check] poses = 'many': expected int"),
    ("[check]\nposes = 0\n", "expected 1 to 100000"),
    ("[check]\nstrict = 1\n", "expected bool"),
    ("[check]\npose = 3\n", "[check] pose: unknown key"),
    ("[checks]\n", "unknown table 'checks'"),
    ("[[accept]]\nengine = \"pytransform3d\"\nrule = \"CLIPS_TO_LIMITS\"\n", "reason required"),
    ("[[accept]]\nengine = \"pytransform\"\nrule = \"R\"\nreason = \"r\"\n", "unknown engine 'pytransform'"),
    ("[[accept]]\nengine = \"pinocchio\"\nrule = \"R\"\nreason = \"r\"\n", "pinocchio has no rule 'R' (it has none)"),
    ("[[accept]]\nengine = \"pytransform3d\"\nrule = \"CLIPS_TO_LIMITS\"\nreason = \"r\"\nmodel = []\n",
     "unknown key 'model'"),
    ("[check\n", "not TOML"),
])
def test_a_bad_project_file_is_one_line_naming_it(tmp_path, capsys, monkeypatch, text, problem):
    root = _project(tmp_path, text)
    monkeypatch.chdir(root)
    code, out, err = run_cli(capsys, "check", "urdf/leg.urdf", "--engines", "pytransform3d", "--poses", "2")
    assert code == 2 and out == "" and err.count("\n") == 1, (out, err)
    assert err.startswith(str(root / "fkref.toml")) and problem in err, err
    with pytest.raises(ProjectError, match=problem.replace("[", r"\[").replace("(", r"\(").replace(")", r"\)")):
        load_project(root / "fkref.toml")


def test_the_search_stops_at_a_repositorys_root_and_config_names_a_file(tmp_path, capsys, monkeypatch):
    (tmp_path / "fkref.toml").write_text("[check]\nposes = 3\n")  # above the repository: not ours
    repo = tmp_path / "repo"
    (repo / ".git").mkdir(parents=True)
    assert find_project(repo) is None and find_project(tmp_path) == tmp_path / "fkref.toml"
    monkeypatch.chdir(repo)
    code, _, err = run_cli(capsys, "check", str(LEG), "--config", "missing.toml")
    assert code == 2 and "--config missing.toml: no such file" in err


def test_assert_engines_agree_and_the_plugin_apply_the_project_file(tmp_path):
    from fkref.testing import assert_engines_agree

    root = _project(tmp_path, "[check]\nstrict = true\n" + ACCEPT.format(models=""))
    assert_engines_agree(root / "urdf" / "leg.urdf", engines=["pytransform3d"], poses=2, project=root / "fkref.toml")
    with pytest.raises(AssertionError, match="fail under --strict"):
        assert_engines_agree(root / "urdf" / "leg.urdf", engines=["pytransform3d"], poses=2, strict=True)


ARM_XACRO = """<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find arm_parts)/part.xacro"/>
  <link name="base"/>
  <xacro:part parent="base"/>
</robot>
"""
PART = """<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="part" params="parent">
    <link name="tip"/>
    <joint name="j" type="revolute"><parent link="${parent}"/><child link="tip"/><origin xyz="0 0 0.5"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  </xacro:macro>
</robot>
"""


def _packages(tmp_path: Path) -> Path:
    """A model whose $(find arm_parts) only the project file resolves (no package.xml names it)."""
    (tmp_path / ".git").mkdir()
    (tmp_path / "vendor" / "parts").mkdir(parents=True)
    (tmp_path / "vendor" / "parts" / "part.xacro").write_text(PART)
    (tmp_path / "arm.urdf.xacro").write_text(ARM_XACRO)
    (tmp_path / "fkref.toml").write_text('[check]\nengines = ["pinocchio"]\nposes = 4\n'
                                         'package_paths = { arm_parts = "vendor/parts" }\n')
    return tmp_path


def test_the_project_files_package_paths_resolve_find_in_check_diff_and_assert(tmp_path, capsys, monkeypatch):
    from fkref.testing import assert_engines_agree

    root = _packages(tmp_path)
    monkeypatch.chdir(root)
    assert load_project(root / "fkref.toml").package_paths == {"arm_parts": str(root / "vendor" / "parts")}
    code, out, err = run_cli(capsys, "check", "arm.urdf.xacro", "--quantities", "fk")
    assert code == 0, out + err
    code, out, err = run_cli(capsys, "diff", "arm.urdf.xacro", "arm.urdf.xacro")
    assert code == 0, out + err
    assert_engines_agree(root / "arm.urdf.xacro", ["pinocchio"], 4, quantities=["fk"], project=root / "fkref.toml")
    (root / "fkref.toml").unlink()  # without it, the package is unknown: exit 2, naming it
    code, _, err = run_cli(capsys, "check", "arm.urdf.xacro", "--engines", "pinocchio")
    assert code == 2 and "unknown package 'arm_parts'" in err


def test_a_package_path_that_is_no_string_is_one_line(tmp_path):
    (tmp_path / "fkref.toml").write_text("[check]\npackage_paths = { arm_parts = 3 }\n")
    with pytest.raises(ProjectError, match=r"package_paths.arm_parts = 3: expected a folder"):
        load_project(tmp_path / "fkref.toml")
