"""The check pipeline as a library: models against every engine, each case in a worker.

``fkref check`` and ``fkref corpus`` (`fkref.cli`) and `fkref.testing.assert_engines_agree`
all run through here, so a verdict means the same wherever it is read:

    from fkref.check import CheckOptions, check_model, verdict
    options = CheckOptions.resolve(engines=["pinocchio", "mujoco"], poses=64)
    checked = check_model(read_source("robot.urdf"), options)
    print(verdict(checked.report, options)); failed(checked.report, options.strict)

Bad options (an engine that is not installed, a tolerance for an engine not run) raise
`OptionError`, one line, before any case runs.
"""

from __future__ import annotations

import math
import shlex
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fkref.engines.tolerances import Tolerance
from fkref.errors import FkrefError, LintError
from fkref.harness.quantities import QUANTITIES, TITLES
from fkref.model.config import value_text

if TYPE_CHECKING:
    from fkref.harness.coverage import Unexercised
    from fkref.harness.pool import RunOutcome
    from fkref.harness.runner import CaseResult
    from fkref.harness.schema import Report
    from fkref.harness.worker import CaseSpec
    from fkref.project import Project
    from fkref.readers.source import ModelSource
    from fkref.robot import Robot

__all__ = ["OptionError", "CheckOptions", "ModelCheck", "ModelsCheck", "preflight", "run_cases", "make_report",
           "check_model", "ModelPaths", "model_paths", "check_models", "apply_rules", "compared", "failed", "verdict", "worst_entries",
           "warnings_json", "strict_lint"]

OnResult = Callable[["CaseResult", int, int], None]  # (result, done, total): progress


class OptionError(FkrefError):
    """An option the run cannot use (one line; the command line exits 2 with it)."""


@dataclass(frozen=True)
class CheckOptions:
    """What a run compares and how. Build it with `resolve`, which checks the engines and
    tolerances and reads each engine's version.

    Attributes:
        engines: the engines to run, installed ones only.
        engine_info: every engine asked for (default: every registered one) -> its
            ``{"version": ...}`` or ``{"unavailable": why}``, for the report.
        tolerances: each engine's tolerance (its adapter's, or an override).
        poses, seed: random poses per case (on top of the edge cases) and their seed.
        quantities: ``"fk"``, ``"jacobian"``, ``"com"``.
        strict: known findings and lint warnings fail the run too.
        jobs, timeout: worker processes; seconds before a case's worker is killed.
        use_server: fork workers from a running engine server (``fkref serve``).
        dask: a Dask scheduler address, or ``"local"``, to run the cases on.
        command_line: recorded in the report.
        project: the project file's settings (`fkref.project`): the known engine
            behaviours it accepts pass even under ``strict``.
    """

    engines: tuple[str, ...]
    engine_info: Mapping[str, Mapping[str, str]]
    tolerances: Mapping[str, Tolerance]
    poses: int = 256
    seed: int = 0
    quantities: tuple[str, ...] = QUANTITIES
    strict: bool = False
    jobs: int = 1
    timeout: float = 600.0
    use_server: bool = True
    dask: str | None = None
    command_line: str = ""
    project: Project | None = None  # fkref.toml: the engine behaviours it accepts, with why

    @classmethod
    def resolve(cls, engines: Sequence[str] | None = None,
                tolerance_overrides: Sequence[tuple[str, float, float]] = (), **options: Any) -> CheckOptions:
        """The options for ``engines`` (None: every installed engine; one named that is
        not installed is an `OptionError`), with ``(engine, position, rotation)``
        tolerance overrides; no engine is imported (versions come from package metadata)."""
        from fkref.engines import base, registry

        info: dict[str, dict[str, str]] = {}
        for name in engines or list(registry.ENGINES):
            try:
                engine = registry.get_engine(name)
                why = engine.why_unavailable()
                info[name] = {"unavailable": why} if why else {"version": engine.version()}
            except base.EngineUnavailable as exc:
                info[name] = {"unavailable": str(exc)}
            if engines and "unavailable" in info[name]:
                raise OptionError(f"fkref: --engines: {info[name]['unavailable']}")
        run = tuple(n for n, v in info.items() if "version" in v)
        if not run:
            raise OptionError("fkref: no engine is installed (pip install 'fkref[engines]')")
        tols = {e: registry.tolerance_for(e) for e in run}
        for overridden, pos, rot in tolerance_overrides:
            if overridden not in tols:
                raise OptionError(f"fkref: --tolerance for engine {overridden!r}, which is not in --engines")
            tols[overridden] = Tolerance(pos, rot, "set on the command line")
        if "jobs" not in options:
            from fkref.kinematics.threads import usable_cores

            options["jobs"] = usable_cores()
        return cls(engines=run, engine_info=info, tolerances=tols, **options)


