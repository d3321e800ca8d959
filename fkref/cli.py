"""The ``fkref`` command line: ``check``, ``corpus``, ``fk``, ``diff``, ``engines``, ``serve``.

Exit status: 0 when everything is within tolerance (``unsupported`` is said plainly and
exits 0), 1 when a discrepancy, a load failure, a crash, an fkref error or a regression
is found (or a known finding no longer reproduces), 2 for bad input or usage (a
one-line message, no traceback, checked before any case runs), 130 / 143 when
interrupted by SIGINT / SIGTERM (the reports are still written, marked incomplete), 141
when the reader of the output goes away (a broken pipe).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import re
import shlex
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

from fkref.errors import FkrefError, LintError, format_choices
from fkref.readers.source import ModelSource

if TYPE_CHECKING:
    from fkref.engines.tolerances import Tolerance
    from fkref.harness.isolation import CaseSpec, RunOutcome
    from fkref.harness.runner import CaseResult
    from fkref.harness.schema import Report
    from fkref.robot import Robot

EXIT_OK, EXIT_FOUND, EXIT_USAGE = 0, 1, 2
EXIT_SIGNAL = {"SIGINT": 130, "SIGPIPE": 141, "SIGTERM": 143}  # 128 + the signal's number, as shells report it
MAX_JOBS = 64
MAX_SEED = 2**63 - 1
# An ASCII decimal literal, as the URDF parser reads them (no 1_0, nan, inf or hex).
_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?", re.ASCII)


class UsageError(Exception):
    """Bad arguments: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, not usage + message
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


# -- option values, all checked before any case runs --------------------------------
def _int_in(lo: int, hi: int) -> Any:
    def parse(text: str) -> int:
        if not re.fullmatch(r"[+-]?[0-9]+", text.strip(), re.ASCII):
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer")
        value = int(text)
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value} is out of range [{lo}, {hi}]")
        return value

    return parse


def _float_above(lo: float, what: str) -> Any:
    def parse(text: str) -> float:
        if not _NUMBER.fullmatch(text.strip()):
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
    positive = _float_above(0.0, "tolerances must be positive and finite")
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


def _add_run_options(p: argparse.ArgumentParser) -> None:
    from fkref.harness.quantities import QUANTITIES
    from fkref.harness.runner import MAX_POSES

    p.add_argument("--engines", type=_engine_list, default=None,
                   help="comma-separated engines (default: every installed one)")
    p.add_argument("--poses", type=_int_in(1, MAX_POSES), default=256,
                   help=f"random poses per case, on top of 5 edge cases (default 256, at most {MAX_POSES})")
    p.add_argument("--seed", type=_int_in(0, MAX_SEED), default=0, help="seed of the random poses (default 0)")
    p.add_argument("--tolerance", type=_tolerance_override, action="append", default=[], metavar="ENGINE=POS,ROT",
                   help="override an engine's tolerance, [m] and [rad]")
    p.add_argument("--quantities", type=_quantity_list, default=QUANTITIES, metavar="fk,jacobian,com",
                   help="what to compare: link poses, link Jacobians, centre of mass (default: all)")
    p.add_argument("--jobs", type=_int_in(1, MAX_JOBS), default=default_jobs(),
                   help="worker processes (default: this machine's usable cores, %(default)s here)")
    p.add_argument("--timeout", type=_float_above(0.0, "the timeout must be a positive number of seconds"),
                   default=600.0, help="seconds before a case's worker is killed (default 600)")
    p.add_argument("--out", type=Path, help="write report.json, report.md, report.html, junit.xml, timings.json here")
    p.add_argument("--json", type=Path, help="write the JSON report here")
    p.add_argument("--markdown", type=Path, help="write the Markdown report here")
    p.add_argument("--html", type=Path, help="write the HTML report here")
    p.add_argument("--junit", type=Path, help="write JUnit XML here")
    p.add_argument("--strict", action="store_true", help="known findings and lint warnings fail the run too")
    p.add_argument("--no-server", action="store_true",
                   help="start the engines here even when an engine server (fkref serve) runs")


def _select_engines(args: argparse.Namespace) -> dict[str, dict[str, str]]:
    """The engines to run, each with its version (package metadata: no engine is
    imported here); an explicitly named engine that is not installed is a usage error,
    and the default is every installed engine."""
    from fkref.engines import base, registry

    info: dict[str, dict[str, str]] = {}
    for name in args.engines or list(registry.ENGINES):
        try:
            engine = registry.get_engine(name)
            why = engine.why_unavailable()
            info[name] = {"unavailable": why} if why else {"version": engine.version()}
        except base.EngineUnavailable as exc:
            info[name] = {"unavailable": str(exc)}
        if args.engines and "unavailable" in info[name]:
            raise UsageError(f"fkref: --engines: {info[name]['unavailable']}")
    args.engines = [n for n, v in info.items() if "version" in v]
    if not args.engines:
        raise UsageError("fkref: no engine is installed (pip install 'fkref[engines]')")
    return info


