"""Verdicts that cannot lie: every way a run could say "agree" or exit 0 wrongly.

Each test here failed on the code before it was written (issue 9 of the tracker names
the classes): overflow and NaN, fkref's own failures blamed on engines, exit statuses,
interrupts, dead parents, inputs read twice or in another encoding, options that were
not checked, reproducers a shell would run, and known findings that masked new
disagreements (issue 10).
"""

from __future__ import annotations

import json
import os
import shlex
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import cast

import numpy as np
import pytest

import fkref
from fkref import corpus
from fkref.cli.main import main
from fkref.engines import registry
from fkref.engines.findings import Finding, match_finding
from fkref.engines.registry import finding_for
from fkref.engines.status import Match, Status
from fkref.harness.pool import run_isolated, threads_per_worker
from fkref.harness.runner import run_case
from fkref.harness.schema import ResultJSON
from fkref.harness.verdict import is_failure
from fkref.harness.worker import CaseSpec
from fkref.readers.source import ModelSource, read_source
from tests.conftest import run_cli

EDGE = corpus.EDGE_CASES_DIR
REPO = Path(__file__).resolve().parents[2]


def chain(origin_x: str, n: int = 3, axis: str = "0 0 1") -> str:
    links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
    joints = "".join(
        f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
        f'<origin xyz="{origin_x} 0 0"/><axis xyz="{axis}"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        for i in range(n)
    )
    return f'<robot name="chain">{links}{joints}</robot>'


# -- a verdict is never "agree" unless every number was compared -------------------------
def test_an_overflowing_model_is_invalid_naming_where_it_overflows(tmp_path, capsys):
    path = tmp_path / "overflow.urdf"
    path.write_text(chain("1.5e308"))
    code, out, err = run_cli(capsys, "check", str(path), "--engines", "mujoco", "--poses", "4")
    assert code == 2, out
    assert "j1" in err and "l2" in err and err.count("\n") == 1, err
    robot = fkref.load_urdf(path)
    results = run_case(robot, read_source(path), "overflow", "pinocchio", n_poses=4, quantities=("fk", "jacobian"))
    for result in results:  # both quantities' reference overflows on the same poses
        assert result.status == Status.INVALID and "j1" in result.reason, result


def test_nan_from_an_engine_never_agrees(test_engines, capsys):
    code, out, _ = run_cli(capsys, "check", str(EDGE / "joint_types.urdf"), "--engines", "nan", "--poses", "4")
    assert code == 1
    row = next(line for line in out.splitlines() if line.startswith("nan "))
    assert " disagree " in row, row


def test_a_link_the_engine_leaves_out_is_a_disagreement(test_engines):
    robot = corpus.get("edge/joint_types").load()
    [result] = run_case(robot, corpus.get("edge/joint_types").model_source, "edge/joint_types", "partial", n_poses=4,
                        quantities=("fk",))
    assert result.status == Status.DISAGREE
    assert result.disagreeing_links == [robot.link_names[-1]], result.disagreeing_links


def test_an_engine_returning_nan_makes_reports_valid(test_engines, tmp_path):
    code = main(["check", str(EDGE / "joint_types.urdf"), "--engines", "nan", "--poses", "4", "--out", str(tmp_path),
                 "--quantities", "fk"])
    assert code == 1
    text = (tmp_path / "report.json").read_text()
    assert "NaN" not in text and "Infinity" not in text
    report = json.loads(text)
    [r] = report["results"]
    assert r["max_position_error"] is None and r["max_position_error_nonfinite"] == "nan"
    ET.parse(tmp_path / "junit.xml")
    assert "<html" in (tmp_path / "report.html").read_text()


def test_huge_limits_are_sampled_like_unlimited_ones(tmp_path, capsys):
    path = tmp_path / "huge.urdf"
    path.write_text(chain("0.1").replace('lower="-1" upper="1"', 'lower="-1e308" upper="1e308"'))
    code, out, _ = run_cli(capsys, "check", str(path), "--engines", "pinocchio,mujoco", "--poses", "8",
                           "--quantities", "fk")
    assert code == 0, out
    assert out.count(" agree ") == 2