@dataclass
class ModelCheck:
    """One model's check: its report, the robot as compared, the source it was read from."""

    report: Report
    robot: Robot
    source: ModelSource
    n_trajectory: int = 0  # poses of the user's own clip, compared after the edge and random ones
    engine_server: int | None = None  # the pid of the engine server the workers came from, if one
    notes: dict[str, list[str]] = field(default_factory=dict)  # engine -> what it does differently


def preflight(robot: Robot, n_poses: int, seed: int, extra: dict[str, Any] | None = None) -> Unexercised:
    """fkref's part before any engine runs: the poses sample and their reference FK is
    finite (else `NonFiniteError` naming where it overflows). Returns what the sample
    never moves (`fkref.harness.coverage`), for the verdict."""
    from fkref.harness.coverage import unexercised
    from fkref.harness.runner import BATCH, poses_for, slice_poses
    from fkref.kinematics.finite import check_finite

    q, n = poses_for(robot, n_poses, seed, extra)
    for start in range(0, n, BATCH):
        stop = min(n, start + BATCH)
        # NumPy's FK (held equal to the compiled one by the tests): the compiled kernels'
        # first load costs this process half a second, and the workers have them loaded.
        check_finite(robot, robot.fk(slice_poses(q, start, stop), batch_size=stop - start, method="numpy"))
    return unexercised(robot, q, n)


def run_cases(specs: list[CaseSpec], options: CheckOptions, on_result: OnResult | None = None) -> RunOutcome:
    """Every case in a worker (or on the Dask cluster of ``options.dask``); SIGINT and
    SIGTERM end the run with what was finished, marked incomplete."""
    from fkref.harness.pool import interrupts_raise, run_isolated

    with interrupts_raise():
        if options.dask:
            return _run_on_dask(specs, options, on_result)
        return run_isolated(specs, jobs=options.jobs, timeout=options.timeout, on_result=on_result,
                            use_server=options.use_server)


def _run_on_dask(specs: list[CaseSpec], options: CheckOptions, on_result: OnResult | None) -> RunOutcome:
    """The cases as tasks on a Dask cluster (`fkref.harness.executors`); a cluster that
    cannot be reached or cannot isolate cases is an `OptionError`."""
    from fkref.harness.executors import ExecutorError, dask_executor, run_on_executor

    address = None if options.dask == "local" else options.dask
    try:
        with dask_executor(address, options.jobs) as executor:
            return run_on_executor(specs, executor, timeout=options.timeout, on_result=on_result)
    except ExecutorError as exc:  # no dask, daemonic workers, no scheduler at the address
        raise OptionError(str(exc)) from None


def reproducer_command(model_argv: list[str], floating_base: bool, configuration: dict[str, Any],
                       quantity: str = "fk", entry: str = "") -> str:
    """A command a user can paste: every argument shell-quoted (names are data);
    ``model_argv`` is the model's own arguments (the file, xacro's ``name:=value``...);
    for a Jacobian or the centre of mass, the option that prints the disagreeing entry."""
    from fkref.harness.quantities import split_jacobian_entry

    argv = ["fkref", "fk", *model_argv] + [f"{k}={value_text(v)}" for k, v in configuration.items()]
    if quantity == "jacobian" and entry:
        link, frame = split_jacobian_entry(entry)
        argv += ["--link", link, "--jacobian", link, "--frame", frame]
    elif quantity == "com":
        argv += ["--com"]
    return shlex.join(argv + (["--floating-base"] if floating_base else []))


