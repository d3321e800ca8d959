"""The report files (JSON, timings, Markdown, HTML, JUnit), writing them, and loading a
baseline back: on synthetic report dicts, no engine needed."""

from __future__ import annotations

import copy
import errno
import json
import math
import os
import re
import stat
import threading
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any, cast

import jsonschema
import pytest

from fkref.engines.status import Match, Status
from fkref.harness import verdict
from fkref.harness.schema import Report
from fkref.reports import baseline, html, junit, markdown
from fkref.reports.document import (
    DEFAULT_FILE_NAMES,
    SCHEMA_PATH,
    SCHEMA_VERSION,
    build_report,
    number,
    render_json,
    render_timings,
    sanitize,
)
from fkref.reports.load import ReportError, load_report
from fkref.reports.write import (
    ReportWriteError,
    check_out_dir,
    check_targets,
    targets_for,
    write_json,
    write_reports,
    write_timings,
)

SCHEMA = json.loads(SCHEMA_PATH.read_text())
NASTY = [
    "pipe|robot", "back`tick", "new\nline", "<script>alert(1)</script>", "a & b", "ctrl\x01char", "bad\udcff.urdf",
    "ends\\", "star*and_under_", "[link](http://x)", "non\ufffechar", "tab\there", "\u202eevil",
]


# -- helpers ---------------------------------------------------------------------------
def result(robot: str = "r", engine: str = "e1", status: str = "agree", **extra) -> dict:
    """A result entry as the runner writes it (all fields), with ``extra`` on top."""
    r = {
        "robot": robot, "engine": engine, "status": status, "quantity": "fk", "format": "urdf", "reason": "", "engine_version": "1.0",
        "floating_base": False, "known_finding": None, "finding": None, "poses": 10,
        "max_position_error": 1e-16, "max_rotation_error": 2e-16, "mean_position_error": 1e-17,
        "mean_rotation_error": 2e-17, "p99_position_error": 1e-16, "p99_rotation_error": 2e-16,
        "load_time_s": 0.01, "engine_time_s": 0.02, "total_time_s": 0.05,
        "links": {"base": stats(0.0), "tip": stats(1e-16)},
        "worst": {"link": "tip", "pose": 3, "position_error": 1e-16, "rotation_error": 2e-16,
                  "configuration": {"j1": 0.5, "j2": [1.0, 2.0, 0.25]}},
        "disagreeing_links": [], "adaptations": [], "missing_links": {}, "reproducer": None,
    }
    r.update(extra)
    return r


def stats(x: float) -> dict:
    return {"max_position_error": x, "mean_position_error": x, "p99_position_error": x,
            "max_rotation_error": x, "mean_rotation_error": x, "p99_rotation_error": x}


def finding(match: Match, summary: str = "a known quirk") -> dict:
    return {"summary": summary, "seen_with": "e1 1.0", "match": match.value, "detail": "links l4, l5"}


def disagreeing(robot: str = "r", engine: str = "e1", match: Match | None = None, **extra) -> dict:
    f = finding(match) if match is not None else None
    fields = dict(reason="1 links outside tolerance, worst 'tip'",
                  max_position_error=0.5, max_rotation_error=0.1, disagreeing_links=["tip"],
                  known_finding=f["summary"] if f is not None and match == Match.EXPLAINED else None, finding=f,
                  reproducer={"configuration": {"j1": 0.5}, "joints_moved": ["j1"], "link": "tip",
                              "position_error": 0.5, "rotation_error": 0.1,
                              "note": "joints not listed are at their neutral value",
                              "command": "fkref fk model.urdf j1=0.5 --link tip"})
    return result(robot, engine, "disagree", **{**fields, **extra})


def report(results=None, *, engines=None, complete=True, interrupted=None, strict=False, warnings=None,
           planned=None, wall_time_s=12.5, created=None, **extra) -> Report:
    results = [result(), result(engine="e2")] if results is None else results
    if engines is None:
        names = dict.fromkeys(r["engine"] for r in results if r["engine"] != "fkref") or {"e1": None}
        engines = {e: {"version": "1.0"} for e in names}
    rep = build_report(
        copy.deepcopy(results), engines=engines,
        tolerances={e: {"position": 1e-9, "position_relative": 0.0, "rotation": 1e-9, "reason": "float64"}
                    for e in engines},
        seed=0, poses=5, complete=complete, command="fkref corpus --out reports/", wall_time_s=wall_time_s,
        interrupted=interrupted, strict=strict, warnings=warnings, planned=planned,
    )
    if created is not None:
        rep["created"] = created
    rep.update(cast(Report, extra))
    return rep


