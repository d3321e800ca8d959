"""Hypothesis profiles. Default "ci": deterministic and quick enough for CI on 2 cores.

Choose another with ``pytest --hypothesis-profile=thorough`` or ``FKREF_PROFILE=thorough``.
A failure prints the shrunk example and a ``@reproduce_failure`` line; with the ci
profile (derandomized) simply re-running the same test reproduces it.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "ci",
    max_examples=40,
    derandomize=True,
    deadline=None,  # first calls import engines and build models: no per-example deadline
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.register_profile(
    "thorough",
    max_examples=1000,
    derandomize=False,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.register_profile("dev", max_examples=10, deadline=None, print_blob=True)
settings.load_profile(os.environ.get("FKREF_PROFILE", "ci"))


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    """Run the ``fkref`` command line in-process: (exit status, stdout, stderr)."""
    from fkref.cli import main

    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def test_engines(monkeypatch):
    """The misbehaving engines of tests/crashing_engine.py, registered for one test."""
    from fkref import adapters
    from tests.crashing_engine import TEST_ENGINES

    for name, entry in TEST_ENGINES.items():
        monkeypatch.setitem(adapters.ENGINES, name, entry)
