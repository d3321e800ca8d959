"""fkref in users' own pipelines: ``fkref check`` on several files and folders,
`fkref.testing.assert_engines_agree`, the pytest plugin, and the documented CI job and
pre-commit hook, each run as the documentation writes it (README.md and docs/*.md, read
together: a block may live in either) on a folder of real models, with real engines
(Pinocchio and MuJoCo: the two the snippets name)."""

from __future__ import annotations

import json
import re
import shlex
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from fkref.readers.folder import model_files
from fkref.testing.engines import assert_engines_agree
from tests.conftest import run_cli

pytest.importorskip("pinocchio")
pytest.importorskip("mujoco")

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "fkref" / "corpus" / "models"


def _documentation() -> str:
    """README.md and every docs/*.md, one after another: where the snippets are looked up."""
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    return "\n".join(page.read_text(encoding="utf-8") for page in pages)


DOCS = _documentation()
# Both engines agree on these; Pinocchio disagrees on planar_tilted (its planar joint
# about a tilted axis: a recorded finding the corpus explains, a failure for check).
GOOD = ("axes.urdf", "continuous_spin.urdf")
BAD = "planar_tilted.urdf"
BROKEN = '<robot name="broken"><link name="a"/><joint name="j" type="revolute"><parent link="a"/>' \
         '<child link="b"/></joint><link name="b"/></robot>'


def doc_block(marker: str) -> str:
    """The code block after ``<!-- marker -->`` in README.md or docs/*.md."""
    match = re.search(rf"<!-- {marker} -->\n```\w*\n(.*?)```", DOCS, re.S)
    assert match, f"neither README.md nor docs/*.md has a block marked <!-- {marker} -->"
    return match.group(1)


@pytest.fixture
def repo(tmp_path: Path) -> Path:
    """A robot-description repository: two good URDFs, an MJCF with its included part,
    and files that are not models."""
    urdf = tmp_path / "urdf"
    urdf.mkdir()
    for name in GOOD:
        shutil.copy(MODELS / name, urdf / name)
    mjcf = tmp_path / "mjcf"
    mjcf.mkdir()
    shutil.copy(MODELS / "mjcf_include.xml", mjcf / "robot.xml")
    shutil.copy(MODELS / "mjcf_include_arm.xml", mjcf / "mjcf_include_arm.xml")
    (tmp_path / "package.xml").write_text("<package><name>my_robot</name></package>")
    hidden = tmp_path / ".venv" / "lib"  # another package's models, in a virtual environment
    hidden.mkdir(parents=True)
    shutil.copy(MODELS / BAD, hidden / BAD)
    (tmp_path / "launch.xml").write_text("<launch/>")
    return tmp_path


# -- the folder's models ----------------------------------------------------------------
def test_a_folder_holds_its_models_not_their_parts_or_other_xml(repo: Path) -> None:
    assert (ET.parse(repo / "mjcf" / "robot.xml").getroot().find("include").get("file")  # type: ignore[union-attr]
            == "mjcf_include_arm.xml")
    assert [p.relative_to(repo).as_posix() for p in model_files(repo)] == [
        "mjcf/robot.xml", "urdf/axes.urdf", "urdf/continuous_spin.urdf"]


# -- fkref check on several models ------------------------------------------------------
def test_check_a_folder_one_line_per_model_exit_0(repo: Path, tmp_path: Path, capsys) -> None:
    code, out, _ = run_cli(capsys, "check", str(repo), "--engines", "pinocchio,mujoco", "--poses", "8",
                           "--json", str(tmp_path / "r.json"))
    assert code == 0, out
    lines = [line for line in out.splitlines() if line.startswith(str(repo))]
    assert [line.split()[0] for line in lines] == [str(p) for p in model_files(repo)]
    assert all("every engine that loads this model agrees" in line for line in lines), out
    assert "pinocchio does not support this model" in lines[0]  # the MJCF: Pinocchio reads URDF only
    report = (tmp_path / "r.json").read_text()
    assert all(str(p) in report for p in model_files(repo))


def test_check_several_files_fails_with_the_failing_model_named(repo: Path, capsys) -> None:
    shutil.copy(MODELS / BAD, repo / "urdf" / BAD)
    files = [str(repo / "urdf" / name) for name in (*GOOD, BAD)]
    code, out, _ = run_cli(capsys, "check", *files, "--engines", "pinocchio,mujoco", "--poses", "8")
    assert code == 1
    (line,) = [line for line in out.splitlines() if line.startswith(files[-1])]
    assert "pinocchio disagrees with the reference on FK" in line
    assert sum("every engine that loads this model agrees" in line for line in out.splitlines()) == 2