def make_report(results: list[CaseResult], outcome: RunOutcome, options: CheckOptions,
                warnings: dict[str, list[dict[str, Any]]], planned: int, started: float,
                model_args: dict[str, list[str]], unexercised: Mapping[str, Unexercised] | None = None,
                model_files: Mapping[str, str] | None = None) -> Report:
    """The run's report; each reproducer gets the command that names its model again;
    ``model_files``: each model's file as the user named it (where CI points)."""
    from fkref.reports.document import build_report

    for r in results:
        if r.reproducer is not None and r.robot in model_args:
            r.reproducer["command"] = reproducer_command(model_args[r.robot], r.floating_base,
                                                         r.reproducer["configuration"], r.quantity,
                                                         r.reproducer.get("link", ""))
    return build_report(
        results,
        engines={name: dict(info) for name, info in options.engine_info.items()},
        tolerances={e: {"position": t.position, "position_relative": t.position_relative, "rotation": t.rotation,
                        "reason": t.reason} for e, t in options.tolerances.items()},
        seed=options.seed,
        poses=options.poses,
        complete=outcome.complete,
        interrupted=outcome.interrupted,
        strict=options.strict,
        warnings=warnings,
        planned=planned,
        command=options.command_line,
        wall_time_s=round(time.monotonic() - started, 2),
        jobs=options.jobs,
        unexercised={name: u.to_json() for name, u in (unexercised or {}).items() if u},
        model_files=model_files,
    )


def warnings_json(robot: Robot) -> list[dict[str, Any]]:
    """The robot's lint as the report keeps it: code, message, and where (file, line, column)."""
    out: list[dict[str, Any]] = []
    for w in robot.warnings:
        where = w.location
        located = {} if where is None else {"file": where.file, "line": where.line, "column": where.column}
        out.append({"code": w.code, "message": w.message, **{k: v for k, v in located.items() if v is not None}})
    return out


def strict_lint(robot: Robot) -> None:
    """Under ``--strict`` a lint warning is an error: `LintError` naming the first."""
    if robot.warnings:
        first = robot.warnings[0]
        more = f" (and {len(robot.warnings) - 1} more)" if len(robot.warnings) > 1 else ""
        raise LintError(f"{first.message} [{first.code}]{more}; --strict makes lint warnings errors")


def check_model(source: ModelSource, options: CheckOptions, *, robot: Robot | None = None,
                floating_base: bool = False, trajectory: Path | None = None, model_argv: list[str] | None = None,
                on_result: OnResult | None = None) -> ModelCheck:
    """One model against every engine of ``options``, with no recorded finding applied
    (a user's model is what they will run). ``robot``: ``source`` already parsed (else it
    is parsed here); ``trajectory``: a motion clip whose poses are compared too;
    ``model_argv``: the arguments that name the model in a printed reproducer (default:
    its path). Bad input raises `FkrefError` before any case runs."""
    from fkref.harness.notes import engine_notes
    from fkref.harness.worker import CaseSpec

    robot = source.load() if robot is None else robot
    if floating_base:
        robot = robot.with_floating_base()
    if options.strict:
        strict_lint(robot)
    extra = None
    if trajectory is not None:
        from fkref.readers.trajectory import read_trajectory

        extra = read_trajectory(trajectory, robot).q  # a bad clip: one line
    still = preflight(robot, options.poses, options.seed, extra)  # an overflowing reference: invalid
    started = time.monotonic()
    name = Path(source.name).stem if source.name != "<stdin>" else "stdin"
    specs = [CaseSpec(source, name, e, floating_base, options.poses, options.seed, options.tolerances[e],
                      use_findings=False, quantities=options.quantities, extra_poses=extra) for e in options.engines]
    outcome = run_cases(specs, options, on_result)
    apply_rules(outcome.results, {name: robot}, options.project, {name: source.name})
    argv = model_argv if model_argv is not None else ["-" if source.name == "<stdin>" else source.name]
    report = make_report(outcome.results, outcome, options, {name: warnings_json(robot)},
                         len(specs) * len(options.quantities), started, {name: argv}, {name: still},
                         {name: source.name})
    n_trajectory = 0 if extra is None else len(next(iter(extra.values()), ()))
    return ModelCheck(report, robot, source, n_trajectory, outcome.engine_server,
                      engine_notes(robot, options.engines))


