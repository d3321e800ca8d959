"""Engines that misbehave on purpose, to test that the harness survives them.

Used only by the harness tests, which register them in registry.ENGINES (`TEST_ENGINES`).
"""

from __future__ import annotations

import os
import signal
import time

import numpy as np

from fkref.engines.base import Engine, EngineModel, LoadFailed, Unsupported


class _TestEngine(Engine):
    module = __name__  # "installed" whenever the tests are
    distribution = "fkref"
    extra = "test"

    def version(self) -> str:
        return "0"


class SelfKillingEngine(_TestEngine):
    """Its worker kills itself with SIGKILL while loading, as a segfaulting engine would die."""

    name = "self-killing"

    def load(self, robot, source):
        os.kill(os.getpid(), signal.SIGKILL)


def _write_pid() -> None:
    pidfile = os.environ.get("FKREF_TEST_PIDFILE")
    if pidfile:
        with open(pidfile, "w") as f:
            f.write(str(os.getpid()))


class HangingEngine(_TestEngine):
    """Never returns from load (writing its pid to $FKREF_TEST_PIDFILE first), as a
    deadlocked engine would."""

    name = "hanging"

    def load(self, robot, source):
        _write_pid()
        time.sleep(3600)


class SpinningEngine(_TestEngine):
    """Computes forever at 100% CPU (writing its pid to $FKREF_TEST_PIDFILE first), as a
    runaway engine would: its worker must still die with the parent."""

    name = "spinning"

    def load(self, robot, source):
        _write_pid()
        while True:
            pass


class _IdentityModel(EngineModel):
    """Every link at the identity, or NaN: a wrong engine, for verdict tests."""

    fill: float = 0.0

    def link_poses(self, values, batch_size):
        T = np.broadcast_to(np.eye(4), (batch_size, 4, 4)).copy()
        if np.isnan(self.fill):
            T[:] = np.nan
        return {link: T.copy() for link in self.robot.link_names}


class NanEngine(_TestEngine):
    """Returns NaN for every pose: NaN must never agree."""

    name = "nan"

    def load(self, robot, source):
        model = _IdentityModel(robot)
        model.fill = float("nan")
        return model


class RefusingEngine(_TestEngine):
    """Fails to load every model, as an engine whose parser rejects a file does."""

    name = "refusing"

    def load(self, robot, source):
        raise LoadFailed("refusing engine: cannot load anything")


class UnsupportingEngine(_TestEngine):
    """Supports no model, as an engine lacking a joint type does."""

    name = "unsupporting"

    def load(self, robot, source):
        raise Unsupported("unsupporting engine: no joint type is supported")


class PartialEngine(_TestEngine):
    """Agrees exactly, but leaves one link out: a verdict needs every link compared."""

    name = "partial"

    def load(self, robot, source):
        return _ReferenceModel(robot, drop=robot.link_names[-1])


class _ReferenceModel(EngineModel):
    drop: str = ""

    def __init__(self, robot, drop=""):
        super().__init__(robot)
        self.drop = drop

    def link_poses(self, values, batch_size):
        q = {c.name: values[c.name][:, 0] if c.nq == 1 else values[c.name] for c in self.robot.coordinates}
        poses = self.robot.fk(q, batch_size=batch_size)
        return {link: poses[link] for link in self.robot.link_names if link != self.drop}


class ThreadsEngine(_TestEngine):
    """Says, as its load failure, how many threads its worker's compiled FK and torch use."""

    name = "threads"

    def load(self, robot, source):
        import numba

        try:
            import torch

            torch_threads = torch.get_num_threads()
        except ImportError:
            torch_threads = 0
        raise LoadFailed(f"numba={numba.get_num_threads()} torch={torch_threads}")


class EnvironmentEngine(_TestEngine):
    """Says, as its load failure, what its worker's environment and folder are: the
    caller's $TEST_ECHO_VALUE, and the run's temporary folder."""

    name = "environment"

    def load(self, robot, source):
        raise LoadFailed(f"echo={os.environ.get('TEST_ECHO_VALUE')} folder={os.path.basename(os.getcwd())[:14]}")


# Name -> (module, class), for tests that register them in registry.ENGINES.
TEST_ENGINES = {
    "self-killing": (__name__, "SelfKillingEngine"),
    "hanging": (__name__, "HangingEngine"),
    "spinning": (__name__, "SpinningEngine"),
    "nan": (__name__, "NanEngine"),
    "refusing": (__name__, "RefusingEngine"),
    "unsupporting": (__name__, "UnsupportingEngine"),
    "partial": (__name__, "PartialEngine"),
    "threads": (__name__, "ThreadsEngine"),
    "environment": (__name__, "EnvironmentEngine"),
}