def test_check_a_folder_with_an_unreadable_model_reports_it_and_exits_2(repo: Path, capsys) -> None:
    (repo / "urdf" / "broken.urdf").write_text(BROKEN)
    code, out, err = run_cli(capsys, "check", str(repo / "urdf"), "--engines", "pinocchio", "--poses", "8")
    assert code == 2
    assert "broken.urdf: <joint name='j'>: a revolute joint needs a <limit> element" in err
    assert sum("every engine that loads this model agrees" in line for line in out.splitlines()) == 2  # the others still checked


def test_check_a_folder_names_every_file_it_leaves_out_on_screen_and_in_every_report(repo: Path, tmp_path: Path,
                                                                                     capsys) -> None:
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    code, out, _ = run_cli(capsys, "check", str(repo), "--engines", "pinocchio", "--poses", "2", "--exclude",
                           "continuous_*", "--json", str(out_dir / "r.json"), "--markdown", str(out_dir / "r.md"),
                           "--junit", str(out_dir / "r.xml"), "--html", str(out_dir / "r.html"))
    left = {str(repo / "mjcf" / "mjcf_include_arm.xml"): f"included by {repo / 'mjcf' / 'robot.xml'}",
            str(repo / "urdf" / "continuous_spin.urdf"): "excluded by --exclude continuous_*",
            str(repo / "launch.xml"): "root element is <launch>", str(repo / "package.xml"): "root element is <package>"}
    screen = out.split("Not checked (", 1)[1]
    for path, why in left.items():
        assert any(path in line and why in line for line in screen.splitlines()), (path, out)
    report = json.loads((out_dir / "r.json").read_text())
    assert set(report["not_checked"]) == set(left) and all(e["status"] == "left_out"
                                                           for e in report["not_checked"].values())
    for name in ("r.md", "r.xml", "r.html"):
        text = (out_dir / name).read_text()
        assert all(path in text for path in left), name


def test_check_a_folder_with_a_dangling_symlink_names_it_and_exits_2(repo: Path, tmp_path: Path, capsys) -> None:
    (repo / "urdf" / "gone.urdf").symlink_to(tmp_path / "nowhere.urdf")
    code, out, err = run_cli(capsys, "check", str(repo / "urdf"), "--engines", "pinocchio", "--poses", "2",
                             "--junit", str(tmp_path / "r.xml"))
    assert code == 2 and "gone.urdf: cannot read" in err, (out, err)
    junit = ET.parse(tmp_path / "r.xml").getroot()
    (case,) = [c for c in junit.iter("testcase") if c.get("classname") == "fkref.files"]
    assert case.get("name") == str(repo / "urdf" / "gone.urdf") and case.find("error") is not None
    with pytest.raises(AssertionError, match="gone.urdf: cannot be read"):
        assert_engines_agree(repo / "urdf", engines=["pinocchio"], poses=2)


def test_exclude_is_for_folders_and_a_folder_of_left_out_files_says_what_it_left_out(tmp_path: Path, capsys) -> None:
    (tmp_path / "arm.urdf").write_text((MODELS / GOOD[0]).read_text())
    code, _, err = run_cli(capsys, "check", str(tmp_path / "arm.urdf"), "--exclude", "x*", "--engines", "pinocchio")
    assert code == 2 and "--exclude leaves files of a folder out" in err
    code, _, err = run_cli(capsys, "check", str(tmp_path), "--exclude", "*.urdf", "--engines", "pinocchio")
    assert code == 2 and "no model files in it" in err and "arm.urdf: excluded by --exclude *.urdf" in err


def test_check_an_empty_folder_is_bad_input(tmp_path: Path, capsys) -> None:
    code, _, err = run_cli(capsys, "check", str(tmp_path), "--engines", "pinocchio")
    assert code == 2 and "no model files in it" in err and "\n" not in err.strip()


# -- fkref.testing ----------------------------------------------------------------------
def test_assert_engines_agree_passes_on_a_model_both_engines_agree_on() -> None:
    assert_engines_agree(MODELS / GOOD[0], engines=["pinocchio", "mujoco"], poses=16)


def test_assert_engines_agree_raises_with_the_verdict() -> None:
    with pytest.raises(AssertionError) as info:
        assert_engines_agree(MODELS / BAD, engines=["pinocchio", "mujoco"], poses=16)
    message = str(info.value)
    assert message.startswith(f"fkref check {MODELS / BAD}: pinocchio disagrees with the reference on FK")
    assert "pinocchio FK:" in message  # its worst links


