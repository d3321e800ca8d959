"""Engines that misbehave on purpose, to test that the harness survives them.

Used only by tests/test_harness.py, which registers them in adapters.ENGINES.
"""

from __future__ import annotations

import os
import signal
import time

from adapters.base import Engine


class SelfKillingEngine(Engine):
    """Its worker kills itself with SIGKILL while loading, as a segfaulting engine would die."""

    name = "self-killing"

    def version(self) -> str:
        return "0"

    def load(self, robot, urdf):
        os.kill(os.getpid(), signal.SIGKILL)


class HangingEngine(Engine):
    """Never returns from load, as a deadlocked engine would."""

    name = "hanging"

    def version(self) -> str:
        return "0"

    def load(self, robot, urdf):
        time.sleep(3600)
