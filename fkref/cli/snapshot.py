"""``fkref snapshot``: a model's golden file (`fkref.snapshot`), and ``check --against``'s
comparison of a model with one."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fkref.cli.options import EXIT_OK, UsageError
from fkref.cli.run import read_model

if TYPE_CHECKING:
    from fkref.robot import Robot


def cmd_snapshot(args: argparse.Namespace) -> int:
    from fkref.readers.xacro.expand import split_xacro_args
    from fkref.snapshot import render, snapshot

    xacro_args, rest = split_xacro_args(args.xacro_args)
    if rest:
        raise UsageError(f"fkref snapshot: {rest[0]!r} is not a xacro argument name:=value")
    robot = read_model(args, [f"{k}:={v}" for k, v in xacro_args.items()])[0].load()
    text = render(snapshot(robot, args.urdf))
    if args.out is None:
        sys.stdout.write(text)
        return EXIT_OK
    _write(args.out, text, {"the model": args.urdf})
    print(f"fkref: wrote {args.out} ({len(robot.joints)} joints, {len(robot.named_links)} links, 5 configurations)",
          file=sys.stderr)
    return EXIT_OK


def _write(path: Path, text: str, inputs: dict[str, Any]) -> None:
    from fkref.reports.write import ReportWriteError, check_targets, write_text

    try:
        check_targets({"golden": path}, inputs)
        write_text(path, text)
    except ReportWriteError as exc:
        raise UsageError(f"fkref: {exc}") from None


def against(robot: Robot, model: str, golden: Path, data: dict[str, Any] | None) -> dict[str, Any]:
    """``check --against GOLDEN``: the model's differences from the golden file's ``data``
    (read before the run); None (``--update``): the file is written anew, or first."""
    from fkref.snapshot import compare, render, snapshot

    now = snapshot(robot, model)
    if data is None:
        _write(golden, render(now), {"the model": model})
        return {"golden": str(golden), "updated": True, "differences": []}
    found = compare(data, now)
    return {"golden": str(golden), "updated": False,
            "differences": [{"what": d.what, "before": d.before, "after": d.after,
                             "amount": None if d.amount == float("inf") else d.amount, "text": d.text()}
                            for d in found]}


def print_against(result: dict[str, Any], limit: int = 20) -> None:
    differences = result["differences"]
    if result["updated"]:
        print(f"Against {result['golden']}: written anew (--update)")
    elif not differences:
        print(f"Against {result['golden']}: no difference beyond 1e-09 (joint table, masses, centres of mass, every "
              "link at the 5 edge configurations)")
    else:
        print(f"Against {result['golden']}: {len(differences)} difference{'s' if len(differences) > 1 else ''} "
              "(fkref check --update writes the model's kinematics as they are now):")
        for d in differences[:limit]:
            print(f"  {d['text']}")
        if len(differences) > limit:
            print(f"  ... and {len(differences) - limit} more (in the JSON report)")
    print()