def nasty_report() -> Report:
    results = []
    for i, name in enumerate(NASTY):
        link = f"link {name}"
        r = disagreeing(name, f"eng{name}" if i % 3 == 0 else "e1", match=[None, Match.EXPLAINED, Match.UNEXPLAINED][i % 3],
                        reason=f"reason {name}", disagreeing_links=[link], missing_links={name: f"why {name}"},
                        adaptations=[{"name": name, "description": f"adapted {name}"}])
        r["links"] = {link: stats(float("nan") if i % 2 else 0.1)}
        r["reproducer"]["configuration"] = {f"joint {name}": 0.5}
        r["reproducer"]["command"] = f"fkref fk '{name}' 'joint {name}=0.5'"
        results.append(r)
    results.append(result(NASTY[0], "fkref", "invalid", reason="<robot>: bad\x01"))
    warnings = {name: [{"code": f"code{name}", "message": f"message {name}"}] for name in NASTY}
    return report(results, warnings=warnings, complete=False, interrupted="SIGINT", planned=100)


def strict_json(text: str):
    def refuse(constant):
        raise AssertionError(f"{constant} in JSON")

    return json.loads(text, parse_constant=refuse)


def table_rows(md: str) -> list[str]:
    return [line for line in md.splitlines() if line.startswith("| ")]


def cells(row: str) -> list[str]:
    """A GFM table row's cells: a pipe preceded by a backslash does not split."""
    return re.split(r"(?<!\\)\|", row.strip())[1:-1]


def child(element: ET.Element, path: str) -> ET.Element:
    """The element at ``path`` under ``element``, which the test expects to be there."""
    found = element.find(path)
    assert found is not None, path
    return found


def child_text(element: ET.Element, path: str) -> str:
    """The text of the element at ``path`` under ``element``, which the test expects to have some."""
    text = child(element, path).text
    assert text is not None, path
    return text


# -- 1. JSON without NaN/inf -----------------------------------------------------------
def test_non_finite_numbers_become_null_with_a_flag():
    r = result(max_position_error=float("nan"), max_rotation_error=float("inf"), mean_position_error=-math.inf)
    r["links"]["tip"]["p99_rotation_error"] = float("nan")
    r["worst"]["configuration"]["j2"] = [1.0, float("nan"), 3.0]
    text = render_json(report([r]))
    assert "NaN" not in text and "Infinity" not in text
    [entry] = strict_json(text)["results"]
    assert entry["max_position_error"] is None and entry["max_position_error_nonfinite"] == "nan"
    assert entry["max_rotation_error"] is None and entry["max_rotation_error_nonfinite"] == "inf"
    assert entry["mean_position_error_nonfinite"] == "-inf"
    assert entry["links"]["tip"]["p99_rotation_error_nonfinite"] == "nan"
    assert entry["worst"]["configuration"]["j2"] == [1.0, None, 3.0]
    assert "p99_position_error_nonfinite" not in entry  # finite values get no flag
    assert number(entry, "max_position_error") != number(entry, "max_position_error")  # NaN read back
    assert number(entry, "max_rotation_error") == math.inf
    jsonschema.validate(strict_json(text), SCHEMA)


def test_sanitize_rounds_to_4_digits_without_overflowing():
    assert sanitize({"x": 0.123456789, "big": 1.7976931348623157e308, "n": 3, "b": True}) == {
        "x": 0.1235, "big": 1.7976931348623157e308, "n": 3, "b": True}
    assert sanitize((1.0, float("-inf"))) == [1.0, None]


def test_one_result_per_line_and_empty_results():
    text = render_json(report([result("a"), result("b"), result("c")]))
    lines = text.splitlines()
    start = lines.index(' "results": [')
    body = lines[start + 1: -2]
    assert len(body) == 3 and all(strict_json(line.rstrip(",")) for line in body)
    assert lines[-2:] == [" ]", "}"]
    empty = render_json(report([]))
    assert strict_json(empty)["results"] == [] and empty.endswith("]\n}\n")


# -- 2. reports that diff cleanly --------------------------------------------------------
def test_identical_runs_give_identical_files_but_the_created_line():
    a_results = [disagreeing("r1", match=Match.EXPLAINED), result("r2")]
    b_results = copy.deepcopy(a_results)
    for r in b_results:  # another run: other timings, links found in another order
        r.update(load_time_s=9.0, engine_time_s=8.0, total_time_s=7.0)
        r["links"] = dict(reversed(list(r["links"].items())))
    a = report(a_results, created="2026-01-01T00:00:00+00:00", wall_time_s=1.0)
    b = report(b_results, created="2026-06-01T12:00:00+00:00", wall_time_s=99.0)
    for render in (render_json, markdown.render):
        ta, tb = render(a).splitlines(), render(b).splitlines()
        assert len(ta) == len(tb)
        diff = [(x, y) for x, y in zip(ta, tb) if x != y]
        assert len(diff) == 1 and "created" in diff[0][0].lower(), diff
    assert render_json(a) == render_json(copy.deepcopy(a))  # re-rendering is byte-identical
    assert markdown.render(a) == markdown.render(copy.deepcopy(a))


