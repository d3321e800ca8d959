"""No input is ever overwritten: a report or output aimed at one of the command's own
inputs (the model, a folder's model, OLD or NEW, the clip, the baseline), compared as
files (so symbolic and hard links count), is refused before any work, exit 2, and the
input is left as it was."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from fkref.corpus.registry import EDGE_CASES_DIR
from tests.conftest import run_cli

MODEL = EDGE_CASES_DIR / "axes.urdf"
CLIP = "time,long_axis_prismatic\n0.0,0.1\n0.1,0.2\n"


@pytest.fixture
def inputs(tmp_path: Path) -> Path:
    shutil.copy(MODEL, tmp_path / "a.urdf")
    shutil.copy(MODEL, tmp_path / "b.urdf")
    (tmp_path / "clip.csv").write_text(CLIP)
    os.symlink(tmp_path / "a.urdf", tmp_path / "symlink.urdf")
    os.link(tmp_path / "a.urdf", tmp_path / "hardlink.urdf")
    os.symlink(tmp_path / "clip.csv", tmp_path / "clip_link.csv")
    return tmp_path


def _refused(capsys, folder: Path, argv: list[str], target: str, what: str) -> None:
    before = {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}
    code, out, err = run_cli(capsys, *argv)
    assert code == 2, (code, out, err)
    assert err.count("\n") == 1 and f"{target}: it is {what}, an input of this" in err, err
    assert {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()} == before  # nothing written


@pytest.mark.parametrize("option", ["--json", "--markdown", "--html", "--junit"])
@pytest.mark.parametrize("target", ["a.urdf", "symlink.urdf", "hardlink.urdf"])
def test_check_never_writes_a_report_over_its_model(capsys, inputs: Path, option: str, target: str) -> None:
    _refused(capsys, inputs, ["check", str(inputs / "a.urdf"), option, str(inputs / target), "--poses", "2"],
             target, "the model")


def test_check_never_writes_a_report_over_its_clip(capsys, inputs: Path) -> None:
    _refused(capsys, inputs, ["check", str(inputs / "a.urdf"), "--trajectory", str(inputs / "clip.csv"),
                              "--json", str(inputs / "clip_link.csv"), "--poses", "2"], "clip_link.csv", "the clip")


def test_check_of_a_folder_never_writes_a_report_over_one_of_its_models(capsys, inputs: Path) -> None:
    models = inputs / "models"
    models.mkdir()
    shutil.copy(MODEL, models / "one.urdf")
    shutil.copy(MODEL, models / "two.urdf")
    _refused(capsys, models, ["check", str(models), "--markdown", str(models / "two.urdf"), "--poses", "2"],
             "two.urdf", f"the model {models / 'two.urdf'}")


def test_check_out_dir_never_writes_over_a_model_named_like_a_report(capsys, tmp_path: Path) -> None:
    shutil.copy(MODEL, tmp_path / "report.json")  # a model file called report.json, in the --out folder
    _refused(capsys, tmp_path, ["check", str(tmp_path / "report.json"), "--format", "urdf", "--out", str(tmp_path),
                                "--poses", "2"], "report.json", "the model")


@pytest.mark.parametrize("option", ["--json", "--markdown", "--html"])
@pytest.mark.parametrize("target, what", [("a.urdf", "OLD"), ("b.urdf", "NEW"), ("symlink.urdf", "OLD")])
def test_diff_never_writes_over_old_or_new(capsys, inputs: Path, option: str, target: str, what: str) -> None:
    _refused(capsys, inputs, ["diff", str(inputs / "a.urdf"), str(inputs / "b.urdf"), option, str(inputs / target)],
             target, what)


@pytest.mark.parametrize("target", ["clip.csv", "clip_link.csv"])
def test_fk_never_writes_its_poses_over_its_clip(capsys, inputs: Path, target: str) -> None:
    _refused(capsys, inputs, ["fk", str(inputs / "a.urdf"), "--trajectory", str(inputs / "clip.csv"),
                              "--out", str(inputs / target)], target, "the clip")


def test_corpus_never_writes_a_report_over_its_baseline(capsys, tmp_path: Path) -> None:
    from fkref.reports.document import build_report, render_json

    baseline = tmp_path / "old.json"  # a valid report (of no result): it is read before the run
    baseline.write_text(render_json(build_report([], engines={}, tolerances={}, seed=0, poses=2, complete=True,
                                                 command="fkref corpus", wall_time_s=0.0)))
    _refused(capsys, tmp_path, ["corpus", "edge/axes", "--baseline", str(baseline), "--json", str(baseline)],
             "old.json", "the baseline")


def test_writing_to_a_device_is_not_refused(capsys, inputs: Path) -> None:
    # /dev/null is no input of anyone's: reports may go there (as to /dev/stdout).
    code, _, err = run_cli(capsys, "diff", str(inputs / "a.urdf"), str(inputs / "b.urdf"), "--json", os.devnull)
    assert code == 0, err
