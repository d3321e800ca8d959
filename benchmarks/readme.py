"""Benchmarks write their tables into the README themselves (``--readme README.md``), so
that every figure there is the output of the command printed above it.

A table sits between ``<!-- benchmark: NAME -->`` and ``<!-- end benchmark -->``; a
README without the block is an error naming the block, never a silent no-op.
"""

from __future__ import annotations

import re
from pathlib import Path

__all__ = ["publish", "write_block"]


def write_block(readme: Path, name: str, text: str) -> None:
    """Replace the block ``name`` of ``readme`` with ``text``."""
    content = readme.read_text()
    pattern = re.compile(rf"(<!-- benchmark: {re.escape(name)} -->\n).*?(<!-- end benchmark -->)", re.S)
    if not pattern.search(content):
        raise SystemExit(f"{readme}: no block '<!-- benchmark: {name} -->' ... '<!-- end benchmark -->' to write into")
    readme.write_text(pattern.sub(lambda m: m.group(1) + text.rstrip("\n") + "\n" + m.group(2), content, count=1))


def publish(name: str, text: str, readme: Path | None) -> None:
    """Print ``text``; with ``--readme``, write it into the block ``name`` too."""
    print(text)
    if readme is not None:
        write_block(readme, name, text)
