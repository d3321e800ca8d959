"""``fkref corpus``: every registered robot (or those matching a filter) x every engine."""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

from fkref.check import CheckOptions, apply_rules, make_report, preflight, warnings_json
from fkref.cli.options import UsageError, report_targets
from fkref.cli.run import check_options, exit_code, run_specs, write_run_reports
from fkref.errors import FkrefError, format_choices

if TYPE_CHECKING:
    from fkref.harness.runner import CaseResult
    from fkref.harness.worker import CaseSpec
    from fkref.robot import Robot


class CorpusCases(NamedTuple):
    """``fkref corpus``'s cases: the specs for the workers, fkref's own results (models it
    rejects, or whose reference overflows), the lint warnings, each case's model
    arguments for its reproducers, and each case's robot (for the engines' rules)."""

    specs: list[CaseSpec]
    fkref_results: list[CaseResult]
    warnings: dict[str, list[dict[str, Any]]]
    model_args: dict[str, list[str]]
    robots: dict[str, Robot]


def corpus_cases(options: CheckOptions, models: Sequence[Any], floating_base: bool = True) -> CorpusCases:
    """The `CorpusCases` of ``models`` (registry entries), with their floating-base
    variants unless ``floating_base`` is False."""
    import fkref.corpus as corpus
    from fkref.engines import registry
    from fkref.engines.registry import finding_for
    from fkref.engines.status import Status
    from fkref.harness.runner import CaseResult, apply_finding, invalid_result
    from fkref.harness.worker import CaseSpec

    fkref_results: list[CaseResult] = []
    specs: list[CaseSpec] = []
    warnings: dict[str, list[dict[str, Any]]] = {}
    model_args: dict[str, list[str]] = {}
    robots: dict[str, Robot] = {}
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
            warnings[m.name] = warnings_json(fixed_base)
        for fb in (False, True) if (m.floating_base_variant and floating_base) else (False,):
            name = corpus.Case(m, "", fb).name
            robot = fixed_base.with_floating_base() if fb else fixed_base
            try:
                preflight(robot, options.poses, options.seed)
            except FkrefError as exc:
                fkref_results.append(invalid_result(name, exc, finding_for("fkref", name), m.format))
                continue
            except Exception as exc:  # noqa: BLE001 - fkref's own failure on one model: recorded, the run goes on
                fkref_results.append(CaseResult(name, "fkref", Status.FKREF_ERROR, format=m.format,
                                                reason=f"fkref failed before any engine ran: {type(exc).__name__}: {exc}"))
                continue
            model_args[name] = [str(m.path)]
            robots[name] = robot
            specs += [CaseSpec(source, name, e, fb, options.poses, options.seed, options.tolerances[e],
                               quantities=options.quantities)
                      for e in options.engines if m.format in registry.get_engine(e).formats]  # engines reading it
    return CorpusCases(specs, fkref_results, warnings, model_args, robots)


def cmd_corpus(args: argparse.Namespace) -> int:
    import fkref.corpus as corpus
    from fkref.harness.verdict import is_failure
    from fkref.reports import baseline as _baseline
    from fkref.reports.load import ReportError, load_report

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
    options = check_options(args)
    inputs: dict[str, Path | str | None] = {f"the model of {m.name}": m.path for m in models}
    targets = report_targets(args, {**inputs, "the baseline": args.baseline})
    started = time.monotonic()
    specs, fkref_results, warnings, model_args, robots = corpus_cases(options, models, not args.no_floating_base)
    outcome = run_specs(specs, options)
    # What no recorded finding covers, the engines' rules may explain, as in check.
    apply_rules(outcome.results, robots)
    report = make_report(fkref_results + outcome.results, outcome, options, warnings,
                         len(fkref_results) + len(specs) * len(options.quantities), started, model_args)
    write_run_reports(report, targets, args.strict)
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
    return exit_code(report, args.strict, extra_failure=regression or lint_failure)
