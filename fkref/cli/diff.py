"""``fkref diff OLD NEW``: two revisions (or two files) of one robot, compared by their
kinematics (`fkref.diff`). Exit status: 0 equivalent within ``--tolerance``, 1 they
differ, 2 bad input (one line).

A side is a file, ``-`` (standard input), or ``REV:PATH``, a file as git revision REV
holds it (`fkref.readers.revision`: an argument that names an existing file is that
file). A revision's side is read from that revision's whole tree, written to a
temporary folder, so that its includes and ``$(find pkg)`` are that revision's too;
messages and reports name it as written (``HEAD~1:robots/arm.urdf.xacro``).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import re
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fkref.errors import FkrefError

__all__ = ["add_parser", "run", "read_side"]

from fkref.cli.options import EXIT_USAGE, MAX_SEED, UsageError, add_bound_options, int_in, position_rotation
from fkref.cli.run import project_of
from fkref.diff.compare import DEFAULT_POSES, DEFAULT_TOLERANCE, diff
from fkref.diff.render import render_html, render_json, render_markdown, render_text

if TYPE_CHECKING:
    from collections.abc import Mapping

    from fkref.readers.source import ModelSource
    from fkref.robot import Robot

_MAP = re.compile(r"([^=]+)=([^=]+)")


def _map_item(text: str) -> tuple[str, str]:
    m = _MAP.fullmatch(text)
    if not m or not m.group(1).strip() or not m.group(2).strip():
        raise argparse.ArgumentTypeError(f"{text!r}: expected OLD_JOINT=NEW_JOINT")
    return m.group(1), m.group(2)


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``diff`` on ``subparsers`` (of `fkref.cli.main.build_parser`)."""
    from fkref.harness.runner import MAX_POSES

    p = subparsers.add_parser("diff", help="two revisions of one robot, compared by their kinematics")
    p.add_argument("old", help="the old model: a file, - for standard input, or REV:PATH (the file as git revision "
                   "REV holds it, with that revision's includes; HEAD~1:robots/arm.urdf.xacro)")
    p.add_argument("new", help="the new model: a file, - for standard input, or REV:PATH")
    p.add_argument("--map", type=_map_item, action="append", default=[], metavar="OLD=NEW",
                   help="joint OLD in the old model is joint NEW in the new one (repeatable)")
    p.add_argument("--tolerance", type=position_rotation, default=DEFAULT_TOLERANCE, metavar="POS,ROT",
                   help="equivalent within POS [m] and ROT [rad] (default 1e-9,1e-9)")
    p.add_argument("--poses", type=int_in(1, MAX_POSES), default=DEFAULT_POSES,
                   help=f"random poses, on top of 5 edge cases (default {DEFAULT_POSES}, at most {MAX_POSES})")
    p.add_argument("--seed", type=int_in(0, MAX_SEED), default=0, help="seed of the random poses (default 0)")
    p.add_argument("--strict", action="store_true",
                   help="any listed difference fails (limits, links and fixed joints in only one model)")
    p.add_argument("--json", type=Path, help="write the JSON report here")
    p.add_argument("--markdown", type=Path, help="write the Markdown report here")
    p.add_argument("--html", type=Path, help="write the HTML report here")
    add_bound_options(p)
    p.set_defaults(func=run)
    return p


def run(args: argparse.Namespace) -> int:
    """``fkref diff``: 0 equivalent, 1 different, 2 bad input (one line on stderr)."""
    try:
        return _run(args)
    except (UsageError, FkrefError) as exc:
        print(str(exc).splitlines()[0] if str(exc) else type(exc).__name__, file=sys.stderr)
        return EXIT_USAGE


def read_side(text: str, trees: contextlib.ExitStack, package_paths: Mapping[str, str] | None = None
              ) -> tuple[ModelSource, Robot]:
    """One side, read and parsed: a file (or ``-``), with ``package_paths`` (the project
    file's, `fkref.project`), or ``REV:PATH`` from its revision's tree (entered on
    ``trees``; its packages are the revision's own), its messages naming it as written."""
    from fkref.readers.revision import revision_path, revision_tree
    from fkref.readers.source import read_source

    spec = revision_path(text)
    if spec is None:
        source = read_source(text, package_paths=package_paths)
        return source, source.load()
    tree = trees.enter_context(revision_tree(spec))
    try:
        source = dataclasses.replace(read_source(str(tree.file)), name=spec.text)
        robot = source.load()
    except FkrefError as exc:  # an included file of the tree: named in the revision too
        raise FkrefError(tree.shown(str(exc))) from None
    robot.warnings = tuple(dataclasses.replace(w, message=tree.shown(w.message), location=None if w.location is None
                                               else dataclasses.replace(w.location, file=tree.shown(w.location.file)))
                           for w in robot.warnings)
    return source, robot


def _run(args: argparse.Namespace) -> int:
    from fkref.reports.write import ReportWriteError, check_targets, write_text

    if args.old == "-" and args.new == "-":
        raise UsageError("fkref diff: OLD and NEW cannot both be standard input")
    targets = {k: v for k, v in (("json", args.json), ("markdown", args.markdown), ("html", args.html)) if v}
    try:
        check_targets(targets, {"OLD": args.old, "NEW": args.new})
    except ReportWriteError as exc:
        raise UsageError(f"fkref diff: {exc}") from None
    with contextlib.ExitStack() as trees:  # a revision's tree lives while its side is read
        project = project_of(args)
        packages = project.package_paths if project is not None else None
        old_src, old = read_side(args.old, trees, packages)
        new_src, new = read_side(args.new, trees, packages)
    result = diff(old, new, joint_map=args.map, tolerance=(float(args.tolerance[0]), float(args.tolerance[1])), poses=args.poses, seed=args.seed,
                  strict=args.strict, old_name=old_src.name, new_name=new_src.name)
    renderers = {"json": render_json, "markdown": render_markdown, "html": render_html}
    try:
        for kind, path in targets.items():
            write_text(path, renderers[kind](result))
            print(f"fkref: wrote {path}", file=sys.stderr)
    except ReportWriteError as exc:
        raise UsageError(f"fkref diff: {exc}") from None
    sys.stdout.write(render_text(result))
    return result.exit_status  # 0 equivalent, 1 different
