"""``fkref check``: one model file, several, or a folder of them, against every engine
(the pipeline: `fkref.check`); what it prints."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fkref.check import (
    CheckOptions,
    ModelCheck,
    ModelPaths,
    OptionError,
    check_model,
    check_models,
    compared,
    error_text,
    model_paths,
    verdict,
    worst_entries,
)
from fkref.cli.options import EXIT_FOUND, EXIT_OK, EXIT_USAGE, UsageError, report_targets
from fkref.cli.run import (
    Progress,
    check_options,
    exit_code,
    project_of,
    read_model,
    say_how_it_ran,
    write_run_reports,
)
from fkref.cli.snapshot import against, print_against

if TYPE_CHECKING:
    from fkref.harness.schema import Report
    from fkref.readers.lint import LintWarning
    from fkref.readers.source import ModelSource


def print_check(checked: ModelCheck, options: CheckOptions, trajectory: Path | None = None,
                compared: dict[str, Any] | None = None) -> None:
    """One model's check on standard output: every result, the worst entries, the lint
    warnings, what each engine does differently, the verdict."""
    from fkref.harness.quantities import TITLES
    from fkref.readers.formats import get_format

    report, robot, source = checked.report, checked.robot, checked.source
    clip = f" + {checked.n_trajectory} from {trajectory}" if checked.n_trajectory else ""
    print(f"fkref check {source.name} ({get_format(source.format).title}): robot {robot.name!r}, "
          f"{len(robot.named_links)} links, {len(robot.joints)} joints, "
          f"nq = {robot.nq}; {report['random_poses']} random + 5 edge-case poses{clip} per engine")
    print()
    print(f"{'engine':<20} {'version':<10} {'quantity':<9} {'status':<12} {'max error':>9} {'':>9}  note")
    for r in report["results"]:
        version = report["engines"].get(r["engine"], {}).get("version", "-")
        note = r["reason"] if r["status"] != "agree" else ""
        finding = r.get("finding")
        if finding and finding.get("rule") and finding.get("match") == "explained":
            note += f" [explained: {finding['rule']}]"
        rotation = error_text(r["max_rotation_error"]) if r.get("quantity") != "com" else ""
        print(f"{r['engine']:<20} {version:<10} {TITLES[r.get('quantity', 'fk')]:<9} {r['status']:<12} "
              f"{error_text(r['max_position_error']):>9} {rotation:>9}  {note}")
    print("  max error: FK position [m] and rotation [rad]; Jacobian linear [m/s] and angular [rad/s] per unit "
          "rate, worst column; COM [m] (and its Jacobian, per unit rate)")
    lines = worst_entries(report)
    if lines:
        print()
        print("Worst entries of what disagrees:")
        print("\n".join(lines))
    if robot.warnings:
        print()
        title = get_format(robot.format).title
        print(f"Lint warnings (the {title} specification's rules that leave FK defined; errors under --strict):")
        for w in robot.warnings:
            print(f"  {lint_line(w, robot.source)}")
    print()
    explained = [(r, f) for r in report["results"] if (f := r.get("finding")) and f.get("rule")]
    if explained:
        print("Known engine behaviours this model sets off (they explain these results; --strict fails on them):")
        for r, f in explained:
            print(f"  {r['engine']} {TITLES[r.get('quantity', 'fk')]}: {f.get('detail', '')}: {f.get('summary', '')}")
        print()
    refused = as_written(report)
    if refused:
        print("As written (what an engine refuses in this file, and what its adapter changed to compare it):")
        for engine, (why, changes) in refused.items():
            print(f"  {engine}: {why}; compared after the adapter's repair: {'; '.join(changes)}")
        print()
    if any(checked.notes.values()):
        print("What each engine does differently with this file:")
        for engine, notes in checked.notes.items():
            for note in notes:
                print(f"  {engine}: {note}")
        print()
    moved = ""
    if compared is not None:
        print_against(compared)
        n = len(compared["differences"])
        moved = f"; against {compared['golden']}: {n} difference{'s' if n > 1 else ''}, so it fails" if n else ""
    print(f"Verdict: {verdict(report, options)}{moved}.")


def as_written(report: Report) -> dict[str, tuple[str, list[str]]]:
    """Engine -> (what it says of the file as written, the adapter's repairs), for the
    engines whose adapter had to change the file to load it (`Adaptation.refused`)."""
    out: dict[str, tuple[str, list[str]]] = {}
    for r in report["results"]:
        repairs = [a for a in r.get("adaptations") or [] if a.get("refused")]
        if repairs and r["engine"] not in out:
            out[r["engine"]] = (repairs[0]["refused"], [a["description"] for a in repairs])
    return out


def lint_line(warning: LintWarning, source: str) -> str:
    """``file:line:column: [code] message``, as compilers and editors spell it (the
    message's own leading file name dropped when it is the location's)."""
    message = warning.message.removeprefix(f"{source}: ")
    return f"{warning.location}: [{warning.code}] {message}" if warning.location else f"[{warning.code}] {warning.message}"


def annotate(report: Report, strict: bool) -> None:
    """Under GitHub Actions, what fkref found as annotations on the user's lines."""
    from fkref.reports.github import in_github_actions, render

    if in_github_actions():
        for line in render(report, strict):
            print(line)


def cmd_check(args: argparse.Namespace) -> int:
    from fkref.readers.xacro.expand import split_xacro_args

    xacro_args, more = split_xacro_args(args.xacro_args)
    models = [args.urdf, *more]
    if len(models) > 1 or Path(args.urdf).is_dir():
        if args.against is not None:
            raise UsageError("fkref check: --against is one model's golden file: give one model with it")
        if args.trajectory is not None:
            raise UsageError("fkref check: --trajectory is one robot's motion: give one model with it")
        return _check_many(args, models, [f"{k}:={v}" for k, v in xacro_args.items()])
    if args.exclude:
        raise UsageError("fkref check: --exclude leaves files of a folder out: give a folder with it")
    if args.changed_since is not None:
        raise UsageError("fkref check: --changed-since REV picks the changed models among several: give a folder "
                         "(or several files) with it")
    if args.update and args.against is None:
        raise UsageError("fkref check: --update writes the golden file of --against GOLDEN: give it")
    return _check_one(args)


def _check_one(args: argparse.Namespace) -> int:
    source, model_argv = read_model(args, args.xacro_args)  # bad input stops here, exit 2
    robot = source.load()  # a model that cannot be read: exit 2 before anything else is checked
    options = check_options(args, project_of(args))
    targets = report_targets(args, {"the model": args.urdf, "the clip": args.trajectory,
                                    "the golden file": args.against})
    golden = None
    if args.against is not None and not args.update:  # a bad golden file: exit 2 before any case runs
        from fkref.snapshot import read_snapshot

        if not args.against.is_file():
            raise UsageError(f"fkref check: --against {args.against}: no such file (write it with fkref snapshot, "
                             "or --update)")
        golden = read_snapshot(args.against)
    checked = check_model(source, options, robot=robot, floating_base=args.floating_base, trajectory=args.trajectory,
                          model_argv=model_argv, on_result=Progress())
    say_how_it_ran(checked.engine_server, checked.report["complete"], checked.report["interrupted"])
    compared = None
    if args.against is not None:
        compared = against(robot, args.urdf, args.against, golden)
        checked.report["against"] = compared
    write_run_reports(checked.report, targets, args.strict)
    annotate(checked.report, args.strict)
    print_check(checked, options, args.trajectory, compared)
    code = exit_code(checked.report, args.strict)
    return EXIT_FOUND if code == EXIT_OK and compared is not None and compared["differences"] else code


def _check_many(args: argparse.Namespace, models: list[str], xacro_items: list[str]) -> int:
    """``check`` over several files or folders: every model x every engine in one run,
    one summary line per model. A model that cannot be read is reported and the others
    are still checked; the exit status is then 2."""
    import copy

    from fkref.readers.formats import get_format

    try:
        found = model_paths(models, args.exclude)
    except OptionError as exc:
        raise UsageError(str(exc)) from None
    if args.changed_since is not None:  # only the models whose files changed since REV
        found = changed_only(args, found, models, xacro_items)
        if not found.paths:
            return nothing_changed(args, found)
    paths = found.paths
    options = check_options(args, project_of(args))
    targets = report_targets(args, {**{f"the model {path}": path for path in paths},
                                    **{f"the file {path}": path for path in found.left_out}})

    def read(path: str) -> tuple[ModelSource, list[str]]:
        one = copy.copy(args)
        one.urdf = path
        try:
            return read_model(one, xacro_items)
        except UsageError as exc:  # a bad --package-path or xacro argument: this model cannot be read
            raise OptionError(str(exc)) from None

    checked = check_models(paths, options, floating_base=args.floating_base, read=read,
                           on_error=lambda line: print(line, file=sys.stderr), on_result=Progress(),
                           left_out=found.left_out)
    say_how_it_ran(checked.engine_server, checked.report["complete"], checked.report["interrupted"])
    report = checked.report
    write_run_reports(report, targets, args.strict)
    annotate(report, args.strict)
    width = max(len(p) for p in paths)
    print(f"fkref check: {len(paths)} models x {len(options.engines)} engines; {report['random_poses']} random + 5 "
          "edge-case poses per engine")
    print()
    print(f"{'model':<{width}}  {'format':<8}  {'links':>5}  verdict")
    for path in paths:
        if path in checked.unreadable:
            print(f"{path:<{width}}  {'-':<8}  {'-':>5}  cannot be read: {checked.unreadable[path]}")
            continue
        robot, source = checked.read[path]
        print(f"{path:<{width}}  {get_format(source.format).title:<8}  {len(robot.named_links):>5}  "
              f"{verdict(checked.model_report(path), options)}")
    if found.left_out:
        print()
        print(f"Not checked ({len(found.left_out)} file{'s' if len(found.left_out) > 1 else ''} found in the folders; "
              "--exclude GLOB leaves out more):")
        for path, why in found.left_out.items():
            print(f"  {path}: {why}")
    print()
    print("fkref check FILE shows one model's engines, errors and reproducers; --html/--json/--markdown/--junit "
          "write every model's.")
    # A model in which nothing was compared fails, as it does checked alone.
    nothing = any(not compared(checked.model_report(path)) for path in checked.read)
    code = exit_code(report, args.strict, extra_failure=nothing)
    return EXIT_USAGE if checked.unreadable and code in (EXIT_OK, EXIT_FOUND) else code  # bad input, as for one file


# --- --changed-since REV ------------------------------------------------------------------


def changed_only(args: argparse.Namespace, found: ModelPaths, models: list[str], xacro_items: list[str]) -> ModelPaths:
    """The models of ``found`` whose own file, or a file their reading opens, changed
    between ``--changed-since REV`` and the working tree of the repository holding the
    first model named (`fkref.readers.folder.keep_changed`); the others left out, each
    "not changed since REV". A bad REV, or no repository, is a `RevisionError` (exit 2)."""
    from fkref.readers.folder import FolderScan, keep_changed
    from fkref.readers.revision import changed_files
    from fkref.readers.xacro.expand import parse_package_path, split_xacro_args

    try:
        package_paths = dict(parse_package_path(text) for text in args.package_path)
    except ValueError as exc:
        raise UsageError(f"fkref: {exc}") from None
    changed = changed_files(models[0], args.changed_since)
    named = {Path(p): p for p in found.paths}  # the paths as the scan spelt them
    scan = keep_changed(FolderScan(list(named)), changed, split_xacro_args(xacro_items)[0], package_paths)
    for path, why in scan.unknown.items():
        print(f"fkref check: --changed-since {args.changed_since}: checking {named[path]}: the files it includes "
              f"cannot all be told ({why})", file=sys.stderr)
    left_out = {**found.left_out, **{named[p]: why for p, why in scan.left_out.items()}}
    return ModelPaths([named[p] for p in scan.models], dict(sorted(left_out.items())))


def nothing_changed(args: argparse.Namespace, found: ModelPaths) -> int:
    """``--changed-since REV`` left no model to check: said plainly, exit 0 (the user
    asked for the changed models only); the reports, if asked for, list every model as
    not checked."""
    rev = args.changed_since
    unchanged = [p for p, why in found.left_out.items() if why.startswith(f"not changed since {rev}")]
    targets = report_targets(args, {f"the file {path}": path for path in found.left_out})
    if targets:
        options = check_options(args, project_of(args))
        write_run_reports(check_models([], options, left_out=found.left_out).report, targets, args.strict)
    print(f"fkref check: nothing to check: none of the {len(unchanged)} models changed since {rev}, nor any file "
          "they include (--changed-since checks changed models only)")
    print()
    print(f"Not checked ({len(found.left_out)} file{'s' if len(found.left_out) > 1 else ''} found):")
    for path, why in found.left_out.items():
        print(f"  {path}: {why}")
    return EXIT_OK
