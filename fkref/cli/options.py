"""What the commands share on the command line: option types (each one line on a bad value), the
options of ``check`` and ``corpus``, exit statuses, `UsageError`."""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import re
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

from fkref.errors import format_choices

if TYPE_CHECKING:
    pass


EXIT_OK, EXIT_FOUND, EXIT_USAGE = 0, 1, 2

EXIT_SIGNAL = {"SIGINT": 130, "SIGPIPE": 141, "SIGTERM": 143}  # 128 + the signal's number, as shells report it

MAX_JOBS = 64

MAX_SEED = 2**63 - 1

# An ASCII decimal literal, as the URDF parser reads them (no 1_0, nan, inf or hex).
NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?", re.ASCII)


class UsageError(Exception):
    """Bad arguments: printed as one line, exit status 2."""


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, not usage + message
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


# -- option values, all checked before any case runs --------------------------------
def int_in(lo: int, hi: int) -> Any:
    def parse(text: str) -> int:
        if not re.fullmatch(r"[+-]?[0-9]+", text.strip(), re.ASCII):
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer")
        value = int(text)
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value} is out of range [{lo}, {hi}]")
        return value

    return parse


def float_above(lo: float, what: str) -> Any:
    def parse(text: str) -> float:
        if not NUMBER.fullmatch(text.strip()):
            raise argparse.ArgumentTypeError(f"{text!r} is not a number")
        value = float(text)
        if not (math.isfinite(value) and value > lo):
            raise argparse.ArgumentTypeError(f"{text!r}: {what}")
        return value

    return parse


def _engine_list(text: str) -> list[str]:
    from fkref.engines import registry

    names = list(dict.fromkeys(n.strip() for n in text.split(",") if n.strip()))
    if not names:
        raise argparse.ArgumentTypeError(f"{text!r} names no engine ({', '.join(registry.ENGINES)})")
    for name in names:
        if name not in registry.ENGINES:
            raise argparse.ArgumentTypeError(f"unknown engine {name!r} ({format_choices(name, registry.ENGINES)})")
    return names


def _quantity_list(text: str) -> tuple[str, ...]:
    from fkref.harness.quantities import QUANTITIES

    names = tuple(dict.fromkeys(n.strip() for n in text.split(",") if n.strip()))
    if not names:
        raise argparse.ArgumentTypeError(f"{text!r} names no quantity ({', '.join(QUANTITIES)})")
    for name in names:
        if name not in QUANTITIES:
            raise argparse.ArgumentTypeError(f"unknown quantity {name!r} ({format_choices(name, QUANTITIES)})")
    return tuple(q for q in QUANTITIES if q in names)


def position_rotation(text: str, expected: str = "POSITION_M,ROTATION_RAD", shown: str | None = None
                      ) -> tuple[float, float]:
    """``POS,ROT`` [m] and [rad], both positive and finite (``--tolerance`` values);
    ``shown`` is the whole argument, for the message."""
    parts = text.split(",")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"{shown or text!r}: expected {expected}")
    positive = float_above(0.0, "tolerances must be positive and finite")
    return positive(parts[0]), positive(parts[1])


def _tolerance_override(text: str) -> tuple[str, float, float]:
    engine, sep, values = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"{text!r}: expected ENGINE=POSITION_M,ROTATION_RAD")
    return (engine, *position_rotation(values, "ENGINE=POSITION_M,ROTATION_RAD", shown=text))


def default_jobs() -> int:
    """One worker per core this process may run on (`fkref.kinematics.threads.usable_cores`)."""
    from fkref.kinematics.threads import usable_cores

    return min(usable_cores(), MAX_JOBS)


