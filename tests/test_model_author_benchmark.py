"""benchmarks/model_author.py (issue 25's model-author benchmark): each defect is planted
as one edit of the base, the outcomes classify as the page says, fkref's JSON is read
whatever fields lint gains, and one defect runs through fkref itself."""

from __future__ import annotations

import difflib
import sys
from pathlib import Path

import pytest

from benchmarks import model_author as ma


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> tuple[ma.Case, list[ma.Case]]:
    return ma.build_cases(tmp_path_factory.mktemp("set"))


def test_the_set_is_twenty_defects_fifteen_counted_and_ten_sound_models(built):
    base, cases = built
    defects = [c for c in cases if c.defect is not None]
    assert len(defects) == len(ma.DEFECTS) == 20 and len(ma.THE_15) == 15
    assert len({d.id for d in ma.DEFECTS}) == 20
    assert [c.name for c in cases if c.defect is None] == [s.name for s in ma.SOUND] and len(ma.SOUND) == 10
    assert all(c.path.is_file() for c in cases) and base.path.is_file()


@pytest.mark.parametrize("defect", ma.DEFECTS, ids=lambda d: d.id)
def test_each_defect_is_one_local_edit_of_the_base(built, defect):
    base, cases = built
    case = next(c for c in cases if c.name == defect.id)
    before, after = base.path.read_text().splitlines(), case.path.read_text().splitlines()
    changed = [line for line in difflib.unified_diff(before, after, lineterm="", n=0)
               if line[:1] in "+-" and not line.startswith(("+++", "---"))]
    assert 1 <= len(changed) <= 8, changed
    assert any(name in case.path.read_text() for name in defect.names)
    # The mirror resolves package:// like the installed tree: the meshes are there.
    assert case.package is not None and (case.package[1] / "robots" / "panda_description" / "meshes").is_dir()


def _outcome(*texts: str, exit: int = 0, engines: tuple[str, ...] = ()) -> ma.Outcome:
    return ma.Outcome(exit, exit != 0, tuple(ma.Finding("c", t) for t in texts), engines)


def test_outcomes_classify_against_the_base():
    defect = next(d for d in ma.DEFECTS if d.id == "axis_not_unit")
    base = _outcome("link 'panda_link1' overlaps by 41.4 mm", engines=("pytransform3d fk disagree (explained)",))
    # A new finding naming the joint, even at exit 0.
    assert ma.classify(defect, _outcome("joint panda_joint2: axis length 2"), base) == ma.NAMED
    # The same message with another figure is not new; a name inside another is not a name.
    assert ma.classify(defect, _outcome("link 'panda_link1' overlaps by 40.0 mm"), base) == ma.MISSED
    assert ma.classify(defect, _outcome("joint xpanda_joint2x", exit=1), base) == ma.REFUSED
    # An engine the base does not have, blamed on the engine.
    engine = _outcome(engines=("ikpy fk disagree (AXIS_NOT_NORMALIZED)", "pytransform3d fk disagree (explained)"),
                      exit=1)
    assert ma.classify(defect, engine, base) == ma.ENGINE
    # A refusal of the base too, with nothing new, says nothing of the defect.
    refused = _outcome("Error opening file package:/x", exit=1)
    assert ma.classify(defect, refused, refused) == ma.MISSED


def test_fkref_json_is_read_whatever_fields_lint_gains():
    report = {
        "warnings": {"m": [{"code": "axis_not_unit", "message": "<joint name='panda_joint2'> axis has length 2",
                            "file": "robot.urdf", "line": 71, "column": 9, "element": {"joint": "panda_joint2"}},
                           {"code": "new_code", "message": "a code this benchmark never heard of",
                            "severity": "error"}]},
        "results": [{"engine": "ikpy", "quantity": "fk", "status": "disagree",
                     "finding": {"match": "explained", "rule": "AXIS_NOT_NORMALIZED"}},
                    {"engine": "mujoco", "quantity": "fk", "status": "agree", "finding": None},
                    {"engine": "kinpy", "quantity": "com", "status": "unsupported"}],
        "a_field_of_tomorrow": [1, 2],
    }
    outcome = ma.fkref_outcome(0, report, "fkref: 33/33 results, 9 s\n")
    assert [f.code for f in outcome.findings] == ["axis_not_unit", "new_code"]
    assert "line=71" in outcome.findings[0].text and "panda_joint2" in outcome.findings[0].text
    assert outcome.findings[1].error and not outcome.refused
    assert outcome.engines == ("ikpy fk disagree (AXIS_NOT_NORMALIZED)",)
    refused = ma.fkref_outcome(2, None, "robot.urdf: <joint name='j'> <axis>: zero length\n")
    assert refused.refused and refused.findings[0].text.startswith("robot.urdf:")


@pytest.mark.slow(reason="fkref check in a subprocess, and a Markdown page of one defect")
def test_fkref_names_a_zero_axis_by_its_joint(tmp_path: Path):
    ctx = ma.Context(tmp_path, Path(sys.prefix), Path(sys.prefix), poses=4, engines="pinocchio", timeout=300)
    results = ma.run([next(t for t in ma.TOOLS if t.name == "fkref")], ctx, ["axis_zero"],
                     progress=lambda line: None)
    outcome = results.outcomes["fkref", "axis_zero"]
    assert outcome.exit == 2 and outcome.refused, outcome
    assert ma.classify(ma.DEFECTS[2], outcome, results.outcomes["fkref", "base"]) == ma.NAMED
    page = ma.markdown(results, "python -m benchmarks.model_author", {str(tmp_path): "<set>"})
    assert "| fkref |" in page and "| `axis_zero` |" in page and str(tmp_path) not in page