def _tolerances(args: argparse.Namespace) -> dict[str, Tolerance]:
    from fkref.engines.tolerances import Tolerance, tolerance_for

    tols = {e: tolerance_for(e) for e in args.engines}
    for engine, pos, rot in args.tolerance:
        if engine not in tols:
            raise UsageError(f"fkref: --tolerance for engine {engine!r}, which is not in --engines")
        tols[engine] = Tolerance(pos, rot, "set on the command line")
    return tols


def _targets(args: argparse.Namespace) -> dict[str, Path]:
    """Report files by kind, checked up front (exit 2 before any case runs)."""
    from fkref.reports.document import ReportWriteError, check_out_dir, check_targets

    targets = {"json": args.json, "markdown": args.markdown, "html": args.html, "junit": args.junit}
    try:
        if args.out is not None:
            check_out_dir(args.out)
            defaults = {"json": "report.json", "markdown": "report.md", "html": "report.html",
                        "junit": "junit.xml", "timings": "timings.json"}
            targets = {k: targets.get(k) or args.out / name for k, name in defaults.items()}
        targets = {k: v for k, v in targets.items() if v is not None}
        check_targets(targets)
    except ReportWriteError as exc:
        raise UsageError(f"fkref: {exc}") from None
    return targets


def _preflight(robot: Robot, n_poses: int, seed: int, extra: dict[str, Any] | None = None) -> None:
    """fkref's part before any engine runs: the poses sample and their reference FK is
    finite (else `NonFiniteError` naming where it overflows)."""
    from fkref.harness.runner import BATCH, _slice, poses_for
    from fkref.kinematics.finite import check_finite

    q, n = poses_for(robot, n_poses, seed, extra)
    for start in range(0, n, BATCH):
        stop = min(n, start + BATCH)
        # NumPy's FK (held equal to the compiled one by the tests): the compiled kernels'
        # first load costs this process half a second, and the workers have them loaded.
        check_finite(robot, robot.fk(_slice(q, start, stop), batch_size=stop - start, method="numpy"))


class _Progress:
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


def _run(specs: list[CaseSpec], args: argparse.Namespace) -> RunOutcome:
    from fkref.harness.isolation import interrupts_raise, run_isolated

    with interrupts_raise():
        if getattr(args, "dask", None):
            outcome = _run_on_dask(specs, args)
        else:
            outcome = run_isolated(specs, jobs=args.jobs, timeout=args.timeout, on_result=_Progress(),
                                   use_server=not args.no_server)
    if outcome.engine_server is not None:
        print(f"fkref: workers forked from the engine server (pid {outcome.engine_server}, fkref serve)",
              file=sys.stderr)
    if not outcome.complete:
        print(f"fkref: interrupted ({outcome.interrupted}); writing what was finished, marked incomplete",
              file=sys.stderr)
    return outcome


def _run_on_dask(specs: list[CaseSpec], args: argparse.Namespace) -> RunOutcome:
    """``corpus --dask``: the cases as tasks on a Dask cluster (`fkref.harness.executors`);
    a cluster that cannot be reached or cannot isolate cases is a usage error (exit 2)."""
    from fkref.harness.executors import ExecutorError, dask_executor, run_on_executor

    address = None if args.dask == "local" else args.dask
    try:
        with dask_executor(address, args.jobs) as executor:
            return run_on_executor(specs, executor, timeout=args.timeout, on_result=_Progress())
    except ExecutorError as exc:  # no dask, daemonic workers, no scheduler at the address
        raise UsageError(str(exc)) from None


def _value_text(value: Any) -> str:
    return ",".join(repr(float(v)) for v in value) if isinstance(value, list) else repr(float(value))


def _reproducer_command(model_argv: list[str], floating_base: bool, configuration: dict[str, Any],
                        quantity: str = "fk", entry: str = "") -> str:
    """A command a user can paste: every argument shell-quoted (names are data);
    ``model_argv`` is the model's own arguments (the file, xacro's ``name:=value``...);
    for a Jacobian or the centre of mass, the option that prints the disagreeing entry."""
    from fkref.harness.quantities import split_jacobian_entry

    argv = ["fkref", "fk", *model_argv] + [f"{k}={_value_text(v)}" for k, v in configuration.items()]
    if quantity == "jacobian" and entry:
        link, frame = split_jacobian_entry(entry)
        argv += ["--link", link, "--jacobian", link, "--frame", frame]
    elif quantity == "com":
        argv += ["--com"]
    return shlex.join(argv + (["--floating-base"] if floating_base else []))