@dataclass
class ModelsCheck:
    """Several models' check, in one run: one report with every model in it (each model's
    results under its path), the models read, those that could not be (path -> the
    one-line reason), and the files found but left out (`ModelPaths.left_out`); the
    report's ``not_checked`` holds both."""

    report: Report
    read: dict[str, tuple[Robot, ModelSource]]
    unreadable: dict[str, str]
    paths: list[str]
    engine_server: int | None = None
    left_out: dict[str, str] = field(default_factory=dict)

    def model_report(self, path: str) -> Report:
        """The report of one model's results (the summary still the run's)."""
        mine = self.report.copy()
        mine["results"] = [r for r in self.report["results"] if r["robot"] == path]
        mine["unexercised"] = {k: v for k, v in self.report.get("unexercised", {}).items() if k == path}
        return mine


@dataclass
class ModelPaths:
    """The model files to check, and the files of a model suffix found in the folders
    but left out (path -> the reason: a part another model includes, an ``.xml`` file
    that is not MJCF, ``--exclude``)."""

    paths: list[str]
    left_out: dict[str, str] = field(default_factory=dict)


def model_paths(models: Sequence[str], exclude: Sequence[str] = ()) -> ModelPaths:
    """The files named, each folder replaced by the model files in it (`fkref.readers.folder`;
    ``exclude``: globs); a folder without any, or standard input among several, is an
    `OptionError`."""
    from fkref.readers.folder import MODEL_SUFFIXES, scan_folder

    paths: list[str] = []
    left_out: dict[str, str] = {}
    for model in models:
        if model == "-":
            raise OptionError("fkref check: standard input (-) is one model: give it alone")
        if Path(model).is_dir():
            scan = scan_folder(Path(model), exclude)
            left_out.update({str(p): why for p, why in scan.left_out.items()})
            if not scan.models:
                shown = "; ".join(f"{p}: {why}" for p, why in list(scan.left_out.items())[:3])
                more = f" and {len(scan.left_out) - 3} more" if len(scan.left_out) > 3 else ""
                found = f"; left out: {shown}{more}" if shown else ""
                raise OptionError(f"fkref check: {model}: no model files in it ({', '.join(MODEL_SUFFIXES)}; "
                                  f".xml with a <mujoco> root){found}")
            paths += [str(p) for p in scan.models]
        else:
            paths.append(model)
    paths = list(dict.fromkeys(paths))  # a file named twice is checked once
    return ModelPaths(paths, {p: why for p, why in left_out.items() if p not in paths})


Reader = Callable[[str], "tuple[ModelSource, list[str]]"]  # path -> (source, its arguments in a reproducer)


def _read(path: str) -> tuple[ModelSource, list[str]]:
    from fkref.readers.source import read_source

    return read_source(path), [path]


def check_models(paths: Sequence[str], options: CheckOptions, *, floating_base: bool = False,
                 read: Reader = _read, on_error: Callable[[str], None] | None = None,
                 on_result: OnResult | None = None, left_out: Mapping[str, str] | None = None) -> ModelsCheck:
    """Several model files x every engine in one run. A model that cannot be read (``read``
    raises an `FkrefError`, or its reference overflows) is recorded in ``unreadable`` (and
    passed to ``on_error``) and the others are still checked."""
    from fkref.harness.worker import CaseSpec

    specs: list[CaseSpec] = []
    loaded: dict[str, tuple[Robot, ModelSource]] = {}
    unreadable: dict[str, str] = {}
    model_args: dict[str, list[str]] = {}
    warnings: dict[str, list[dict[str, Any]]] = {}
    still: dict[str, Unexercised] = {}
    for path in paths:
        try:
            source, model_args[path] = read(path)
            robot = source.load()
            if floating_base:
                robot = robot.with_floating_base()
            if options.strict:
                strict_lint(robot)
            still[path] = preflight(robot, options.poses, options.seed)
        except FkrefError as exc:
            unreadable[path] = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            if on_error is not None:
                on_error(unreadable[path])
            continue
        loaded[path] = (robot, source)
        warnings[path] = warnings_json(robot)
        specs += [CaseSpec(source, path, e, floating_base, options.poses, options.seed, options.tolerances[e],
                           use_findings=False, quantities=options.quantities) for e in options.engines]
    started = time.monotonic()
    outcome = run_cases(specs, options, on_result)
    apply_rules(outcome.results, {path: robot for path, (robot, _) in loaded.items()}, options.project,
                {path: path for path in loaded})
    report = make_report(outcome.results, outcome, options, warnings, len(specs) * len(options.quantities), started,
                         model_args, still, {path: path for path in loaded})
    report["not_checked"] = {
        **{p: {"status": "unreadable", "reason": why} for p, why in unreadable.items()},
        **{p: {"status": "left_out", "reason": why} for p, why in (left_out or {}).items()}}
    return ModelsCheck(report, loaded, unreadable, list(paths), outcome.engine_server, dict(left_out or {}))


