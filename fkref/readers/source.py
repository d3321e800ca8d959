"""A model file read once, its format told, xacro expanded, and the reader it needs:
the dispatch above the format readers (`fkref.readers.urdf`, `.mjcf`, `.sdf`), which
none of them imports.

A file is read exactly once, so ``-`` (stdin), ``/dev/stdin`` and ``<(cmd)`` work; its
text is decoded by `fkref.readers.xml`.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

from fkref.errors import FkrefError, MJCFError, SDFError, URDFError
from fkref.readers.bounds import read_bounded, read_stream_bounded
from fkref.readers.formats import detect_format, get_format
from fkref.readers.lint import LintWarning, Location
from fkref.readers.mjcf.reader import parse_mjcf
from fkref.readers.sdf.reader import parse_sdf
from fkref.readers.xacro.expand import Trace, expand_xacro_traced, is_xacro
from fkref.readers.xml import decode_xml, printable_name

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["ModelSource", "read_source", "load_urdf", "load_mjcf", "load_sdf"]


@dataclass(frozen=True)
class ModelSource:
    """A model file's bytes, read once, its format (`fkref.readers.formats`) and a name for messages.

    Engines must take `text` (not re-read the path): stdin and pipes can be read only
    once, and `text` is decoded and stripped of its declaration as fkref parses it.
    ``path`` is the file's own path, from which the formats that include other files
    (MJCF, SDFormat) resolve them; None for stdin and for text made in memory.
    """

    data: bytes
    name: str
    format: str = "urdf"
    path: str | None = None
    # Lint of the file as written that its parsed form cannot show (a .urdf that held xacro).
    warnings: tuple[LintWarning, ...] = ()
    # A xacro expansion's elements -> where the user wrote them (`expand_xacro_traced`):
    # lint names the .xacro line, not a line of the expansion nobody sees.
    trace: Trace | None = field(default=None, repr=False)
    # Where a xacro expansion's file lives (its `path` is None: the expansion is no file),
    # for what resolves from there (meshes).
    directory: str | None = None

    @cached_property
    def text(self) -> str:
        """The decoded text, without what precedes the XML declaration nor the declaration."""
        return decode_xml(self.data, self.name).text

    @property
    def base_dir(self) -> str | None:
        """The directory the file's includes are relative to (None: the working directory)."""
        return os.path.dirname(os.path.abspath(self.path)) if self.path is not None else self.directory

    def load(self) -> Robot:
        robot = get_format(self.format).parse(self.data, self.name, self.base_dir)
        robot.format = self.format
        if self.trace is not None:
            robot.warnings = tuple(w.located(self._traced(w.element)) for w in robot.warnings)
        if self.warnings:
            robot.warnings = (*self.warnings, *robot.warnings)
        return robot


    def _traced(self, element: int) -> Location:
        found = self.trace[element] if self.trace is not None and 0 <= element < len(self.trace) else None
        return found or Location(self.name)  # made by xacro itself (<xacro:element>): the file alone


def read_source(
    path: str | bytes | os.PathLike,
    format: str | None = None,
    xacro_args: Mapping[str, str] | None = None,
    package_paths: Mapping[str, str | os.PathLike] | None = None,
) -> ModelSource:
    """Read a model file once: a path, or ``-`` for stdin.

    ``format`` (`fkref.readers.formats.FORMATS`: "urdf", "mjcf", "sdf") is told from the file's
    root element when None (`fkref.readers.formats.detect_format`). A xacro file (see
    `fkref.readers.xacro.expand.is_xacro`) is expanded by the xacro processor,
    with ``xacro_args`` (``name:=value``) and ``package_paths`` (``$(find NAME)`` -> DIR,
    ahead of ``ROS_PACKAGE_PATH``); the source keeps the xacro file's name. From stdin,
    relative includes resolve from the working directory. Both are ignored otherwise.

    Raises `URDFError` ``"<name>: cannot read: <reason>"`` on any OS error, and when
    ``path`` is not a path at all; `XacroError` when xacro cannot expand the file.
    """
    if format is not None:
        get_format(format)  # an unknown format is an error before anything is read
    if path is None or not isinstance(path, (str, bytes, os.PathLike)):
        raise URDFError(
            f"expected a URDF file path (str or os.PathLike, or '-' for stdin), got {type(path).__name__}"
        )
    if isinstance(path, str) and path == "-":
        name = "<stdin>"
        try:
            data = read_stream_bounded(sys.stdin.buffer, name, error=URDFError)
        except (OSError, AttributeError, ValueError) as exc:  # closed, or no binary buffer
            raise URDFError(f"{name}: cannot read: {getattr(exc, 'strerror', None) or exc}") from None
        source = ModelSource(data, name, format or _detect(data, name, None))
        return _maybe_expand(source, None, xacro_args, package_paths)
    try:
        fspath = os.fspath(path)
    except TypeError as exc:  # an os.PathLike whose __fspath__ returns neither str nor bytes
        raise URDFError(f"expected a URDF file path, got {type(path).__name__}: {exc}") from None
    name = printable_name(fspath)
    try:
        data = read_bounded(os.fsdecode(fspath), name, error=URDFError)
    except OSError as exc:
        raise URDFError(f"{name}: cannot read: {exc.strerror or exc}") from None
    local = os.path.abspath(os.fsdecode(fspath))  # workers may run elsewhere: includes stay found
    source = ModelSource(data, name, format or _detect(data, name, local), local)
    return _maybe_expand(source, fspath, xacro_args, package_paths)