def _read_model(args: argparse.Namespace, xacro_items: list[str]) -> tuple[ModelSource, list[str]]:
    """The model named on the command line, read once (a xacro file expanded with its
    ``name:=value`` arguments and ``--package-path`` folders), and the arguments that
    name it again in a reproducer."""
    from fkref.readers.source import read_source
    from fkref.readers.xacro.expand import parse_package_path, split_xacro_args

    try:
        package_paths = dict(parse_package_path(text) for text in args.package_path)
    except ValueError as exc:
        raise UsageError(f"fkref: {exc}") from None
    xacro_args, rest = split_xacro_args(xacro_items)
    if rest:
        raise UsageError(f"fkref: {rest[0]!r} is not a xacro argument name:=value")
    fmt = getattr(args, "format", None)
    source = read_source(args.urdf, format=fmt, xacro_args=xacro_args, package_paths=package_paths)
    argv = ["-" if source.name == "<stdin>" else args.urdf, *(f"{k}:={v}" for k, v in xacro_args.items())]
    if fmt is not None:
        argv += ["--format", fmt]
    for name, folder in package_paths.items():
        argv += ["--package-path", f"{name}={folder}"]
    return source, argv


def _report(
    results: list[CaseResult], outcome: RunOutcome, args: argparse.Namespace, engines: dict[str, dict[str, str]],
    tols: dict[str, Tolerance], warnings: dict[str, list[dict[str, str]]], planned: int, started: float,
    model_args: dict[str, list[str]],
) -> Report:
    from fkref.reports.document import build_report

    for r in results:
        if r.reproducer is not None and r.robot in model_args:
            r.reproducer["command"] = _reproducer_command(model_args[r.robot], r.floating_base,
                                                          r.reproducer["configuration"], r.quantity,
                                                          r.reproducer.get("link", ""))
    return build_report(
        results,
        engines=engines,
        tolerances={e: {"position": t.position, "position_relative": t.position_relative, "rotation": t.rotation,
                        "reason": t.reason} for e, t in tols.items()},
        seed=args.seed,
        poses=args.poses,
        complete=outcome.complete,
        interrupted=outcome.interrupted,
        strict=args.strict,
        warnings=warnings,
        planned=planned,
        command=args.command_line,
        wall_time_s=round(time.monotonic() - started, 2),
        jobs=args.jobs,
    )


def _write(report: Report, targets: dict[str, Path], strict: bool) -> None:
    from fkref.reports.document import ReportWriteError, write_reports

    try:
        for path in write_reports(report, targets, strict):
            print(f"fkref: wrote {path}", file=sys.stderr)
    except ReportWriteError as exc:
        raise UsageError(f"fkref: {exc}") from None


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:.1e}"


def _magnitude(x: float | None) -> float:
    """An error for ranking: a missing or NaN one ranks first (it never agrees)."""
    return math.inf if x is None or math.isnan(x) else x


def _warnings_json(robot: Robot) -> list[dict[str, str]]:
    return [{"code": w.code, "message": w.message} for w in robot.warnings]


def _strict_lint(robot: Robot) -> None:
    if robot.warnings:
        first = robot.warnings[0]
        more = f" (and {len(robot.warnings) - 1} more)" if len(robot.warnings) > 1 else ""
        raise LintError(f"{first.message} [{first.code}]{more}; --strict makes lint warnings errors")


def _exit_code(report: Report, strict: bool, extra_failure: bool = False) -> int:
    from fkref.harness.verdict import is_failure

    if not report["complete"]:
        return EXIT_SIGNAL.get(report.get("interrupted") or "", 130)
    failed = extra_failure or any(is_failure(r, strict) for r in report["results"])
    return EXIT_FOUND if failed else EXIT_OK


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


def cmd_engines(args: argparse.Namespace) -> int:
    from fkref.engines import registry

    for name, engine in registry.available_engines().items():
        print(f"{name:<20} {engine if isinstance(engine, str) else engine.version()}")
    return EXIT_OK


def _parse_value(robot: Robot, item: str, seen: set[str]) -> tuple[str, Any]:
    """``joint=value`` for `fkref fk`: exactly the joint's number of coordinates."""
    name, sep, text = item.partition("=")
    if not sep:
        raise UsageError(f"fkref fk: {item!r} is not joint=value")
    if name in seen:
        raise UsageError(f"fkref fk: joint {name!r} is given twice")
    seen.add(name)
    parts = text.split(",")
    if not all(_NUMBER.fullmatch(p.strip()) for p in parts):
        raise UsageError(f"fkref fk: {item!r}: value is not a number (planar: x,y,theta; floating: x,y,z,qw,qx,qy,qz)")
    values = [float(p) for p in parts]
    coord = {c.name: c for c in robot.coordinates}.get(name)
    if coord is None:
        robot.fk({name: 0.0})  # raises the ConfigurationError listing the joints that exist
    assert coord is not None
    if len(values) != coord.nq:
        raise UsageError(f"fkref fk: {item!r}: a {coord.type.value} joint takes {coord.nq} number(s), "
                         f"got {len(values)}")
    return name, values[0] if coord.nq == 1 else values


