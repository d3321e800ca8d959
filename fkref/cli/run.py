"""What ``check`` and ``corpus`` share on the command line: their options as the library's
`fkref.check.CheckOptions`, the progress line, the run's messages, report files and the
exit status. The pipeline itself is `fkref.check`."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from fkref.check import CheckOptions, OptionError, failed, run_cases
from fkref.cli.options import EXIT_FOUND, EXIT_OK, EXIT_SIGNAL, UsageError
from fkref.readers.source import ModelSource

if TYPE_CHECKING:
    from fkref.harness.pool import RunOutcome
    from fkref.harness.runner import CaseResult
    from fkref.harness.schema import Report
    from fkref.harness.worker import CaseSpec
    from fkref.project import Project


def check_options(args: argparse.Namespace, project: Project | None = None) -> CheckOptions:
    """The run's options from ``check``'s or ``corpus``'s arguments, and the project
    file's ``[check]`` where the command line says nothing (``args.strict`` is updated):
    an engine that is not installed, or a tolerance for one not run, is a usage error
    (exit 2)."""
    engines = args.engines if args.engines is not None else (project.engines if project else None)
    poses = args.poses if args.poses is not None else (project.poses if project and project.poses else 256)
    args.strict = bool(args.strict or (project is not None and project.strict))
    try:
        return CheckOptions.resolve(engines, args.tolerance, poses=poses, seed=args.seed,
                                    quantities=tuple(args.quantities), strict=args.strict, jobs=args.jobs,
                                    timeout=args.timeout, use_server=not args.no_server,
                                    dask=getattr(args, "dask", None), command_line=args.command_line,
                                    project=project)
    except OptionError as exc:
        raise UsageError(str(exc)) from None


def project_of(args: argparse.Namespace) -> Project | None:
    """``--config FILE``, else ``fkref.toml`` here or above (`fkref.project`), read; a bad
    one is a usage error (exit 2). ``--no-config``: none."""
    from fkref.project import find_project, load_project

    if getattr(args, "no_config", False):
        return None
    path = args.config if getattr(args, "config", None) is not None else find_project()
    if path is None:
        return None
    if not path.is_file():
        raise UsageError(f"fkref: --config {path}: no such file")
    return load_project(path)


class Progress:
    """A progress bar on a terminal; a line every so often otherwise."""

    def __init__(self) -> None:
        self.tty = sys.stderr.isatty()
        self.started = time.monotonic()

    def __call__(self, result: CaseResult, done: int, total: int) -> None:
        elapsed = time.monotonic() - self.started
        if self.tty:
            width = 30
            filled = int(width * done / max(total, 1))
            line = (f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {elapsed:5.0f}s "
                    f"{result.robot[:28]:<28} {result.engine:<18} {result.quantity:<8}")
            sys.stderr.write(line + ("\n" if done == total else ""))
            sys.stderr.flush()
        elif done == total or done % 25 == 0:
            print(f"fkref: {done}/{total} results, {elapsed:.0f} s", file=sys.stderr, flush=True)


def say_how_it_ran(engine_server: int | None, complete: bool, interrupted: str | None) -> None:
    """On standard error: the engine server the workers came from; an interrupted run."""
    if engine_server is not None:
        print(f"fkref: workers forked from the engine server (pid {engine_server}, fkref serve)", file=sys.stderr)
    if not complete:
        print(f"fkref: interrupted ({interrupted}); writing what was finished, marked incomplete", file=sys.stderr)


def run_specs(specs: list[CaseSpec], options: CheckOptions) -> RunOutcome:
    try:
        outcome = run_cases(specs, options, Progress())
    except OptionError as exc:  # the Dask cluster cannot be used
        raise UsageError(str(exc)) from None
    say_how_it_ran(outcome.engine_server, outcome.complete, outcome.interrupted)
    return outcome


def read_model(args: argparse.Namespace, xacro_items: list[str]) -> tuple[ModelSource, list[str]]:
    """The model named on the command line, read once (a xacro file expanded with its
    ``name:=value`` arguments and ``--package-path`` folders), and the arguments that
    name it again in a reproducer."""
    from fkref.readers.source import read_source
    from fkref.readers.xacro.expand import parse_package_path, split_xacro_args

    try:
        given = dict(parse_package_path(text) for text in args.package_path)
    except ValueError as exc:
        raise UsageError(f"fkref: {exc}") from None
    project = project_of(args)
    package_paths = {**(project.package_paths if project is not None else {}), **given}  # the command line wins
    xacro_args, rest = split_xacro_args(xacro_items)
    if rest:
        raise UsageError(f"fkref: {rest[0]!r} is not a xacro argument name:=value")
    fmt = getattr(args, "format", None)
    source = read_source(args.urdf, format=fmt, xacro_args=xacro_args, package_paths=package_paths)
    argv = ["-" if source.name == "<stdin>" else args.urdf, *(f"{k}:={v}" for k, v in xacro_args.items())]
    if fmt is not None:
        argv += ["--format", fmt]
    for name, folder in given.items():  # the project's are found again from the model's folder
        argv += ["--package-path", f"{name}={folder}"]
    return source, argv


def write_run_reports(report: Report, targets: dict[str, Path], strict: bool) -> None:
    from fkref.reports.write import ReportWriteError, write_reports

    try:
        for path in write_reports(report, targets, strict):
            print(f"fkref: wrote {path}", file=sys.stderr)
    except ReportWriteError as exc:
        raise UsageError(f"fkref: {exc}") from None


def exit_code(report: Report, strict: bool, extra_failure: bool = False) -> int:
    if not report["complete"]:
        return EXIT_SIGNAL.get(report.get("interrupted") or "", 130)
    return EXIT_FOUND if extra_failure or failed(report, strict) else EXIT_OK
