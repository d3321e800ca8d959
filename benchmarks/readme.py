"""Benchmarks write their tables into the documentation themselves (``--doc
docs/performance.md``; ``--readme`` is the same option's older name), so that every
figure there is the output of the command printed above it.

A table sits between ``<!-- benchmark: NAME -->`` and ``<!-- end benchmark -->``; a
file without the block is an error naming the file and the block, never a silent no-op.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

__all__ = ["DOC", "add_doc_option", "publish", "write_block"]

# Where the benchmark blocks live, relative to the repository.
DOC = Path("docs") / "performance.md"


def add_doc_option(parser: argparse.ArgumentParser, what: str = "the table") -> None:
    """``--doc FILE`` (alias ``--readme``): write ``what`` into FILE's benchmark blocks."""
    parser.add_argument("--doc", "--readme", dest="doc", type=Path, metavar="FILE",
                        help=f"write {what} into this file's benchmark blocks ({DOC.as_posix()}); "
                             "--readme is its older name")


def write_block(doc: Path, name: str, text: str) -> None:
    """Replace the block ``name`` of the file ``doc`` with ``text``."""
    content = doc.read_text()
    pattern = re.compile(rf"(<!-- benchmark: {re.escape(name)} -->\n).*?(<!-- end benchmark -->)", re.S)
    if not pattern.search(content):
        raise SystemExit(f"{doc}: no block '<!-- benchmark: {name} -->' ... '<!-- end benchmark -->' to write into")
    doc.write_text(pattern.sub(lambda m: m.group(1) + text.rstrip("\n") + "\n" + m.group(2), content, count=1))


def publish(name: str, text: str, doc: Path | None) -> None:
    """Print ``text``; with ``--doc``, write it into the block ``name`` too."""
    print(text)
    if doc is not None:
        write_block(doc, name, text)