def test_fkrefs_own_failure_is_never_blamed_on_the_engine():
    spec = CaseSpec(ModelSource(b"<robot name='x'><link", "broken.urdf"), "broken", "mujoco", n_poses=2)
    results = run_isolated([spec]).results
    assert [r.quantity for r in results] == list(spec.quantities)
    for result in results:
        assert result.status == Status.FKREF_ERROR, result
        assert "broken.urdf" in result.reason


def test_check_exits_1_when_an_engine_fails_to_load(test_engines, capsys):
    code, out, _ = run_cli(capsys, "check", str(EDGE / "joint_types.urdf"), "--engines", "refusing", "--poses", "2")
    assert code == 1, out
    assert "refusing fails to load it" in out


def test_check_exits_1_when_an_engine_crashes(test_engines, capsys):
    code, out, _ = run_cli(capsys, "check", str(EDGE / "joint_types.urdf"), "--engines", "self-killing", "--poses", "2")
    assert code == 1, out
    assert "self-killing crashed" in out and "SIGKILL" in out


@pytest.mark.parametrize("extra", [[], ["--strict"]])
def test_a_check_that_compared_nothing_never_passes(test_engines, capsys, extra):
    # Only an engine that supports nothing: every result unsupported, no number compared.
    code, out, _ = run_cli(capsys, "check", str(EDGE / "joint_types.urdf"), "--engines", "unsupporting",
                           "--poses", "2", *extra)
    assert code == 1, out
    assert "Verdict: nothing was compared, so nothing is known of this model: it fails" in out


def test_no_selected_engine_reads_the_format_so_nothing_is_compared(capsys):
    # An SDFormat file, and two engines that read URDF only.
    code, out, _ = run_cli(capsys, "check", str(EDGE / "kinpy_sdf_nested.sdf"), "--engines", "ikpy,pinocchio",
                           "--poses", "2")
    assert code == 1, out
    assert "nothing was compared" in out and "agrees with the reference" not in out


def test_only_a_quantity_the_model_does_not_define_compares_nothing(capsys):
    # axes.urdf has no mass: its centre of mass is undefined, so --quantities com compares nothing.
    code, out, _ = run_cli(capsys, "check", str(EDGE / "axes.urdf"), "--engines", "pinocchio", "--quantities", "com",
                           "--poses", "2")
    assert code == 1 and "nothing was compared" in out, out


def test_a_folder_check_fails_when_one_of_its_models_compared_nothing(capsys, tmp_path):
    import shutil

    shutil.copy(EDGE / "axes.urdf", tmp_path / "axes.urdf")  # pinocchio compares it
    shutil.copy(EDGE / "kinpy_sdf_nested.sdf", tmp_path / "nested.sdf")  # pinocchio reads no SDFormat
    code, out, _ = run_cli(capsys, "check", str(tmp_path), "--engines", "pinocchio", "--poses", "2")
    assert code == 1, out
    assert "nothing was compared" in next(line for line in out.splitlines() if "nested.sdf" in line)


def test_assert_engines_agree_fails_when_nothing_was_compared():
    from fkref.testing import assert_engines_agree

    with pytest.raises(AssertionError, match="nothing was compared"):
        assert_engines_agree(EDGE / "kinpy_sdf_nested.sdf", engines=["ikpy"], poses=2)


def test_check_says_unsupported_plainly_and_exits_0(test_engines, capsys):
    code, out, _ = run_cli(capsys, "check", str(EDGE / "joint_types.urdf"), "--engines", "mujoco,unsupporting",
                           "--poses", "2")
    assert code == 0, out
    assert "not checked: unsupporting does not support this model" in out


# -- known findings: one exact matcher (issue 10's masking bug) ------------------------
FINDING = Finding("e", "r", "disagree", "axis defaults differ", "e 1.0", links=("l4", "l5"))


