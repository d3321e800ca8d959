"""``fkref engines``: every registered engine, its version or why it is unavailable."""

from __future__ import annotations

import argparse

from fkref.cli.options import EXIT_OK


def cmd_engines(args: argparse.Namespace) -> int:
    from fkref.engines import registry

    for name, engine in registry.available_engines().items():
        print(f"{name:<20} {engine if isinstance(engine, str) else engine.version()}")
    return EXIT_OK