def test_timings_leave_the_report_for_timings_json(tmp_path):
    rep = report([result("a"), result("b", load_time_s=None)])
    text = render_json(rep)
    for key in ("load_time_s", "engine_time_s", "total_time_s", "wall_time_s"):
        assert key not in text and key not in markdown.render(rep)
    paths = write_reports(rep, {"json": tmp_path / "report.json", "timings": tmp_path / "timings.json"}, False)
    assert paths == [tmp_path / "report.json", tmp_path / "timings.json"]
    lines = (tmp_path / "timings.json").read_text().splitlines()
    timings = strict_json("\n".join(lines))
    assert timings["wall_time_s"] == 12.5
    assert timings["cases"] == [
        {"robot": "a", "engine": "e1", "quantity": "fk", "load_time_s": 0.01, "engine_time_s": 0.02, "total_time_s": 0.05},
        {"robot": "b", "engine": "e1", "quantity": "fk", "load_time_s": None, "engine_time_s": 0.02, "total_time_s": 0.05},
    ]
    assert sum(line.startswith('{"robot"') for line in lines) == 2  # one line per case
    write_timings(rep, tmp_path / "t2.json")
    assert (tmp_path / "t2.json").read_text() == render_timings(rep)


def test_summary_sorted_and_failures_from_verdict():
    rep = report([disagreeing("z"), result("a", status="unsupported"), disagreeing("b", match=Match.EXPLAINED),
                  result("c", finding=finding(Match.RESOLVED))])
    assert list(rep["summary"]["by_status"]) == ["agree", "disagree", "unsupported"]
    assert rep["summary"]["failures"] == 2  # the unexplained disagreement and the resolved finding
    assert report(rep["results"], strict=True)["summary"]["failures"] == 3
    assert rep["summary"]["planned"] == 4


# -- 3. atomic writes and upfront checks ---------------------------------------------------
def test_write_reports_writes_every_kind_and_the_json_validates(tmp_path):
    rep = nasty_report()
    targets: dict[str, Path] = {}
    for kind, path in targets_for(tmp_path / "out", {}).items():
        assert path is not None  # --out gives every kind a path
        targets[kind] = path
    assert {k: p.name for k, p in targets.items()} == DEFAULT_FILE_NAMES
    check_targets(targets)
    check_out_dir(tmp_path / "out")
    assert not (tmp_path / "out").exists()  # checks create nothing
    written = write_reports(rep, targets, False)
    assert sorted(written) == sorted(targets.values())
    loaded = load_report(targets["json"])
    jsonschema.validate(loaded, SCHEMA)
    assert [r["robot"] for r in loaded["results"]] == [r["robot"] for r in rep["results"]]  # surrogates round-trip
    ET.parse(targets["junit"])
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == sorted(DEFAULT_FILE_NAMES.values())
    assert stat.S_IMODE(os.stat(targets["json"]).st_mode) == 0o666 & ~_umask()


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def test_lone_surrogates_are_written_as_backslash_escapes(tmp_path):
    rep = report([result("bad\udcff.urdf")])
    write_reports(rep, {"markdown": tmp_path / "r.md", "json": tmp_path / "r.json", "html": tmp_path / "r.html"}, False)
    assert "bad\\udcff.urdf" in (tmp_path / "r.md").read_text(encoding="utf-8")
    assert "bad\\udcff.urdf" in (tmp_path / "r.html").read_text(encoding="utf-8")
    assert strict_json((tmp_path / "r.json").read_text(encoding="utf-8"))["results"][0]["robot"] == "bad\udcff.urdf"


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
def test_dev_full_is_no_space_left_on_device(tmp_path):
    rep = report()
    with pytest.raises(ReportWriteError) as info:
        write_reports(rep, {"json": Path("/dev/full"), "markdown": tmp_path / "r.md"}, False)
    assert str(info.value) == "cannot write /dev/full: No space left on device"
    assert info.value.written == [tmp_path / "r.md"]  # the other targets are still written
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)
    check_targets({"json": Path("/dev/full")})  # a device: only writing can tell
    with pytest.raises(ReportWriteError, match="No space left on device"):
        write_json(rep, Path("/dev/full"))


def test_dev_null_takes_several_reports():
    rep = report()
    targets = {kind: Path("/dev/null") for kind in ("json", "markdown", "html", "junit")}
    check_targets(targets)
    assert write_reports(rep, targets, False) == list(targets.values())
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_a_fifo_is_written_directly(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()))
    reader.start()
    write_reports(report(), {"markdown": fifo}, False)
    reader.join(10)
    assert got and got[0].startswith(b"# fkref conformance report")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_a_directory_as_target(tmp_path):
    target = tmp_path / "dir"
    target.mkdir()
    with pytest.raises(ReportWriteError) as info:
        check_targets({"json": target})
    assert str(info.value) == f"cannot write {target}: it is a directory"
    with pytest.raises(ReportWriteError) as info:
        write_reports(report(), {"json": target}, False)
    assert str(info.value).startswith(f"cannot write {target}: ") and "\n" not in str(info.value)
    assert list(target.iterdir()) == [] and list(tmp_path.iterdir()) == [target]


def test_a_parent_that_is_a_file(tmp_path):
    (tmp_path / "file").write_text("x")
    target = tmp_path / "file" / "sub" / "report.json"
    with pytest.raises(ReportWriteError) as info:
        check_targets({"json": target})
    assert str(info.value) == f"cannot write {target}: {tmp_path / 'file'} is not a directory"
    with pytest.raises(ReportWriteError) as info:
        write_reports(report(), {"json": target}, False)
    assert str(info.value) == f"cannot write {target}: Not a directory"
    with pytest.raises(ReportWriteError, match="exists and is not a directory"):
        check_out_dir(tmp_path / "file")