# The statuses of a result in which an engine's numbers were compared with the reference.
COMPARED = frozenset({"agree", "disagree"})


def compared(report: Report) -> bool:
    """Whether any number was compared: a run whose every result is unsupported (no
    selected engine reads the model, or computes what was asked) compared nothing."""
    return any(r["status"] in COMPARED for r in report["results"])


def failed(report: Report, strict: bool = False) -> bool:
    """Whether the run fails: a result that fails (`fkref.harness.verdict.is_failure`),
    a run cut short, a run in which nothing was compared (it never passes), or, under
    ``strict``, a joint that no pose moved (`fkref.harness.coverage`)."""
    from fkref.harness.verdict import is_failure

    return (not report["complete"] or not compared(report)
            or any(is_failure(r, strict) for r in report["results"])
            or (strict and any(u.get("joints") for u in report.get("unexercised", {}).values())))


def verdict(report: Report, options: CheckOptions) -> str:
    """One sentence: what fails (engine and quantity), and what was not compared."""
    from fkref.harness.verdict import is_failure

    results = report["results"]
    if not report["complete"]:
        return (f"interrupted ({report['interrupted']}) after {len(results)} of "
                f"{len(options.engines) * len(options.quantities)} results; no verdict")
    by_engine: dict[str, list[Any]] = {}
    for r in results:
        by_engine.setdefault(r["engine"], []).append(r)
    words = {"disagree": "disagrees with the reference", "load_failed": "fails to load it",
             "crashed": "crashed", "fkref_error": "could not be checked (an fkref error)"}
    failing, unsupported_engines = [], []
    none_from: dict[str, list[str]] = {}  # quantity -> engines that compute none of it
    undefined: dict[str, list[str]] = {}  # quantity -> why it is not compared (the model, or one engine)
    for engine, rs in by_engine.items():
        bad = [r for r in rs if is_failure(r, options.strict)]
        if bad and {r["status"] for r in bad} - {"disagree"}:  # a failure of the whole case: said once
            if bad[0]["status"] == "fkref_error" and bad[0].get("reason"):  # fkref's: say why, so it can be fixed
                failing.append(f"{engine} could not be checked (an fkref error: {bad[0]['reason']})")
            else:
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
    explained = _explained(report)
    if failing:
        text = "; ".join(failing) + " on this model: act on it before trusting these engines"
    elif not compared(report):
        text = "nothing was compared, so nothing is known of this model: it fails"
    elif explained:
        text = ("every engine that loads this model agrees with the reference within its tolerance, but for "
                "disagreements that known engine behaviours, set off by this model, explain")
    else:
        text = "every engine that loads this model agrees with the reference within its tolerance"
    if explained:
        unaccepted = any(not (r.get("finding") or {}).get("accepted") for r in report["results"]
                         if (r.get("finding") or {}).get("rule"))
        strict_note = ": they fail under --strict" if options.strict and unaccepted else ""
        text += f" (explained: {'; '.join(explained)}{strict_note})"
    repaired = sorted({r["engine"] for r in report["results"] for a in r.get("adaptations") or [] if a.get("refused")})
    if repaired:  # what the author's file does in these engines is not what was compared
        text += f" (as written, {' and '.join(repaired)} {'refuses' if len(repaired) == 1 else 'refuse'} the file: " \
                "compared after the adapter's repair)"
    if unsupported_engines:
        verb = "does" if len(unsupported_engines) == 1 else "do"
        text += f" (not checked: {' and '.join(unsupported_engines)} {verb} not support this model)"
    skipped = [f"{q}: {why}" for q, whys in undefined.items() for why in whys]
    skipped += [f"no {q} from {', '.join(engines)}" for q, engines in none_from.items()]
    if skipped:
        text += f" (not compared: {'; '.join(skipped)})"
    return text + _unexercised_text(report, options.strict)