@pytest.mark.parametrize(
    "status, links, version, match",
    [
        ("disagree", ["l4", "l5"], "1.0", Match.EXPLAINED),
        ("disagree", ["l4", "l5", "l6"], "1.0", Match.UNEXPLAINED),  # a new link disagrees too
        ("disagree", ["l4"], "1.0", Match.UNEXPLAINED),  # part of the finding vanished
        ("agree", [], "1.0", Match.RESOLVED),  # the findings are out of date
        ("agree", [], "1.1", Match.RESOLVED_IN_NEWER),  # the engine may be fixed
        ("crashed", [], "1.0", Match.UNEXPLAINED),
    ],
)
def test_a_finding_explains_exactly_its_links(status, links, version, match):
    got, detail = match_finding(FINDING, status, links, "", version)
    assert got == match, detail
    result = cast(ResultJSON, {"status": status, "finding": {"match": str(got)}})
    expected_failure = {Match.EXPLAINED: False, Match.UNEXPLAINED: True, Match.RESOLVED: True,
                        Match.RESOLVED_IN_NEWER: False}[match]
    assert is_failure(result) is expected_failure
    assert is_failure(result, strict=True) is (match != Match.EXPLAINED or status in ("disagree", "crashed"))


def test_a_second_disagreeing_link_is_not_masked_by_a_known_finding():
    model = corpus.get("edge/axes")
    known = finding_for("pytorch-kinematics", "edge/axes")
    assert known is not None
    narrowed = Finding(**{**known.__dict__, "links": known.links[:1]})  # as if only one link were known
    [result] = run_case(model.load(), model.model_source, "edge/axes", "pytorch-kinematics", n_poses=8,
                        find_reproducer=False, findings={"fk": narrowed}, quantities=("fk",))
    assert (result.finding is not None and result.finding["match"] == "unexplained"
            and is_failure(cast(ResultJSON, result.to_json())))
    [exact] = run_case(model.load(), model.model_source, "edge/axes", "pytorch-kinematics", n_poses=8,
                       find_reproducer=False, findings={"fk": known}, quantities=("fk",))
    assert (exact.finding is not None and exact.finding["match"] == "explained"
            and not is_failure(cast(ResultJSON, exact.to_json())))


def test_a_finding_that_no_longer_reproduces_fails_the_corpus():
    model = corpus.get("edge/joint_types")  # every engine agrees on it
    engine = registry.get_engine("mujoco")
    stale = Finding("mujoco", "edge/joint_types", "disagree", "once disagreed", f"mujoco {engine.version()}",
                    links=("rev",))
    [result] = run_case(model.load(), model.model_source, "edge/joint_types", "mujoco", n_poses=4,
                        findings={"fk": stale}, quantities=("fk",))
    assert result.status == Status.AGREE and result.finding is not None and result.finding["match"] == "resolved"
    assert is_failure(cast(ResultJSON, result.to_json()))


# -- quaternions ----------------------------------------------------------------------
def test_a_huge_quaternion_is_normalized_not_replaced(capsys):
    path = str(EDGE / "joint_types.urdf")
    code, out, _ = run_cli(capsys, "fk", path, "root_joint=0,0,0,1e200,1e200,0,0", "--floating-base", "--link",
                           corpus.get("edge/joint_types").load().root_link)
    assert code == 0
    values = [float(v) for v in out.splitlines()[1].split()[1:]]
    np.testing.assert_allclose(values[3:], [np.sqrt(0.5), np.sqrt(0.5), 0, 0], atol=1e-12)
    code, _, err = run_cli(capsys, "fk", path, "root_joint=0,0,0,0,0,0,0", "--floating-base")
    assert code == 2 and "quaternion" in err


# -- inputs read once, in any encoding ------------------------------------------------
def test_check_reads_standard_input_once(monkeypatch, capsys):
    data = (EDGE / "joint_types.urdf").read_bytes()

    class Stdin:
        buffer = __import__("io").BytesIO(data)

    monkeypatch.setattr(sys, "stdin", Stdin())
    code, out, _ = run_cli(capsys, "check", "-", "--engines", "mujoco,pinocchio", "--poses", "4", "--quantities", "fk")
    assert code == 0, out
    assert out.count(" agree ") == 2