def test_missing_folders_are_made_at_write_time(tmp_path):
    target = tmp_path / "a" / "b" / "report.md"
    check_targets({"markdown": target})
    check_out_dir(tmp_path / "out" / "deeper")
    assert list(tmp_path.iterdir()) == []
    write_reports(report(), {"markdown": target}, False)
    assert target.read_text().startswith("# fkref")


def test_a_folder_where_no_file_can_be_created(tmp_path, monkeypatch):
    if os.path.isdir("/sys/kernel"):  # root may write anywhere but sysfs
        with pytest.raises(ReportWriteError, match=r"^cannot write /sys/kernel/report.json: cannot create a file in"):
            check_targets({"json": Path("/sys/kernel/report.json")})
    import tempfile

    def refuse(*args, **kwargs):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES))

    monkeypatch.setattr(tempfile, "mkstemp", refuse)
    with pytest.raises(ReportWriteError) as info:
        check_targets({"junit": tmp_path / "junit.xml"})
    assert str(info.value) == f"cannot write {tmp_path / 'junit.xml'}: cannot create a file in {tmp_path}: Permission denied"
    with pytest.raises(ReportWriteError) as info:
        write_reports(report(), {"junit": tmp_path / "junit.xml"}, False)
    assert str(info.value) == f"cannot write {tmp_path / 'junit.xml'}: Permission denied"


def test_the_same_file_for_two_reports(tmp_path):
    with pytest.raises(ReportWriteError, match="also the json report's target"):
        check_targets({"json": tmp_path / "r", "markdown": tmp_path / "." / "r"})


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "report.json"
    target.write_text("old")
    real_write = os.write

    def full(fd, data):
        if len(data) > 100:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real_write(fd, data)

    monkeypatch.setattr(os, "write", full)
    with pytest.raises(ReportWriteError) as info:
        write_reports(report(), {"json": target}, False)
    assert str(info.value) == f"cannot write {target}: No space left on device"
    assert target.read_text() == "old"
    assert list(tmp_path.iterdir()) == [target]


def test_an_interrupted_write_leaves_no_temporary(tmp_path, monkeypatch):
    def interrupted(*args):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_reports(report(), {"markdown": tmp_path / "r.md"}, False)
    assert list(tmp_path.iterdir()) == []


def test_a_symlink_target_keeps_the_link(tmp_path):
    real = tmp_path / "real.md"
    real.write_text("old")
    real.chmod(0o640)
    link = tmp_path / "link.md"
    link.symlink_to(real)
    write_reports(report(), {"markdown": link}, False)
    assert link.is_symlink() and real.read_text().startswith("# fkref")
    assert stat.S_IMODE(real.stat().st_mode) == 0o640  # an existing file keeps its mode


# -- 4. Markdown -------------------------------------------------------------------------
def test_markdown_nasty_names_keep_the_table_intact():
    rep = nasty_report()
    md = markdown.render(rep)
    rows = table_rows(md)
    header = cells(rows[0])
    assert len(rows) == 1 + len(NASTY)  # the header, then one row per robot
    for row in rows:
        assert len(cells(row)) == len(header), row
    outside_code = re.sub(r"(`+).*?\1", "", md)  # a code span shows its text literally, markup included
    assert "<" not in outside_code and "&lt;script&gt;" in md and "`<script>alert(1)</script>`" in md
    assert "\x01" not in md and "\u202e" not in md
    for line in md.splitlines():  # no name starts a line of its own (a heading, a list, a quote)
        assert not line.startswith(("new", "line", "<", "alert")), line
    assert [c.strip() for c in header[1:]] == [markdown.escape(e).strip() for e in markdown.matrix_engines(rep)]
    assert len(header) == 1 + len(rep["engines"])


@pytest.mark.parametrize("name", NASTY)
def test_markdown_escape_and_code(name):
    text = markdown.escape(name)
    assert "\n" not in text and "<" not in text and not re.search(r"(?<!\\)[|`*\[\]]", text)
    assert not re.search(r"&(?!amp;|lt;|gt;)", text)
    span = markdown.code(name)
    fence_match = re.match("`+", span)
    assert fence_match is not None
    fence = fence_match.group()
    inner = span[len(fence):-len(fence)]
    assert "\n" not in span and fence not in inner and span.endswith(fence)
    assert "|" not in markdown.code(name, in_table=True).replace("\\|", "")


