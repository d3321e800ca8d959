"""The ``fkref`` command line: ``check``, ``corpus``, ``fk``, ``engines``.

Exit status: 0 when everything is within tolerance, 1 when a discrepancy or a
regression is found, 2 for bad input or usage (a one-line message, no traceback).
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from pathlib import Path
from typing import Any, NoReturn, Sequence

import numpy as np

from .errors import FkrefError, format_choices

EXIT_OK, EXIT_FOUND, EXIT_USAGE = 0, 1, 2


class UsageError(Exception):
    """Bad arguments: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, not usage + message
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


# -- shared options ------------------------------------------------------------------
def _engine_list(text: str) -> list[str]:
    import adapters

    names = [n.strip() for n in text.split(",") if n.strip()]
    for name in names:
        if name not in adapters.ENGINES:
            raise argparse.ArgumentTypeError(f"unknown engine {name!r} ({format_choices(name, adapters.ENGINES)})")
    return names


def _tolerance_override(text: str) -> tuple[str, float, float]:
    try:
        engine, values = text.split("=", 1)
        pos, rot = (float(v) for v in values.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected ENGINE=POSITION_M,ROTATION_RAD") from None
    if not (pos > 0 and rot > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: tolerances must be positive")
    return engine, pos, rot


def _add_run_options(p: argparse.ArgumentParser) -> None:
    import adapters

    p.add_argument("--engines", type=_engine_list, default=list(adapters.ENGINES),
                   help="comma-separated engines (default: all)")
    p.add_argument("--poses", type=int, default=256, help="random poses per case, on top of 5 edge cases (default 256)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random poses (default 0)")
    p.add_argument("--tolerance", type=_tolerance_override, action="append", default=[], metavar="ENGINE=POS,ROT",
                   help="override an engine's tolerance, [m] and [rad]")
    p.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    p.add_argument("--timeout", type=float, default=600.0, help="seconds before a case's worker is killed (default 600)")
    p.add_argument("--out", type=Path, help="write report.json, report.md, report.html, junit.xml into this folder")
    p.add_argument("--json", type=Path, help="write the JSON report here")
    p.add_argument("--markdown", type=Path, help="write the Markdown report here")
    p.add_argument("--html", type=Path, help="write the HTML report here")
    p.add_argument("--junit", type=Path, help="write JUnit XML here")
    p.add_argument("--strict", action="store_true", help="known findings fail the run too")


def _tolerances(args: argparse.Namespace) -> dict[str, Any]:
    from adapters.tolerances import Tolerance, tolerance_for

    tols = {e: tolerance_for(e) for e in args.engines}
    for engine, pos, rot in args.tolerance:
        if engine not in tols:
            raise UsageError(f"fkref: --tolerance for engine {engine!r}, which is not in --engines")
        tols[engine] = Tolerance(pos, rot, "set on the command line")
    return tols


def _engines_info(engines: list[str]) -> dict[str, dict[str, str]]:
    import adapters

    info = {}
    for name in engines:
        try:
            info[name] = {"version": adapters.get_engine(name).version()}
        except adapters.EngineUnavailable as exc:
            info[name] = {"unavailable": str(exc)}
    return info


class _Progress:
    """A progress bar on a terminal; a line every so often otherwise."""

    def __init__(self, total: int) -> None:
        self.total = total
        self.tty = sys.stderr.isatty()
        self.started = time.monotonic()

    def __call__(self, result: Any, done: int, total: int) -> None:
        elapsed = time.monotonic() - self.started
        if self.tty:
            width = 30
            filled = int(width * done / max(total, 1))
            line = f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {elapsed:5.0f}s {result.robot[:28]:<28} {result.engine:<18}"
            sys.stderr.write(line + ("\n" if done == total else ""))
            sys.stderr.flush()
        elif done == total or done % 25 == 0:
            print(f"fkref: {done}/{total} cases, {elapsed:.0f} s", file=sys.stderr, flush=True)


def _run(
    specs: list[Any], args: argparse.Namespace, tols: dict[str, Any], invalid: list[Any], command: str
) -> dict[str, Any]:
    from .harness.isolation import run_isolated
    from .harness.report import build_report

    started = time.monotonic()
    progress = _Progress(len(specs))
    results, complete = run_isolated(specs, jobs=args.jobs, timeout=args.timeout, on_result=progress)
    if not complete:
        print("fkref: interrupted; writing what was finished, marked incomplete", file=sys.stderr)
    return build_report(
        invalid + results,
        engines=_engines_info(args.engines),
        tolerances={e: {"position": t.position, "position_relative": t.position_relative, "rotation": t.rotation,
                        "reason": t.reason} for e, t in tols.items()},
        seed=args.seed,
        poses=args.poses,
        complete=complete,
        command=command,
        wall_time_s=round(time.monotonic() - started, 2),
    )


def _write_reports(report: dict[str, Any], args: argparse.Namespace) -> None:
    from .harness import html, junit, markdown
    from .harness.report import write_json

    targets = {"json": args.json, "markdown": args.markdown, "html": args.html, "junit": args.junit}
    if args.out is not None:
        defaults = {"json": "report.json", "markdown": "report.md", "html": "report.html", "junit": "junit.xml"}
        targets = {k: v or args.out / defaults[k] for k, v in targets.items()}
    for kind, path in targets.items():
        if path is None:
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        if kind == "json":
            write_json(report, path)
        elif kind == "markdown":
            path.write_text(markdown.render(report), encoding="utf-8")
        elif kind == "html":
            path.write_text(html.render(report), encoding="utf-8")
        else:
            path.write_text(junit.render(report, args.strict), encoding="utf-8")
        print(f"fkref: wrote {path}", file=sys.stderr)


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:.1e}"


# -- commands --------------------------------------------------------------------------
def cmd_engines(args: argparse.Namespace) -> int:
    import adapters

    for name, engine in adapters.available_engines().items():
        print(f"{name:<20} {engine if isinstance(engine, str) else engine.version()}")
    return EXIT_OK


def cmd_fk(args: argparse.Namespace) -> int:
    from .spatial import matrix_to_quat_wxyz
    from .urdf import load_urdf

    robot = load_urdf(args.urdf)
    if args.floating_base:
        robot = robot.with_floating_base()
    q: dict[str, Any] = {}
    for item in args.values:
        name, sep, text = item.partition("=")
        if not sep:
            raise UsageError(f"fkref fk: {item!r} is not joint=value")
        try:
            values = [float(v) for v in text.split(",")]
        except ValueError:
            raise UsageError(f"fkref fk: {item!r}: value is not a number (planar: x,y,theta; floating: x,y,z,qw,qx,qy,qz)") from None
        q[name] = values[0] if len(values) == 1 else values
    poses = robot.fk(q)
    links = args.link or list(robot.link_names)
    print(f"# link poses in the {poses.frame!r} frame: x y z [m], qw qx qy qz")
    for link in links:
        T = poses[link]
        x, y, z = T[:3, 3]
        w, a, b, c = matrix_to_quat_wxyz(T[:3, :3])
        print(f"{link:<32} {x: .9f} {y: .9f} {z: .9f}   {w: .9f} {a: .9f} {b: .9f} {c: .9f}")
        if args.matrix:
            with np.printoptions(precision=12, suppress=True):
                print(T)
    return EXIT_OK


def cmd_check(args: argparse.Namespace) -> int:
    from .harness.isolation import CaseSpec
    from .harness.notes import engine_notes
    from .urdf import load_urdf

    path = Path(args.urdf)
    robot = load_urdf(path)  # bad input stops here, exit 2
    if args.floating_base:
        robot = robot.with_floating_base()
    tols = _tolerances(args)
    name = path.stem
    specs = [CaseSpec(str(path), name, e, args.floating_base, args.poses, args.seed, tols[e]) for e in args.engines]
    report = _run(specs, args, tols, [], "fkref check " + shlex.join(sys.argv[2:]))
    _write_reports(report, args)
    print(f"fkref check {path}: robot {robot.name!r}, {len(robot.links)} links, {len(robot.joints)} joints, "
          f"nq = {robot.nq}; {report['random_poses']} random + 5 edge-case poses per engine")
    print()
    print(f"{'engine':<20} {'version':<10} {'status':<12} {'max pos [m]':>12} {'max rot [rad]':>14}  note")
    failed = False
    for r in report["results"]:
        version = report["engines"][r["engine"]].get("version", "-")
        note = r["reason"] if r["status"] != "agree" else ""
        print(f"{r['engine']:<20} {version:<10} {r['status']:<12} {_fmt(r['max_position_error']):>12} "
              f"{_fmt(r['max_rotation_error']):>14}  {note}")
        failed |= r["status"] in ("disagree", "crashed")
    print()
    print("Worst links:")
    for r in report["results"]:
        worst = sorted(r["links"].items(), key=lambda kv: -max(kv[1]["max_position_error"], kv[1]["max_rotation_error"]))[:3]
        if worst:
            text = ", ".join(f"{link} ({s['max_position_error']:.1e} m, {s['max_rotation_error']:.1e} rad)" for link, s in worst)
            print(f"  {r['engine']}: {text}")
        if r.get("reproducer"):
            rep = r["reproducer"]
            config = " ".join(
                f"{k}={','.join(map(str, v)) if isinstance(v, list) else v}" for k, v in rep["configuration"].items()
            ) or "(neutral)"
            print(f"    minimal reproducer: fkref fk {path} {config}  -> {rep['link']} off by "
                  f"{rep['position_error']:.3g} m, {rep['rotation_error']:.3g} rad")
    print()
    print("What each engine does differently with this file:")
    for engine, notes in engine_notes(robot, path.read_text(encoding="utf-8")).items():
        if engine in args.engines:
            for note in notes:
                print(f"  {engine}: {note}")
    print()
    verdict = "some engines disagree with the URDF specification on this model" if failed else \
        "every engine that loads this model agrees with the reference within its tolerance"
    print(f"Verdict: {verdict}.")
    return EXIT_FOUND if failed else EXIT_OK


def cmd_corpus(args: argparse.Namespace) -> int:
    import robots

    from .harness import baseline as _baseline
    from .harness import junit
    from .harness.isolation import CaseSpec
    from .harness.report import ReportError, load_report
    from .harness.runner import FLOATING_BASE_SUFFIX, invalid_result

    old = None
    if args.baseline is not None:
        try:
            old = load_report(args.baseline)
        except ReportError as exc:
            raise UsageError(f"fkref corpus: {exc}") from None
    models = robots.select(args.filter)
    if not models:
        raise UsageError(f"fkref corpus: no robot matches {args.filter!r} "
                         f"({format_choices(args.filter or '', [m.name for m in robots.registry()])})")
    tols = _tolerances(args)
    invalid, specs = [], []
    for m in models:
        if m.invalid:
            invalid.append(invalid_result(m.name, FkrefError(m.invalid)))
            continue
        variants = [False, True] if (m.name in robots.FLOATING_BASE_VARIANTS and not args.no_floating_base) else [False]
        for fb in variants:
            name = m.name + (FLOATING_BASE_SUFFIX if fb else "")
            specs += [CaseSpec(str(m.path), name, e, fb, args.poses, args.seed, tols[e]) for e in args.engines]
    report = _run(specs, args, tols, invalid, "fkref corpus " + shlex.join(sys.argv[2:]))
    _write_reports(report, args)
    results = report["results"]
    by_status: dict[str, int] = report["summary"]["by_status"]
    print(f"fkref corpus: {len(models)} robots, {len(results)} cases in {report['summary']['wall_time_s']:.0f} s: "
          + ", ".join(f"{n} {s}" for s, n in sorted(by_status.items())))
    failures = [r for r in results if junit.is_failure(r, args.strict)]
    for r in results:
        if r["status"] != "agree":
            known = " (known finding)" if r.get("known_finding") else ""
            print(f"  {r['status']:<12} {r['engine']:<19} {r['robot']}{known}: {r['reason']}")
    code = EXIT_FOUND if failures or not report["complete"] else EXIT_OK
    if old is not None:
        changes = _baseline.compare(old, report, args.regression_factor)
        for change in changes:
            print(f"  {change}")
        if any(c.kind == "regression" for c in changes):
            code = EXIT_FOUND
        print(f"fkref corpus: against {args.baseline}: "
              f"{sum(c.kind == 'regression' for c in changes)} regressions, "
              f"{sum(c.kind == 'improvement' for c in changes)} improvements")
    return code


def build_parser() -> argparse.ArgumentParser:
    from .harness.baseline import DEFAULT_FACTOR

    parser = _Parser(prog="fkref", description="Cross-check robot forward kinematics against a reference.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("check", help="is my new model safe? every engine on one URDF")
    p.add_argument("urdf", help="the URDF file")
    p.add_argument("--floating-base", action="store_true", help="attach the root to the world by a free joint")
    _add_run_options(p)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("corpus", help="every registered robot (or those matching FILTER) x every engine")
    p.add_argument("filter", nargs="?", help="only robots whose name contains this")
    p.add_argument("--baseline", type=Path, help="an earlier report.json: report regressions and improvements")
    p.add_argument("--regression-factor", type=float, default=DEFAULT_FACTOR,
                   help=f"an error this many times the baseline's is a regression (default {DEFAULT_FACTOR:g})")
    p.add_argument("--no-floating-base", action="store_true", help="skip the floating-base variants")
    _add_run_options(p)
    p.set_defaults(func=cmd_corpus)

    p = sub.add_parser("fk", help="link poses from the reference")
    p.add_argument("urdf")
    p.add_argument("values", nargs="*", metavar="joint=value", help="planar: x,y,theta; floating: x,y,z,qw,qx,qy,qz")
    p.add_argument("--link", action="append", help="only this link (repeatable)")
    p.add_argument("--matrix", action="store_true", help="also print each 4x4 matrix")
    p.add_argument("--floating-base", action="store_true", help="the root on a free joint named root_joint")
    p.set_defaults(func=cmd_fk)

    p = sub.add_parser("engines", help="installed engines and their versions")
    p.set_defaults(func=cmd_engines)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        if getattr(args, "jobs", 1) < 1 or getattr(args, "poses", 1) < 0:
            raise UsageError("fkref: --jobs must be at least 1 and --poses at least 0")
        return args.func(args)
    except (UsageError, FkrefError) as exc:
        print(str(exc).splitlines()[0] if str(exc) else type(exc).__name__, file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("fkref: interrupted", file=sys.stderr)
        return EXIT_FOUND


if __name__ == "__main__":
    sys.exit(main())