@pytest.mark.parametrize("encoding", ["ISO-8859-1", "UTF-16"])
def test_check_loads_a_file_in_its_declared_encoding(tmp_path, capsys, encoding):
    text = (EDGE / "joint_types.urdf").read_text().split("?>", 1)[-1].replace('name="rev"', 'name="révolute"')
    text = text.replace('link="rev"', 'link="révolute"')
    path = tmp_path / "encoded.urdf"
    path.write_bytes(f'<?xml version="1.0" encoding="{encoding}"?>{text}'.encode(encoding.lower().replace("-", "_")
                                                                                    if encoding != "UTF-16" else "utf-16"))
    assert "révolute" in read_source(path).load().link_names
    code, out, err = run_cli(capsys, "check", str(path), "--engines", "mujoco,pinocchio", "--poses", "4",
                             "--quantities", "fk")
    assert code == 0, out + err
    assert out.count(" agree ") == 2


def test_notes_come_from_the_parsed_model(tmp_path, capsys):
    # A joint name with spaces and an <axis> on a fixed joint broke the notes' second parser.
    text = ('<robot name="r"><link name="a"/><link name="b"/><link name="c"/>'
            '<joint name="a b" type="fixed"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/></joint>'
            '<joint name="j" type="continuous"><parent link="b"/><child link="c"/></joint></robot>')
    path = tmp_path / "odd.urdf"
    path.write_text(text)
    code, out, err = run_cli(capsys, "check", str(path), "--engines", "mujoco", "--poses", "2")
    assert code == 0, out + err
    assert "What each engine does differently" in out


# -- the command line validates before it works ----------------------------------------
@pytest.mark.parametrize(
    "options, fragment",
    [
        (["--engines", ","], "names no engine"),
        (["--timeout", "0"], "positive number of seconds"),
        (["--timeout", "-1"], "positive number of seconds"),
        (["--timeout", "nan"], "not a number"),
        (["--seed", "-1"], "out of range"),
        (["--seed", str(2**70)], "out of range"),
        (["--poses", "0"], "out of range"),
        (["--poses", "-5"], "out of range"),
        (["--poses", "10000000000"], "out of range"),
        (["--jobs", "0"], "out of range"),
        (["--jobs", "100000"], "out of range"),
        (["--tolerance", "mujoco=inf,1"], "not a number"),
    ],
)
def test_bad_options_exit_2_before_any_case(capsys, options, fragment):
    started = time.monotonic()
    code, _, err = run_cli(capsys, "check", str(EDGE / "axes.urdf"), *options)
    assert code == 2 and fragment in err and err.count("\n") == 1, err
    assert time.monotonic() - started < 30  # nothing ran (a case takes seconds)


@pytest.mark.parametrize("factor", ["1", "0.5", "nan", "inf"])
def test_bad_regression_factor_exits_2(capsys, factor):
    code, _, err = run_cli(capsys, "corpus", "edge/axes", "--regression-factor", factor)
    assert code == 2 and "factor" in err or "not a number" in err, err


def test_output_paths_are_checked_up_front(tmp_path, capsys):
    existing = tmp_path / "file"
    existing.write_text("x")
    code, _, err = run_cli(capsys, "check", str(EDGE / "axes.urdf"), "--out", str(existing))
    assert code == 2 and str(existing) in err
    code, _, err = run_cli(capsys, "check", str(EDGE / "axes.urdf"), "--json", str(tmp_path))
    assert code == 2 and str(tmp_path) in err


def test_a_malformed_baseline_exits_2_before_the_run(tmp_path, capsys):
    bad = tmp_path / "old.json"
    bad.write_text('{"schema": "fkref-conformance-report", "schema_version": 4, "results": [')
    code, _, err = run_cli(capsys, "corpus", "edge/axes", "--baseline", str(bad))
    assert code == 2 and str(bad) in err and "Traceback" not in err


