"""A project's settings for ``fkref check``: ``fkref.toml`` in the working folder or the
nearest folder above it (up to a repository's root), or ``--config FILE``.

    # fkref.toml
    [check]
    engines = ["pinocchio", "mujoco", "pytransform3d"]   # as --engines (default: every installed one)
    poses = 64                                           # as --poses
    strict = true                                        # as --strict
    package_paths = { arm_description = "arm_description" }  # as --package-path NAME=DIR (relative to this file)

    [[accept]]                       # a known engine behaviour this project lives with
    engine = "pytransform3d"
    rule = "CLIPS_TO_LIMITS"         # a rule of that engine (fkref engines lists them in docs/engines.md)
    reason = "our controllers never command outside the limits"   # required: it is printed
    models = ["urdf/*.urdf"]         # optional: globs relative to this file's folder (default: every model)

An accepted rule's explained results pass even under ``strict``, and the verdict says
why, with the reason. The command line's options win over ``[check]``. Anything else in
the file (an unknown key, an engine or rule that does not exist) is one line naming the
file and the entry, exit 2.
"""

from __future__ import annotations

import fnmatch
import os
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fkref.errors import FkrefError, format_choices

__all__ = ["PROJECT_FILE", "Accept", "Project", "ProjectError", "find_project", "load_project"]

PROJECT_FILE = "fkref.toml"
_CHECK_KEYS = {"engines": list, "poses": int, "strict": bool, "package_paths": dict}
_ACCEPT_KEYS = {"engine", "rule", "reason", "models"}


class ProjectError(FkrefError):
    """A project file fkref cannot use (one line)."""


@dataclass(frozen=True)
class Accept:
    engine: str
    rule: str
    reason: str
    models: tuple[str, ...] = ()  # globs, relative to `root`; empty: every model
    root: Path = Path(".")

    def covers(self, engine: str, rules: Sequence[str], model: str) -> bool:
        """Whether this entry accepts ``engine``'s ``rules`` (every one of them) on ``model``."""
        if engine != self.engine or not rules or any(r != self.rule for r in rules):
            return False
        if not self.models:
            return True
        try:
            relative = Path(os.path.abspath(model)).relative_to(self.root.resolve()).as_posix()
        except ValueError:
            relative = Path(model).as_posix()
        return any(fnmatch.fnmatchcase(relative, g) or fnmatch.fnmatchcase(Path(model).name, g) for g in self.models)


@dataclass(frozen=True)
class Project:
    path: Path | None = None
    engines: tuple[str, ...] | None = None
    poses: int | None = None
    strict: bool | None = None
    accepts: tuple[Accept, ...] = field(default_factory=tuple)
    # $(find NAME) and package://NAME -> an absolute folder (`[check] package_paths`).
    package_paths: Mapping[str, str] = field(default_factory=dict)

    def accepted(self, engine: str, rules: Sequence[str], model: str) -> Accept | None:
        return next((a for a in self.accepts if a.covers(engine, rules, model)), None)


def find_project(start: Path | None = None) -> Path | None:
    """``fkref.toml`` in ``start`` (default: the working folder) or the nearest folder
    above it; the search stops at a repository's root (a folder with ``.git``)."""
    folder = (start or Path.cwd()).resolve()
    for candidate in (folder, *folder.parents):
        if (candidate / PROJECT_FILE).is_file():
            return candidate / PROJECT_FILE
        if (candidate / ".git").exists():
            return None
    return None


def _toml(path: Path) -> dict[str, Any]:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - Python 3.10
        import tomli as tomllib
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ProjectError(f"{path}: cannot read: {exc.strerror or exc}") from None
    except (ValueError, UnicodeDecodeError) as exc:
        raise ProjectError(f"{path}: not TOML: {exc}") from None


def load_project(path: Path) -> Project:
    """The settings of the project file at ``path``; `ProjectError` names what is wrong."""
    from fkref.engines import registry

    data = _toml(path)
    unknown = set(data) - {"check", "accept"}
    if unknown:
        raise ProjectError(f"{path}: unknown table {sorted(unknown)[0]!r} (known: 'check', 'accept')")
    check: Mapping[str, Any] = data.get("check", {})
    if not isinstance(check, Mapping):
        raise ProjectError(f"{path}: [check] must be a table")
    for key, value in check.items():
        kind = _CHECK_KEYS.get(key)
        if kind is None:
            raise ProjectError(f"{path}: [check] {key}: unknown key ({format_choices(key, _CHECK_KEYS)})")
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise ProjectError(f"{path}: [check] {key} = {value!r}: expected {kind.__name__}")
    engines = check.get("engines")
    for name in engines or ():
        if name not in registry.ENGINES:
            raise ProjectError(f"{path}: [check] engines: unknown engine {name!r} "
                               f"({format_choices(str(name), registry.ENGINES)})")
    poses = check.get("poses")
    if poses is not None and not 1 <= poses <= 100_000:
        raise ProjectError(f"{path}: [check] poses = {poses}: expected 1 to 100000, as --poses")
    package_paths = {}
    for name, folder in check.get("package_paths", {}).items():
        if not isinstance(folder, str) or not folder.strip():
            raise ProjectError(f"{path}: [check] package_paths.{name} = {folder!r}: expected a folder (a string)")
        package_paths[str(name)] = os.path.normpath(os.path.join(path.parent.resolve(), folder))
    accepts = []
    entries = data.get("accept", [])
    if not isinstance(entries, list):
        raise ProjectError(f"{path}: accept must be an array of tables ([[accept]])")
    for i, entry in enumerate(entries, start=1):
        where = f"{path}: [[accept]] {i}"
        if not isinstance(entry, Mapping):
            raise ProjectError(f"{where}: must be a table")
        extra = set(entry) - _ACCEPT_KEYS
        if extra:
            raise ProjectError(f"{where}: unknown key {sorted(extra)[0]!r} (known: {', '.join(sorted(_ACCEPT_KEYS))})")
        missing = [k for k in ("engine", "rule", "reason") if not isinstance(entry.get(k), str) or not entry[k].strip()]
        if missing:
            raise ProjectError(f"{where}: {', '.join(missing)} required (a reason says why the project accepts it)")
        if entry["engine"] not in registry.ENGINES:
            raise ProjectError(f"{where}: unknown engine {entry['engine']!r} "
                               f"({format_choices(entry['engine'], registry.ENGINES)})")
        rules = [r.name for r in registry.get_engine(entry["engine"]).rules]
        if entry["rule"] not in rules:
            raise ProjectError(f"{where}: {entry['engine']} has no rule {entry['rule']!r} "
                               f"({format_choices(entry['rule'], rules) if rules else 'it has none'})")
        models = entry.get("models", [])
        if not isinstance(models, list) or not all(isinstance(g, str) for g in models):
            raise ProjectError(f"{where}: models must be a list of globs")
        accepts.append(Accept(entry["engine"], entry["rule"], entry["reason"].strip(), tuple(models), path.parent))
    return Project(path, tuple(engines) if engines is not None else None, poses, check.get("strict"), tuple(accepts),
                   package_paths)