def test_markdown_incomplete_verdict_and_lint_warnings():
    rep = report([disagreeing("a"), result("b")], complete=False, interrupted="SIGINT", planned=7,
                 warnings={"b": [{"code": "zero-axis", "message": "joint 'j' has a zero axis"}]})
    md = markdown.render(rep)
    assert "**Incomplete: the run was interrupted (SIGINT); 2 of 7 cases ran.**" in md
    assert "**Verdict: 1 case fails the run.**" in md.split("## ")[0]
    assert "## Lint warnings" in md and "- `b`:\n  - `zero-axis`: joint 'j' has a zero axis" in md
    ok = markdown.render(report([result("a"), result("b", status="unsupported")]))
    assert "**Verdict: no case fails the run.**" in ok and "Incomplete" not in ok
    assert "**Verdict: 2 cases fail the run.**" in markdown.render(report([disagreeing("a"), disagreeing("b")]))


def test_markdown_cells_say_how_the_finding_matches():
    rep = report([disagreeing("a", match=Match.EXPLAINED), disagreeing("b", match=Match.UNEXPLAINED),
                  result("c", finding=finding(Match.RESOLVED)), result("d", finding=finding(Match.RESOLVED_IN_NEWER)),
                  disagreeing("e", known_finding="stale summary")])
    rows = {cells(row)[0].strip(): cells(row)[1] for row in table_rows(markdown.render(rep))[1:]}
    assert "(known)" in rows["a"]
    assert "(known)" not in rows["b"] and "not explained by its finding" in rows["b"]
    assert "(known)" not in rows["c"] and "resolved" in rows["c"]
    assert "(known)" not in rows["d"] and "resolved" in rows["d"]
    assert "(known)" not in rows["e"]  # a known_finding without an explaining match is not "known"
    assert "**Verdict: 3 cases fail the run.**" in markdown.render(rep)
    assert "5 cases fail the run (--strict" in markdown.render(report(rep["results"], strict=True))


def test_markdown_non_finite_and_missing_numbers_and_engine_columns():
    rep = report([disagreeing("a", max_position_error=float("nan"), max_rotation_error=float("inf")),
                  result("a", engine="e3", status="load_failed", max_position_error=None, max_rotation_error=None)],
                 engines={"e1": {"version": "1"}, "e2": {"unavailable": "not installed"}, "e3": {"version": "3"}})
    md = markdown.render(rep)
    assert "| robot | e1 | e3 |" in md and "e2 (unavailable: not installed)" in md
    assert "**disagree** nan m, inf rad" in md
    loaded = strict_json(render_json(rep))  # flags read back the same
    assert "**disagree** nan m, inf rad" in markdown.render(loaded)


def test_markdown_and_html_with_an_invalid_robot():
    rep = report([result("bad", "fkref", "invalid", reason="<robot>: missing attribute 'name'"), result("good")])
    md = markdown.render(rep)
    assert "| bad | invalid URDF |" in md
    assert "invalid URDF" in html.render(rep)


# -- 5. JUnit ----------------------------------------------------------------------------
def test_junit_is_failure_is_verdicts():
    assert junit.is_failure is verdict.is_failure


def test_junit_parses_with_every_nasty_name():
    rep = nasty_report()
    root = ET.fromstring(junit.render(rep, False))
    cases = root.findall("testcase")
    assert len(cases) == len(rep["results"]) + 1
    for case in cases:
        text = ET.tostring(case, encoding="unicode")
        assert "\x01" not in text and "\ufffe" not in text and not re.search("[\ud800-\udfff]", text)
    names = {c.get("name") for c in cases}
    assert "ctrlchar" in names and "bad.urdf" in names and "nonchar" in names and "<script>alert(1)</script>" in names


def test_junit_leaves_out_what_an_engine_does_not_compute_and_names_it_once():
    results = [result("a", status="unsupported", reason="e1 computes no Jacobian"), result("b"),
               result("c", status="unsupported", reason="no planar joints")]
    root = ET.fromstring(junit.render(report(results), False))
    names = [c.get("name") for c in root.findall("testcase")]
    assert names == ["b", "c"] and root.get("tests") == "2" and root.get("skipped") == "1"  # a lacking feature: a skip
    assert "not applicable (the engine computes no such quantity):\na: e1 computes no Jacobian" in \
        str(child(root, "system-out").text)


def test_junit_failures_follow_the_verdict():
    results = [disagreeing("a"), disagreeing("b", match=Match.EXPLAINED), disagreeing("c", match=Match.UNEXPLAINED),
               result("d", finding=finding(Match.RESOLVED)), result("e", finding=finding(Match.RESOLVED_IN_NEWER)),
               result("f", status="unsupported", reason="no planar joints"), result("g")]
    rep = report(results)
    for strict in (False, True):
        root = ET.fromstring(junit.render(rep, strict))
        by_name = {c.get("name"): c for c in root.findall("testcase")}
        failed = {n for n, c in by_name.items() if c.find("failure") is not None}
        assert failed == {r["robot"] for r in rep["results"] if verdict.is_failure(r, strict)}
        for name in failed:
            r = next(r for r in rep["results"] if r["robot"] == name)
            message = str(child(by_name[name], "failure").get("message"))
            # the title says what failed: engine, quantity, why (and the result's reason)
            assert message.startswith(f"{r['engine']} {r.get('quantity') or 'fk'}: {verdict.failure_reason(r, strict)}")
        assert root.get("failures") == str(len(failed)) and root.get("errors") == "0"
        assert child(root, "properties/property[@name='complete']").get("value") == "true"
    assert "fkref fk model.urdf" in child_text(ET.fromstring(junit.render(rep)), "testcase[@name='a']/failure")


