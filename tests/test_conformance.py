"""Cross-engine conformance: every registered robot x every engine, one test id each.

Each test loads the robot into the engine and compares every link with the reference:
first on a fixed batch (edge-case poses and uniform random ones), then over poses drawn
by Hypothesis, which shrinks a failure to a minimal configuration. A known engine
discrepancy (adapters/findings.py) is asserted strictly: it must still be there, on
exactly its links, and every other link must agree. Tolerances: adapters/tolerances.py.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import pytest
from hypothesis import given
from hypothesis import strategies as st

import adapters
import robots
from adapters.compare import compare_poses, describe, disagreeing_links
from adapters.findings import FINDINGS, FLOATING_BASE, Finding, finding_for, match_finding
from adapters.tolerances import tolerance_for
from fkref.harness.runner import poses_for
from fkref.model import JointType
from fkref.strategies import as_batch, configurations, urdf_models

RANDOM_POSES = 64  # the fixed batch, on top of the edge-case poses


@dataclass(frozen=True)
class Case:
    robot: str
    engine: str
    floating_base: bool = False

    @property
    def name(self) -> str:
        return self.robot + (FLOATING_BASE if self.floating_base else "")

    @property
    def id(self) -> str:
        return f"{self.name}-{self.engine}"


CASES = [
    Case(m.name, engine, fb)
    for m in robots.registry()
    if m.invalid is None
    for fb in ((False, True) if m.name in robots.FLOATING_BASE_VARIANTS else (False,))
    for engine in adapters.ENGINES
]


@cache
def reference(case_name: str):
    robot_name, _, _ = case_name.partition(FLOATING_BASE)
    robot = robots.get(robot_name).load()
    return robot.with_floating_base() if case_name.endswith(FLOATING_BASE) else robot


@cache
def engine_model(case: Case):
    """The loaded engine model, or (status, message) when it does not load."""
    try:
        engine = adapters.get_engine(case.engine)
    except adapters.EngineUnavailable as exc:
        return ("unavailable", str(exc))
    try:
        return engine.load(reference(case.name), robots.get(case.robot).urdf)
    except adapters.Unsupported as exc:
        return ("unsupported", str(exc))
    except adapters.LoadFailed as exc:
        return ("load_failed", str(exc))


def check_poses(case: Case, model, q, batch: int, finding: Finding | None) -> set[str]:
    """Assert every link outside the finding agrees; return the links that disagree."""
    robot = reference(case.name)
    tol = tolerance_for(case.engine)
    ref = robot.fk(q, batch_size=batch)
    got = model.fk(q, batch_size=batch)
    errors = compare_poses(ref, got)
    expected = set(finding.links) if finding else set()
    for link in sorted(disagreeing_links(errors, tol) - expected):
        pytest.fail(f"{case.engine} disagrees with the reference on {case.name}: "
                    + describe(link, errors[link], ref[link], got[link], tol))
    return disagreeing_links(errors, tol)


def test_every_finding_has_a_case():
    names = {(c.name, c.engine) for c in CASES}
    orphans = [(f.robot, f.engine) for f in FINDINGS if f.engine != "fkref" and (f.robot, f.engine) not in names]
    assert not orphans, f"findings for cases that do not exist: {orphans}"


def assert_explained(case: Case, finding: Finding | None, status: str, links=(), message: str = "") -> None:
    """The one matcher (adapters.findings.match_finding) the corpus and check use too."""
    if finding is None:
        assert status == "agree", f"{case.engine} on {case.name}: unexpected {status}: {message} {sorted(links)}"
        return
    version = adapters.get_engine(case.engine).version()
    match, detail = match_finding(finding, status, links, message, version)
    assert match == "explained", f"{case.engine} on {case.name}: {match}: {detail} ({finding.summary})"


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_engine_matches_reference(case: Case):
    model = engine_model(case)
    finding = finding_for(case.engine, case.name)
    if isinstance(model, tuple):
        status, message = model
        if status == "unavailable":
            pytest.skip(message)
        assert_explained(case, finding, status, message=message)
        return
    assert finding is None or finding.status == "disagree", f"{case.engine} on {case.name} now loads: {finding}"
    assert not model.missing_links, f"{case.engine} on {case.name} lacks links: {model.missing_links}"
    robot = reference(case.name)

    q, batch = poses_for(robot, RANDOM_POSES, seed=0)  # the runner's batch: edge cases, then random
    disagreeing = check_poses(case, model, q, batch, finding)
    assert_explained(case, finding, "disagree" if disagreeing else "agree", disagreeing)

    @given(st.lists(configurations(robot), min_size=1, max_size=4))
    def search(configs):
        check_poses(case, model, as_batch(configs), len(configs), finding)

    search()


# What each engine's random models leave out, and why: each is a known finding above
# (or a feature the engine lacks), which the registry's edge cases assert strictly.
_BASIC = (JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS)
RANDOM_MODELS = {
    # JointModelPlanar ignores the axis (edge/planar_tilted); a mimic of a continuous
    # joint wraps the master's angle (edge/mimic_continuous).
    "pinocchio": dict(joint_types=_BASIC + (JointType.FLOATING,), mimic_of_continuous=False),
    # free joints only at the top of the tree (edge/floating_inside).
    "mujoco": dict(joint_types=_BASIC + (JointType.PLANAR,)),
    # no planar or floating joints; a missing axis is +z there (edge/axes).
    "pytorch-kinematics": dict(joint_types=_BASIC, missing_axes=False),
    # floating and planar values ignored, prismatic axes not normalized, mimic chains
    # not followed (edge/floating_inside, edge/planar_tilted, edge/axes, edge/mimic_chain).
    "yourdfpy": dict(joint_types=_BASIC, non_unit_axes=False, mimic_chains=False),
}


def test_random_models_cover_every_engine():
    assert set(RANDOM_MODELS) == set(adapters.ENGINES)


@pytest.mark.parametrize("engine_name", list(adapters.ENGINES))
def test_random_models_match_reference(engine_name):
    try:
        engine = adapters.get_engine(engine_name)
    except adapters.EngineUnavailable as exc:
        pytest.skip(str(exc))
    tol = tolerance_for(engine_name)

    @given(data=st.data())
    def search(data):
        generated = data.draw(urdf_models(max_links=6, **RANDOM_MODELS[engine_name]))
        robot = generated.robot
        try:
            model = engine.load(robot, generated.urdf)
        except (adapters.LoadFailed, adapters.Unsupported) as exc:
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

    search()
