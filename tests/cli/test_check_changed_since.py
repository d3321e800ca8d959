"""``fkref check DIR --changed-since REV``: only the models whose own file, or a file
they include, changed since REV are checked; the others are named "not changed since
REV"; nothing changed is said plainly, exit 0; a REV git does not know is exit 2."""

from __future__ import annotations

import pytest

from tests.conftest import run_cli
from tests.git_repository import Repository

XACRO = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'
HAND = f'<robot {XACRO}><xacro:macro name="hand" params="parent"><link name="hand"/><joint name="wrist" type="revolute">' \
       '<parent link="${parent}"/><child link="hand"/><origin xyz="0 0 {z}"/><axis xyz="0 0 1"/>' \
       '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></xacro:macro></robot>'
ARM = f'<robot name="arm" {XACRO}><xacro:include filename="hand.xacro"/><link name="base"/>' \
      '<xacro:hand parent="base"/></robot>'
LEG = ('<robot name="leg"><link name="hip"/><link name="knee"/><joint name="j" type="revolute"><parent link="hip"/>'
       '<child link="knee"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>')


@pytest.fixture
def repo(tmp_path, monkeypatch) -> Repository:
    repo = Repository(tmp_path / "repo")
    repo.commit("one", {"urdf/arm.urdf.xacro": ARM, "urdf/hand.xacro": HAND.replace("{z}", "0.1"),
                        "urdf/leg.urdf": LEG})
    monkeypatch.chdir(repo.top)
    return repo


def test_nothing_changed_is_said_and_exits_0(capsys, repo, tmp_path):
    junit = tmp_path / "junit.xml"
    code, out, err = run_cli(capsys, "check", "urdf", "--changed-since", "HEAD", "--junit", str(junit))
    assert code == 0, err
    assert out.startswith("fkref check: nothing to check: none of the 2 models changed since HEAD")
    assert "  urdf/arm.urdf.xacro: not changed since HEAD (nor any file it includes)" in out
    assert "  urdf/leg.urdf: not changed since HEAD (nor any file it includes)" in out
    assert "urdf/hand.xacro: included by urdf/arm.urdf.xacro" in out
    assert 'tests="0"' in junit.read_text() and "urdf/leg.urdf: not changed since HEAD" in junit.read_text()


@pytest.mark.slow(reason="checks a model with an engine, in worker processes")
def test_only_the_model_whose_include_changed_is_checked(capsys, repo):
    repo.commit("the hand moves", {"urdf/hand.xacro": HAND.replace("{z}", "0.2")})
    code, out, err = run_cli(capsys, "check", "urdf", "--changed-since", "HEAD~1", "--engines", "pinocchio",
                             "--poses", "2")
    assert code == 0, out + err
    assert out.startswith("fkref check: 1 models x 1 engines")
    rows = [line.split()[0] for line in out.splitlines() if line.startswith("urdf/")]
    assert rows == ["urdf/arm.urdf.xacro"]  # the model table: the arm alone
    assert "  urdf/leg.urdf: not changed since HEAD~1 (nor any file it includes)" in out


def test_an_untracked_model_counts_as_changed(capsys, repo):
    from fkref.check import model_paths
    from fkref.cli.check import changed_only
    from fkref.cli.main import build_parser

    repo.write({"urdf/new.urdf": LEG})
    args = build_parser().parse_args(["check", "urdf", "--changed-since", "HEAD"])
    found = changed_only(args, model_paths(["urdf"]), ["urdf"], [])
    assert found.paths == ["urdf/new.urdf"]
    assert found.left_out["urdf/leg.urdf"] == "not changed since HEAD (nor any file it includes)"


@pytest.mark.parametrize("argv, message", [
    (["urdf", "--changed-since", "nope"], "--changed-since nope: 'nope' is not a revision of the repository"),
    (["urdf/leg.urdf", "--changed-since", "HEAD"], "--changed-since REV picks the changed models among several"),
])
def test_a_bad_revision_or_one_file_is_one_line_exit_2(capsys, repo, argv, message):
    code, out, err = run_cli(capsys, "check", *argv)
    assert code == 2 and out == "" and err.count("\n") == 1 and message in err, err


def test_outside_a_repository_is_one_line_exit_2(capsys, tmp_path, monkeypatch):
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "leg.urdf").write_text(LEG)
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli(capsys, "check", "models", "--changed-since", "HEAD")
    assert code == 2 and err.count("\n") == 1 and "is not in a git repository" in err, err
