"""fkref in a robot-description repository's own tests.

    from fkref.testing import assert_engines_agree

    def test_my_robot():
        assert_engines_agree("urdf/my_robot.urdf", engines=["pinocchio", "mujoco"])

`assert_engines_agree` runs the check pipeline of ``fkref check`` (`fkref.check`) on the model
(a file or a folder of them) and raises `AssertionError` whose message is the check's
verdict when anything fails. The
pytest plugin (`fkref.testing.plugin`, registered on install) makes one such test per
model file from the ``fkref_models`` ini option.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from fkref.check import CheckOptions, check_model, check_models, failed, model_paths, verdict, worst_entries
from fkref.errors import FkrefError
from fkref.project import load_project

__all__ = ["assert_engines_agree"]


def assert_engines_agree(
    path: str | os.PathLike[str],
    engines: Sequence[str] | None = None,
    poses: int = 256,
    *,
    seed: int = 0,
    quantities: Sequence[str] | None = None,
    floating_base: bool = False,
    strict: bool = False,
    exclude: Sequence[str] = (),
    project: str | os.PathLike[str] | None = None,
    against: str | os.PathLike[str] | None = None,
) -> None:
    """Every engine (``engines``: names as ``fkref engines`` lists them; default every
    installed one) agrees with the reference on the model at ``path`` (a URDF, xacro,
    MJCF or SDFormat file, or a folder of them) over ``poses`` random poses and the edge
    cases, for every quantity (or ``quantities``: ``"fk"``, ``"jacobian"``, ``"com"``).

    Passes exactly when ``fkref check`` exits 0: an engine that disagrees, fails to load
    the model or crashes, a model that cannot be read, and (``strict``) lint warnings
    raise `AssertionError` with the check's verdict as its message. An engine that does
    not support the model is not a failure, as in ``fkref check``. In a folder, the files
    left out (parts other models include, ``.xml`` files that are not MJCF, ``exclude``
    globs, as ``fkref check DIR --exclude``) are named in the failure's message.
    ``project``: a project file (``fkref.toml``, `fkref.project`) whose ``[[accept]]``ed
    engine behaviours pass even under ``strict``, and whose ``strict`` and
    ``package_paths`` apply.
    ``against``: the model's golden file (``fkref snapshot``, `fkref.snapshot`): any
    difference from it fails too, named (one model only).
    """
    from fkref.harness.quantities import QUANTITIES
    from fkref.readers.source import read_source

    where = os.fspath(path)
    try:
        settings = load_project(Path(project)) if project is not None else None
        strict = strict or bool(settings and settings.strict)
        options = CheckOptions.resolve(engines, poses=poses, seed=seed, strict=strict, project=settings,
                                       quantities=tuple(quantities) if quantities is not None else QUANTITIES)
        if not Path(where).is_dir():
            packages = settings.package_paths if settings is not None else None
            checked = check_model(read_source(where, package_paths=packages), options, floating_base=floating_base)
            if failed(checked.report, strict):
                raise AssertionError("\n".join([f"fkref check {where}: {verdict(checked.report, options)}",
                                                 *worst_entries(checked.report)]))
            if against is not None:
                from fkref.snapshot import compare, read_snapshot, snapshot

                moved = compare(read_snapshot(Path(against)), snapshot(checked.robot, where))
                if moved:
                    raise AssertionError("\n".join([f"fkref check {where} --against {os.fspath(against)}: "
                                                     f"{len(moved)} difference(s) from the golden file",
                                                     *(f"  {d.text()}" for d in moved[:20])]))
            return
        found = model_paths([where], exclude)
        packages = settings.package_paths if settings is not None else None
        models = check_models(found.paths, options, floating_base=floating_base, left_out=found.left_out,
                              read=lambda p: (read_source(p, package_paths=packages), [p]))
    except FkrefError as exc:  # bad input: the one line ``fkref check`` would print
        raise AssertionError(f"fkref check {where} failed: {str(exc).splitlines()[0] if str(exc) else exc!r}") from None
    failing = [p for p in models.read if failed(models.model_report(p), strict)]  # each model as if alone
    if models.unreadable or failing or failed(models.report, strict):
        lines = [f"{p}: cannot be read: {why}" for p, why in models.unreadable.items()]
        lines += [f"{p}: {verdict(models.model_report(p), options)}" for p in failing]
        lines += [f"{p}: not checked: {why}" for p, why in models.left_out.items()]
        raise AssertionError("\n".join([f"fkref check {where} failed", *lines]))
