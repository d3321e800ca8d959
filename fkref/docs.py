"""Writes the README's generated tables from the code that holds their facts:
``python -m fkref.docs`` (``--check`` exits 1 when README.md differs; a test runs it).

- ``engines``: every registered engine's adapter (`Engine.driven`, `Engine.adapts`,
  `Engine.tolerance`, `Engine.extra`);
- ``quantities``: what each engine computes besides link poses (`Engine.jacobians`,
  `Engine.centre_of_mass`);
- ``findings``: every recorded finding (`fkref.engines.findings.all_findings`);
- ``lint``: the lint codes (`fkref.readers.lint.CODES`).
Each table sits between ``<!-- generated: NAME -->`` and ``<!-- end generated -->``.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"
_BLOCK = re.compile(r"(<!-- generated: (\w+) -->\n).*?(<!-- end generated -->)", re.S)


def _cell(text: str) -> str:
    """Text for a Markdown table cell: pipes escaped, and ``<tag>`` shown (not taken
    for HTML) outside code spans."""
    parts = text.replace("|", "\\|").replace("\n", " ").split("`")
    return "`".join(p if i % 2 else p.replace("<", "&lt;").replace(">", "&gt;") for i, p in enumerate(parts))


def engines_table() -> str:
    from fkref.engines import registry
    from fkref.readers.formats import get_format

    lines = ["| engine | install | reads | how it is driven | adaptations | tolerance |", "|---|---|---|---|---|---|"]
    for name in registry.ENGINES:
        engine = registry.get_engine(name)
        tol = engine.tolerance
        relative = f" + {tol.position_relative:g} m/m" if tol.position_relative else ""
        tolerance = f"{tol.position:g} m{relative}, {tol.rotation:g} rad: {tol.reason}"
        reads = ", ".join(get_format(f).title for f in engine.formats)
        lines.append(f"| {name} | `fkref[{engine.extra}]` | {reads} | {_cell(engine.driven)} | {_cell(engine.adapts)} | "
                     f"{_cell(tolerance)} |")
    return "\n".join(lines)


def quantities_table() -> str:
    from fkref.engines import registry

    lines = ["| engine | Jacobians: frames, API, velocity coordinates mapped | centre of mass |", "|---|---|---|"]
    for name in registry.ENGINES:
        engine = registry.get_engine(name)
        lines.append(f"| {name} | {_cell(engine.jacobians) or 'none'} | {_cell(engine.centre_of_mass) or 'none'} |")
    return "\n".join(lines)


def findings_table() -> str:
    from fkref.engines.findings import FLOATING_BASE, all_findings
    from fkref.harness.quantities import NOUNS

    grouped: dict[tuple[str, str, str, str, str], list[str]] = {}
    for f in all_findings(outside_corpus=True):
        if f.status == "outside_corpus":  # found outside a corpus run: its reproducer is a test
            robots = [f"`{f.robot}` (outside the corpus run: a test in tests/ reproduces it)"]
        else:
            robots = [f"`{f.robot.removesuffix(FLOATING_BASE)}`" + (" (floating base)" if f.robot.endswith(FLOATING_BASE)
                                                                    else "")]
        models = grouped.setdefault((f.engine, f.quantity, f.summary, f.status, f.seen_with), [])
        for robot in robots:
            plain = robot.replace(" (floating base)", "")
            if robot.endswith("(floating base)") and plain in models:
                continue  # the floating-base variant of a listed model says nothing new
            if robot not in models:
                models.append(robot)
    lines = ["| engine | quantity | finding | status | models | seen with |", "|---|---|---|---|---|---|"]
    for (engine, quantity, summary, status, seen), models in grouped.items():
        what = "all" if status in ("load_failed", "unsupported", "invalid") else NOUNS.get(quantity, quantity)
        lines.append(f"| {engine} | {what} | {_cell(summary)} | {status} | {', '.join(models)} | {seen} |")
    return "\n".join(lines)


def lint_table() -> str:
    from fkref.readers.lint import CODES

    return "\n".join(["| code | what it flags, and what fkref does |", "|---|---|"]
                     + [f"| `{code}` | {_cell(text)} |" for code, text in CODES.items()])


TABLES = {"engines": engines_table, "quantities": quantities_table, "findings": findings_table, "lint": lint_table}


def render(readme: str) -> str:
    """``readme`` with every generated block rewritten."""
    def replace(match: re.Match[str]) -> str:
        name = match.group(2)
        if name not in TABLES:
            raise SystemExit(f"README.md: unknown generated block {name!r} (known: {', '.join(TABLES)})")
        return match.group(1) + TABLES[name]() + "\n" + match.group(3)

    return _BLOCK.sub(replace, readme)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m fkref.docs", description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if README.md is not current")
    parser.add_argument("--readme", type=Path, default=README)
    args = parser.parse_args(argv)
    text = args.readme.read_text(encoding="utf-8")
    new = render(text)
    if args.check:
        if new != text:
            print(f"{args.readme}: generated tables are stale; run python -m fkref.docs", file=sys.stderr)
            return 1
        return 0
    args.readme.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
