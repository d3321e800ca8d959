"""The README's performance figures are written by the benchmark commands themselves
(`benchmarks/readme.py`): every block they write must exist, and writing replaces only
the block's text."""

from __future__ import annotations

from pathlib import Path

import pytest

from benchmarks import readme

README = Path(__file__).resolve().parent.parent / "README.md"
# What each benchmark command writes with --readme.
BLOCKS = ("fk_speed", "fk_adapters", "fk_threads", "corpus_time", "jacobian_speed", "corpus_throughput", "latency")


@pytest.mark.parametrize("name", BLOCKS)
def test_the_readme_has_every_block_a_benchmark_writes(name):
    text = README.read_text()
    start = text.find(f"<!-- benchmark: {name} -->\n")
    assert start >= 0, f"README.md has no block {name!r}"
    assert text.find("<!-- end benchmark -->", start) > start


def test_writing_a_block_replaces_its_text_only(tmp_path):
    path = tmp_path / "README.md"
    path.write_text("before\n<!-- benchmark: a -->\nold\n<!-- end benchmark -->\n"
                    "<!-- benchmark: b -->\nkept\n<!-- end benchmark -->\nafter\n")
    readme.write_block(path, "a", "| new | table |\n")
    assert path.read_text() == ("before\n<!-- benchmark: a -->\n| new | table |\n<!-- end benchmark -->\n"
                                "<!-- benchmark: b -->\nkept\n<!-- end benchmark -->\nafter\n")
    with pytest.raises(SystemExit, match="no block '<!-- benchmark: c -->'"):
        readme.write_block(path, "c", "x")
