"""The model formats fkref reads: one `Format` entry each, and how a file's format is told.

A file's format is its root element's (``<robot>`` URDF, ``<mujoco>`` MJCF, ``<sdf>``
SDFormat), read from the first element of its text; when no root element can be read
(not XML), its suffix; else URDF, whose parser then says what is wrong. xacro files are
URDF (``<robot>``), expanded first (`fkref.readers.xacro.expand`). Adding a format is an entry
here and its reader module.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import PurePath
from typing import TYPE_CHECKING

from fkref.errors import ModelError, format_choices

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["Format", "FORMATS", "detect_format", "get_format"]

# parse(data, name, base_dir) -> Robot; base_dir resolves the file's includes (None: stdin).
Parser = Callable[[bytes, str, "str | None"], "Robot"]


def _urdf(data: bytes, name: str, base_dir: str | None) -> Robot:
    from fkref.readers.meshes import mesh_resolver
    from fkref.readers.urdf.reader import parse_urdf

    # Meshes resolve from the model's directory (a file stands for it: packages are found near it).
    meshes = mesh_resolver(os.path.join(base_dir, os.path.basename(name))) if base_dir is not None else None
    return parse_urdf(data, source=name, meshes=meshes)


def _mjcf(data: bytes, name: str, base_dir: str | None) -> Robot:
    from fkref.readers.mjcf.reader import parse_mjcf

    return parse_mjcf(data, source=name, base_dir=base_dir)


# Where SDFormat's <include> looks for model:// URIs, as libsdformat and Gazebo do.
SDF_PATH_VARIABLES = ("SDF_PATH", "GZ_SIM_RESOURCE_PATH")


def sdf_search_paths() -> tuple[str, ...]:
    """The folders of ``SDF_PATH`` and ``GZ_SIM_RESOURCE_PATH``, in that order."""
    return tuple(folder for variable in SDF_PATH_VARIABLES
                 for folder in os.environ.get(variable, "").split(os.pathsep) if folder)


def _sdf(data: bytes, name: str, base_dir: str | None) -> Robot:
    from fkref.readers.sdf.reader import parse_sdf

    return parse_sdf(data, source=name, base_dir=base_dir, search_paths=sdf_search_paths())


@dataclass(frozen=True)
class Format:
    """One format: ``name`` (as in reports and ``--format``), its ``title``, the root
    element that tells it, the file suffixes that hint at it, and its reader."""

    name: str
    title: str
    root: str
    suffixes: tuple[str, ...]
    parse: Parser


FORMATS: dict[str, Format] = {
    "urdf": Format("urdf", "URDF", "robot", (".urdf", ".xacro"), _urdf),
    "mjcf": Format("mjcf", "MJCF", "mujoco", (".mjcf",), _mjcf),
    "sdf": Format("sdf", "SDFormat", "sdf", (".sdf", ".world"), _sdf),
}

# The first element's name, after the declaration, comments, processing instructions and
# a doctype: enough to tell the formats apart without parsing the file.
FIRST_ELEMENT = re.compile(r"(?:\s|<\?.*?\?>|<!--.*?-->|<!DOCTYPE[^>]*>)*<([A-Za-z_][\w.:-]*)", re.S)


def get_format(name: str) -> Format:
    """The format called ``name``; raises `ModelError` listing the formats."""
    try:
        return FORMATS[name]
    except (KeyError, TypeError):
        raise ModelError(f"unknown model format {name!r} ({format_choices(str(name), FORMATS)})") from None


def detect_format(text: str, path: str | None = None) -> str:
    """The format of a model whose decoded ``text`` (or its start) is given."""
    match = FIRST_ELEMENT.match(text)
    if match is not None:
        tag = match.group(1).rsplit(":", 1)[-1]
        for fmt in FORMATS.values():
            if fmt.root == tag:
                return fmt.name
    if path is not None:
        suffix = PurePath(path).suffix.lower()
        for fmt in FORMATS.values():
            if suffix in fmt.suffixes:
                return fmt.name
    return "urdf"
