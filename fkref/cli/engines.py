"""``fkref engines``: every registered engine, its version or why it is unavailable."""

from __future__ import annotations

import argparse

from fkref.cli.options import EXIT_OK


def cmd_engines(args: argparse.Namespace) -> int:
    from fkref.engines import registry

    if args.rules:
        return _rules()
    for name, engine in registry.available_engines().items():
        print(f"{name:<20} {engine if isinstance(engine, str) else engine.version()}")
    return EXIT_OK


def _rules() -> int:
    """``fkref engines --rules``: each engine's rules, and how many of its recorded corpus
    disagreements they explain from the model alone (the rest: rules still to write)."""
    from fkref.engines import registry

    for name in registry.ENGINES:
        engine = registry.get_engine(name)
        explained, total, _ = registry.rules_coverage(name)
        rules = ", ".join(r.name for r in engine.rules) or "none"
        print(f"{name:<20} {explained:>3} of {total:>3} recorded disagreements explained by its rules: {rules}")
    return EXIT_OK