def _detect(data: bytes, name: str, path: str | None) -> str:
    try:
        head = decode_xml(data[:65536], name).text
    except URDFError:  # undecodable (or cut inside a character): the reader will say so
        head = data[:65536].decode("latin-1")
    return detect_format(head, path)


def _maybe_expand(
    source: ModelSource,
    path: str | bytes | None,
    xacro_args: Mapping[str, str] | None,
    package_paths: Mapping[str, str | os.PathLike] | None,
) -> ModelSource:
    """The source itself, or its xacro expansion when it is xacro (and read as URDF)."""
    if source.format != "urdf":
        return source
    if not is_xacro(path, source.data):
        return source
    urdf, trace = expand_xacro_traced(source.data, source.name, xacro_args, package_paths, filename=path)
    named = os.fsdecode(path).lower() if path is not None else ""
    warnings: tuple[LintWarning, ...] = ()
    if named.endswith(".urdf"):  # named URDF, yet xacro: engines read the file as written
        warnings = (LintWarning("xacro_in_urdf", f"{source.name}: holds xacro, yet is named .urdf: fkref expanded "
                                "it with xacro; engines that read it as written (Pinocchio, MuJoCo, urdfdom) refuse it "
                                "(name it .urdf.xacro, or commit the expanded URDF)"),)
    return ModelSource(urdf, source.name, "urdf", warnings=warnings, trace=trace, directory=source.base_dir)


def load_urdf(path: str | os.PathLike[str]) -> Robot:
    """Read (once; ``-`` is stdin) and parse a URDF file. Raises `URDFError` naming the
    file on any problem."""
    return read_source(path).load()


def load_mjcf(path: str | os.PathLike[str]) -> Robot:
    """Read (once; ``-`` is stdin) and parse an MJCF file; includes are relative to its
    directory (from stdin: the working directory). Raises `MJCFError` naming the file
    on any problem."""
    try:
        source = read_source(path, "mjcf")
    except FkrefError as exc:  # read_source's errors are URDFError: the same line, as MJCF's
        raise MJCFError(str(exc)) from None
    base_dir = None if isinstance(path, str) and path == "-" else os.path.dirname(os.path.abspath(os.fspath(path)))
    return parse_mjcf(source.data, source.name, base_dir)


def load_sdf(path: str | os.PathLike[str], search_paths: Iterable[str | os.PathLike[str]] = ()) -> Robot:
    """Read (once; ``-`` is stdin) and parse an SDFormat file; its includes resolve from
    its directory, then ``search_paths``. Raises `SDFError` naming the file."""
    try:
        source = read_source(path, format="sdf")
    except URDFError as exc:  # this module's class for unreadable files
        raise SDFError(str(exc)) from None
    if isinstance(path, str) and path == "-":
        return parse_sdf(source.data, source.name, os.getcwd(), search_paths)
    local = os.path.abspath(os.fsdecode(os.fspath(path)))
    return parse_sdf(source.data, source.name, os.path.dirname(local), search_paths, path=local)
