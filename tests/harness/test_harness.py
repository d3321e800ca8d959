"""The runner, its worker isolation, the reports, baselines and the command line."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import jsonschema
import numpy as np
import pytest

import fkref
from fkref import corpus
from fkref.cli.main import main
from fkref.engines import registry
from fkref.harness.cases import cases
from fkref.harness.pool import run_isolated
from fkref.harness.worker import CaseSpec
from fkref.readers.source import read_source
from fkref.reports import baseline
from fkref.reports.document import SCHEMA_PATH
from fkref.reports.load import load_report
from tests.conftest import run_cli

EDGE = corpus.EDGE_CASES_DIR
REPORTS = Path(__file__).resolve().parents[2] / "reports"
SCHEMA = json.loads(SCHEMA_PATH.read_text())


# -- isolation -------------------------------------------------------------------------
@pytest.mark.slow(reason="worker processes")
def test_a_worker_that_kills_itself_is_recorded_and_the_run_goes_on(test_engines):
    source = read_source(EDGE / "joint_types.urdf")
    specs = [
        CaseSpec(source, "edge/joint_types", "self-killing", n_poses=4),
        CaseSpec(source, "edge/joint_types", "hanging", n_poses=4),
        CaseSpec(source, "edge/joint_types", "mujoco", n_poses=4),
    ]
    outcome = run_isolated(specs, jobs=2, timeout=3.0)
    results = outcome.results
    assert outcome.complete
    # One result per quantity; a worker that dies takes every quantity of its case with it.
    assert [(r.engine, r.quantity, r.status) for r in results] == [
        ("self-killing", "fk", "crashed"), ("self-killing", "jacobian", "crashed"), ("self-killing", "com", "crashed"),
        ("hanging", "fk", "crashed"), ("hanging", "jacobian", "crashed"), ("hanging", "com", "crashed"),
        ("mujoco", "fk", "agree"), ("mujoco", "jacobian", "agree"), ("mujoco", "com", "unsupported"),
    ]
    assert "no link has a mass" in results[-1].reason
    results = results[::3]
    assert "SIGKILL" in results[0].reason
    assert "timed out after 3 s" in results[1].reason


def test_interrupted_run_returns_what_it_has():
    source = read_source(EDGE / "joint_types.urdf")
    specs = [CaseSpec(source, "edge/joint_types", e, n_poses=4, quantities=("fk",))
             for e in ("pinocchio", "mujoco", "yourdfpy")]

    def interrupt(result, done, total):
        raise KeyboardInterrupt

    outcome = run_isolated(specs, jobs=1, on_result=interrupt)
    assert not outcome.complete and outcome.interrupted == "SIGINT"
    assert len(outcome.results) == 1 and outcome.results[0].status == "agree"


# -- the command line --------------------------------------------------------------------
def test_engines_lists_every_engine(capsys):
    code, out, _ = run_cli(capsys, "engines")
    assert code == 0
    for name in registry.ENGINES:
        assert name in out


@pytest.mark.slow(reason="every engine in workers")
def test_check_gives_a_verdict_and_plain_words(capsys):
    code, out, _ = run_cli(capsys, "check", str(EDGE / "axes.urdf"), "--poses", "16")
    # Every disagreement is a known behaviour axes.urdf sets off (a missing <axis>, a
    # non-unit prismatic axis): explained by the engines' rules, so the check passes.
    assert code == 0, out
    assert "pytorch-kinematics   " in out and "disagree" in out and "[explained: AXIS_DEFAULT_Z]" in out
    assert "reads the missing <axis> of missing_axis_revolute, missing_axis_prismatic as +z" in out
    assert "moves prismatic joints by q * |axis|" in out
    assert "minimal reproducer (pytorch-kinematics FK): fkref fk" in out
    verdict = next(line for line in out.splitlines() if line.startswith("Verdict: "))
    assert "pytorch-kinematics on FK by its known behaviour AXIS_DEFAULT_Z" in verdict
    # yourdfpy's disagreement is its known behaviour, which this model's non-unit prismatic axes set off
    assert "yourdfpy on FK by its known behaviour PRISMATIC_AXIS_NOT_NORMALIZED" in verdict


@pytest.mark.slow(reason="every engine in workers")
def test_check_on_an_example_robot_data_model(capsys):
    model = corpus.get("panda")
    code, out, _ = run_cli(capsys, "check", str(model.path), "--poses", "16")
    installed = [name for name, e in registry.available_engines().items() if not isinstance(e, str)]
    rows = {(line.split()[0], line.split()[2]): line.split()[3] for line in out.splitlines()
            if line.split()[:1] in ([e] for e in installed) and line.split()[2] in ("FK", "Jacobian", "COM")}
    assert set(rows) == {(e, q) for e in installed for q in ("FK", "Jacobian", "COM")}, out
    explained = {(line.split()[0], line.split()[2]) for line in out.splitlines() if "[explained: " in line}
    disagreeing = sorted({e for (e, q), status in rows.items() if status == "disagree" and (e, q) not in explained})
    assert code == (1 if disagreeing else 0), out
    verdict = next(line for line in out.splitlines() if line.startswith("Verdict: "))
    for engine in disagreeing:  # the verdict names exactly the engines a user must act on
        assert f"{engine} disagrees" in verdict
    if not disagreeing:
        assert "every engine that loads this model agrees" in verdict
    assert "mujoco: would fuse 3 fixed links" in out
    assert "pytorch-kinematics: ignores the mimic on panda_finger_joint2" in out


def test_fk_prints_reference_poses(capsys):
    path = EDGE / "joint_types.urdf"
    code, out, _ = run_cli(capsys, "fk", str(path), "rev_joint=0.4", "slide_joint=0.1", "--link", "slide_tip")
    assert code == 0
    row = next(line for line in out.splitlines() if line.startswith("slide_tip"))
    values = np.array([float(v) for v in row.split()[1:]])
    T = fkref.load_urdf(path).fk({"rev_joint": 0.4, "slide_joint": 0.1})["slide_tip"]
    np.testing.assert_allclose(values[:3], T[:3, 3], atol=1e-9)


def test_fk_com_on_a_massless_model_exits_2_before_any_output(capsys):
    code, out, err = run_cli(capsys, "fk", str(EDGE / "axes.urdf"), "--com")
    assert code == 2 and out == "" and "total mass is 0.0 kg" in err and err.count("\n") == 1


def test_fk_into_a_closed_pipe_is_not_an_internal_error():
    # The reader is gone before fkref writes (deterministic, unlike `| head` where the
    # output may fit in the pipe's buffer): the shell's SIGPIPE status, no traceback.
    import os
    import subprocess
    import sys

    read, write = os.pipe()
    os.close(read)
    try:
        done = subprocess.run([sys.executable, "-m", "fkref", "fk", str(corpus.get("talos_reduced").path)],
                              stdout=write, stderr=subprocess.PIPE, text=True, timeout=120)
    finally:
        os.close(write)
    assert done.returncode == 141, done
    assert "internal error" not in done.stderr and "Traceback" not in done.stderr, done.stderr


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["check", "no/such/file.urdf"], "no/such/file.urdf: cannot read"),
        (["check", str(EDGE / "axes.urdf"), "--engines", "bullet"], "unknown engine 'bullet'"),
        (["check", str(EDGE / "axes.urdf"), "--tolerance", "mujoco=abc"], "expected ENGINE=POSITION_M,ROTATION_RAD"),
        (["corpus", "--jobs", "0"], "argument --jobs: 0 is out of range"),
        (["corpus", "no-robot-is-called-this"], "no robot matches 'no-robot-is-called-this'"),
        (["corpus", "--baseline", "README.md"], "README.md: cannot read report"),
        (["fk", str(EDGE / "axes.urdf"), "long_axis_revolute=abc"], "value is not a number"),
        (["fk", str(EDGE / "axes.urdf"), "nope=1"], "'nope' is not an independent joint"),
        (["fk", str(EDGE / "axes.urdf"), "--link", "l9"], "no link 'l9'"),
        (["frobnicate"], "invalid choice: 'frobnicate'"),
        ([], "the following arguments are required: command"),
    ],
)
def test_bad_input_exits_2_with_one_line(capsys, argv, fragment):
    code, out, err = run_cli(capsys, *argv)
    assert code == 2
    assert fragment in err, err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_bad_urdf_exits_2_naming_file_and_element(capsys, tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r"><link name="a"/><joint name="j" type="hinge"/></robot>')
    code, _, err = run_cli(capsys, "check", str(bad))
    assert code == 2
    assert f"{bad}: <joint name='j'>: unknown joint type 'hinge'" in err


# -- reports and baselines ---------------------------------------------------------------
@pytest.fixture(scope="module")
def edge_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    code = main(["corpus", "edge/", "--poses", "8", "--jobs", "2", "--out", str(out)])
    return code, out


@pytest.mark.full  # every edge model x every engine: about 2 minutes
def test_corpus_writes_all_four_reports(edge_report):
    code, out = edge_report
    assert code == 0  # every disagreement among the edge cases is a known finding
    report = load_report(out / "report.json")
    jsonschema.validate(report, SCHEMA)
    edge = [m for m in corpus.registry() if m.name.startswith("edge/")]
    assert {r["robot"].split("+")[0] for r in report["results"]} == {m.name for m in edge}
    md = (out / "report.md").read_text()
    engines = [e for e, v in report["engines"].items() if "version" in v]
    assert "| robot | " + " | ".join(engines) + " |" in md and "## Findings" in md
    html = (out / "report.html").read_text()
    assert html.startswith("<!DOCTYPE html>") and html.count("<svg") >= 9 and "http" not in html.split("<body>")[1]
    junit = ET.parse(out / "junit.xml").getroot()
    # A quantity an engine computes none of is not applicable: no test case (the suite's system-out lists it).
    not_applicable = [r for r in report["results"] if r["status"] == "unsupported"
                      and str(r.get("reason", "")).startswith(f"{r['engine']} computes no")]
    assert not_applicable and len(junit.findall("testcase")) == len(report["results"]) - len(not_applicable)
    assert junit.get("failures") == "0"


def test_baseline_catches_an_injected_regression(tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["corpus", "edge/axes", "--engines", "yourdfpy", "--poses", "8", "--jobs", "1", "--out", str(out)]) == 0
    report = load_report(out / "report.json")
    # Pretend yourdfpy agreed on edge/axes before: today's disagreement is a regression.
    for r in report["results"]:
        if (r["robot"], r["engine"], r["quantity"]) == ("edge/axes", "yourdfpy", "fk"):
            r.update({"status": "agree", "known_finding": None,
                      "max_position_error": 1e-16, "max_rotation_error": 1e-16})
    old = tmp_path / "old.json"
    old.write_text(json.dumps(report))
    code, stdout, _ = run_cli(capsys, "corpus", "edge/axes", "--engines", "yourdfpy", "--poses", "8", "--jobs", "1",
                              "--baseline", str(old))
    assert code == 1
    assert "regression: yourdfpy on edge/axes: agree -> disagree" in stdout
    assert "1 regressions" in stdout


def test_baseline_factor_and_noise_floor():
    def report(status, pos):
        return {"results": [{"robot": "r", "engine": "e", "status": status, "reason": "",
                             "max_position_error": pos, "max_rotation_error": 0.0}]}

    assert baseline.compare(report("agree", 1e-16), report("agree", 1e-14)) == []  # below the floor
    [change] = baseline.compare(report("agree", 1e-9), report("agree", 2e-8))
    assert change.kind == "regression" and "more than 10x" in change.what
    [change] = baseline.compare(report("disagree", 0.5), report("agree", 1e-16))
    assert change.kind == "improvement"
    [change] = baseline.compare(report("agree", 1e-16), report("load_failed", None))
    assert change.kind == "regression"


@pytest.mark.full  # validating the 24 MB report against its schema: about 40 s
def test_committed_report_is_valid_and_covers_the_registry():
    report = load_report(REPORTS / "report.json")
    jsonschema.validate(report, SCHEMA)
    assert report["complete"]
    covered = {(r["robot"], r["engine"]) for r in report["results"]}
    for model in corpus.registry():
        if model.invalid:
            assert (model.name, "fkref") in covered, model.name
    # Every case of the one list (each model with each engine that reads its format).
    expected = {(case.name, case.engine) for case in cases(list(registry.ENGINES))}
    assert not expected - covered, sorted(expected - covered)[:5]
    assert {engine for _, engine in covered} == {*registry.ENGINES, "fkref"}
    for name in ("report.md", "report.html", "junit.xml"):
        assert (REPORTS / name).stat().st_size > 0


@pytest.mark.slow(reason="three commands in a fresh interpreter")
def test_no_engine_is_imported_by_fkref_fk_or_the_parent_of_check(tmp_path):
    # Engines are heavy (torch alone takes seconds): `import fkref`, `fkref fk`,
    # `fkref engines` and the parent process of `fkref check` import none of them.
    probe = (
        "import sys\n"
        "from fkref.engines import registry\n"
        "from fkref.cli.main import main\n"
        f"main(['fk', {str(EDGE / 'joint_types.urdf')!r}, 'rev_joint=0.3'])\n"
        "main(['engines'])\n"
        f"main(['check', {str(EDGE / 'joint_types.urdf')!r}, '--poses', '2', '--jobs', '1'])\n"
        "modules = [e.module for e in registry.available_engines().values() if not isinstance(e, str)]\n"
        "print('IMPORTED', [m for m in modules if m in sys.modules])\n"
    )
    done = __import__("subprocess").run([__import__("sys").executable, "-c", probe], capture_output=True, text=True,
                                        timeout=600, cwd=tmp_path)
    assert "IMPORTED []" in done.stdout, done.stdout[-2000:] + done.stderr[-2000:]


def test_fk_prints_a_jacobian(capsys):
    path = EDGE / "joint_types.urdf"
    code, out, _ = run_cli(capsys, "fk", str(path), "rev_joint=0.4", "--link", "slide_tip", "--jacobian", "slide_tip",
                           "--frame", "local")
    assert code == 0, out
    robot = fkref.load_urdf(path)
    J = robot.jacobian({"rev_joint": 0.4}, "slide_tip", frame="local")
    rows = {line.split()[0]: [float(v) for v in line.split()[1:]] for line in out.splitlines()
            if line.split() and line.split()[0] in robot.velocity_names}
    assert list(rows) == list(robot.velocity_names)
    np.testing.assert_allclose(np.array(list(rows.values())).T, J, atol=1e-9)  # printed to 9 decimals
    code, _, err = run_cli(capsys, "fk", str(path), "--jacobian", "nope")
    assert code == 2 and "no link 'nope'" in err
