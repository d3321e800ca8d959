"""One SDFormat file as `fkref.readers.sdf.reader` reads it: text to an element tree, numbers, booleans,
poses, messages and warnings, and the files ``<include><uri>`` names.

Every error is an `SDFError` of one line, ``"<file>: <element>: <problem>"``.
"""

from __future__ import annotations

import math
import os
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from fkref.errors import SDFError, URDFError, format_choices
from fkref.readers.bounds import read_bounded
from fkref.readers.lint import LintCollector
from fkref.readers.numbers import INFINITE, NumberError, parse_numbers
from fkref.readers.sdf.frames import pose_matrix
from fkref.readers.xml import ElementLocator, decode_xml, printable_name
from fkref.spatial import make_transform, quat_wxyz_to_matrix

__all__ = ["SDFFile", "open_file", "resolve_uri", "VERSIONS"]

# The versions read, as (1, minor): 1.4 to 1.11.
VERSIONS = tuple((1, minor) for minor in range(4, 12))
# [0-9], not \d: \d and float() also take Arabic-Indic or fullwidth digits (as fkref.readers.urdf.reader).
_VERSION = re.compile(r"1\.([0-9]{1,3})", re.ASCII)
_BOOLEANS = {"true": True, "1": True, "false": False, "0": False}  # libsdformat's, case-insensitive
_ROTATION_FORMATS = ("euler_rpy", "quat_xyzw")
_IDENTITY = np.eye(4)
_IDENTITY.setflags(write=False)


def _strip(text: str | None) -> str:
    return (text or "").strip(" \t\r\n")  # XML's white space, not str.strip()'s Unicode spaces


