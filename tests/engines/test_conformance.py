"""Cross-engine conformance: every registered robot x every engine, one test id each.

The cases are the corpus's own (`fkref.harness.cases`: robot x engine x floating-base
variant). Each loads the robot into the engine and compares every link with the
reference, on a fixed batch (edge-case poses and uniform random ones) and over poses
drawn by Hypothesis, which shrinks a failure to a minimal configuration; then every
other quantity the engine computes (Jacobians in each of its frames, the centre of
mass: `fkref.harness.quantities`) on the fixed batch, one test id per quantity. A known
engine discrepancy (the adapter's `Engine.findings`) is matched exactly by the one
matcher the corpus and ``check`` use (`match_finding`): it must still be there, on
exactly its links, and every other link must agree. Tolerances: `Engine.tolerance`.
No engine is named here: a new engine's cases appear with its registration.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fkref import corpus
from fkref.corpus import Case
from fkref.engines import base, registry
from fkref.engines.compare import compare_poses, describe, disagreeing_links
from fkref.engines.findings import CORPUS_FINDINGS, Finding, match_finding
from fkref.engines.registry import all_findings, finding_for
from fkref.harness.cases import cases
from fkref.harness.quantities import get_quantity
from fkref.harness.runner import poses_for
from fkref.readers.source import ModelSource
from fkref.testing.strategies import as_batch, configurations, urdf_models

RANDOM_POSES = 64  # the fixed batch, on top of the edge-case poses
ENGINES = list(registry.ENGINES)
# The fast tier's sample of the matrix: every engine on a model of each format and on the
# edge model with the most findings. Every other case is in the full tier (pytest
# --full): CI's `fkref corpus` checks every case already, each engine in its own worker.
SAMPLE = frozenset({"panda", "mjcf/panda", "edge/axes", "edge/mjcf_ball", "edge/kinpy_sdf_nested"})
ALL_CASES = cases(ENGINES)
CASES = [pytest.param(case, id=case.id, marks=() if case.model.name in SAMPLE else pytest.mark.full)
         for case in ALL_CASES]


# tests/engines/conftest.py runs each case's tests one after another, so a few loaded
# models suffice: a cache of every one held 7.5 GB.
@lru_cache(maxsize=4)
def reference(case: Case):
    robot = case.model.load()
    return robot.with_floating_base() if case.floating_base else robot


@lru_cache(maxsize=4)
def engine_model(case: Case):
    """The loaded engine model, or (status, message) when it does not load."""
    try:
        engine = registry.get_engine(case.engine)
    except base.EngineUnavailable as exc:
        return ("unavailable", str(exc))
    if engine.why_unavailable():
        return ("unavailable", engine.why_unavailable())
    try:
        return engine.load(reference(case), case.model.model_source)
    except base.Unsupported as exc:
        return ("unsupported", str(exc))
    except base.LoadFailed as exc:
        return ("load_failed", str(exc))


def assert_explained(case: Case, finding: Finding | None, status: str, links=(), message: str = "") -> None:
    """The one matcher (`match_finding`) the corpus and ``check`` use too."""
    if finding is None:
        assert status == "agree", f"{case.engine} on {case.name}: unexpected {status}: {message} {sorted(links)}"
        return
    version = registry.get_engine(case.engine).version()
    match, detail = match_finding(finding, status, links, message, version)
    assert match == "explained", f"{case.engine} on {case.name}: {match}: {detail} ({finding.summary})"


def loaded(case: Case):
    """The engine model, or the test ends: skipped when not installed, else the load
    status checked against the finding."""
    model = engine_model(case)
    if isinstance(model, tuple):
        status, message = model
        if status == "unavailable":
            pytest.skip(message)
        assert_explained(case, finding_for(case.engine, case.name), status, message=message)
        return None
    return model


def disagreeing(case: Case, model, q, batch: int, finding: Finding | None) -> set[str]:
    """Fail on any link outside the finding; return the links that disagree."""
    robot = reference(case)
    tol = registry.get_engine(case.engine).tolerance
    ref = robot.fk(q, batch_size=batch)
    got = model.fk(q, batch_size=batch)
    # A link the engine lacks disagrees, as in the harness: only a finding explains it.
    assert set(got) <= set(robot.named_links), f"{case.engine} on {case.name}: links {set(got) - set(robot.named_links)}"
    assert set(got) | set(model.missing_links) == set(robot.named_links), f"{case.engine} on {case.name}: links unaccounted"
    errors = compare_poses({link: ref[link] for link in got}, got)
    found = disagreeing_links(errors, tol) | set(model.missing_links)
    expected = set(finding.links) if finding else set()
    for link in sorted(found - expected):
        pytest.fail(f"{case.engine} disagrees with the reference on {case.name}: "
                    + describe(link, errors[link], ref[link], got[link], tol))
    return found


def test_every_finding_has_a_case():
    names = {(c.name, c.engine) for c in ALL_CASES}
    orphans = [(f.robot, f.engine) for f in all_findings() if f.engine != "fkref" and (f.robot, f.engine) not in names]
    assert not orphans, f"findings for cases that do not exist: {orphans}"
    invalid = {m.name for m in corpus.registry() if m.invalid}
    assert {f.robot for f in CORPUS_FINDINGS} == invalid


@pytest.mark.parametrize("case", CASES)
def test_engine_matches_reference(case: Case):
    """The runner's batch (edge cases, then random): exactly the finding, if any."""
    model = loaded(case)
    if model is None:
        return
    finding = finding_for(case.engine, case.name)
    assert finding is None or finding.status == "disagree", f"{case.engine} on {case.name} now loads: {finding}"
    q, batch = poses_for(reference(case), RANDOM_POSES, seed=0)
    found = disagreeing(case, model, q, batch, finding)
    assert_explained(case, finding, "disagree" if found else "agree", found)


