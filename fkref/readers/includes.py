"""The files a model's reading opens besides its own, told from the files themselves
without reading the model: for ``fkref check --changed-since``, which checks a model
when any of them changed.

- xacro (and a ``.urdf`` that holds xacro): ``<xacro:include filename>`` and the
  literal ``load_yaml('...')`` of every file reached, relative to the including file,
  with ``$(find pkg)`` resolved as the expansion resolves it
  (`fkref.readers.xacro.expand.find_package`: ``--package-path``, the file's own
  repository, ``ROS_PACKAGE_PATH``), ``$(dirname)``, and ``$(arg name)`` from the run's
  ``name:=value`` arguments or the ``<xacro:arg>`` defaults. An include under
  ``<xacro:if>`` counts whatever the condition: more files, never fewer.
- MJCF: ``<include file>``, in both places MuJoCo's rule may find it (the model's folder,
  then the including file's: `fkref.readers.mjcf.xml`).
- SDFormat: ``<include><uri>``: a path or ``file://`` relative to the including file,
  then to each ``SDF_PATH`` and ``GZ_SIM_RESOURCE_PATH`` folder, ``model://`` and
  ``package://`` under those folders; a folder stands for every file in it.

What cannot be told this way (a filename built from a property, a ``load_yaml`` of an
expression, an unknown ``$(...)``, a file that is not well-formed XML, an unknown URI
scheme) makes the set incomplete: `FilesRead.unknown` says why, and the caller checks
such a model (erring on the side of checking). Meshes do not count: kinematics does not
read them.
"""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from fkref.errors import FkrefError
from fkref.readers.bounds import read_bounded
from fkref.readers.formats import detect_format, sdf_search_paths
from fkref.readers.lint import XACRO_NAMESPACES
from fkref.readers.xacro.expand import find_package, is_xacro
from fkref.readers.xml import decode_xml, printable_name

__all__ = ["FilesRead", "files_read"]

_MAX_FILES = 4096  # files reached from one model; more is a loop of includes or not a model
_SUBSTITUTION = re.compile(r"\$\((\w+)(?:\s+([^)]*))?\)")
_LOAD_YAML = re.compile(r"load_yaml\s*\(")
_LITERAL_YAML = re.compile(r"""load_yaml\s*\(\s*(['"])([^'"$]*(?:\$\([^)]*\)[^'"$]*)*)\1\s*\)""")


@dataclass(frozen=True)
class FilesRead:
    """``files``: the model, then every file (or folder: every file in it) its reading
    opens, as far as known; ``unknown``: why there may be more (empty: none)."""

    files: tuple[Path, ...]
    unknown: str = ""


class _Unknown(Exception):
    """What makes the set incomplete: one line."""


def _root(path: Path) -> ET.Element:
    name = printable_name(str(path))
    try:
        return ET.fromstring(decode_xml(read_bounded(path, name, "file a model includes"), name).text)
    except OSError as exc:
        raise _Unknown(f"{name}: cannot read: {exc.strerror or exc}") from None
    except (ET.ParseError, FkrefError) as exc:
        raise _Unknown(f"{name}: {str(exc).splitlines()[0] if str(exc) else 'not well-formed XML'}") from None


def _local(tag: object) -> str:
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


