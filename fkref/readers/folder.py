"""The model files a folder holds, for ``fkref check DIR`` (and `fkref.testing`): every
URDF, xacro, MJCF and SDFormat file under it, told by suffix and root element, and every
other file of those suffixes named with the reason it is not checked.

A robot-description repository keeps more than models: ``package.xml``, launch files,
meshes, and parts other files include (xacro macros, MJCF ``<include>`` fragments).
Those are left out, each named: an ``.xml`` file counts only with a ``<mujoco>`` root; a
file that a real include element of another model resolves to (``<include file=...>``,
``<xacro:include filename=...>``, relative to the including file, or through ``$(find
pkg)`` to a package of the folder) is part of that model; ``exclude`` globs leave out
the rest. An include in a comment, or one naming a file elsewhere, excludes nothing.
Hidden folders (``.git``, ``.venv``, ``.tox``: a virtual environment holds other
packages' models) are not searched. A file that cannot be read (a symbolic link whose
target is gone) is still a model: checking it fails as it does given alone.

`keep_changed` (``fkref check DIR --changed-since REV``) leaves out, each named "not
changed since REV", the models whose own file and every file their reading opens
(`fkref.readers.includes`) are the same as in that revision (`fkref.readers.revision`);
a model whose files cannot all be told is kept.
"""

from __future__ import annotations

import contextlib
import fnmatch
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from fkref.errors import FkrefError
from fkref.readers.bounds import read_bounded
from fkref.readers.formats import FIRST_ELEMENT
from fkref.readers.includes import files_read
from fkref.readers.xml import decode_xml

if TYPE_CHECKING:
    from fkref.readers.revision import ChangedFiles

__all__ = ["MODEL_SUFFIXES", "FolderScan", "scan_folder", "model_files", "keep_changed"]

# Suffixes of model files; an ".xml" file only with a <mujoco> root (MJCF), since ROS
# packages hold many other XML files. A file of the others is always a model: if it is
# not a good one, its reader says so.
MODEL_SUFFIXES = (".urdf", ".xacro", ".sdf", ".mjcf", ".xml")
_HEAD_BYTES = 1 << 16  # the root element is usually within this; a longer prolog reads on
_PROLOG_BYTES = 1 << 24  # ...up to this (a prolog of 16 MiB is no model's)
_FIND = re.compile(r"\$\(find ([^)\s]+)\)")


@dataclass
class FolderScan:
    """``models``: the model files to check (sorted); ``left_out``: every other file of a
    model suffix, with the reason it is not one (path -> one line); ``unknown``: the
    models `keep_changed` kept because what they read cannot all be told (path -> why)."""

    models: list[Path] = field(default_factory=list)
    left_out: dict[Path, str] = field(default_factory=dict)
    unknown: dict[Path, str] = field(default_factory=dict)


def _root(path: Path) -> str | None:
    """The root element's local name, or None if there is none to find (undecodable,
    not XML, no element in the first 16 MiB)."""
    try:
        with path.open("rb") as f:
            data = f.read(_HEAD_BYTES)
            while True:
                try:
                    match = FIRST_ELEMENT.match(decode_xml(data, str(path)).text)
                except FkrefError:  # undecodable, or cut inside a character: read on
                    match = None
                if match is not None or len(data) >= _PROLOG_BYTES:
                    break
                more = f.read(len(data))
                if not more:
                    break
                data += more
    except OSError:
        return None
    return match.group(1).rsplit(":", 1)[-1] if match else None


def _packages(folder: Path) -> dict[str, Path]:
    """Package name -> folder, for each ``package.xml`` under ``folder`` ($(find pkg))."""
    found: dict[str, Path] = {}
    for manifest in folder.rglob("package.xml"):
        try:
            name = ET.parse(manifest).getroot().findtext("name")
        except (ET.ParseError, OSError):
            continue
        if name and name.strip():
            found.setdefault(name.strip(), manifest.parent)
    return found


