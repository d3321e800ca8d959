"""``fkref serve``: the engine server in the foreground (`fkref.harness.server`)."""

from __future__ import annotations

import argparse
import sys

from fkref.cli.options import EXIT_OK, EXIT_SIGNAL, UsageError


# -- commands --------------------------------------------------------------------------
def cmd_serve(args: argparse.Namespace) -> int:
    """``fkref serve``: the engine server in the foreground (`fkref.harness.server`)."""
    from fkref.harness.server import IDLE_TIMEOUT_S, ServerError, serve

    minutes = args.idle_timeout
    idle_s = IDLE_TIMEOUT_S if minutes is None else (minutes * 60 or None)
    try:
        stopped_by = serve(idle_s, log=lambda line: print(f"fkref serve: {line}", file=sys.stderr, flush=True))
    except ServerError as exc:
        raise UsageError(f"fkref serve: {exc}") from None
    return EXIT_OK if stopped_by is None else EXIT_SIGNAL.get(stopped_by, 130)
