"""The ``fkref`` command line: ``check``, ``corpus``, ``fk``, ``diff``, ``engines``, ``serve``.

Exit status: 0 when everything is within tolerance (``unsupported`` is said plainly and
exits 0), 1 when a discrepancy, a load failure, a crash, an fkref error or a regression
is found (or a known finding no longer reproduces), 2 for bad input or usage (a
one-line message, no traceback, checked before any case runs), 130 / 143 when
interrupted by SIGINT / SIGTERM (the reports are still written, marked incomplete), 141
when the reader of the output goes away (a broken pipe). Each command is a module of
this package; `options` holds what they share on the command line, `run` what
``check`` and ``corpus`` share.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path

from fkref.cli.check import cmd_check
from fkref.cli.corpus import cmd_corpus
from fkref.cli.engines import cmd_engines
from fkref.cli.fk import cmd_fk
from fkref.cli.options import (
    EXIT_FOUND,
    EXIT_SIGNAL,
    EXIT_USAGE,
    Parser,
    UsageError,
    add_model_options,
    add_run_options,
    bounds_set,
    float_above,
    int_in,
)
from fkref.cli.serve import cmd_serve
from fkref.cli.snapshot import cmd_snapshot
from fkref.errors import FkrefError


def build_parser() -> argparse.ArgumentParser:
    from fkref.reports.baseline import DEFAULT_FACTOR

    parser = Parser(prog="fkref", description="Cross-check robot forward kinematics against a reference.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)

    p = sub.add_parser("check", help="is my new model safe? every engine on one model (URDF, xacro, MJCF, SDFormat)")
    p.add_argument("urdf", metavar="model",
                   help="the model file (URDF, xacro, MJCF or SDFormat), a folder of them, or - for standard input")
    p.add_argument("xacro_args", nargs="*", metavar="[model ...] [name:=value ...]",
                   help="more model files or folders (one summary line each), and xacro arguments, ROS-style")
    add_model_options(p)
    p.add_argument("--floating-base", action="store_true", help="attach the root to the world by a free joint")
    p.add_argument("--trajectory", type=Path, metavar="CLIP",
                   help="also compare on every pose of this clip (CSV: a header of joint names, a pose per row; "
                        "or .npz), after the edge and random poses")
    p.add_argument("--config", type=Path, metavar="FILE",
                   help="the project file (default: fkref.toml here or in a folder above, up to the repository's "
                        "root): [check] options, and [[accept]]ed engine behaviours with their reasons")
    p.add_argument("--no-config", action="store_true", help="read no project file")
    p.add_argument("--against", type=Path, metavar="GOLDEN",
                   help="also compare the model with its golden file (fkref snapshot): a difference fails the run")
    p.add_argument("--update", action="store_true", help="with --against: write the golden file anew instead")
    p.add_argument("--exclude", action="append", default=[], metavar="GLOB",
                   help="in a folder, leave out the files whose path (relative to the folder) or name matches GLOB "
                        "(repeatable); each is named as left out")
    p.add_argument("--changed-since", metavar="REV",
                   help="of a folder (or several files), check only the models whose file, or a file they include, "
                        "changed since git revision REV (committed, staged, unstaged or untracked)")
    add_run_options(p)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("corpus", help="every registered robot (or those matching FILTER) x every engine")
    p.add_argument("filter", nargs="?", help="only robots whose name contains this")
    p.add_argument("--baseline", type=Path, help="an earlier report.json: report regressions and improvements")
    p.add_argument("--regression-factor", type=float_above(1.0, "the factor must be a finite number above 1"),
                   default=DEFAULT_FACTOR,
                   help=f"an error this many times the baseline's is a regression (default {DEFAULT_FACTOR:g})")
    p.add_argument("--no-floating-base", action="store_true", help="skip the floating-base variants")
    p.add_argument("--dask", metavar="ADDRESS",
                   help="run the cases on the Dask cluster whose scheduler is at ADDRESS, or 'local' for a local "
                        "cluster of --jobs workers (needs dask[distributed]; see the README)")
    add_run_options(p)
    p.set_defaults(func=cmd_corpus)

    p = sub.add_parser("fk", help="link poses from the reference")
    p.add_argument("urdf", metavar="model", help="the model file (URDF, xacro, MJCF or SDFormat), or - for standard input")
    p.add_argument("values", nargs="*", metavar="joint=value",
                   help="planar: x,y,theta; floating: x,y,z,qw,qx,qy,qz; ball: qw,qx,qy,qz; xacro arguments as name:=value")
    add_model_options(p)
    p.add_argument("--link", action="append", help="only this link (repeatable)")
    p.add_argument("--matrix", action="store_true", help="also print each 4x4 matrix")
    p.add_argument("--jacobian", action="append", metavar="LINK",
                   help="also print this link's Jacobian, one row per velocity coordinate (repeatable)")
    p.add_argument("--frame", choices=("world_aligned", "local", "world"), default="world_aligned",
                   help="the Jacobian's frame (default world_aligned: Pinocchio's LOCAL_WORLD_ALIGNED)")
    p.add_argument("--com", action="store_true", help="also print the centre of mass and its Jacobian")
    p.add_argument("--floating-base", action="store_true", help="the root on a free joint named root_joint")
    p.add_argument("--trajectory", type=Path, metavar="CLIP",
                   help="every pose of a clip (CSV: a header of joint names, a pose per row; or .npz): "
                        "every link's pose at each, as CSV (or .npz by --out's suffix)")
    p.add_argument("--out", type=Path, help="with --trajectory: write the link poses here (.csv or .npz)")
    p.set_defaults(func=cmd_fk)

    from fkref.cli.diff import add_parser as add_diff_parser

    add_diff_parser(sub)

    p = sub.add_parser("snapshot", help="a model's golden file: its joint table, masses, centres of mass and every "
                       "link's pose at the edge configurations, for check --against")
    p.add_argument("urdf", metavar="model", help="the model file (URDF, xacro, MJCF or SDFormat), or - for standard input")
    p.add_argument("xacro_args", nargs="*", metavar="name:=value", help="xacro arguments, ROS-style")
    add_model_options(p)
    p.add_argument("--out", type=Path, metavar="GOLDEN", help="write it here (default: standard output)")
    p.set_defaults(func=cmd_snapshot)

    p = sub.add_parser("engines", help="installed engines and their versions")
    p.add_argument("--rules", action="store_true",
                   help="each engine's rules, and how many of its recorded corpus disagreements they explain")
    p.set_defaults(func=cmd_engines)

    p = sub.add_parser("serve", help="an engine server: keeps every installed engine imported, so that check and "
                       "corpus start their cases at once")
    p.add_argument("--idle-timeout", type=int_in(0, 7 * 24 * 60), default=None, metavar="MINUTES",
                   help="exit after this many minutes without work (default 30; 0: never)")
    p.set_defaults(func=cmd_serve)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    from fkref.harness.pool import Interrupted

    argv = list(sys.argv[1:] if argv is None else argv)
    for stream in (sys.stdout, sys.stderr):  # names are data: never an encoding error on output
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            reconfigure(errors="backslashreplace")
    try:
        args = build_parser().parse_args(argv)
        args.command_line = "fkref " + shlex.join(argv)
        with bounds_set(args):
            code = int(args.func(args))
        sys.stdout.flush()  # a closed pipe shows here, inside the handlers below, not at exit
        return code
    except (UsageError, FkrefError) as exc:
        print(str(exc).splitlines()[0] if str(exc) else type(exc).__name__, file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("fkref: interrupted (SIGINT)", file=sys.stderr)
        return EXIT_SIGNAL["SIGINT"]
    except BrokenPipeError:  # the reader stopped (`fkref fk ... | head`): no traceback, the shell's SIGPIPE status
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_SIGNAL["SIGPIPE"]
    except Interrupted as exc:
        print(f"fkref: interrupted ({exc.name})", file=sys.stderr)
        return EXIT_SIGNAL.get(exc.name, 130)
    except Exception as exc:  # fkref's own bug: one line and a failing status, not a traceback
        if os.environ.get("FKREF_DEBUG"):
            raise
        text = " ".join(str(exc).split())[:300]
        print(f"fkref: internal error: {type(exc).__name__}: {text} (a bug in fkref: FKREF_DEBUG=1 shows the "
              "traceback)", file=sys.stderr)
        return EXIT_FOUND

if __name__ == "__main__":
    sys.exit(main())