def add_run_options(p: argparse.ArgumentParser) -> None:
    from fkref.harness.quantities import QUANTITIES
    from fkref.harness.runner import MAX_POSES

    p.add_argument("--engines", type=_engine_list, default=None,
                   help="comma-separated engines (default: every installed one)")
    p.add_argument("--poses", type=int_in(1, MAX_POSES), default=None,
                   help=f"random poses per case, on top of 5 edge cases (default 256, at most {MAX_POSES})")
    p.add_argument("--seed", type=int_in(0, MAX_SEED), default=0, help="seed of the random poses (default 0)")
    p.add_argument("--tolerance", type=_tolerance_override, action="append", default=[], metavar="ENGINE=POS,ROT",
                   help="override an engine's tolerance, [m] and [rad]")
    p.add_argument("--quantities", type=_quantity_list, default=QUANTITIES, metavar="fk,jacobian,com",
                   help="what to compare: link poses, link Jacobians, centre of mass (default: all)")
    p.add_argument("--jobs", type=int_in(1, MAX_JOBS), default=default_jobs(),
                   help="worker processes (default: this machine's usable cores, %(default)s here)")
    p.add_argument("--timeout", type=float_above(0.0, "the timeout must be a positive number of seconds"),
                   default=600.0, help="seconds before a case's worker is killed (default 600)")
    p.add_argument("--out", type=Path, help="write report.json, report.md, report.html, junit.xml, report.sarif, "
                   "timings.json here")
    p.add_argument("--json", type=Path, help="write the JSON report here")
    p.add_argument("--markdown", type=Path, help="write the Markdown report here")
    p.add_argument("--html", type=Path, help="write the HTML report here")
    p.add_argument("--junit", type=Path, help="write JUnit XML here")
    p.add_argument("--sarif", type=Path, help="write SARIF 2.1.0 here (code scanning: lint and failures at the user's lines)")
    p.add_argument("--strict", action="store_true", help="known findings and lint warnings fail the run too")
    p.add_argument("--no-server", action="store_true",
                   help="start the engines here even when an engine server (fkref serve) runs")


def report_targets(args: argparse.Namespace, inputs: Mapping[str, Path | str | None] | None = None
                   ) -> dict[str, Path]:
    """Report files by kind, checked up front (exit 2 before any case runs); none may be
    one of the run's ``inputs`` (description -> file)."""
    from fkref.reports.document import DEFAULT_FILE_NAMES
    from fkref.reports.write import ReportWriteError, check_out_dir, check_targets

    targets = {"json": args.json, "markdown": args.markdown, "html": args.html, "junit": args.junit,
               "sarif": args.sarif}
    try:
        if args.out is not None:
            check_out_dir(args.out)
            targets = {k: targets.get(k) or args.out / name for k, name in DEFAULT_FILE_NAMES.items()}
        targets = {k: v for k, v in targets.items() if v is not None}
        check_targets(targets, inputs)
    except ReportWriteError as exc:
        raise UsageError(f"fkref: {exc}") from None
    return targets


def add_bound_options(p: argparse.ArgumentParser) -> None:
    """The bounds on what reading a model may cost (`fkref.readers.bounds`)."""
    positive = float_above(0.0, "a bound must be a finite number above 0")
    p.add_argument("--max-file-mb", type=positive, metavar="MB",
                   help="the largest model file (and file it includes, and clip) read (default 64)")
    p.add_argument("--max-xacro-seconds", type=positive, metavar="S",
                   help="the CPU time a xacro expansion may take (default 30)")
    p.add_argument("--max-xacro-mb", type=positive, metavar="MB",
                   help="the memory a xacro expansion may take beyond fkref's own (default 2048)")


@contextlib.contextmanager
def bounds_set(args: argparse.Namespace) -> Iterator[None]:
    """The bound options given, as the environment variables the readers (and the
    workers, which inherit them) read, for the duration of the command."""
    from fkref.readers.bounds import FILE_MB_ENV, XACRO_MB_ENV, XACRO_SECONDS_ENV

    given = {variable: getattr(args, option, None) for variable, option in (
        (FILE_MB_ENV, "max_file_mb"), (XACRO_SECONDS_ENV, "max_xacro_seconds"), (XACRO_MB_ENV, "max_xacro_mb"))}
    saved = {variable: os.environ.get(variable) for variable, value in given.items() if value is not None}
    try:
        for variable in saved:
            os.environ[variable] = repr(given[variable])
        yield
    finally:
        for variable, value in saved.items():
            if value is None:
                os.environ.pop(variable, None)
            else:
                os.environ[variable] = value


def add_model_options(p: argparse.ArgumentParser) -> None:
    from fkref.readers.formats import FORMATS

    add_bound_options(p)

    p.add_argument("--package-path", action="append", default=[], metavar="NAME=DIR",
                   help="where xacro's $(find NAME) is (repeatable; also ROS_PACKAGE_PATH)")
    p.add_argument("--format", choices=list(FORMATS), default=None,
                   help="the model file's format (default: told from its root element: <robot>, <mujoco>, <sdf>)")
