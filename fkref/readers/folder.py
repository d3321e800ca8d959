"""The model files a folder holds, for ``fkref check DIR`` (and `fkref.testing`): every
URDF, xacro, MJCF and SDFormat file under it, told by suffix and root element.

A robot-description repository keeps more than models: ``package.xml``, launch files,
meshes, and parts other files include (xacro macros, MJCF ``<include>`` fragments).
Those are left out: an ``.xml`` file counts only with a ``<mujoco>`` root; a file that
another of the folder's models includes by name (``<include file=...>``,
``<xacro:include filename=...>``) is part of that model, not one of its own. Hidden
folders (``.git``, ``.venv``, ``.tox``: a virtual environment holds other packages'
models) are not searched.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from pathlib import Path

from fkref.readers.formats import FIRST_ELEMENT

__all__ = ["MODEL_SUFFIXES", "model_files"]

# Suffixes of model files; an ".xml" file only with a <mujoco> root (MJCF), since ROS
# packages hold many other XML files. A file of the others is always a model: if it is
# not a good one, its reader says so.
MODEL_SUFFIXES = (".urdf", ".xacro", ".sdf", ".mjcf", ".xml")
# What an include names: MJCF's <include file=...>, xacro's <xacro:include filename=...>.
_INCLUDE = re.compile(r"<(?:[\w.-]+:)?include\b[^>]*?\bfile(?:name)?\s*=\s*[\"']([^\"']+)[\"']", re.S)
_HEAD_BYTES = 4096  # enough to reach the root element past a licence comment


def _root(path: Path) -> str | None:
    with path.open("rb") as f:
        head = f.read(_HEAD_BYTES).decode("utf-8", errors="replace")
    match = FIRST_ELEMENT.match(head)
    return match.group(1).rsplit(":", 1)[-1] if match else None


def _included_names(paths: Iterable[Path]) -> set[str]:
    names: set[str] = set()
    for path in paths:
        text = path.read_text(encoding="utf-8", errors="replace")
        names.update(Path(target.replace("\\", "/")).name for target in _INCLUDE.findall(text))
    return names


def model_files(folder: Path) -> list[Path]:
    """Every model file under ``folder`` (recursively, sorted), without the parts other
    files include."""
    candidates = []
    for path in sorted(p for p in folder.rglob("*") if p.is_file()
                       and not any(part.startswith(".") for part in p.relative_to(folder).parts[:-1])):
        suffix = path.suffix.lower()
        if suffix in MODEL_SUFFIXES and (suffix != ".xml" or _root(path) == "mujoco"):
            candidates.append(path)
    included = _included_names(candidates)
    return [p for p in candidates if p.name not in included]