class _Xacro:
    """The xacro substitutions a filename may hold, for one model's run."""

    def __init__(self, args: Mapping[str, str], package_paths: Mapping[str, str | os.PathLike[str]] | None) -> None:
        self.args = dict(args)
        self.defaults: dict[str, str] = {}
        self.package_paths = package_paths

    def read_defaults(self, root: ET.Element) -> None:
        for element in root.iter():
            if _local(element.tag) == "arg" and element.tag.startswith("{") and \
                    element.tag[1:].split("}")[0] in XACRO_NAMESPACES:
                name, default = element.get("name"), element.get("default")
                if name and default is not None:
                    self.defaults.setdefault(name, default)

    def substitute(self, text: str, near: Path, depth: int = 0) -> str:
        if "${" in text:
            raise _Unknown(f"{printable_name(str(near))}: a filename built from a property ({text!r})")

        def one(match: re.Match[str]) -> str:
            command, rest = match.group(1), (match.group(2) or "").strip()
            if command == "dirname" and not rest:
                return str(near.parent)
            if command == "find" and rest:
                try:
                    return find_package(rest, self.package_paths, near=str(near))
                except Exception:  # noqa: BLE001 - the resolver's own error: an unknown package
                    raise _Unknown(f"{printable_name(str(near))}: $(find {rest}): unknown package") from None
            if command == "arg" and rest:
                value = self.args.get(rest, self.defaults.get(rest))
                if value is None or depth > 8:
                    raise _Unknown(f"{printable_name(str(near))}: $(arg {rest}) has no value to tell the file by")
                return self.substitute(value, near, depth + 1)
            raise _Unknown(f"{printable_name(str(near))}: a filename with $({command} ...)")

        out = _SUBSTITUTION.sub(one, text)
        if "$" in out:
            raise _Unknown(f"{printable_name(str(near))}: a filename xacro substitutes ({text!r})")
        return out

    def reached(self, path: Path) -> list[tuple[Path, bool]]:
        root = _root(path)
        self.read_defaults(root)
        found = []
        for element in root.iter():
            if _local(element.tag) != "include" or element.get("filename") is None:
                continue
            target = self.substitute(str(element.get("filename")), path)
            if any(c in target for c in "*?["):
                raise _Unknown(f"{printable_name(str(path))}: an include of a glob ({target!r})")
            found.append((path.parent / target, True))
        text = ET.tostring(root, encoding="unicode")
        literal = [m.group(2) for m in _LITERAL_YAML.finditer(text)]
        if len(literal) < len(_LOAD_YAML.findall(text)):
            raise _Unknown(f"{printable_name(str(path))}: load_yaml of an expression")
        found += [(path.parent / self.substitute(file, path), False) for file in literal]  # data, not XML
        return found


def _mjcf(path: Path, top: Path) -> list[tuple[Path, bool]]:
    found = []
    for element in _root(path).iter():
        file = element.get("file") if _local(element.tag) == "include" else None
        if file:
            found += [(p, True) for p in dict.fromkeys([top / file, path.parent / file])]  # MuJoCo's two places
    return found


def _sdf(path: Path) -> list[tuple[Path, bool]]:
    found = []
    for include in _root(path).iter("include"):
        uri = (include.findtext("uri") or "").strip()
        if not uri:
            continue
        scheme, sep, rest = uri.partition("://")
        if not sep:
            scheme, rest = "", uri
        search = [Path(s) for s in sdf_search_paths()]
        if scheme in ("model", "package"):
            found += [(s / rest, True) for s in search]
        elif scheme in ("", "file"):
            bases = [Path("/")] if os.path.isabs(rest) else [path.parent, *search]
            found += [(base / rest, True) for base in bases]
        else:
            raise _Unknown(f"{printable_name(str(path))}: <include><uri>{uri}</uri>: a scheme fkref does not follow")
    return found


def files_read(path: str | os.PathLike[str], xacro_args: Mapping[str, str] | None = None,
               package_paths: Mapping[str, str | os.PathLike[str]] | None = None) -> FilesRead:
    """Every file the reading of the model at ``path`` opens, as far as the files tell
    (module docstring); ``xacro_args`` and ``package_paths`` as the run expands it."""
    model = Path(os.path.abspath(path))
    files: dict[Path, None] = {model: None}
    try:
        data = read_bounded(model, printable_name(str(model)))
        try:
            head = decode_xml(data[:65536], str(model)).text
        except FkrefError:
            head = data[:65536].decode("latin-1")
        fmt = detect_format(head, str(model))
        xacro = _Xacro(xacro_args or {}, package_paths) if fmt == "urdf" and is_xacro(model, data) else None
        todo = [model]
        while todo:
            current = todo.pop()
            if xacro is not None:
                found = xacro.reached(current)
            elif fmt == "mjcf":
                found = _mjcf(current, model.parent)
            elif fmt == "sdf":
                found = _sdf(current)
            else:
                found = []  # URDF includes nothing
            for target, holds_includes in found:
                target = Path(os.path.normpath(target))
                if target in files:
                    continue
                files[target] = None
                if len(files) > _MAX_FILES:
                    raise _Unknown(f"{printable_name(str(model))}: reaches more than {_MAX_FILES} files")
                if target.is_file() and holds_includes:
                    todo.append(target)
                elif target.is_dir() and fmt == "sdf":  # a model folder: its SDFormat files
                    todo += sorted(target.glob("*.sdf"))
    except (OSError, FkrefError) as exc:
        return FilesRead(tuple(files), str(exc).splitlines()[0] if str(exc) else type(exc).__name__)
    except _Unknown as exc:
        return FilesRead(tuple(files), str(exc))
    return FilesRead(tuple(files))