def test_junit_interrupted_run_is_an_error():
    rep = report([result("a"), result("b")], complete=False, interrupted="SIGTERM", planned=9)
    root = ET.fromstring(junit.render(rep, False))
    props = {p.get("name"): p.get("value") for p in root.findall("properties/property")}
    assert props["complete"] == "false" and props["interrupted"] == "SIGTERM"
    assert root.get("errors") == "1" and root.get("tests") == "3"
    [run] = root.findall("testcase[@classname='fkref.run']")
    assert run.get("name") == "run-complete"
    message = child(run, "error").get("message")
    assert message is not None and "interrupted (SIGTERM); 2 of 9 cases ran" in message


def test_junit_lint_warnings_and_times():
    rep = report([result("a"), result("a+floating_base")],
                 warnings={"a": [{"code": "zero-axis", "message": "joint 'j' has a zero axis"}]})
    root = ET.fromstring(junit.render(rep))
    for case in root.findall("testcase"):
        assert "zero-axis: joint 'j' has a zero axis" in child_text(case, "system-out")
        assert case.get("time") == "0.050"
    assert root.get("time") == "12.500"
    loaded = strict_json(render_json(rep))  # no timings in a loaded report: no time attributes
    assert child(ET.fromstring(junit.render(loaded)), "testcase").get("time") is None


# -- 6. HTML -----------------------------------------------------------------------------
def _no_markup_leaks(page: str) -> None:
    assert "<script" not in page.lower()
    assert "**" not in page and "\n##" not in page and "## " not in page
    for external in ("href", "src=", "<a ", "url(", "@import", "<link", "<iframe", "<object"):
        assert external not in page.lower(), external
    assert "\x01" not in page


def test_html_nasty_names_are_escaped():
    page = html.render(nasty_report())
    _no_markup_leaks(page)
    assert "http" not in html.render(report()).split("<body>")[1]
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert page.count("<tr>") == 1 + len(NASTY)
    assert "Incomplete: the run was interrupted (SIGINT)" in page and "Lint warnings" in page
    assert "codeback`tick" in page


def test_html_always_renders():
    nan = float("nan")
    awkward = [
        report([]),
        report([], engines={"e1": {"unavailable": "not installed"}}),
        report([result(max_position_error=None, max_rotation_error=None, links={}, worst=None),
                result("n", max_position_error=nan, links={"x": stats(nan), "y": stats(math.inf)})]),
        report([result()], complete=False, interrupted=None, planned=3),
        report([disagreeing(reproducer=None), result("u", status="crashed"), result("v", status="fkref_error")]),
    ]
    for rep in awkward:
        for variant in (rep, strict_json(render_json(rep))):
            page = html.render(variant)
            assert page.startswith("<!DOCTYPE html>") and page.endswith("</html>\n")
            _no_markup_leaks(page)
    page = html.render(awkward[2])
    assert "1 not finite" in page or "2 not finite" in page
    assert "nan" in page


def test_html_findings_are_html_and_the_matrix_scrolls():
    engines = {f"engine-{i}": {"version": str(i)} for i in range(11)}
    results = [disagreeing(f"robot{j}", e, match=Match.EXPLAINED if j else None) for j in range(3) for e in engines]
    page = html.render(report(results, engines=engines))
    findings = page.split("<h2>Findings</h2>")[1].split("<h2>")[0]
    assert findings.startswith("<ul><li><b>engine-0</b> on <code>robot0</code> (FK): disagree")
    assert "<li>Minimal reproducer: <code>j1</code>=0.5 (other joints neutral)" in findings
    assert '<div class="matrix">' in page and "overflow-x:auto" in page and "position:sticky;left:0" in page
    header = page.split("<thead>")[1].split("</thead>")[0]
    assert header.count("<th>") == 12
    assert "Verdict: 11 cases fail the run." in page
    assert page.count('class="fail"') == 11


# -- 7. baselines ----------------------------------------------------------------------
def _good(tmp_path: Path) -> Path:
    path = tmp_path / "good.json"
    write_json(report([disagreeing("a", max_position_error=float("nan")), result("b")]), path)
    return path


def test_a_written_report_loads_back(tmp_path):
    data = load_report(_good(tmp_path))
    # ResultJSON does not declare the *_nonfinite flags the written JSON carries: read the entry as plain JSON.
    entry = cast(dict[str, Any], data["results"][0])
    assert data["schema_version"] == SCHEMA_VERSION and entry["max_position_error_nonfinite"] == "nan"


def _mutate(path: Path, change) -> str:
    data = json.loads(path.read_text())
    change(data)
    return json.dumps(data)


