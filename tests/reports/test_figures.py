"""The stick figure at an engine's worst pose: what the runner records (every link's
origin, the reference's and the engine's, with its parent) on a real engine that
disagrees, and how the HTML report draws it."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

import fkref
from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.reports import html
from fkref.reports.figures import ENGINE_COLOUR, REFERENCE_COLOUR, stick_figure_svg
from tests.conftest import run_cli

PLANAR = EDGE_CASES_DIR / "planar_tilted.urdf"


def test_the_runner_records_both_poses_at_the_worst_pose(tmp_path: Path, capsys) -> None:
    # Pinocchio ignores a planar joint's tilted normal (a recorded finding; a
    # disagreement for check): its links leave the tilted plane.
    pytest.importorskip("pinocchio")
    out = tmp_path / "r.json"
    code, _, _ = run_cli(capsys, "check", str(PLANAR), "--engines", "pinocchio", "--poses", "8", "--json", str(out),
                         "--html", str(tmp_path / "r.html"))
    assert code == 1
    fk, jacobian = json.loads(out.read_text())["results"][:2]
    assert jacobian["quantity"] == "jacobian" and jacobian.get("figure") is None  # FK only
    figure = fk["figure"]
    robot = fkref.load_urdf(PLANAR)
    assert [(item["link"], item["parent"]) for item in figure["links"]] == [
        ("base", None), ("slider", "base"), ("arm", "slider")]
    q = {k: np.asarray(v) for k, v in fk["worst"]["configuration"].items()}
    poses = robot.fk(q)
    for item in figure["links"]:  # the report keeps 4 significant digits: plenty for a picture
        assert np.allclose(item["reference"], poses[item["link"]][:3, 3], rtol=1e-3, atol=1e-4)
    worst = next(item for item in figure["links"] if item["link"] == fk["worst"]["link"])
    gap = np.linalg.norm(np.subtract(worst["engine"], worst["reference"]))
    assert gap == pytest.approx(fk["worst"]["position_error"], rel=1e-3)
    page = (tmp_path / "r.html").read_text()
    assert "planar_tilted, pinocchio: the worst pose (link slider)" in page


def _figure() -> dict:
    return {"links": [
        {"link": "base", "parent": None, "reference": [0.0, 0.0, 0.0], "engine": [0.0, 0.0, 0.0]},
        {"link": "arm", "parent": "base", "reference": [1.0, 0.0, 0.0], "engine": [0.0, 1.0, 0.0]},
        {"link": "tip", "parent": "arm", "reference": [1.0, 0.0, 0.5], "engine": None},
    ]}


def test_three_views_both_robots_the_disagreeing_links_circled() -> None:
    svg = stick_figure_svg("r, e1: the worst pose", _figure(), ["arm"])  # type: ignore[arg-type]
    assert [v in svg for v in ("top (x, y)", "front (x, z)", "side (y, z)")] == [True] * 3
    # Per view: two reference segments (arm, tip), one engine segment (arm; tip missing).
    assert len(re.findall(rf'<line [^>]*stroke="{REFERENCE_COLOUR}"', svg)) == 3 * 2
    assert len(re.findall(rf'<line [^>]*stroke="{ENGINE_COLOUR}"', svg)) == 3 * 1
    assert len(re.findall(r'r="5" fill="none"', svg)) == 3  # arm, once per view
    assert "it has no such link): tip" in svg
    assert "<script" not in svg


def test_one_scale_for_every_view() -> None:
    svg = stick_figure_svg("t", _figure(), [])  # type: ignore[arg-type]
    # top view: base at the centre-left, the reference arm 1 m to its right; front view: the
    # same 1 m, drawn the same length.
    lines = [tuple(map(float, m)) for m in re.findall(
        rf'<line x1="([\d.]+)" y1="([\d.]+)" x2="([\d.]+)" y2="([\d.]+)" stroke="{REFERENCE_COLOUR}"', svg)]
    top_arm, front_arm = lines[0], lines[2]
    assert top_arm[2] - top_arm[0] == pytest.approx(front_arm[2] - front_arm[0])


def test_the_report_draws_figures_of_disagreements_only() -> None:
    from tests.reports.test_reports import disagreeing, report, result

    page = html.render(report([disagreeing(figure=_figure()), result(engine="e2", figure=_figure())]))
    assert page.count("<title>r, e1: the worst pose (link tip)</title>") == 1
    assert "e2: the worst pose" not in page  # e2 agrees
    assert "None: no link pose disagrees." in html.render(report([result()]))


def test_the_report_draws_the_tree_coloured_by_disagreement() -> None:
    from fkref.reports.figures import MISSING_COLOUR
    from tests.reports.test_reports import disagreeing, report

    page = html.render(report([disagreeing(figure=_figure(), disagreeing_links=["arm", "tip"])]))
    (tree,) = re.findall(r"<svg[^>]*><title>r, e1: the kinematic tree</title>.*?</svg>", page, re.S)
    colour_of = {link: c for c, link in re.findall(r'<circle [^>]*fill="(#\w+)"><title>([^<]+)</title>', tree)}
    assert colour_of == {"base": REFERENCE_COLOUR, "arm": ENGINE_COLOUR, "tip": MISSING_COLOUR}
    assert len(re.findall(r"<line ", tree)) == 2  # base-arm, arm-tip


def test_named_parents_skip_the_auxiliary_frames_between() -> None:
    # mjcf_ref.xml: joints at a pos or with a ref lead through auxiliary links (J#frame, B#weld).
    robot = fkref.load_mjcf(PLANAR.with_name("mjcf_ref.xml"))
    assert any(link.auxiliary for link in robot.links)
    parents = robot.named_parents
    assert list(parents) == list(robot.named_links)
    assert all(p is None or p in parents for p in parents.values())
    assert [link for link, p in parents.items() if p is None] == ["world"]