def _includes(path: Path, packages: dict[str, Path]) -> list[Path]:
    """The files ``path``'s include elements name, resolved; a target that cannot be
    resolved (a xacro property, an unknown package) is skipped."""
    try:
        root = ET.fromstring(decode_xml(read_bounded(path, str(path)), str(path)).text)  # as the readers decode
    except (ET.ParseError, OSError, ValueError, FkrefError):
        return []  # not well-formed: checked on its own, its reader names the problem
    targets = []
    for element in root.iter():
        if not isinstance(element.tag, str) or element.tag.rsplit("}", 1)[-1] != "include":
            continue
        target = element.get("file") or element.get("filename")
        if not target:
            continue
        target = target.replace("$(dirname)", str(path.parent)).replace("\\", "/")
        match = _FIND.match(target)
        if match:
            if match.group(1) not in packages:
                continue
            target = os.path.abspath(packages[match.group(1)]) + target[match.end():]  # not relative to path
        if "$" in target:
            continue
        resolved = Path(target) if os.path.isabs(target) else path.parent / target
        targets.append(resolved)
    return targets


def _identity(path: Path) -> tuple[int, int]:
    """What a file is on disk (device, inode): the same for every name of it."""
    info = os.stat(path)
    return info.st_dev, info.st_ino


def scan_folder(folder: Path, exclude: Sequence[str] = ()) -> FolderScan:
    """Every model file under ``folder`` (recursively, sorted), and every other file of a
    model suffix with why it is not one. ``exclude``: globs matched against the path
    relative to ``folder`` and against the file's name."""
    scan = FolderScan()
    candidates = []
    for path in sorted(p for p in folder.rglob("*") if (p.is_file() or p.is_symlink()) and not p.is_dir()
                       and not any(part.startswith(".") for part in p.relative_to(folder).parts[:-1])):
        suffix = path.suffix.lower()
        if suffix not in MODEL_SUFFIXES:
            continue
        relative = path.relative_to(folder).as_posix()
        glob = next((g for g in exclude if fnmatch.fnmatchcase(relative, g) or fnmatch.fnmatchcase(path.name, g)), None)
        if glob is not None:
            scan.left_out[path] = f"excluded by --exclude {glob}"
            continue
        if suffix == ".xml" and path.exists():
            root = _root(path)
            if root != "mujoco":
                scan.left_out[path] = (f"an .xml file whose root element is <{root}>, not <mujoco>" if root
                                       else "an .xml file with no XML root element")
                continue
        candidates.append(path)
    packages = _packages(folder)
    parts: dict[Path, Path] = {}  # part -> the model that includes it
    found = candidates + list(scan.left_out)  # a part is named as one, whatever its root
    by_file: dict[tuple[int, int], Path] = {}  # each found file by what it is on disk (a link is its file)
    for path in found:
        with contextlib.suppress(OSError):
            by_file.setdefault(_identity(path), path)
    for path in candidates:
        for target in _includes(path, packages):
            try:
                other = by_file.get(_identity(target))
            except OSError:
                continue  # an include of a file that is not there: its model's reader says so
            if other is not None and other != path and other not in parts:
                parts[other] = path
    for path in found:
        if path in parts and not scan.left_out.get(path, "").startswith("excluded"):
            scan.left_out[path] = f"included by {parts[path]} (a part of that model)"
        elif path not in scan.left_out:
            scan.models.append(path)
    scan.left_out = dict(sorted(scan.left_out.items()))
    return scan


def model_files(folder: Path, exclude: Sequence[str] = ()) -> list[Path]:
    """Every model file under ``folder`` (recursively, sorted), without the parts other
    files include (`scan_folder` also names what it leaves out)."""
    return scan_folder(folder, exclude).models


def keep_changed(scan: FolderScan, changed: ChangedFiles, xacro_args: Mapping[str, str] | None = None,
                 package_paths: Mapping[str, str | os.PathLike[str]] | None = None) -> FolderScan:
    """``scan`` with each model none of whose files (its own, and every file its reading
    opens, with the run's ``xacro_args`` and ``package_paths``) changed since
    ``changed.rev`` moved to ``left_out``: "not changed since REV". A model whose files
    cannot all be told stays, named in ``unknown``."""
    out = FolderScan(left_out=dict(scan.left_out), unknown=dict(scan.unknown))
    for model in scan.models:
        read = files_read(model, xacro_args, package_paths)
        if any(changed.touches(path) for path in read.files):
            out.models.append(model)
        elif read.unknown:
            out.models.append(model)  # erring on the side of checking
            out.unknown[model] = read.unknown
        else:
            out.left_out[model] = f"not changed since {changed.rev} (nor any file it includes)"
    out.left_out = dict(sorted(out.left_out.items()))
    return out
