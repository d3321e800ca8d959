"""pytest plugin: one test per robot model, for a robot-description repository.

Registered on install (entry point ``pytest11``); it does nothing unless the ini file
names models::

    [pytest]                       # or [tool.pytest.ini_options] in pyproject.toml
    fkref_models = urdf/*.urdf mjcf/*.xml
    fkref_engines = pinocchio mujoco   # default: every installed engine
    fkref_poses = 256

Every file pytest visits whose path (relative to the rootdir) matches one of the
``fkref_models`` patterns becomes a test item ``PATH::fkref``, which runs
`fkref.testing.assert_engines_agree` on it: it fails with the check's verdict.
"""

from __future__ import annotations

from fnmatch import fnmatch
from pathlib import Path
from typing import Any

import pytest

GOLDEN_SUFFIX = ".golden.json"  # a model's golden file, beside it: panda.urdf.golden.json


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addini("fkref_models", "robot model files to check with fkref (glob patterns, relative to the rootdir)",
                  type="args", default=[])
    parser.addini("fkref_engines", "engines fkref checks the models against (default: every installed one)",
                  type="args", default=[])
    parser.addini("fkref_poses", "random poses per engine, on top of 5 edge cases", default="256")


def pytest_configure(config: pytest.Config) -> None:
    """Refuse a bad ``fkref_poses`` or ``fkref_engines`` once, as a usage error (pytest
    exits 4), rather than in every test."""
    if config.getini("fkref_models"):
        _poses(config)
        _check_engines(config)
        _check_patterns(config)


def _where(config: pytest.Config) -> str:
    return str(config.inipath or "pytest's options")  # the ini file, or -o fkref_...=... without one


def _poses(config: pytest.Config) -> int:
    from fkref.harness.runner import MAX_POSES

    raw = config.getini("fkref_poses")
    text = str(raw).strip()
    poses = int(text) if text.isascii() and text.isdigit() else -1  # the command line's --poses: digits only
    if not 1 <= poses <= MAX_POSES:
        raise pytest.UsageError(f"{_where(config)}: fkref_poses = {raw!r}: expected a whole number of random poses "
                                f"per engine, 1 to {MAX_POSES} (default 256), as fkref check --poses")
    return poses


def _check_patterns(config: pytest.Config) -> None:
    """A pattern that matches no file under the rootdir is a typo, not a pass: one usage
    error naming it (hidden folders, such as .git and .venv, are not searched)."""
    import os

    patterns = list(config.getini("fkref_models"))
    root = config.rootpath
    unmatched = set(patterns)
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if not d.startswith(".") and d != "__pycache__"]
        for name in files:
            relative = Path(folder, name).relative_to(root).as_posix()
            unmatched -= {p for p in unmatched if fnmatch(relative, p)}
        if not unmatched:
            return
    shown = ", ".join(repr(p) for p in patterns if p in unmatched)
    raise pytest.UsageError(f"{_where(config)}: fkref_models: {shown} match{'es' if len(unmatched) == 1 else ''} no "
                            f"file under {root} (patterns are relative to the rootdir)")


def _check_engines(config: pytest.Config) -> None:
    from fkref.check import CheckOptions, OptionError

    engines = config.getini("fkref_engines") or None
    try:
        CheckOptions.resolve(engines)
    except OptionError as exc:
        raise pytest.UsageError(f"{_where(config)}: fkref_engines: {str(exc).removeprefix('fkref: ').removeprefix('--engines: ')}") from None


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> pytest.Collector | None:
    patterns = parent.config.getini("fkref_models")
    if not patterns:
        return None
    relative = file_path.relative_to(parent.config.rootpath).as_posix() if file_path.is_relative_to(
        parent.config.rootpath) else file_path.as_posix()
    if any(fnmatch(relative, pattern) for pattern in patterns):
        return ModelFile.from_parent(parent, path=file_path)
    return None


class ModelFile(pytest.File):
    """A robot model file: one test, ``fkref``."""

    def collect(self) -> list[pytest.Item]:
        return [ModelCheck.from_parent(self, name="fkref")]


class ModelCheck(pytest.Item):
    """Every engine agrees with fkref's reference on this model."""

    def runtest(self) -> None:
        from fkref.testing.engines import assert_engines_agree

        config = self.config
        from fkref.project import find_project

        engines = config.getini("fkref_engines") or None
        poses = _poses(config)
        # The project's fkref.toml (its accepted engine behaviours), as fkref check finds it,
        # and the model's golden file beside it (MODEL.golden.json, fkref snapshot), if any.
        golden = self.path.with_name(self.path.name + GOLDEN_SUFFIX)
        assert_engines_agree(self.path, engines=engines, poses=poses, project=find_project(self.path.parent),
                             against=golden if golden.is_file() else None)

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException], style: Any = None) -> str:
        if isinstance(excinfo.value, AssertionError):
            return str(excinfo.value)  # the verdict, not a traceback into fkref
        return str(super().repr_failure(excinfo))

    def reportinfo(self) -> tuple[Path, int | None, str]:
        return self.path, None, f"fkref check {self.path.name}"