@pytest.mark.parametrize("quantity", ["jacobian", "com"])
@pytest.mark.parametrize("case", CASES)
def test_engine_quantities_match_reference(case: Case, quantity: str):
    """Jacobians and the centre of mass on the runner's batch: exactly the quantity's
    finding, if any; a quantity the engine does not compute, or the model does not
    define, has nothing to compare (and no finding)."""
    model = loaded(case)
    if model is None:
        return
    robot = reference(case)
    q_of = get_quantity(quantity)
    finding = finding_for(case.engine, case.name, quantity)
    if q_of.unsupported(robot, model, case.engine) is not None:
        assert finding is None, f"{case.engine} on {case.name}: {quantity} not compared, yet a finding: {finding}"
        return
    q, batch = poses_for(robot, RANDOM_POSES, seed=0)
    entries = q_of.entries(robot, model)
    found: set[str] = set()
    tol = registry.get_engine(case.engine).tolerance
    for start in range(0, batch, q_of.batch):
        qb = {k: v[start:start + q_of.batch] for k, v in q.items()}
        n = min(batch, start + q_of.batch) - start
        ref, distance = q_of.reference(robot, qb, n, entries)
        got = q_of.engine(robot, model, qb, n, entries)
        found |= entries - set(got)  # what the engine does not return disagrees, as in the harness
        ref = {k: v for k, v in ref.items() if k in got}
        found |= {k for k, e in q_of.compare(ref, distance, got).items() if (e.ratio(tol) > 1.0).any()}
    assert_explained(case, finding, "disagree" if found else "agree", found)


@pytest.mark.parametrize("case", CASES)
@given(data=st.data())
def test_engine_matches_reference_on_drawn_poses(case: Case, data):
    """Poses drawn by Hypothesis (shrunk on failure): no link outside the finding."""
    model = loaded(case)
    if model is None:
        return
    configs = data.draw(st.lists(configurations(reference(case)), min_size=1, max_size=4))
    disagreeing(case, model, as_batch(configs), len(configs), finding_for(case.engine, case.name))


@pytest.mark.parametrize("engine_name", ENGINES)
@given(data=st.data())
def test_random_models_match_reference(engine_name, data):
    """Random models, minus what the engine's `random_models` leaves out (each a
    finding, or a feature it lacks, asserted on the registry's edge cases)."""
    engine = registry.get_engine(engine_name)
    why = engine.why_unavailable()
    if why:
        pytest.skip(why)
    tol = engine.tolerance
    generated = data.draw(urdf_models(max_links=6, inertials=True, **engine.random_models))
    robot = generated.robot
    try:
        model = engine.load(robot, ModelSource(generated.urdf.encode(), "<generated>"))
    except (base.LoadFailed, base.Unsupported) as exc:
        known = finding_for(engine_name, "quadrotor_base")
        if not robot.joints and known is not None and known.message in str(exc):
            return  # a model with no joint at all: the quadrotor_base finding
        raise AssertionError(f"{engine_name} failed to load a generated model: {exc}\n{generated.urdf}") from None
    configs = data.draw(st.lists(configurations(robot), min_size=1, max_size=4))
    q = as_batch(configs)
    ref = robot.fk(q, batch_size=len(configs))
    got = model.fk(q, batch_size=len(configs))
    assert set(got) == set(robot.link_names)
    errors = compare_poses(ref, got)
    for link in sorted(disagreeing_links(errors, tol)):
        raise AssertionError(
            f"{engine_name} disagrees with the reference on a generated model: "
            + describe(link, errors[link], ref[link], got[link], tol)
            + f"\nURDF:\n{generated.urdf}"
        )
    B = len(configs)
    for quantity in ("jacobian", "com"):  # whatever else the engine computes, the same way
        q_of = get_quantity(quantity)
        if q_of.unsupported(robot, model, engine_name) is not None:
            continue
        entries = q_of.entries(robot, model)
        ref_q, distance = q_of.reference(robot, q, B, entries)
        got_q = q_of.engine(robot, model, q, B, entries)
        assert set(got_q) == entries
        for key, e in sorted(q_of.compare(ref_q, distance, got_q).items()):
            assert not (e.ratio(tol) > 1.0).any(), (
                f"{engine_name} {quantity} {key!r} off by {np.nanmax(e.position):.3g}, {np.nanmax(e.rotation):.3g}"
                f" on a generated model at {configs}\nURDF:\n{generated.urdf}"
            )


def test_the_fast_tiers_sample_is_registered():
    assert SAMPLE <= {m.name for m in corpus.registry()}, SAMPLE - {m.name for m in corpus.registry()}