def cmd_fk(args: argparse.Namespace) -> int:
    from fkref.kinematics.finite import check_finite
    from fkref.readers.xacro.expand import split_xacro_args
    from fkref.spatial import matrix_to_quat_wxyz

    xacro_args, args.values = split_xacro_args(args.values)
    robot = _read_model(args, [f"{k}:={v}" for k, v in xacro_args.items()])[0].load()
    if args.floating_base:
        robot = robot.with_floating_base()
    if args.trajectory is not None or args.out is not None:
        return _fk_trajectory(robot, args)
    seen: set[str] = set()
    q = dict(_parse_value(robot, item, seen) for item in args.values)
    poses = robot.fk(q)
    check_finite(robot, poses)
    # A massless model: exit 2 before any output.
    com, com_jacobian = robot.center_of_mass_and_jacobian(q) if args.com else (None, None)
    links = args.link or list(robot.named_links)
    from fkref.readers.formats import get_format

    print(f"# {robot.source} ({get_format(robot.format).title}): link poses in the {poses.frame!r} frame: "
          "x y z [m], qw qx qy qz")
    for link in links:
        T = poses[link]
        x, y, z = T[:3, 3]
        w, a, b, c = matrix_to_quat_wxyz(T[:3, :3])
        print(f"{link:<32} {x: .9f} {y: .9f} {z: .9f}   {w: .9f} {a: .9f} {b: .9f} {c: .9f}")
        if args.matrix:
            import numpy as np

            with np.printoptions(precision=12, suppress=True):
                print(T)
    if com is not None:
        import numpy as np

        c = com
        print(f"# centre of mass ({robot.mass:.9g} kg) in the {poses.frame!r} frame: x y z [m]")
        print(f"{'com':<32} {c[0]: .9f} {c[1]: .9f} {c[2]: .9f}")
        print("# centre of mass Jacobian: rows vx vy vz [m/s], one column per velocity coordinate")
        width = max([len(n) for n in robot.velocity_names] + [8])
        for name, column in zip(robot.velocity_names, np.asarray(com_jacobian).T):
            print(f"{name:<{width}} " + " ".join(f"{v: .9f}" for v in column))
    for link in args.jacobian or []:
        J = robot.jacobian(q, link, frame=args.frame)
        print(f"# Jacobian of {link!r}, frame {args.frame!r}: rows vx vy vz [m/s] wx wy wz [rad/s], "
              "one column per velocity coordinate")
        width = max([len(n) for n in robot.velocity_names] + [8])
        for name, column in zip(robot.velocity_names, J.T):
            print(f"{name:<{width}} " + " ".join(f"{v: .9f}" for v in column))
    return EXIT_OK


def _fk_trajectory(robot: Robot, args: argparse.Namespace) -> int:
    """``fk --trajectory CLIP [--out FILE]``: every link's pose at every pose of the clip."""
    from fkref.readers.trajectory import read_trajectory, write_link_poses

    if args.trajectory is None:
        raise UsageError("fkref fk: --out writes a trajectory's link poses: give --trajectory CLIP")
    if args.values or args.com or args.jacobian or args.matrix:
        raise UsageError("fkref fk: --trajectory takes its poses from the clip: no joint=value, --com, --jacobian "
                         "or --matrix with it")
    if args.out is not None and not args.out.parent.is_dir():
        raise UsageError(f"fkref fk: --out {args.out}: no such folder {str(args.out.parent)!r}")
    if args.out is not None and args.out.suffix.lower() not in (".csv", ".npz"):
        raise UsageError(f"fkref fk: --out {args.out}: write .csv or .npz")
    links = args.link or list(robot.named_links)
    unknown = [link for link in links if link not in robot.link_names]
    if unknown:
        raise UsageError(f"fkref fk: --link {unknown[0]!r}: no such link ({format_choices(unknown[0], robot.link_names)})")
    trajectory = read_trajectory(args.trajectory, robot)
    try:
        frame = write_link_poses(robot, trajectory, links, args.out, sys.stdout)
    except OSError as exc:
        raise UsageError(f"fkref fk: --out {args.out}: {exc.strerror or exc}") from None
    where = args.out if args.out is not None else "standard output"
    print(f"fkref: {trajectory.n_poses} poses x {len(links)} links, in the {frame!r} frame, to {where}",
          file=sys.stderr)
    return EXIT_OK