@pytest.mark.parametrize(
    "value, fragment",
    [("rev_joint=1,2", "takes 1 number"), ("rev_joint=1_0", "not a number"), ("rev_joint=٣", "not a number")],
)
def test_fk_values_are_exact(capsys, value, fragment):
    code, _, err = run_cli(capsys, "fk", str(EDGE / "joint_types.urdf"), value)
    assert code == 2 and fragment in err, err
    code, _, err = run_cli(capsys, "fk", str(EDGE / "joint_types.urdf"), "rev_joint=1", "rev_joint=2")
    assert code == 2 and "given twice" in err


@pytest.mark.slow(reason="a shell runs the reproducer")
def test_a_printed_reproducer_is_safe_to_paste(tmp_path, capsys):
    name = "s;touch pwned;y"
    text = corpus.get("edge/axes").urdf.replace('"missing_axis_prismatic"', f'"{name}"')
    path = tmp_path / "axes $(touch pwned).urdf"
    path.write_text(text)
    code, out, _ = run_cli(capsys, "check", str(path), "--engines", "pytorch-kinematics", "--poses", "8")
    assert code == 0, out  # explained (AXIS_DEFAULT_Z), and still reproduced
    line = next(line for line in out.splitlines() if "minimal reproducer (pytorch-kinematics FK):" in line)
    command = line.split("): ", 1)[1].split("  -> ")[0]
    argv = shlex.split(command)
    assert argv[:3] == ["fkref", "fk", str(path)]
    subprocess.run(command, shell=True, cwd=tmp_path, capture_output=True, timeout=60)
    assert not (tmp_path / "pwned").exists()


# -- interrupts, dead parents, hygiene: the real command in a subprocess --------------
_LAUNCH = ("import sys; from fkref.engines import registry; from tests.crashing_engine import TEST_ENGINES; registry.ENGINES.update(TEST_ENGINES); "
           "from fkref.cli.main import main; sys.exit(main(sys.argv[1:]))")


def launch(*argv: str, cwd: Path = REPO, env: dict | None = None) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-c", _LAUNCH, *argv], cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env={**os.environ, "PYTHONPATH": str(REPO), **(env or {})})


def wait_for_worker(pidfile: Path) -> int:
    """The pid a test engine's worker writes when it starts (tests/crashing_engine.py)."""
    deadline = time.monotonic() + 60
    while not pidfile.exists() or not pidfile.read_text():
        assert time.monotonic() < deadline, "the worker never started"
        time.sleep(0.05)
    return int(pidfile.read_text())


@pytest.mark.slow(reason="a command in a subprocess, interrupted")
@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_check_exits_nonzero_and_marks_every_report(tmp_path, sig, code):
    pidfile = tmp_path / "worker.pid"
    process = launch("check", str(EDGE / "joint_types.urdf"), "--engines", "mujoco,hanging", "--poses", "2",
                     "--out", str(tmp_path / "out"), env={"FKREF_TEST_PIDFILE": str(pidfile)})
    wait_for_worker(pidfile)  # the hanging engine's worker has started: the run is under way
    process.send_signal(sig)
    out, err = process.communicate(timeout=60)
    assert process.returncode == code, (out, err)
    assert "interrupted" in out
    report = json.loads((tmp_path / "out" / "report.json").read_text())
    assert report["complete"] is False and report["interrupted"] == signal.Signals(sig).name
    junit = ET.parse(tmp_path / "out" / "junit.xml").getroot()
    assert int(junit.get("errors", "0")) >= 1
    assert "ncomplete" in (tmp_path / "out" / "report.md").read_text()


@pytest.mark.slow(reason="a command in a subprocess")
def test_workers_die_with_their_parent(tmp_path):
    pidfile = tmp_path / "worker.pid"
    process = launch("check", str(EDGE / "joint_types.urdf"), "--engines", "spinning", "--poses", "2",
                     env={"FKREF_TEST_PIDFILE": str(pidfile)})
    worker = wait_for_worker(pidfile)
    process.kill()
    process.communicate(timeout=30)
    deadline = time.monotonic() + 15
    while True:
        try:
            os.kill(worker, 0)
        except ProcessLookupError:
            break
        assert time.monotonic() < deadline, f"worker {worker} outlived its killed parent"
        time.sleep(0.2)