def _corruptions(good: Path) -> dict[str, tuple[str | bytes, str]]:
    text = good.read_text()

    def set_(*keys_value):
        *keys, value = keys_value

        def change(data):
            for k in keys[:-1]:
                data = data[k]
            data[keys[-1]] = value
        return change

    def delete(*keys):
        def change(data):
            for k in keys[:-1]:
                data = data[k]
            del data[keys[-1]]
        return change

    m = lambda change: _mutate(good, change)
    return {
        "empty": ("", "invalid JSON (truncated?)"),
        "truncated": (text[: len(text) // 2], "invalid JSON (truncated?)"),
        "truncated_last_line": (text[:-3], "invalid JSON (truncated?)"),
        "not_json": ("# a README\n", "cannot read report: invalid JSON"),
        "not_utf8": (b'{"schema": "\xff"}', "not UTF-8"),
        "array": ("[1, 2]", "not an fkref report (a JSON list, not an object)"),
        "no_schema": (m(delete("schema")), 'not an fkref report ("schema" is None'),
        "wrong_schema": (m(set_("schema", "something-else")), "not an fkref report (\"schema\" is 'something-else'"),
        "version_1": (m(set_("schema_version", 1)), f"schema version 1; this fkref reads {SCHEMA_VERSION}: regenerate the baseline"),
        "version_next": (m(set_("schema_version", SCHEMA_VERSION + 1)),
                         f"schema version {SCHEMA_VERSION + 1}; this fkref reads {SCHEMA_VERSION}: upgrade fkref"),
        "version_string": (m(set_("schema_version", str(SCHEMA_VERSION))), f"at schema_version: {SCHEMA_VERSION} was expected"),
        "results_not_list": (m(set_("results", {"a": 1})), "at results: "),
        "results_missing": (m(delete("results")), "'results' is a required property"),
        "result_missing_status": (m(delete("results", 1, "status")), "at results/1: 'status' is a required property"),
        "result_not_object": (m(set_("results", 0, "oops")), "at results/0: 'oops' is not of type 'object'"),
        "status_unknown": (m(set_("results", 0, "status", "exploded")), "at results/0/status: 'exploded' is not one of"),
        "string_error": (m(set_("results", 1, "max_position_error", "1e-9")),
                         "at results/1/max_position_error: '1e-9' is not of type 'number', 'null'"),
        "null_robot": (m(set_("results", 0, "robot", None)), "at results/0/robot: None is not of type 'string'"),
        "null_links": (m(set_("results", 0, "links", None)), "at results/0/links: None is not of type 'object'"),
        "link_string": (m(set_("results", 0, "links", "base", "max_rotation_error", "big")),
                        "at results/0/links/base/max_rotation_error"),
        "bad_flag": (m(set_("results", 0, "max_position_error_nonfinite", "NaN")),
                     "at results/0/max_position_error_nonfinite: 'NaN' is not one of"),
        "nan_literal": (text.replace('"max_rotation_error":0.1,', '"max_rotation_error":NaN,', 1),
                        "at results/0/max_rotation_error: NaN or Infinity is not JSON"),
        "summary_null": (m(set_("summary", None)), "at summary: None is not of type 'object'"),
        "complete_string": (m(set_("complete", "yes")), "at complete: 'yes' is not of type 'boolean'"),
        "bad_finding_match": (m(set_("results", 0, "finding", {"summary": "s", "match": "maybe"})),
                              "at results/0/finding/match: 'maybe' is not one of"),
        "reproducer_list": (m(set_("results", 0, "reproducer", [])), "at results/0/reproducer: [] is not of type"),
        "warnings_list": (m(set_("warnings", {"a": "zero-axis"})), "at warnings/a: 'zero-axis' is not of type 'array'"),
        "deeply_nested": ("[" * 100000 + "]" * 100000, "cannot read report"),
    }


def test_at_least_18_corrupted_baselines_are_one_line_errors(tmp_path):
    good = _good(tmp_path)
    cases = _corruptions(good)
    assert len(cases) >= 18
    for name, (content, fragment) in cases.items():
        path = tmp_path / f"{name}.json"
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)
        with pytest.raises(ReportError) as info:
            load_report(path)
        message = str(info.value)
        assert message.startswith(f"{path}: "), (name, message)
        assert fragment in message, (name, message)
        assert "\n" not in message and len(message) < 400, (name, message)


def test_a_missing_baseline(tmp_path):
    with pytest.raises(ReportError, match=r"nope.json: cannot read report: No such file or directory$"):
        load_report(tmp_path / "nope.json")
    with pytest.raises(ReportError, match="cannot read report: Is a directory"):
        load_report(tmp_path)


def test_compare_copes_with_nulls_and_non_finite_flags():
    def rep(*errors):
        return {"results": [{"robot": f"r{i}", "engine": "e", "status": "agree", "reason": "",
                             "max_position_error": x, "max_rotation_error": 0.0} for i, x in enumerate(errors)]}

    nan, inf = float("nan"), float("inf")
    old = rep(1e-16, None, nan, 1e-16, inf, 1e-9)
    new = rep(nan, 1e-16, nan, inf, 1e-16, None)
    changes = baseline.compare(old, new)
    assert [(c.robot, c.kind) for c in changes] == [("r0", "regression"), ("r3", "regression"), ("r4", "improvement")]
    assert "1e-16 -> nan m (no longer finite)" in changes[0].what
    # The same through written files: null plus a _nonfinite flag.
    loaded_old, loaded_new = (strict_json(json.dumps(sanitize(x))) for x in (old, new))
    assert loaded_old["results"][2]["max_position_error_nonfinite"] == "nan"
    assert [(c.robot, c.kind) for c in baseline.compare(loaded_old, loaded_new)] == [(c.robot, c.kind) for c in changes]


def test_compare_against_a_loaded_report(tmp_path):
    path = tmp_path / "old.json"
    old = report([result("a"), result("b", max_position_error=0.25)])
    write_json(old, path)
    new = report([result("a", max_position_error=float("nan")), result("b", status="fkref_error")])
    changes = baseline.compare(load_report(path), new)
    assert [str(c) for c in changes] == [
        "regression: e1 on a: max_position_error 1e-16 -> nan m (no longer finite)",
        "regression: e1 on b: agree -> fkref_error (ok)",
    ]


# -- 8. the schema itself ----------------------------------------------------------------
def test_schema_enums_are_the_verdict_values():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    assert set(SCHEMA["$defs"]["status"]["enum"]) == {s.value for s in Status}
    assert set(SCHEMA["$defs"]["match"]["enum"]) == {m.value for m in Match}
    assert SCHEMA["properties"]["schema_version"]["const"] == SCHEMA_VERSION


def test_reports_in_memory_and_written_validate(tmp_path):
    for rep in (report(), nasty_report(), report([]), report([disagreeing(match=Match.EXPLAINED)], strict=True)):
        jsonschema.validate(strict_json(render_json(rep)), SCHEMA)
        jsonschema.validate(strict_json(json.dumps(sanitize(rep))), SCHEMA)  # with timings too


def test_build_report_takes_lint_warning_objects_and_status_enums():
    class LintWarning:
        code, message = "zero-axis", "joint 'j' has a zero axis"

    rep = report([result("a", status=Status.DISAGREE)], warnings={"a": [LintWarning()]})
    assert rep["warnings"] == {"a": [{"code": "zero-axis", "message": "joint 'j' has a zero axis"}]}
    assert strict_json(render_json(rep))["results"][0]["status"] == "disagree"
    assert rep["summary"]["by_status"] == {"disagree": 1}


def test_write_reports_skips_none_and_refuses_unknown_kinds(tmp_path):
    assert write_reports(report(), {"json": None, "markdown": None}, False) == []
    check_targets({"json": None})
    with pytest.raises(ValueError, match="unknown report kinds"):
        write_reports(report(), {"pdf": tmp_path / "r.pdf"}, False)


# -- the HTML report's charts ------------------------------------------------------------
def _svgs(page: str, title_start: str) -> list[str]:
    return re.findall(rf'<svg[^>]*><title>{re.escape(title_start)}.*?</svg>', page, re.S)


def test_charts_keep_metres_and_radians_apart() -> None:
    page = html.render(report([disagreeing(links={"base": stats(0.0), "tip": stats(0.5)})]))
    (position,) = _svgs(page, "largest link position errors")
    (rotation,) = _svgs(page, "largest link rotation errors")
    assert "[m]" in position and "[rad]" in rotation
    assert "m or rad" not in page


def test_errors_inside_the_tolerance_are_not_drawn_red() -> None:
    # 1e-13 m and rad: far inside the 1e-9 tolerance, not a single red bar.
    page = html.render(report([result(links={"base": stats(0.0), "tip": stats(1e-13)})]))
    charts = _svgs(page, "e1: position error per link") + _svgs(page, "largest link position errors")
    assert len(charts) == 2
    assert all(html._OUTSIDE not in chart for chart in charts)
    assert "tolerance 1e-09" in charts[0]  # the tolerance is drawn, where the bars can be read against it


def test_a_disagreeing_link_is_red_and_an_agreeing_one_is_not() -> None:
    page = html.render(report([disagreeing(links={"base": stats(1e-14), "tip": stats(0.5)})]))
    (worst,) = _svgs(page, "largest link position errors")
    bars = re.findall(r'<title>([^<]*)</title>[^<]*</text><rect [^>]*fill="(#\w+)"', worst)
    assert dict(bars) == {"tip (r, e1)": html._OUTSIDE, "base (r, e1)": html._WITHIN}
    (histogram,) = _svgs(page, "e1: position error per link")
    assert html._OUTSIDE in histogram  # the 0.5 m decade


def test_an_engine_that_compared_nothing_says_so_instead_of_an_empty_chart() -> None:
    failed = result(engine="e2", status="load_failed", reason="ParseError", links={}, max_position_error=None,
                    max_rotation_error=None, worst=None)
    page = html.render(report([result(), failed]))
    (empty,) = _svgs(page, "e2: position error per link")
    assert "nothing to draw: e2 compared no link" in empty and "<rect" not in empty
    unavailable = html.render(report([result()], engines={"e1": {"version": "1.0"}, "e2": {"unavailable": "no module"}}))
    charts = _svgs(unavailable, "e2: position error per link")
    assert not charts or "e2 is not available" in charts[0]