def _print_check(report: Report, robot: Robot, source: ModelSource, args: argparse.Namespace,
                 n_trajectory: int = 0) -> None:
    from fkref.harness.notes import engine_notes
    from fkref.harness.quantities import TITLES
    from fkref.readers.formats import get_format

    clip = f" + {n_trajectory} from {args.trajectory}" if n_trajectory else ""
    print(f"fkref check {source.name} ({get_format(source.format).title}): robot {robot.name!r}, "
          f"{len(robot.named_links)} links, {len(robot.joints)} joints, "
          f"nq = {robot.nq}; {report['random_poses']} random + 5 edge-case poses{clip} per engine")
    print()
    print(f"{'engine':<20} {'version':<10} {'quantity':<9} {'status':<12} {'max error':>9} {'':>9}  note")
    for r in report["results"]:
        version = report["engines"].get(r["engine"], {}).get("version", "-")
        note = r["reason"] if r["status"] != "agree" else ""
        print(f"{r['engine']:<20} {version:<10} {TITLES[r.get('quantity', 'fk')]:<9} {r['status']:<12} "
              f"{_fmt(r['max_position_error']):>9} {_fmt(r['max_rotation_error']) if r.get('quantity') != 'com' else '':>9}"
              f"  {note}")
    print("  max error: FK position [m] and rotation [rad]; Jacobian linear [m/s] and angular [rad/s] per unit "
          "rate, worst column; COM [m] (and its Jacobian, per unit rate)")
    lines = []
    for r in report["results"]:
        worst = sorted(r["links"].items(), key=lambda kv: -max(_magnitude(kv[1]["max_position_error"]),
                                                               _magnitude(kv[1]["max_rotation_error"])))[:3]
        label = f"{r['engine']} {TITLES[r.get('quantity', 'fk')]}"
        if worst and r["status"] != "agree":
            text = ", ".join(f"{link} ({_fmt(s['max_position_error'])}, {_fmt(s['max_rotation_error'])})"
                             for link, s in worst)
            lines.append(f"  {label}: {text}")
        rep = r.get("reproducer")
        if rep:
            lines.append(f"    minimal reproducer ({label}): {rep.get('command', '')}  -> {rep['link']} off by "
                         f"{rep['position_error']:.3g}, {rep['rotation_error']:.3g}")
    if lines:
        print()
        print("Worst entries of what disagrees:")
        print("\n".join(lines))
    if robot.warnings:
        print()
        title = get_format(robot.format).title
        print(f"Lint warnings (the {title} specification's rules that leave FK defined; errors under --strict):")
        for w in robot.warnings:
            print(f"  [{w.code}] {w.message}")
    print()
    notes = engine_notes(robot, args.engines)
    if any(notes.values()):
        print("What each engine does differently with this file:")
        for engine, lines in notes.items():
            for note in lines:
                print(f"  {engine}: {note}")
        print()
    print(f"Verdict: {_verdict(report, args)}.")


def _verdict(report: Report, args: argparse.Namespace) -> str:
    """One sentence: what fails (engine and quantity), and what was not compared."""
    from fkref.harness.quantities import TITLES
    from fkref.harness.verdict import is_failure

    results = report["results"]
    if not report["complete"]:
        return (f"interrupted ({report['interrupted']}) after {len(results)} of "
                f"{len(args.engines) * len(args.quantities)} results; no verdict")
    by_engine: dict[str, list[Any]] = {}
    for r in results:
        by_engine.setdefault(r["engine"], []).append(r)
    words = {"disagree": "disagrees with the reference", "load_failed": "fails to load it",
             "crashed": "crashed", "fkref_error": "could not be checked (an fkref error)"}
    failing, unsupported_engines = [], []
    none_from: dict[str, list[str]] = {}  # quantity -> engines that compute none of it
    undefined: dict[str, list[str]] = {}  # quantity -> why it is not compared (the model, or one engine)
    for engine, rs in by_engine.items():
        bad = [r for r in rs if is_failure(r, args.strict)]
        if bad and {r["status"] for r in bad} - {"disagree"}:  # a failure of the whole case: said once
            failing.append(f"{engine} {words.get(bad[0]['status'], bad[0]['status'])}")
        elif bad:
            failing.append(f"{engine} {words['disagree']} on "
                           + " and ".join(TITLES[r.get("quantity", "fk")] for r in bad))
        unsupported = [r for r in rs if r["status"] == "unsupported"]
        if any(r.get("quantity", "fk") == "fk" for r in unsupported):
            unsupported_engines.append(engine)
            continue
        for r in unsupported:
            quantity = TITLES[r.get("quantity", "fk")]
            if r["reason"].startswith(f"{engine} computes no"):
                none_from.setdefault(quantity, []).append(engine)
            elif r["reason"] not in undefined.setdefault(quantity, []):
                undefined[quantity].append(r["reason"])
    if failing:
        verdict = "; ".join(failing) + " on this model: act on it before trusting these engines"
    else:
        verdict = "every engine that loads this model agrees with the reference within its tolerance"
    if unsupported_engines:
        verb = "does" if len(unsupported_engines) == 1 else "do"
        verdict += f" (not checked: {' and '.join(unsupported_engines)} {verb} not support this model)"
    skipped = [f"{q}: {why}" for q, whys in undefined.items() for why in whys]
    skipped += [f"no {q} from {', '.join(engines)}" for q, engines in none_from.items()]
    if skipped:
        verdict += f" (not compared: {'; '.join(skipped)})"
    return verdict


def cmd_check(args: argparse.Namespace) -> int:
    from fkref.readers.xacro.expand import split_xacro_args

    xacro_args, more = split_xacro_args(args.xacro_args)
    models = [args.urdf, *more]
    if len(models) > 1 or Path(args.urdf).is_dir():
        if args.trajectory is not None:
            raise UsageError("fkref check: --trajectory is one robot's motion: give one model with it")
        return _check_many(args, models, [f"{k}:={v}" for k, v in xacro_args.items()])
    return _check_one(args)