def _explained(report: Report) -> list[str]:
    """Each result a rule explains (`apply_rules`): engine, quantity, rule, trigger."""
    out = []
    for r in report["results"]:
        finding = r.get("finding")
        if finding and finding.get("rule") and finding.get("match") == "explained":
            joints = finding.get("trigger", [])
            shown = ", ".join(repr(j) for j in joints[:3]) + (f" and {len(joints) - 3} more" if len(joints) > 3 else "")
            accepted = f", accepted: {finding['accepted']}" if finding.get("accepted") else ""
            kind = finding.get("trigger_kind", "joint")
            out.append(f"{r['engine']} on {TITLES[r.get('quantity', 'fk')]} by its known behaviour "
                       f"{finding['rule']}, set off by {kind}{'s' if len(joints) > 1 else ''} {shown}{accepted}")
    return out


def apply_rules(results: Sequence[CaseResult], robots: Mapping[str, Robot], project: Project | None = None,
                paths: Mapping[str, str] | None = None) -> None:
    """Explain each disagreement or load failure of a user's model by its engine's rules
    (`fkref.engines.rules`), which apply to any model; what no rule predicts stays
    unexplained, a failure. ``robots``: each result's robot by its name in the report;
    ``project``: the rules it accepts (``paths``: each robot's file, for its globs)."""
    from fkref.engines import registry
    from fkref.engines.rules import explain
    from fkref.engines.status import Status

    for r in results:
        robot = robots.get(r.robot)
        if r.status not in (Status.DISAGREE, Status.LOAD_FAILED) or r.finding is not None or robot is None:
            continue
        if r.engine not in registry.ENGINES:
            continue
        found = explain(registry.get_engine(r.engine).rules, robot, str(r.status), r.quantity,
                        r.disagreeing_links, r.reason)
        if found is not None:
            accepted = project.accepted(r.engine, str(found["rule"]).split(", "), (paths or {}).get(r.robot, r.robot)) \
                if project is not None else None
            if accepted is not None:
                found["accepted"] = f"{accepted.reason} ({project.path if project and project.path else 'the project'})"
            r.finding, r.known_finding = found, str(found["summary"])


def _unexercised_text(report: Report, strict: bool) -> str:
    """The joints and links no pose moved: agreement says nothing of them."""
    from fkref.harness.coverage import Unexercised

    robots = {r["robot"] for r in report["results"]}
    still = {k: Unexercised.from_json(v) for k, v in report.get("unexercised", {}).items() if k in robots and v}
    if not still:
        return ""
    said = "; ".join(u.sentence() if len(still) == 1 else f"{k}: {u.sentence()}" for k, u in sorted(still.items()))
    return f" (never exercised: {said}, so nothing is known of their motion{': it fails under --strict' if strict else ''})"


def error_text(x: float | None) -> str:
    return "-" if x is None else f"{x:.1e}"


def _magnitude(x: float | None) -> float:
    """An error for ranking: a missing or NaN one ranks first (it never agrees)."""
    return math.inf if x is None or math.isnan(x) else x


def worst_entries(report: Report) -> list[str]:
    """For each result that does not agree: its three worst links, and its minimal
    reproducer (lines indented for a terminal)."""
    lines = []
    for r in report["results"]:
        worst = sorted(r["links"].items(), key=lambda kv: -max(_magnitude(kv[1]["max_position_error"]),
                                                               _magnitude(kv[1]["max_rotation_error"])))[:3]
        label = f"{r['engine']} {TITLES[r.get('quantity', 'fk')]}"
        if worst and r["status"] != "agree":
            text = ", ".join(f"{link} ({error_text(s['max_position_error'])}, {error_text(s['max_rotation_error'])})"
                             for link, s in worst)
            lines.append(f"  {label}: {text}")
        rep = r.get("reproducer")
        if rep:
            lines.append(f"    minimal reproducer ({label}): {rep.get('command', '')}  -> {rep['link']} off by "
                         f"{rep['position_error']:.3g}, {rep['rotation_error']:.3g}")
    return lines