class SDFFile:
    """Where we are, for messages, in one file (the top one or an included one); its
    SDFormat version, directory and warnings."""

    def __init__(self, source: str, locator: ElementLocator, version: tuple[int, int], base_dir: str | None,
                 lint: LintCollector) -> None:
        self.source = source
        self.version = version
        self.base_dir = base_dir
        self.lint = lint
        self._locator = locator  # document order, and where each element is written

    @property
    def version_text(self) -> str:
        return f"{self.version[0]}.{self.version[1]}"

    def error(self, where: str, problem: str) -> SDFError:
        return SDFError(f"{self.source}: {where}: {problem}")

    def warn(self, code: str, element: ET.Element, where: str, problem: str, action: str) -> None:
        self.lint.warn(code, where, problem, action, self._locator.position(element))

    def require(self, minor: int, where: str, what: str) -> None:
        """An error unless the file is SDFormat 1.<minor> or later."""
        if self.version < (1, minor):
            raise self.error(where, f"{what} is SDFormat 1.{minor} or later, and this file is {self.version_text}")

    # -- elements ----------------------------------------------------------------------
    def first(self, parent: ET.Element, tag: str, where: str) -> ET.Element | None:
        """The first ``<tag>`` child; a second one is a warning (the first is used)."""
        found = parent.findall(tag)
        if len(found) > 1:
            self.warn("duplicate_element", found[1], where,
                      f"{len(found)} <{tag}> elements where the specification allows one", "fkref uses the first")
        return found[0] if found else None

    def name(self, element: ET.Element, where: str) -> str:
        """The ``name`` attribute: required, not reserved, without the scope delimiter."""
        value = element.get("name")
        if value is None or not _strip(value):
            raise self.error(where, "missing attribute 'name'")
        shown = f"<{element.tag} name={value!r}>"
        if "::" in value:
            raise self.error(shown, "'::' is the scope delimiter: it cannot be part of a name")
        if value in ("world", "__model__"):
            raise self.error(shown, f"{value!r} is a reserved name (a frame of every model)")
        if self.version >= (1, 7) and len(value) >= 4 and value.startswith("__") and value.endswith("__"):
            raise self.error(shown, "names that start and end with '__' are reserved")
        return value

    def text(self, element: ET.Element, where: str) -> str:
        """The element's text, stripped; an error when empty."""
        value = _strip(element.text)
        if not value:
            raise self.error(where, "is empty")
        return value

    def numbers(self, text: str, count: int, where: str, allow_infinite: bool = False) -> tuple[float, ...]:
        try:
            return parse_numbers(_strip(text), count, INFINITE if allow_infinite else None)
        except NumberError as exc:
            problem = f"{exc} in {text!r}" if str(exc).startswith("expected") else str(exc)
            raise self.error(where, problem) from None

    def number(self, element: ET.Element, where: str, allow_infinite: bool = False) -> float:
        return self.numbers(element.text or "", 1, where, allow_infinite)[0]

    def optional_number(self, parent: ET.Element, tag: str, where: str, allow_infinite: bool = False) -> float | None:
        element = self.first(parent, tag, where)
        return None if element is None else self.number(element, f"{where} <{tag}>", allow_infinite)

    def boolean(self, element: ET.Element, where: str) -> bool:
        text = _strip(element.text).lower()
        if text not in _BOOLEANS:
            raise self.error(where, f"{_strip(element.text)!r} is not a boolean (true, false, 1 or 0)")
        return _BOOLEANS[text]

    def pose(self, parent: ET.Element, where: str) -> tuple[np.ndarray, str, ET.Element | None]:
        """``parent``'s ``<pose>``: ``(X_R_F, relative_to as written or "", element)``.

        No ``<pose>`` or an empty one is the identity (libsdformat's default, "0 0 0 0 0
        0"). SDFormat 1.5 and 1.6 wrote ``@frame`` for what 1.7 calls ``@relative_to``
        (libsdformat's 1.6 to 1.7 conversion renames it); ``@rotation_format`` and
        ``@degrees`` are 1.9's.
        """
        element = self.first(parent, "pose", where)
        if element is None:
            return _IDENTITY, "", None
        where = f"{where} <pose>"
        relative_to = element.get("relative_to")
        frame = element.get("frame")
        if relative_to is not None:
            if self.version < (1, 7) and relative_to:
                self.require(7, where, "@relative_to")
        if frame:
            if self.version >= (1, 7):
                raise self.error(where, f"@frame={frame!r} is SDFormat 1.5 and 1.6's; 1.7 and later write @relative_to")
            relative_to = frame
        rotation_format = element.get("rotation_format")
        degrees_text = element.get("degrees")
        if rotation_format is not None:
            self.require(9, where, "@rotation_format")
        if degrees_text is not None:
            self.require(9, where, "@degrees")
        rotation_format = rotation_format if rotation_format is not None else "euler_rpy"
        if rotation_format not in _ROTATION_FORMATS:
            raise self.error(where, f"unknown @rotation_format {rotation_format!r} "
                                    f"({format_choices(rotation_format, _ROTATION_FORMATS)})")
        degrees = False
        if degrees_text is not None:
            lowered = _strip(degrees_text).lower()
            if lowered not in _BOOLEANS:
                raise self.error(where, f"@degrees={degrees_text!r} is not a boolean (true, false, 1 or 0)")
            degrees = _BOOLEANS[lowered]
        text = element.text or ""
        if not _strip(text):
            return _IDENTITY, relative_to or "", element
        if rotation_format == "euler_rpy":
            x, y, z, roll, pitch, yaw = self.numbers(text, 6, where)
            if degrees:
                roll, pitch, yaw = math.radians(roll), math.radians(pitch), math.radians(yaw)
            X = pose_matrix((x, y, z), (roll, pitch, yaw))
        else:
            if degrees:
                raise self.error(where, "@degrees='true' does not apply to @rotation_format='quat_xyzw'")
            x, y, z, qx, qy, qz, qw = self.numbers(text, 7, where)
            if qw == qx == qy == qz == 0.0:
                raise self.error(where, "the quaternion (x y z w) is zero: it has no rotation (the identity is 0 0 0 1)")
            X = make_transform(quat_wxyz_to_matrix(np.array([qw, qx, qy, qz])), np.array([x, y, z]))
        return X, relative_to or "", element


def _decode_and_parse(data: str | bytes, source: str) -> tuple[ET.Element, str, str | None]:
    """The root element, the text it was parsed from, and what preceded the XML declaration (to warn about)."""
    try:
        decoded = decode_xml(data, source)
    except URDFError as exc:  # fkref.readers.source speaks URDF's error class; the message is the same
        raise SDFError(str(exc)) from None
    try:
        root = ET.fromstring(decoded.text)
    except (ET.ParseError, ValueError, UnicodeError, TypeError) as exc:
        raise SDFError(f"{source}: not well-formed XML: {exc}") from None
    return root, decoded.text, decoded.dropped