def _check_one(args: argparse.Namespace) -> int:
    from fkref.harness.isolation import CaseSpec

    source, model_argv = _read_model(args, args.xacro_args)  # bad input stops here, exit 2
    robot = source.load()
    if args.floating_base:
        robot = robot.with_floating_base()
    if args.strict:
        _strict_lint(robot)
    extra = None
    if args.trajectory is not None:
        from fkref.readers.trajectory import read_trajectory

        extra = read_trajectory(args.trajectory, robot).q  # a bad clip: one line, exit 2
    engines = _select_engines(args)
    tols = _tolerances(args)
    targets = _targets(args)
    _preflight(robot, args.poses, args.seed, extra)  # an overflowing reference: invalid, exit 2
    started = time.monotonic()
    name = Path(source.name).stem if source.name != "<stdin>" else "stdin"
    specs = [CaseSpec(source, name, e, args.floating_base, args.poses, args.seed, tols[e], use_findings=False,
                      quantities=args.quantities, extra_poses=extra) for e in args.engines]
    outcome = _run(specs, args)
    report = _report(outcome.results, outcome, args, engines, tols, {name: _warnings_json(robot)},
                     len(specs) * len(args.quantities), started, {name: model_argv})
    _write(report, targets, args.strict)
    _print_check(report, robot, source, args, 0 if extra is None else len(next(iter(extra.values()), ())))
    return _exit_code(report, args.strict)


def _model_paths(models: list[str]) -> list[str]:
    """The files named, each folder replaced by the model files in it."""
    from fkref.readers.folder import MODEL_SUFFIXES, model_files

    paths: list[str] = []
    for model in models:
        if model == "-":
            raise UsageError("fkref check: standard input (-) is one model: give it alone")
        if Path(model).is_dir():
            found = model_files(Path(model))
            if not found:
                raise UsageError(f"fkref check: {model}: no model files in it ({', '.join(MODEL_SUFFIXES)}; "
                                 ".xml with a <mujoco> root)")
            paths += [str(p) for p in found]
        else:
            paths.append(model)
    return list(dict.fromkeys(paths))  # a file named twice is checked once


def _check_many(args: argparse.Namespace, models: list[str], xacro_items: list[str]) -> int:
    """``check`` over several files or folders: every model x every engine in one run,
    one summary line per model. A model that cannot be read is reported and the others
    are still checked; the exit status is then 2."""
    import copy

    from fkref.harness.isolation import CaseSpec
    from fkref.readers.formats import get_format

    paths = _model_paths(models)
    engines = _select_engines(args)
    tols = _tolerances(args)
    targets = _targets(args)
    specs: list[CaseSpec] = []
    read: dict[str, tuple[Robot, ModelSource]] = {}
    unreadable: dict[str, str] = {}
    model_args: dict[str, list[str]] = {}
    warnings: dict[str, list[dict[str, str]]] = {}
    for path in paths:
        one = copy.copy(args)
        one.urdf = path
        try:
            source, model_args[path] = _read_model(one, xacro_items)
            robot = source.load()
            if args.floating_base:
                robot = robot.with_floating_base()
            if args.strict:
                _strict_lint(robot)
            _preflight(robot, args.poses, args.seed)
        except (UsageError, FkrefError) as exc:
            unreadable[path] = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            print(unreadable[path], file=sys.stderr)
            continue
        read[path] = (robot, source)
        warnings[path] = _warnings_json(robot)
        specs += [CaseSpec(source, path, e, args.floating_base, args.poses, args.seed, tols[e], use_findings=False,
                           quantities=args.quantities) for e in args.engines]
    started = time.monotonic()
    outcome = _run(specs, args)
    report = _report(outcome.results, outcome, args, engines, tols, warnings, len(specs) * len(args.quantities),
                     started, model_args)
    _write(report, targets, args.strict)
    width = max(len(p) for p in paths)
    print(f"fkref check: {len(paths)} models x {len(args.engines)} engines; {report['random_poses']} random + 5 "
          "edge-case poses per engine")
    print()
    print(f"{'model':<{width}}  {'format':<8}  {'links':>5}  verdict")
    for path in paths:
        if path in unreadable:
            print(f"{path:<{width}}  {'-':<8}  {'-':>5}  cannot be read: {unreadable[path]}")
            continue
        robot, source = read[path]
        mine = report.copy()
        mine["results"] = [r for r in report["results"] if r["robot"] == path]
        print(f"{path:<{width}}  {get_format(source.format).title:<8}  {len(robot.named_links):>5}  "
              f"{_verdict(mine, args)}")
    print()
    print("fkref check FILE shows one model's engines, errors and reproducers; --html/--json/--markdown/--junit "
          "write every model's.")
    code = _exit_code(report, args.strict)
    return EXIT_USAGE if unreadable and code in (EXIT_OK, EXIT_FOUND) else code  # bad input, as for one file