@pytest.mark.slow(reason="a command in a subprocess")
def test_no_log_file_in_the_working_directory_and_no_leaked_semaphores(tmp_path):
    # MuJoCo writes MUJOCO_LOG.TXT into the working directory when it rejects a model.
    process = launch("check", str(EDGE / "floating_inside.urdf"), "--engines", "mujoco", "--poses", "2", cwd=tmp_path)
    out, err = process.communicate(timeout=120)
    assert process.returncode == 1, (out, err)  # MuJoCo refuses the model: nothing compared, which fails
    assert "unsupported" in out and "nothing was compared" in out
    assert list(tmp_path.iterdir()) == []
    assert "leaked" not in err, err


@pytest.mark.slow(reason="worker processes")
def test_workers_and_threads_do_not_multiply(test_engines):
    cores = os.cpu_count() or 1
    for jobs in (1, 2, 4, cores):
        assert jobs * threads_per_worker(jobs) <= max(cores, jobs)
    source = read_source(EDGE / "joint_types.urdf")
    for jobs in (1, 2):
        outcome = run_isolated([CaseSpec(source, "x", "threads", n_poses=2)] * jobs, jobs=jobs)
        expected = threads_per_worker(jobs)
        for result in outcome.results:
            numba_threads, torch_threads = (int(part.split("=")[1]) for part in result.reason.split())
            assert numba_threads == expected and torch_threads in (0, expected), (jobs, result.reason)


def test_an_internal_error_is_one_line_and_fails(monkeypatch, capsys):
    # fkref's own bug must neither print a traceback nor exit 0.
    import fkref.cli.main as cli_main

    def broken(args):
        raise RuntimeError("boom\nsecond line")

    monkeypatch.setattr(cli_main, "cmd_engines", broken)
    code, _, err = run_cli(capsys, "engines")
    assert code == 1 and "internal error: RuntimeError: boom second line" in err
    assert err.count("\n") == 1 and "Traceback" not in err


# -- a joint no pose moves: named by the verdict, in every report, a failure under --strict
_LOCKED = """<robot name="locked"><link name="base"/><link name="arm"/><link name="hand"/>
  <joint name="lock" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="revolute"><parent link="arm"/><child link="hand"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"""


def test_a_joint_no_pose_moves_is_named_by_the_verdict_and_fails_under_strict(capsys, tmp_path):
    model = tmp_path / "locked.urdf"
    model.write_text(_LOCKED)
    code, out, _ = run_cli(capsys, "check", str(model), "--engines", "pinocchio", "--poses", "4",
                           "--json", str(tmp_path / "r.json"), "--markdown", str(tmp_path / "r.md"),
                           "--junit", str(tmp_path / "r.xml"), "--html", str(tmp_path / "r.html"))
    verdict_line = next(line for line in out.splitlines() if line.startswith("Verdict:"))
    assert code == 0 and "never exercised: joint 'lock' never moved within its range" in verdict_line, out
    assert "link 'arm'" in verdict_line and "'hand'" not in verdict_line  # the wrist moves the hand
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["unexercised"] == {"locked": {"joints": ["lock"], "links": ["arm"], "poses": 9}}
    for name in ("r.md", "r.xml", "r.html"):
        assert "joint &#x27;lock&#x27;" in (text := (tmp_path / name).read_text()) or "joint 'lock'" in text, name
    # Under --strict a range that is one point is a lint error first (range_single_point)...
    code, _, err = run_cli(capsys, "check", str(model), "--engines", "pinocchio", "--poses", "4", "--strict")
    assert code == 2 and "[range_single_point]" in err, err
    # ...and a joint no pose moves for another reason (a mimic with multiplier 0) fails the run.
    still = _LOCKED.replace('<limit lower="0.5" upper="0.5" effort="1" velocity="1"/>',
                            '<limit lower="-1" upper="1" effort="1" velocity="1"/>').replace(
        '<parent link="arm"/><child link="hand"/>', '<parent link="arm"/><child link="hand"/><mimic joint="lock" multiplier="0"/>')
    model.write_text(still)
    code, out, _ = run_cli(capsys, "check", str(model), "--engines", "pinocchio", "--poses", "4", "--strict")
    assert code == 1 and "joint 'wrist' never moved" in out and "it fails under --strict" in out, out