def test_assert_engines_agree_on_an_unreadable_model_says_why(tmp_path: Path) -> None:
    (tmp_path / "broken.urdf").write_text(BROKEN)
    with pytest.raises(AssertionError, match="a revolute joint needs a <limit> element"):
        assert_engines_agree(tmp_path / "broken.urdf", engines=["pinocchio"], poses=8)


# -- the documentation's snippets -------------------------------------------------------
def _pytest_in(folder: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q"], cwd=folder,
                          capture_output=True, text=True, timeout=600)


@pytest.mark.slow(reason="pytest in a subprocess")
def test_pytest_plugin_one_test_per_model_as_the_readme_configures_it(repo: Path) -> None:
    (repo / "pytest.ini").write_text(doc_block("pytest-plugin"))
    shutil.copy(MODELS / BAD, repo / "urdf" / BAD)
    result = _pytest_in(repo)
    assert result.returncode == 1, result.stdout + result.stderr
    # The two URDFs, and both MJCF files: the pattern names the included part too (a
    # complete model itself), where a folder given to fkref check leaves it out.
    assert re.search(r"1 failed, 4 passed", result.stdout), result.stdout
    assert f"FAILED urdf/{BAD}::fkref" in result.stdout
    assert "pinocchio disagrees with the reference on FK" in result.stdout
    assert "Traceback" not in result.stdout


@pytest.mark.parametrize("poses", ["many", "-3", "2.5", "0", "1_0", "100001"])
def test_pytest_plugin_rejects_a_bad_poses_setting_in_one_line(repo: Path, poses: str) -> None:
    (repo / "pytest.ini").write_text(f"[pytest]\nfkref_models = urdf/*.urdf\nfkref_poses = {poses}\n")
    result = _pytest_in(repo)
    assert result.returncode == pytest.ExitCode.USAGE_ERROR, result.stdout + result.stderr
    assert f"pytest.ini: fkref_poses = '{poses}': expected a whole number" in result.stderr
    assert "Traceback" not in result.stdout + result.stderr


@pytest.mark.slow(reason="pytest in a subprocess")
def test_pytest_plugin_rejects_an_unknown_engine_in_one_line(repo: Path) -> None:
    (repo / "pytest.ini").write_text("[pytest]\nfkref_models = urdf/*.urdf\nfkref_engines = pinocchio pinochio\n")
    result = _pytest_in(repo)
    assert result.returncode == pytest.ExitCode.USAGE_ERROR, result.stdout + result.stderr
    assert "pytest.ini: fkref_engines: unknown engine 'pinochio'" in result.stderr and "pinocchio" in result.stderr
    assert "Traceback" not in result.stdout + result.stderr and "failed" not in result.stdout


def test_pytest_plugin_names_the_options_when_no_ini_file_set_the_poses(tmp_path: Path) -> None:
    result = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", "-o", "fkref_models=*.urdf",
                             "-o", "fkref_poses=some"], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert result.returncode == pytest.ExitCode.USAGE_ERROR, result.stdout + result.stderr
    assert "pytest's options: fkref_poses = 'some': expected a whole number" in result.stderr


@pytest.mark.slow(reason="pytest in a subprocess")
def test_pytest_plugin_refuses_a_pattern_that_matches_no_file(repo: Path) -> None:
    (repo / "pytest.ini").write_text("[pytest]\nfkref_models = urdf/*.urdf robots/*.urdf\n")
    result = _pytest_in(repo)
    assert result.returncode == pytest.ExitCode.USAGE_ERROR, result.stdout + result.stderr
    assert "fkref_models: 'robots/*.urdf' matches no file" in result.stderr and "urdf/*.urdf'" not in result.stderr


@pytest.mark.slow(reason="pytest in a subprocess")
def test_pytest_plugin_is_idle_without_models(tmp_path: Path) -> None:
    shutil.copy(MODELS / BAD, tmp_path / BAD)
    (tmp_path / "test_x.py").write_text("def test_x():\n    assert 1 + 1 == 2\n")
    result = _pytest_in(tmp_path)
    assert result.returncode == 0 and "1 passed" in result.stdout, result.stdout