def corpus_cases(args: argparse.Namespace, models: Sequence[Any], tols: dict[str, Tolerance]
                 ) -> tuple[list[CaseSpec], list[CaseResult], dict[str, list[dict[str, str]]], dict[str, list[str]]]:
    """``fkref corpus``'s cases of ``models`` (registry entries) with the parsed ``args``
    (after `_select_engines`): the specs for the workers, fkref's own results (models it
    rejects, or whose reference overflows), the lint warnings and each case's model
    arguments for its reproducers."""
    import fkref.corpus as corpus
    from fkref.engines import registry
    from fkref.engines.findings import finding_for
    from fkref.engines.status import Status
    from fkref.harness.isolation import CaseSpec
    from fkref.harness.runner import CaseResult, apply_finding, invalid_result

    fkref_results: list[CaseResult] = []
    specs: list[CaseSpec] = []
    warnings: dict[str, list[dict[str, str]]] = {}
    model_args: dict[str, list[str]] = {}
    for m in models:
        known = finding_for("fkref", m.name)
        if m.invalid:
            fkref_results.append(invalid_result(m.name, m.invalid, known, m.format))
            continue
        if known is not None:  # fkref rejected this file before: the finding no longer holds
            resolved = CaseResult(m.name, "fkref", Status.AGREE, engine_version=m.source.rsplit(" ", 1)[-1],
                                  format=m.format)
            apply_finding(resolved, known)
            fkref_results.append(resolved)
        source = m.model_source
        fixed_base = source.load()  # parsed once; the floating variant shares it
        if fixed_base.warnings:
            warnings[m.name] = _warnings_json(fixed_base)
        for fb in (False, True) if (m.floating_base_variant and not args.no_floating_base) else (False,):
            name = corpus.Case(m, "", fb).name
            robot = fixed_base.with_floating_base() if fb else fixed_base
            try:
                _preflight(robot, args.poses, args.seed)
            except FkrefError as exc:
                fkref_results.append(invalid_result(name, exc, finding_for("fkref", name), m.format))
                continue
            except Exception as exc:  # noqa: BLE001 - fkref's own failure on one model: recorded, the run goes on
                fkref_results.append(CaseResult(name, "fkref", Status.FKREF_ERROR, format=m.format,
                                                reason=f"fkref failed before any engine ran: {type(exc).__name__}: {exc}"))
                continue
            model_args[name] = [str(m.path)]
            specs += [CaseSpec(source, name, e, fb, args.poses, args.seed, tols[e], quantities=args.quantities)
                      for e in args.engines if m.format in registry.get_engine(e).formats]  # engines reading it
    return specs, fkref_results, warnings, model_args


def cmd_corpus(args: argparse.Namespace) -> int:
    import fkref.corpus as corpus
    from fkref.harness.verdict import is_failure
    from fkref.reports import baseline as _baseline
    from fkref.reports.document import ReportError, load_report

    old = None
    if args.baseline is not None:
        try:
            old = load_report(args.baseline)
        except ReportError as exc:
            raise UsageError(f"fkref corpus: {exc}") from None
    models = corpus.select(args.filter)
    if not models:
        raise UsageError(f"fkref corpus: no robot matches {args.filter!r} "
                         f"({format_choices(args.filter or '', [m.name for m in corpus.registry()])})")
    engines = _select_engines(args)
    tols = _tolerances(args)
    targets = _targets(args)
    started = time.monotonic()
    specs, fkref_results, warnings, model_args = corpus_cases(args, models, tols)
    outcome = _run(specs, args)
    report = _report(fkref_results + outcome.results, outcome, args, engines, tols, warnings,
                     len(fkref_results) + len(specs) * len(args.quantities), started, model_args)
    _write(report, targets, args.strict)
    results = report["results"]
    by_status: dict[str, int] = report["summary"]["by_status"]
    n_cases = len({(r["robot"], r["engine"]) for r in results})
    print(f"fkref corpus: {len(models)} robots, {n_cases} cases, {len(results)} results (one per quantity) in "
          f"{time.monotonic() - started:.0f} s: "
          + ", ".join(f"{n} {s}" for s, n in sorted(by_status.items())))
    not_compared = 0
    for r in results:
        if r["status"] == "unsupported" and r.get("quantity", "fk") != "fk" and not r.get("finding"):
            not_compared += 1  # an engine computes no Jacobian or COM, or the model defines none: counted below
            continue
        if r["status"] != "agree" or r.get("finding"):
            finding = r.get("finding")
            match = finding["match"] if finding else None
            mark = {"explained": " (known finding)", None: ""}.get(match, f" (finding {match})")
            fails = " FAILS" if is_failure(r, args.strict) else ""
            print(f"  {r['status']:<12} {r['engine']:<19} {r.get('quantity', 'fk'):<8} {r['robot']}{mark}{fails}: "
                  f"{r['reason']}")
            if finding and match != "explained":
                print(f"    {finding['detail']}")
    if not_compared:
        print(f"  ({not_compared} Jacobian and centre-of-mass results not compared: the engine computes none, or "
              "the model defines none; each says why in the report)")
    lint_failure = bool(args.strict and warnings)
    if lint_failure:
        print(f"fkref corpus: {len(warnings)} robots have lint warnings, which fail the run under --strict")
    regression = False
    if old is not None:
        changes = _baseline.compare(old, report, args.regression_factor)
        for change in changes:
            print(f"  {change}")
        regression = any(c.kind == "regression" for c in changes)
        print(f"fkref corpus: against {args.baseline}: "
              f"{sum(c.kind == 'regression' for c in changes)} regressions, "
              f"{sum(c.kind == 'improvement' for c in changes)} improvements")
    if not report["complete"]:
        print(f"fkref corpus: interrupted ({report['interrupted']}): incomplete, no verdict")
    return _exit_code(report, args.strict, extra_failure=regression or lint_failure)


