"""Findings are data (fkref/engines/*.findings.toml, fkref/engines/*/findings.toml,
fkref/corpus/findings.toml): every file reads, and the reader refuses what is not a
finding, naming the file and the entry."""

from __future__ import annotations

from pathlib import Path

import pytest

from fkref.engines.findings import FindingsError, load_findings
from fkref.engines.registry import ENGINES, get_engine

PACKAGE = Path(__file__).resolve().parents[2] / "fkref"
FILES = sorted([*PACKAGE.glob("engines/*.findings.toml"), *PACKAGE.glob("engines/*/findings.toml"),
                PACKAGE / "corpus" / "findings.toml"])


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_every_findings_file_reads(path: Path) -> None:
    found = load_findings(path, "any", seen_with="any 1.0")
    assert found.corpus or found.outside_corpus, f"{path}: no finding in it"
    assert all(f.summary and f.seen_with for f in (*found.corpus, *found.outside_corpus))


@pytest.mark.parametrize("name", sorted(ENGINES))
def test_every_engines_findings_come_from_its_files(name: str) -> None:
    engine = get_engine(name)
    assert all(f.engine == name for f in (*engine.findings, *engine.findings_outside_corpus))


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "x.findings.toml"
    path.write_text(text)
    return path


def test_an_unknown_field_is_named_with_the_fields_there_are(tmp_path: Path) -> None:
    path = _write(tmp_path, 'seen_with = "e 1"\n[[finding]]\nrobots = ["r"]\nstatus = "disagree"\nsummary = "s"\n'
                            'link = ["a"]\n')
    with pytest.raises(FindingsError, match=r"x.findings.toml: finding 1: unknown fields \['link'\] \(known: .*links"):
        load_findings(path, "e")


def test_a_finding_without_its_required_fields_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path, '[[finding]]\nname = "N"\nrobots = ["r"]\nstatus = "disagree"\nsummary = "s"\n')
    with pytest.raises(FindingsError, match=r"finding 1 \(N\): robots, status, summary and seen_with are required"):
        load_findings(path, "e")


def test_names_and_groups(tmp_path: Path) -> None:
    path = _write(tmp_path, 'seen_with = "e 1"\n'
                            '[[finding]]\nname = "ONE"\ngroup = "G"\nrobots = ["a", "b"]\nstatus = "disagree"\n'
                            'summary = "s"\nlinks = ["l"]\n'
                            '[[finding]]\ngroup = "G"\nrobots = ["c"]\nstatus = "load_failed"\nsummary = "t"\n'
                            'message = "m"\noutside_corpus = true\n')
    found = load_findings(path, "e")
    assert [f.robot for f in found.corpus] == ["a", "b"] and [f.robot for f in found.outside_corpus] == ["c"]
    assert found["ONE"].robot == "a" and [f.robot for f in found.group("G")] == ["a", "b", "c"]
    with pytest.raises(KeyError, match="no finding named 'TWO' .named: ONE, G"):
        found["TWO"]


def test_a_file_that_is_not_toml_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(FindingsError, match="x.findings.toml: "):
        load_findings(_write(tmp_path, "[[finding]\n"), "e")