def open_file(data: str | bytes, source: str, base_dir: str | None) -> tuple[SDFFile, ET.Element]:
    """Parse one SDFormat file: its ``<sdf version>`` root checked, its version read."""
    root, decoded, dropped = _decode_and_parse(data, source)
    locator = ElementLocator(source, decoded, root)
    lint = LintCollector(source, locator.at)
    if dropped:
        lint.warn("text_before_declaration", "<?xml ...?>",
                  f"{dropped} before the XML declaration, which must open the file", "fkref drops what precedes it")
    tag = root.tag if isinstance(root.tag, str) else str(root.tag)
    if tag != "sdf":
        raise SDFError(f"{source}: <{tag}>: the root element must be <sdf>")
    text = root.get("version")
    if text is None or not _strip(text):
        raise SDFError(f"{source}: <sdf>: missing attribute 'version'")
    match = _VERSION.fullmatch(_strip(text))
    version = (1, int(match.group(1))) if match else None
    if version not in VERSIONS:
        raise SDFError(f"{source}: <sdf version={text!r}>: fkref reads SDFormat 1.4 to 1.11")
    assert version is not None
    return SDFFile(source, locator, version, base_dir, lint), root


@dataclass(frozen=True)
class ResolvedURI:
    path: str  # the file to read
    name: str  # for messages


def resolve_uri(file: SDFFile, uri: str, where: str, search_paths: tuple[str, ...]) -> ResolvedURI:
    """The file an ``<include><uri>`` names.

    ``model://rest`` (and ``package://rest``) is ``rest`` under each search path in turn;
    ``file://path`` and a plain path are relative to the including file's directory, then
    to each search path. A directory stands for its model: the file its ``model.config``
    names for the newest SDFormat version fkref reads, else its ``model.sdf``.
    """
    scheme, sep, rest = uri.partition("://")
    if not sep:
        scheme, rest = "", uri
    if scheme in ("model", "package"):
        candidates = [os.path.join(s, rest) for s in search_paths]
    elif scheme in ("", "file"):
        if os.path.isabs(rest):
            candidates = [rest]
        else:
            bases = ([file.base_dir] if file.base_dir is not None else []) + list(search_paths)
            candidates = [os.path.join(b, rest) for b in bases]
    else:
        raise file.error(where, f"{uri!r}: fkref resolves model://, package://, file:// and paths, not {scheme}://")
    for candidate in candidates:
        if os.path.isdir(candidate):
            return _model_directory(file, candidate, where)
        if os.path.isfile(candidate):
            return ResolvedURI(candidate, printable_name(candidate))
    looked = ", ".join(repr(printable_name(os.path.dirname(c) or ".")) for c in candidates) or "nowhere: no search paths"
    raise file.error(where, f"cannot find {uri!r} (looked in {looked})")


def _model_directory(file: SDFFile, directory: str, where: str) -> ResolvedURI:
    config = os.path.join(directory, "model.config")
    shown = printable_name(directory)
    if os.path.isfile(config):
        try:
            data = read_bounded(config, printable_name(config), "file a model includes",
                                error=lambda message: file.error(where, message))
            root, _, _ = _decode_and_parse(data, printable_name(config))
        except OSError as exc:
            raise file.error(where, f"cannot read {printable_name(config)!r}: {exc.strerror or exc}") from None
        best: tuple[tuple[int, int], str] | None = None
        for entry in root.findall("sdf"):
            match = _VERSION.fullmatch(_strip(entry.get("version")))
            name = _strip(entry.text)
            if match is None or not name:
                continue
            version = (1, int(match.group(1)))
            if version in VERSIONS and (best is None or version > best[0]):
                best = (version, name)
        if best is not None:
            return ResolvedURI(os.path.join(directory, best[1]), printable_name(os.path.join(directory, best[1])))
        raise file.error(where, f"{printable_name(config)!r} names no SDFormat file of version 1.4 to 1.11")
    model = os.path.join(directory, "model.sdf")
    if os.path.isfile(model):
        return ResolvedURI(model, printable_name(model))
    raise file.error(where, f"directory {shown!r} has neither a model.config nor a model.sdf")


def read_included(file: SDFFile, resolved: ResolvedURI, where: str) -> tuple[SDFFile, ET.Element]:
    try:
        data = read_bounded(resolved.path, resolved.name, "file a model includes",
                            error=lambda message: file.error(where, message))
    except OSError as exc:
        raise file.error(where, f"cannot read {resolved.name!r}: {exc.strerror or exc}") from None
    return open_file(data, resolved.name, os.path.dirname(os.path.abspath(resolved.path)))