def _add_model_options(p: argparse.ArgumentParser) -> None:
    from fkref.readers.formats import FORMATS

    p.add_argument("--package-path", action="append", default=[], metavar="NAME=DIR",
                   help="where xacro's $(find NAME) is (repeatable; also ROS_PACKAGE_PATH)")
    p.add_argument("--format", choices=list(FORMATS), default=None,
                   help="the model file's format (default: told from its root element: <robot>, <mujoco>, <sdf>)")


def build_parser() -> argparse.ArgumentParser:
    from fkref.reports.baseline import DEFAULT_FACTOR

    parser = _Parser(prog="fkref", description="Cross-check robot forward kinematics against a reference.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("check", help="is my new model safe? every engine on one model (URDF, xacro, MJCF, SDFormat)")
    p.add_argument("urdf", metavar="model",
                   help="the model file (URDF, xacro, MJCF or SDFormat), a folder of them, or - for standard input")
    p.add_argument("xacro_args", nargs="*", metavar="[model ...] [name:=value ...]",
                   help="more model files or folders (one summary line each), and xacro arguments, ROS-style")
    _add_model_options(p)
    p.add_argument("--floating-base", action="store_true", help="attach the root to the world by a free joint")
    p.add_argument("--trajectory", type=Path, metavar="CLIP",
                   help="also compare on every pose of this clip (CSV: a header of joint names, a pose per row; "
                        "or .npz), after the edge and random poses")
    _add_run_options(p)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("corpus", help="every registered robot (or those matching FILTER) x every engine")
    p.add_argument("filter", nargs="?", help="only robots whose name contains this")
    p.add_argument("--baseline", type=Path, help="an earlier report.json: report regressions and improvements")
    p.add_argument("--regression-factor", type=_float_above(1.0, "the factor must be a finite number above 1"),
                   default=DEFAULT_FACTOR,
                   help=f"an error this many times the baseline's is a regression (default {DEFAULT_FACTOR:g})")
    p.add_argument("--no-floating-base", action="store_true", help="skip the floating-base variants")
    p.add_argument("--dask", metavar="ADDRESS",
                   help="run the cases on the Dask cluster whose scheduler is at ADDRESS, or 'local' for a local "
                        "cluster of --jobs workers (needs dask[distributed]; see the README)")
    _add_run_options(p)
    p.set_defaults(func=cmd_corpus)

    p = sub.add_parser("fk", help="link poses from the reference")
    p.add_argument("urdf", metavar="model", help="the model file (URDF, xacro, MJCF or SDFormat), or - for standard input")
    p.add_argument("values", nargs="*", metavar="joint=value",
                   help="planar: x,y,theta; floating: x,y,z,qw,qx,qy,qz; ball: qw,qx,qy,qz; xacro arguments as name:=value")
    _add_model_options(p)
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

    from fkref.diff import add_parser as _add_diff

    _add_diff(sub)

    p = sub.add_parser("engines", help="installed engines and their versions")
    p.set_defaults(func=cmd_engines)

    p = sub.add_parser("serve", help="an engine server: keeps every installed engine imported, so that check and "
                       "corpus start their cases at once")
    p.add_argument("--idle-timeout", type=_int_in(0, 7 * 24 * 60), default=None, metavar="MINUTES",
                   help="exit after this many minutes without work (default 30; 0: never)")
    p.set_defaults(func=cmd_serve)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    from fkref.harness.isolation import Interrupted

    argv = list(sys.argv[1:] if argv is None else argv)
    for stream in (sys.stdout, sys.stderr):  # names are data: never an encoding error on output
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            reconfigure(errors="backslashreplace")
    try:
        args = build_parser().parse_args(argv)
        args.command_line = "fkref " + shlex.join(argv)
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
    except Exception as exc:  # noqa: BLE001 - fkref's own bug: one line and a failing status, not a traceback
        if os.environ.get("FKREF_DEBUG"):
            raise
        text = " ".join(str(exc).split())[:300]
        print(f"fkref: internal error: {type(exc).__name__}: {text} (a bug in fkref: FKREF_DEBUG=1 shows the "
              "traceback)", file=sys.stderr)
        return EXIT_FOUND


if __name__ == "__main__":
    sys.exit(main())