@pytest.mark.slow(reason="the documented job, as a subprocess")
def test_readme_ci_job_checks_the_folder_and_writes_junit_and_html(repo: Path) -> None:
    steps = yaml.safe_load(doc_block("ci-job"))["jobs"]["fkref"]["steps"]
    (command,) = [s["run"] for s in steps if "run" in s and s["run"].startswith("fkref ")]
    uploaded = [s["with"] for s in steps if "uses" in s and s.get("if") == "always()"]
    result = subprocess.run(shlex.split(command), cwd=repo, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout + result.stderr
    suites = ET.parse(repo / "fkref-junit.xml").getroot()
    cases = suites.findall(".//testcase")
    assert {c.get("classname", "") + c.get("name", "") for c in cases}  # one per model, engine and quantity
    assert any("axes" in (c.get("classname", "") + c.get("name", "")) for c in cases)
    assert (repo / "fkref-report.html").read_text().lstrip().lower().startswith("<!doctype html")
    assert {u["path"] for u in uploaded if "path" in u} == {"fkref-report.html"}
    assert {u.get("report_paths") for u in uploaded if "report_paths" in u} == {"fkref-junit.xml"}
    assert {u.get("sarif_file") for u in uploaded if "sarif_file" in u} == {"fkref.sarif"}
    from sarif import loader  # a real SARIF reader: the file code scanning gets

    assert loader.load_sarif_file(str(repo / "fkref.sarif")).get_distinct_tool_names() == ["fkref"]
    shutil.copy(MODELS / BAD, repo / "urdf" / BAD)
    again = subprocess.run(shlex.split(command), cwd=repo, capture_output=True, text=True, timeout=600)
    assert again.returncode == 1, again.stdout


def _pre_commit_run(hook: dict, repo: Path, changed: list[str]) -> subprocess.CompletedProcess[str]:
    """What pre-commit runs for a hook: its entry, then the changed files its ``files``
    pattern selects (one call: fkref takes them all)."""
    selected = [name for name in changed if re.search(hook["files"], name)]
    assert selected, "the hook selects none of the changed files"
    return subprocess.run([*shlex.split(hook["entry"]), *selected], cwd=repo, capture_output=True, text=True,
                          timeout=600)


@pytest.mark.slow(reason="the documented hook, as a subprocess")
def test_readme_pre_commit_hook_checks_the_changed_models(repo: Path) -> None:
    (hook,) = yaml.safe_load(doc_block("pre-commit"))["repos"][0]["hooks"]
    assert hook["language"] == "system"
    changed = ["urdf/axes.urdf", "package.xml", "README.md"]
    assert _pre_commit_run(hook, repo, changed).returncode == 0
    shutil.copy(MODELS / BAD, repo / "urdf" / BAD)
    failed = _pre_commit_run(hook, repo, [*changed, f"urdf/{BAD}"])
    assert failed.returncode == 1 and "pinocchio disagrees" in failed.stdout


def test_published_hook_runs_fkref_check_on_model_files() -> None:
    (hook,) = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    assert hook["id"] == "fkref-check" and hook["entry"] == "fkref check" and hook["pass_filenames"]
    assert all(re.search(hook["files"], n) for n in ("a.urdf", "b.urdf.xacro", "c.sdf", "d.mjcf"))
    assert not any(re.search(hook["files"], n) for n in ("package.xml", "mesh.stl", "README.md"))


def _console_block(start: str) -> list[str]:
    """The documentation's ``console`` block whose first command starts with ``start``
    (one only: a second copy would go stale untested)."""
    blocks = [b for b in re.findall(r"```console\n(.*?)```", DOCS, re.S) if b.startswith(f"$ {start}")]
    assert blocks, f"neither README.md nor docs/*.md has a console block starting with $ {start}"
    assert len(blocks) == 1, f"README.md and docs/*.md have {len(blocks)} console blocks starting with $ {start}"
    return blocks[0].splitlines()


def test_readme_check_example_is_the_commands_output(capsys, monkeypatch) -> None:
    command, *shown = _console_block("fkref check fkref/corpus/models/axes.urdf")
    monkeypatch.chdir(ROOT)  # the example's paths are the repository's
    code, out, _ = run_cli(capsys, *shlex.split(command[2:])[1:])
    assert code == 1
    assert out.splitlines() == shown


def test_readme_trajectory_example_is_the_commands_output(tmp_path: Path, capsys) -> None:
    lines = _console_block("cat clip.csv")
    at = lines.index("$ fkref fk fkref/corpus/models/planar_tilted.urdf --trajectory clip.csv")
    clip = tmp_path / "clip.csv"
    clip.write_text("\n".join(lines[1:at]) + "\n")
    code, out, err = run_cli(capsys, "fk", str(MODELS / "planar_tilted.urdf"), "--trajectory", str(clip))
    assert code == 0
    shown = lines[at + 1:]
    assert out.splitlines() == [line for line in shown if not line.startswith("fkref: ")]
    assert err.strip() in shown