def test_a_folder_check_and_assert_engines_agree_name_a_joint_no_pose_moves(capsys, tmp_path):
    from fkref.testing import assert_engines_agree

    (tmp_path / "locked.urdf").write_text(_LOCKED)
    code, out, _ = run_cli(capsys, "check", str(tmp_path), "--engines", "pinocchio", "--poses", "2")
    assert code == 0 and "joint 'lock' never moved" in out, out
    assert_engines_agree(tmp_path / "locked.urdf", engines=["pinocchio"], poses=2)  # agrees: not strict
    with pytest.raises(AssertionError, match=r"range_single_point"):  # under strict: the lint first
        assert_engines_agree(tmp_path / "locked.urdf", engines=["pinocchio"], poses=2, strict=True)


# -- blame: fkref's own failures are fkref's -------------------------------------------
@pytest.mark.parametrize("model", ["mjcf_include.xml", "sdf_world_joint.sdf", "kinpy_sdf_world_joint.sdf"])
def test_a_floating_base_on_a_world_root_is_bad_usage_not_an_engine_failure(capsys, model):
    # MJCF's world body and an SDFormat model joined to `world` do not move: no joint is invented.
    code, out, err = run_cli(capsys, "check", str(EDGE / model), "--floating-base", "--engines", "mujoco,drake",
                             "--poses", "2")
    assert code == 2 and not out, out
    assert err.count("\n") == 1 and "the root is the world ('world'), which does not move" in err
    assert str(EDGE / model) in err
    with pytest.raises(AssertionError, match="which does not move"):
        from fkref.testing import assert_engines_agree

        assert_engines_agree(EDGE / model, engines=["mujoco"], poses=2, floating_base=True)


def test_a_floating_base_on_a_free_sdformat_model_and_a_rerooted_mjcf_still_float():
    robot = fkref.load_sdf(EDGE / "kinpy_sdf_nested.sdf")
    assert not robot.world_root and robot.with_floating_base().floating_base == "root_joint"
    mjcf = fkref.load_mjcf(EDGE / "mjcf_include.xml")
    assert mjcf.world_root
    body = next(link for link in mjcf.link_names if link != "world")
    assert mjcf.reroot(body).with_floating_base().floating_base == "root_joint"  # a body as the root may float


_SCRIPT = """from fkref.testing import assert_engines_agree
try:
    assert_engines_agree({model!r}, engines=["pinocchio"], poses=2)
except AssertionError as exc:
    print(exc)
"""


@pytest.mark.slow(reason="a Python subprocess that imports fkref and starts a forkserver")
@pytest.mark.parametrize("how", ["file", "stdin"])
def test_a_worker_that_cannot_start_is_fkrefs_failure_not_the_engines(tmp_path, how):
    # multiprocessing's forkserver imports the calling script again: without a __main__
    # guard (or read from standard input) the worker never starts, and no engine ran.
    script = _SCRIPT.format(model=str(EDGE / "axes.urdf"))
    path = tmp_path / "script.py"
    path.write_text(script)
    argv, stdin = ([sys.executable, str(path)], None) if how == "file" else ([sys.executable, "-"], script)
    result = subprocess.run(argv, input=stdin, capture_output=True, text=True, timeout=300, cwd=tmp_path,
                            env={**os.environ, "PYTHONPATH": str(Path(fkref.__file__).parents[1])})
    out = result.stdout
    assert "pinocchio could not be checked (an fkref error: a worker process could not start" in out, (out, result.stderr)
    assert "crashed" not in out and 'if __name__ == "__main__":' in out
