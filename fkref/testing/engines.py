"""fkref in a robot-description repository's own tests.

    from fkref.testing import assert_engines_agree

    def test_my_robot():
        assert_engines_agree("urdf/my_robot.urdf", engines=["pinocchio", "mujoco"])

`assert_engines_agree` runs ``fkref check`` on the model (a file or a folder of them) and
raises `AssertionError` whose message is the check's verdict when anything fails. The
pytest plugin (`fkref.testing.plugin`, registered on install) makes one such test per
model file from the ``fkref_models`` ini option.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
from collections.abc import Sequence

__all__ = ["assert_engines_agree"]

_PROGRESS = re.compile(r"fkref: (\d+/\d+ results|wrote )")  # stderr lines that are not errors


def _check_argv(path: str, engines: Sequence[str] | None, poses: int, seed: int, quantities: Sequence[str] | None,
                floating_base: bool, strict: bool) -> list[str]:
    argv = ["check", path, "--poses", str(poses), "--seed", str(seed)]
    if engines is not None:
        argv += ["--engines", ",".join(engines)]
    if quantities is not None:
        argv += ["--quantities", ",".join(quantities)]
    if floating_base:
        argv.append("--floating-base")
    if strict:
        argv.append("--strict")
    return argv


def _message(path: str, code: int, out: str, err: str) -> str:
    """What the check said: its verdict and worst entries (one model), its summary
    table (several), or the one-line error (bad input)."""
    lines = out.splitlines()
    if any(line.startswith("Verdict: ") for line in lines):  # one model
        verdict = next(line for line in lines if line.startswith("Verdict: "))
        start = next((i for i, line in enumerate(lines) if line.startswith("Worst entries")), None)
        worst = []
        if start is not None:
            worst = [line for line in lines[start + 1:] if line.startswith("  ")]
        return "\n".join([f"fkref check {path}: {verdict[len('Verdict: '):]}", *worst])
    table = [line for line in lines if line.strip() and not line.startswith("fkref check FILE")]
    errors = [line for line in err.splitlines() if line and not _PROGRESS.match(line)]
    return "\n".join([f"fkref check {path} failed (exit status {code})", *errors, *table])


def assert_engines_agree(
    path: str | os.PathLike[str],
    engines: Sequence[str] | None = None,
    poses: int = 256,
    *,
    seed: int = 0,
    quantities: Sequence[str] | None = None,
    floating_base: bool = False,
    strict: bool = False,
) -> None:
    """Every engine (``engines``: names as ``fkref engines`` lists them; default every
    installed one) agrees with the reference on the model at ``path`` (a URDF, xacro,
    MJCF or SDFormat file, or a folder of them) over ``poses`` random poses and the edge
    cases, for every quantity (or ``quantities``: ``"fk"``, ``"jacobian"``, ``"com"``).

    Passes exactly when ``fkref check`` exits 0: an engine that disagrees, fails to load
    the model or crashes, a model that cannot be read, and (``strict``) lint warnings
    raise `AssertionError` with the check's verdict as its message. An engine that does
    not support the model is not a failure, as in ``fkref check``.
    """
    from fkref.cli import main

    where = os.fspath(path)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(_check_argv(where, engines, poses, seed, quantities, floating_base, strict))
    if code != 0:
        raise AssertionError(_message(where, code, out.getvalue(), err.getvalue()))
