"""The test tiers themselves (tests/conftest.py): an unmarked slow test fails the fast
tier, ``full`` tests run only with ``--full``, and Ctrl-C stops the suite even while a
test runs fkref's command line in-process. Each runs pytest on a small suite of its own,
with this repository's conftest as a plugin."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
EDGE = REPO / "fkref" / "corpus" / "models"


def _suite(tmp_path: Path, body: str) -> Path:
    folder = tmp_path / "suite"
    folder.mkdir()
    (folder / "test_suite.py").write_text(body)
    return folder


def _pytest(folder: Path, *args: str, env: dict[str, str] | None = None) -> subprocess.Popen[str]:
    environ = {**os.environ, "PYTHONPATH": str(REPO), **(env or {})}
    environ.pop("FKREF_TIER", None)
    return subprocess.Popen([sys.executable, "-m", "pytest", "-p", "tests.conftest", "-p", "no:cacheprovider",
                             "-q", "--rootdir", str(folder), str(folder), *args],
                            cwd=REPO, env=environ, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


@pytest.mark.slow(reason="pytest in a subprocess")
def test_an_unmarked_slow_test_fails_the_fast_tier_and_a_marked_one_passes(tmp_path: Path) -> None:
    folder = _suite(tmp_path, """
import time
import pytest

def test_unmarked():
    time.sleep(0.8)

@pytest.mark.slow(reason="it says so")
def test_marked():
    time.sleep(0.8)
""")
    out, _ = _pytest(folder, env={"FKREF_FAST_LIMIT_S": "0.5"}).communicate(timeout=120)  # the limit, scaled down
    assert "1 failed, 1 passed" in out, out
    assert "test_unmarked took" in out and "mark it pytest.mark.slow" in out, out


@pytest.mark.slow(reason="pytest in a subprocess, twice")
def test_full_tests_run_only_in_the_full_tier(tmp_path: Path) -> None:
    folder = _suite(tmp_path, """
import pytest

def test_fast():
    pass

@pytest.mark.full
def test_sweep():
    pass
""")
    fast, _ = _pytest(folder).communicate(timeout=120)
    assert "1 passed, 1 deselected" in fast, fast
    full, _ = _pytest(folder, "--full").communicate(timeout=120)
    assert "2 passed" in full, full


@pytest.mark.slow(reason="a command in-process in a pytest subprocess, interrupted")
def test_ctrl_c_stops_the_suite_while_a_test_runs_a_command_in_process(tmp_path: Path) -> None:
    pidfile = tmp_path / "worker.pid"
    folder = _suite(tmp_path, f"""
from fkref.cli.main import main
from fkref.engines import registry
from tests.crashing_engine import TEST_ENGINES

def test_a_hanging_check():
    registry.ENGINES.update(TEST_ENGINES)
    main(["check", {str(EDGE / "joint_types.urdf")!r}, "--engines", "hanging", "--poses", "2", "--jobs", "1"])

def test_after_it():
    open({str(tmp_path / "ran")!r}, "w").close()
""")
    process = _pytest(folder, env={"FKREF_TEST_PIDFILE": str(pidfile)})
    deadline = time.monotonic() + 120
    while not (pidfile.exists() and pidfile.read_text()):
        assert time.monotonic() < deadline and process.poll() is None, "the hanging engine's worker never started"
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    out, _ = process.communicate(timeout=60)
    assert process.returncode == 2, out  # pytest's status for an interrupted session
    assert not (tmp_path / "ran").exists(), "the suite went on after Ctrl-C"
