"""The test tiers, and Hypothesis's profiles.

Two tiers, as Drake sizes its tests ("small" unless a test says otherwise):

- the **fast tier**, ``python -m pytest`` (the README's test command, what CI runs):
  every module's unit and property tests, the readers' tests without engines, and a
  sample of the engine matrix; a test whose call takes longer than `FAST_LIMIT_S`
  fails unless it is marked ``slow`` (it stays in the fast tier, and says so);
- the **full tier**, ``python -m pytest --full`` (or ``FKREF_TIER=full``;
  ``.ci/full`` runs it): the fast tier plus every test marked ``full`` (every robot x
  engine of the conformance suite, the engine server, the slowest process tests), with
  Hypothesis's ``full`` profile.

Choose a Hypothesis profile with ``FKREF_PROFILE=ci|full|thorough|dev``. A failure prints the
shrunk example and a ``@reproduce_failure`` line; with the ci profile (derandomized)
re-running the same test reproduces it.

Every process a test starts (fkref's command line, engine workers, the engine server,
Dask workers) imports this checkout's fkref: the checkout is put first on PYTHONPATH,
so a second working copy does not test the code of the one installed in development
mode. Every test runs in a temporary working folder (engines such as MuJoCo write logs into
the working folder: nothing but caches is written into the repository), and Ctrl-C
stops the suite even when a test runs fkref's command line in-process (whose own
SIGINT handler would otherwise turn it into exit status 130 and let the suite go on).
"""

from __future__ import annotations

import os
import signal

import pytest
from hypothesis import HealthCheck, settings

# A fast-tier test's call phase (not its fixtures) above this fails unless marked
# ``slow`` ("every test is small unless it says otherwise"): a few seconds is what one
# test of a 5-minute suite on 2 cores may take; the slowest unmarked ones take under 2.7 s
# here, room for a busy machine. Engines are imported when their test modules are
# collected, and numba's kernels compile in a session fixture: neither counts.
FAST_LIMIT_S = float(os.environ.get("FKREF_FAST_LIMIT_S", "5"))  # the variable: tests/test_tiers.py's own

_CHECKOUT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
os.environ["PYTHONPATH"] = os.pathsep.join([_CHECKOUT, *[p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep)
                                                          if p and p != _CHECKOUT]])


def _profile(name: str, max_examples: int, derandomize: bool) -> None:
    settings.register_profile(
        name,
        max_examples=max_examples,
        derandomize=derandomize,  # then re-running the same test reproduces a failure
        deadline=None,  # first calls import engines and build models: no per-example deadline
        print_blob=True,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    )


_profile("ci", 40, derandomize=True)  # the fast tier's
# The full tier's: five times the ci profile's examples, randomized, over every robot x
# engine case (thorough's 1 000 would make that sweep take days on 2 cores).
_profile("full", 200, derandomize=False)
_profile("thorough", 1000, derandomize=False)
settings.register_profile("dev", max_examples=10, deadline=None, print_blob=True)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--full", action="store_true", default=os.environ.get("FKREF_TIER") == "full",
                     help="run the full tier: every robot x engine, the engine server, the slowest process tests, "
                          "Hypothesis's full profile (also FKREF_TIER=full)")


def full_tier(config: pytest.Config) -> bool:
    return bool(config.getoption("--full"))


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "full: in the full tier only (pytest --full): slow, or a sweep the corpus run "
                                       "already makes")
    config.addinivalue_line("markers", f"slow(reason): in the fast tier, allowed a call over {FAST_LIMIT_S:g} s")
    default = "full" if full_tier(config) else "ci"
    settings.load_profile(os.environ.get("FKREF_PROFILE", default))


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if full_tier(config):
        return
    fast: list[pytest.Item] = []
    full: list[pytest.Item] = []
    for item in items:
        (full if item.get_closest_marker("full") else fast).append(item)
    if full:
        config.hook.pytest_deselected(items=full)
        items[:] = fast


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo):
    report = yield
    if (report.when == "call" and report.passed and not full_tier(item.config)
            and report.duration > FAST_LIMIT_S and item.get_closest_marker("slow") is None
            and item.get_closest_marker("full") is None):
        report.outcome = "failed"
        report.longrepr = (f"{item.nodeid} took {report.duration:.1f} s, over the fast tier's {FAST_LIMIT_S:g} s: "
                           "make it faster, or mark it pytest.mark.slow(reason=...) or pytest.mark.full "
                           "(tests/conftest.py)")
    return report


_interrupted = False


@pytest.fixture(autouse=True, scope="session")
def _stop_on_ctrl_c():
    """Any SIGINT handler a test installs (fkref's command line in-process) also marks
    the run interrupted, so the suite stops after that test instead of going on."""
    real_signal = signal.signal

    def watching(signum, handler):
        if signum == signal.SIGINT and callable(handler):
            inner = handler

            def handler(signum, frame):  # the wrapped handler
                global _interrupted
                _interrupted = True
                return inner(signum, frame)
        return real_signal(signum, handler)

    signal.signal = watching
    yield
    signal.signal = real_signal


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    if _interrupted:
        raise KeyboardInterrupt


@pytest.fixture(autouse=True, scope="session")
def _compiled_kernels():
    """numba compiles fkref's kernels on their first use in an install (seconds each,
    then its disk cache): here, before the first test's call, not inside it, where the
    fast tier's time limit would count it."""
    from fkref.harness import warm
    from fkref.kinematics import threads

    warm.warm_up()
    before = threads.PARALLEL_MIN_WORK
    threads.PARALLEL_MIN_WORK = 0  # the parallel kernels too
    try:
        warm.warm_up()
    finally:
        threads.PARALLEL_MIN_WORK = before


@pytest.fixture(autouse=True, scope="session")
def _working_folder(tmp_path_factory: pytest.TempPathFactory):
    """Every process a test starts (fkref's command line, engine workers, the engine server,
Dask workers) imports this checkout's fkref: the checkout is put first on PYTHONPATH,
so a second working copy does not test the code of the one installed in development
mode. Every test runs in a temporary working folder: what engines write there (MuJoCo's
    MUJOCO_LOG.TXT) never lands in the repository."""
    before = os.getcwd()
    os.chdir(tmp_path_factory.mktemp("cwd"))
    yield
    os.chdir(before)


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    """Run the ``fkref`` command line in-process: (exit status, stdout, stderr)."""
    from fkref.cli.main import main

    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def test_engines(monkeypatch):
    """The misbehaving engines of tests/crashing_engine.py, registered for one test."""
    from fkref.engines import registry
    from tests.crashing_engine import TEST_ENGINES

    for name, entry in TEST_ENGINES.items():
        monkeypatch.setitem(registry.ENGINES, name, entry)
