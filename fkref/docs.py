"""Writes the generated tables of README.md and docs/*.md from the code that holds their
facts: ``python -m fkref.docs`` (``--check`` exits 1 when a file differs; a test runs it).

- ``engines``: every registered engine's adapter (`Engine.driven`, `Engine.adapts`,
  `Engine.tolerance`, `Engine.extra`);
- ``quantities``: what each engine computes besides link poses (`Engine.jacobians`,
  `Engine.center_of_mass`);
- ``findings``: every recorded finding (`fkref.engines.registry.all_findings`);
- ``lint``: the lint codes (`fkref.readers.lint.CODES`);
- ``rules``: every engine's rules (`fkref.engines.rules`) and their triggers.
Each table sits between ``<!-- generated: NAME -->`` and ``<!-- end generated -->``, in
any of the files (today: docs/engines.md and docs/cli.md). A block of an unknown name is
an error naming its file, and so is a table that no file holds.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
_BLOCK = re.compile(r"(<!-- generated: (\w+) -->\n).*?(<!-- end generated -->)", re.S)


def documents(root: Path = ROOT) -> list[Path]:
    """The files whose generated blocks this module writes: ``README.md`` and every
    ``docs/*.md`` under ``root``, in that order."""
    return [p for p in [root / "README.md", *sorted((root / "docs").glob("*.md"))] if p.is_file()]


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
        lines.append(f"| {name} | {_cell(engine.jacobians) or 'none'} | {_cell(engine.center_of_mass) or 'none'} |")
    return "\n".join(lines)


def findings_table(engine: str | None = None, model: str | None = None) -> str:
    """Every recorded finding, grouped by engine, quantity and summary (only those of
    ``engine`` on ``model``, when given: the README's example)."""
    from fkref.engines.findings import FLOATING_BASE
    from fkref.engines.registry import all_findings
    from fkref.harness.quantities import NOUNS

    grouped: dict[tuple[str, str, str, str, str], list[str]] = {}
    for f in all_findings(outside_corpus=True):
        if (engine and f.engine != engine) or (model and f.robot.removesuffix(FLOATING_BASE) != model):
            continue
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
    for (name, quantity, summary, status, seen), models in grouped.items():
        what = "all" if status in ("load_failed", "unsupported", "invalid") else NOUNS.get(quantity, quantity)
        lines.append(f"| {name} | {what} | {_cell(summary)} | {status} | {', '.join(models)} | {seen} |")
    return "\n".join(lines)


def rules_table() -> str:
    """Every engine's rules (`fkref.engines.rules`): what sets each off, what it explains."""
    from fkref.engines import registry
    from fkref.engines.triggers import TRIGGERS
    from fkref.harness.quantities import NOUNS

    lines = ["| engine | rule | explains | set off by | what the engine does |", "|---|---|---|---|---|"]
    for name in registry.ENGINES:
        for rule in registry.get_engine(name).rules:
            what = "a load failure" if rule.status == "load_failed" else \
                "a disagreement on " + ", ".join(NOUNS.get(q, q) for q in rule.quantities)
            doc = " ".join((TRIGGERS[rule.trigger].__doc__ or "").split()).replace("``", "`")  # Markdown code
            lines.append(f"| {name} | `{rule.name}` | {what} | `{rule.trigger}`: {_cell(doc)} | {_cell(rule.summary)} |")
    return "\n".join(lines)


def lint_table() -> str:
    from fkref.readers.lint import CODES

    return "\n".join(["| code | what it flags, and what fkref does |", "|---|---|"]
                     + [f"| `{code}` | {_cell(text)} |" for code, text in CODES.items()])


TABLES = {"engines": engines_table, "quantities": quantities_table, "findings": findings_table, "lint": lint_table,
          "rules": rules_table,
          # the README's example of a finding: Pinocchio's planar joint
          "findings_example": lambda: findings_table("pinocchio", "edge/planar_tilted")}


def blocks(text: str) -> list[str]:
    """The names of ``text``'s generated blocks, in order."""
    return [m.group(2) for m in _BLOCK.finditer(text)]


def render(text: str, source: str = "README.md") -> str:
    """``text`` (the file ``source``, for messages) with every generated block rewritten."""
    def replace(match: re.Match[str]) -> str:
        name = match.group(2)
        if name not in TABLES:
            raise SystemExit(f"{source}: unknown generated block {name!r} (known: {', '.join(TABLES)})")
        return match.group(1) + TABLES[name]() + "\n" + match.group(3)

    return _BLOCK.sub(replace, text)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m fkref.docs", description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if a file's generated tables are not current")
    parser.add_argument("--root", type=Path, default=ROOT,
                        help="the repository whose README.md and docs/*.md to write (default: fkref's)")
    args = parser.parse_args(argv)
    files = documents(args.root)
    texts = {path: path.read_text(encoding="utf-8") for path in files}
    held: set[str] = set()
    for path, text in texts.items():
        for name in blocks(text):
            if name not in TABLES:
                raise SystemExit(f"{path}: unknown generated block {name!r} (known: {', '.join(TABLES)})")
            held.add(name)
    missing = [name for name in TABLES if name not in held]
    if missing:
        names = ", ".join(repr(n) for n in missing)
        tables = "table" if len(missing) == 1 else "tables"
        where = ", ".join(p.relative_to(args.root).as_posix() for p in files) or "no README.md or docs/*.md"
        raise SystemExit(f"{args.root}: generated {tables} {names} in no file ({where}); "
                         "add a <!-- generated: NAME --> ... <!-- end generated --> block")
    stale = []
    for path, text in texts.items():
        new = render(text, str(path))
        if new == text:
            continue
        stale.append(path)
        if not args.check:
            path.write_text(new, encoding="utf-8")
    if args.check and stale:
        for path in stale:
            print(f"{path}: generated tables are stale; run python -m fkref.docs", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
