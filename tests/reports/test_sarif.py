"""SARIF and GitHub annotations put what fkref found at the user's file and line.

SARIF is read back by sarif-tools (a real SARIF consumer), annotations by a decoder
written here from GitHub's documented escaping, so neither checks fkref against itself."""

from __future__ import annotations

import json
import os
import re
import sys

import pytest
from sarif import loader

from fkref.engines.status import Match
from fkref.harness.verdict import is_failure
from fkref.reports import github, sarif
from fkref.reports.document import build_report
from tests.reports.test_reports import disagreeing, finding, result

LINT = {"arm": [
    {"code": "axis_not_unit", "message": "arm.urdf: <joint name='j'> <axis>: axis 0 0 2 has length 2, not 1 (...)",
     "file": "desc/urdf/arm.urdf", "line": 12, "column": 8},
    {"code": "xacro_in_urdf", "message": "arm.urdf: holds xacro (...)", "file": "desc/urdf/arm.urdf"},
]}


def make(results, *, strict=False, complete=True, not_checked=None):
    rep = build_report(results, engines={"e1": {"version": "1"}, "e2": {"version": "1"}}, tolerances={}, seed=0,
                       poses=5, complete=complete, command="fkref check desc", wall_time_s=1.0, strict=strict,
                       warnings=LINT, interrupted=None if complete else "SIGINT",
                       model_files={"arm": "desc/urdf/arm.urdf"})
    if not_checked:
        rep["not_checked"] = not_checked
    return rep


RESULTS = [result("arm", "e1"), disagreeing("arm", "e2"),
           disagreeing("arm", "e1", quantity="jacobian", finding={**finding(Match.EXPLAINED), "rule": "R"})]


def records(report, tmp_path, strict=False):
    path = tmp_path / "out.sarif"
    path.write_text(sarif.render(report, strict))
    return loader.load_sarif_file(str(path)).get_records()


def test_lint_and_failures_are_at_the_users_lines(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    found = {(r["Code"], r["Severity"], r["Location"], str(r["Line"])) for r in records(make(RESULTS), tmp_path)}
    assert found == {
        ("lint/axis_not_unit", "warning", "desc/urdf/arm.urdf", "12"),
        ("lint/xacro_in_urdf", "warning", "desc/urdf/arm.urdf", "1"),  # no line known: sarif-tools says "1"
        ("engine/disagree", "error", "desc/urdf/arm.urdf", "1"),  # the engine's verdict: on the file
        ("engine/disagree", "note", "desc/urdf/arm.urdf", "1"),  # explained by a known engine behaviour
    }


def test_strict_makes_lint_and_explained_results_errors(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    report = make(RESULTS, strict=True)
    severities = {r["Code"]: r["Severity"] for r in records(report, tmp_path)}
    assert set(severities.values()) == {"error"}
    assert sum(is_failure(r, True) for r in report["results"]) == 2  # both disagreements, as the exit status says


def test_what_a_run_could_not_do_is_an_error_too(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    report = make([result("arm", "e1")], complete=False,
                  not_checked={"desc/urdf/bad.urdf": {"status": "unreadable", "reason": "bad.urdf: not well-formed"},
                               "desc/README.md": {"status": "left_out", "reason": "not a model"}})
    found = {(r["Code"], r["Severity"], r["Location"]) for r in records(report, tmp_path) if r["Severity"] == "error"}
    assert found == {("file/unreadable", "error", "desc/urdf/bad.urdf"), ("run/incomplete", "error", "-")}  # no file: sarif-tools says "-"


def test_every_rule_of_the_log_is_described_and_indexed(tmp_path):
    log = json.loads(sarif.render(make(RESULTS)))
    [run] = log["runs"]
    rules = run["tool"]["driver"]["rules"]
    assert log["version"] == "2.1.0"
    for r in run["results"]:
        assert rules[r["ruleIndex"]]["id"] == r["ruleId"] and rules[r["ruleIndex"]]["shortDescription"]["text"]


def test_a_file_outside_the_working_directory_is_a_file_uri(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    [location] = sarif.locations("/elsewhere/a b.urdf", 3, 1)
    artifact = location["physicalLocation"]["artifactLocation"]
    assert artifact == {"uri": "file:///elsewhere/a%20b.urdf"}
    assert sarif.locations("<stdin>", 3) == []


# GitHub's workflow command syntax, decoded as the runner does (actions/toolkit, command.ts).
COMMAND = re.compile(r"::(?P<level>error|warning|notice) (?P<properties>[^:]*)::(?P<text>.*)")


def unescape(text: str) -> str:
    return text.replace("%0D", "\r").replace("%0A", "\n").replace("%3A", ":").replace("%2C", ",").replace("%25", "%")


def decode(line: str) -> tuple[str, dict[str, str], str]:
    match = COMMAND.fullmatch(line)
    assert match, line
    properties = dict(item.split("=", 1) for item in match["properties"].split(","))
    return match["level"], {k: unescape(v) for k, v in properties.items()}, unescape(match["text"])


def test_annotations_decode_to_the_same_file_line_and_text():
    lint = {"code": "axis_not_unit", "message": "50% off: a, b\nnext line", "file": "odd,name:1.urdf", "line": 4,
            "column": 2}
    rep = build_report([disagreeing("arm", "e2")], engines={"e2": {"version": "1"}}, tolerances={}, seed=0, poses=5,
                       complete=True, command="c", wall_time_s=1.0, warnings={"arm": [lint]},
                       model_files={"arm": "odd,name:1.urdf"})
    decoded = [decode(line) for line in github.render(rep)]
    assert decoded[0] == ("warning", {"title": "fkref lint/axis_not_unit", "file": "odd,name:1.urdf", "line": "4",
                                      "col": "2"}, "50% off: a, b\nnext line")
    level, properties, text = decoded[1]
    assert (level, properties["file"]) == ("error", "odd,name:1.urdf") and "e2" in text and "disagree" in text


@pytest.mark.parametrize("value, expected", [("true", True), ("false", False), (None, False)])
def test_annotations_only_under_github_actions(value, expected):
    environ = {} if value is None else {"GITHUB_ACTIONS": value}
    assert github.in_github_actions(environ) is expected


@pytest.mark.slow(reason="runs fkref check with one engine in a process of its own")
def test_check_prints_annotations_at_the_models_line_under_github_actions(tmp_path):
    import subprocess

    (tmp_path / "arm.urdf").write_text(
        '<robot name="r">\n  <link name="a"/>\n  <link name="b"/>\n'
        '  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>\n'
        '    <axis xyz="0 0 2"/>\n    <limit lower="-1" upper="1" effort="1" velocity="1"/>\n  </joint>\n</robot>\n')
    env = {**os.environ, "GITHUB_ACTIONS": "true"}
    done = subprocess.run([sys.executable, "-m", "fkref", "check", "arm.urdf", "--engines", "pinocchio", "--poses",
                           "4", "--quantities", "fk", "--sarif", "out.sarif"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    commands = [decode(line) for line in done.stdout.splitlines() if line.startswith("::")]
    assert [(level, p["file"], p["line"], p["col"]) for level, p, _ in commands] == [("warning", "arm.urdf", "5", "5")]
    [record] = loader.load_sarif_file(str(tmp_path / "out.sarif")).get_records()
    assert (record["Location"], record["Line"], record["Code"]) == ("arm.urdf", 5, "lint/axis_not_unit")


def test_every_failing_status_has_a_rule_description():
    from fkref.harness.verdict import FAILING_STATUSES

    for status in FAILING_STATUSES:
        assert sarif._rule(f"engine/{status}")["shortDescription"]["text"] != f"engine/{status}", status
