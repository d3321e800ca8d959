"""The performance figures of docs/performance.md are written by the benchmark commands
themselves (``--doc docs/performance.md``, `benchmarks/readme.py`): every block they
write must exist there, and writing replaces only the block's text."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from benchmarks import readme

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / readme.DOC
# What each benchmark command writes with --doc.
BLOCKS = ("fk_speed", "fk_adapters", "fk_threads", "corpus_time", "jacobian_speed", "corpus_throughput", "latency")


@pytest.mark.parametrize("name", BLOCKS)
def test_the_performance_page_has_every_block_a_benchmark_writes(name):
    text = DOC.read_text()
    start = text.find(f"<!-- benchmark: {name} -->\n")
    assert start >= 0, f"{readme.DOC} has no block {name!r}"
    assert text.find("<!-- end benchmark -->", start) > start


def test_the_pages_commands_write_into_the_page_itself():
    commands = [line for line in DOC.read_text().splitlines() if line.startswith("python -m benchmarks.")]
    assert commands and all(line.endswith(f"--doc {readme.DOC.as_posix()}") for line in commands), commands


def test_no_other_page_holds_a_benchmark_block():
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    assert [p.relative_to(ROOT) for p in pages if "<!-- benchmark: " in p.read_text() and p != DOC] == []


def test_writing_a_block_replaces_its_text_only(tmp_path):
    path = tmp_path / "performance.md"
    path.write_text("before\n<!-- benchmark: a -->\nold\n<!-- end benchmark -->\n"
                    "<!-- benchmark: b -->\nkept\n<!-- end benchmark -->\nafter\n")
    readme.write_block(path, "a", "| new | table |\n")
    assert path.read_text() == ("before\n<!-- benchmark: a -->\n| new | table |\n<!-- end benchmark -->\n"
                                "<!-- benchmark: b -->\nkept\n<!-- end benchmark -->\nafter\n")
    with pytest.raises(SystemExit, match="no block '<!-- benchmark: c -->'"):
        readme.write_block(path, "c", "x")


def test_the_option_keeps_readme_as_its_older_name():
    parser = argparse.ArgumentParser()
    readme.add_doc_option(parser)
    assert parser.parse_args(["--doc", "a.md"]).doc == parser.parse_args(["--readme", "a.md"]).doc == Path("a.md")
    assert parser.parse_args([]).doc is None
