"""xacro files expanded by the real xacro processor (the ``xacro`` package from PyPI).

- `expand_xacro` runs xacro on a file (or its bytes) and returns the bytes of the
  expanded URDF, named after the xacro file: messages and lint warnings say
  ``robot.urdf.xacro: ...``. Line numbers in them are the expansion's, not the file's.
- ``$(find pkg)`` (and ``find('pkg')`` in expressions) resolves through explicit
  ``NAME=DIR`` mappings first, then ``ROS_PACKAGE_PATH``: in each of its directories, in
  order, a folder holding a ``package.xml`` whose ``<name>`` is pkg, else a folder named
  pkg. No ROS install (rospkg, ament index) is needed.
- Every failure is one `XacroError` line naming the file: xacro's message condensed, and
  where it happened (macro, included file). What xacro prints (warnings, locations) is
  captured, never shown.
- `is_xacro` says whether `fkref.readers.source.read_source` expands a file; `split_xacro_args`
  and `parse_package_path` turn command-line items into `expand_xacro`'s arguments.

xacro keeps its state in module globals: expansions are serialized by a lock.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import re
import threading
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator, Mapping
from typing import Any, TypeVar

from fkref.errors import URDFError, XacroError
from fkref.readers.bounds import (
    XACRO_MB_ENV,
    XACRO_SECONDS_ENV,
    raise_hint,
    read_bounded,
    xacro_bytes,
    xacro_seconds,
)
from fkref.readers.lint import XACRO_NAMESPACES, Location, xacro_marker
from fkref.readers.xml import decode_xml, printable_name

__all__ = ["expand_xacro", "expand_xacro_traced", "Trace", "UnknownPackage", "is_xacro", "split_xacro_args", "parse_package_path", "find_package"]

_LOCK = threading.Lock()
_COMMENT = re.compile(r"<!--.*?(?:-->|\Z)", re.S)
_ROOT_START = re.compile(r"<([A-Za-z_][\w.:-]*)([^>]*)>")  # the first element's start tag
_NS_DECLARATION = re.compile(r"""xmlns:([A-Za-z_][\w.-]*)[ \t\r\n]*=[ \t\r\n]*["']([^"']*)["']""")
_XACRO_ELEMENT = re.compile(r"</?xacro:[\w.-]+")
_ROS_ARG = re.compile(r"([A-Za-z_][\w.-]*):=(.*)", re.S)
_IGNORE_MARKERS = ("CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE")
_MAX_DEPTH = 8  # below each ROS_PACKAGE_PATH entry
_T = TypeVar("_T")
Trace = tuple[Location | None, ...]  # per element of the expansion, in document order: where it is written


# --- bounds ---------------------------------------------------------------------------


def _address_space() -> int:
    """This process's virtual memory now [bytes] (what RLIMIT_AS counts)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def _bounded(expand: Callable[[], _T], name: str) -> _T:
    """``expand()`` in a forked child held to the xacro bounds (`fkref.readers.bounds`):
    CPU time, and memory beyond what this process already maps. A Python expression
    costs what it costs (``${9**9**9}``, ``${'a' * 10**9}``): only the operating system
    can stop it. Its result, or its one-line error, comes back through a pipe."""
    import pickle
    import resource
    import signal

    seconds, extra = xacro_seconds(), xacro_bytes()
    if not hasattr(os, "fork"):  # no fork (Windows): unbounded, as xacro itself is
        return expand()
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: expand, send, exit; never return into the caller's code
        code = 0
        try:
            os.close(read_end)
            cpu = max(1, math.ceil(seconds))
            resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
            limit = _address_space() + extra
            with contextlib.suppress(ValueError, OSError):  # a lower hard limit than that: keep it
                resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
            try:
                outcome: tuple[str, Any] = ("ok", expand())
            except MemoryError:
                outcome = ("memory", None)
            except (XacroError, URDFError) as exc:
                outcome = ("error", (type(exc).__name__, str(exc)))
            with os.fdopen(write_end, "wb") as pipe:
                pipe.write(pickle.dumps(outcome))
        except BaseException:  # noqa: BLE001 - whatever happens, the child must not return
            code = 1
        finally:
            os._exit(code)
    os.close(write_end)
    with os.fdopen(read_end, "rb") as pipe:
        data = pipe.read()
    _, status = os.waitpid(pid, 0)
    killed = os.WTERMSIG(status) if os.WIFSIGNALED(status) else None
    kind, payload = pickle.loads(data) if data else ("died", None)
    if kind == "ok":
        return payload  # type: ignore[return-value]  # what expand() returned, pickled
    if kind == "error" and isinstance(payload, tuple):
        raise (XacroError if payload[0] == "XacroError" else URDFError)(payload[1])
    if kind == "memory":
        raise XacroError(f"{name}: xacro: the expansion needs more than {extra >> 20} MiB of memory (an expression "
                         f"such as ${{'a' * 10**9}}?) {raise_hint(XACRO_MB_ENV)}")
    if killed == signal.SIGXCPU:
        raise XacroError(f"{name}: xacro: the expansion took more than {seconds:g} s of CPU time (an expression "
                         f"such as ${{9**9**9}}?) {raise_hint(XACRO_SECONDS_ENV)}")
    why = f"killed by {signal.Signals(killed).name}" if killed else "no result"
    raise XacroError(f"{name}: xacro: the expansion stopped ({why}: out of memory or CPU time? "
                     f"{raise_hint(XACRO_MB_ENV)[1:-1]}; {raise_hint(XACRO_SECONDS_ENV)[1:-1]})")


# --- detection ----------------------------------------------------------------------


def is_xacro(path: str | bytes | os.PathLike | None, data: bytes | str) -> bool:
    """Whether a model file is xacro, to be expanded before it is read as URDF.

    True for a name ending in ``.xacro`` (``robot.urdf.xacro`` too), for ``<xacro:...>``
    elements, and for a xacro namespace declared on the root element when the text has
    something to expand (``${...}``, ``$(...)``, elements of that prefix). The namespace
    alone does not count: xacro's own output keeps ``xmlns:xacro`` on ``<robot>``, and
    ``fkref check <(xacro robot.xacro)`` must read that URDF as written.
    """
    if path is not None and path != "-":
        raw = os.fspath(path)
        name = os.fsdecode(raw) if isinstance(raw, bytes) else raw
        if name.lower().endswith(".xacro"):
            return True
    try:
        text = decode_xml(data, "<sniff>").text
    except URDFError:
        text = data.decode("utf-8", errors="replace") if isinstance(data, bytes) else data
    body = _COMMENT.sub("", text)
    if _XACRO_ELEMENT.search(body):
        return True
    root = _ROOT_START.search(re.sub(r"<[?!][^>]*>", "", body))
    if root is None:
        return False
    declared = any(uri in XACRO_NAMESPACES for _, uri in _NS_DECLARATION.findall(root.group(2)))
    return declared and xacro_marker(text) is not None


# --- command-line helpers -----------------------------------------------------------


def split_xacro_args(items: list[str]) -> tuple[dict[str, str], list[str]]:
    """Separate ROS-style ``name:=value`` items (xacro arguments) from the others, kept
    in order: ``["arm:=left", "joint1=0.3"]`` -> ``({"arm": "left"}, ["joint1=0.3"])``.

    The last value of a name repeated wins, as with xacro's own command line.
    """
    args: dict[str, str] = {}
    rest: list[str] = []
    for item in items:
        match = _ROS_ARG.fullmatch(item)
        if match is None:
            rest.append(item)
        else:
            args[match.group(1)] = match.group(2)
    return args, rest


def parse_package_path(text: str) -> tuple[str, str]:
    """``NAME=DIR`` of a ``--package-path`` option -> ``(NAME, DIR)``.

    Raises ValueError (a message to show as is) when there is no ``=``, the name is not
    a package name, or DIR is not a directory.
    """
    name, sep, directory = text.partition("=")
    name = name.strip()
    if not sep or not name or not directory:
        raise ValueError(f"--package-path {text!r}: expected NAME=DIR (e.g. my_robot_description=./src/desc)")
    if not re.fullmatch(r"[A-Za-z0-9_][\w.-]*", name):
        raise ValueError(f"--package-path {text!r}: {name!r} is not a package name")
    if not os.path.isdir(directory):
        raise ValueError(f"--package-path {text!r}: {printable_name(directory)!r} is not a directory")
    return name, directory


# --- $(find pkg) --------------------------------------------------------------------


class UnknownPackage(Exception):
    """Raised inside xacro by the package resolver; turned into XacroError outside."""


def _package_xml_name(directory: str) -> str | None:
    try:
        element = ET.parse(os.path.join(directory, "package.xml")).getroot().find("name")
    except (OSError, ET.ParseError):
        return None
    text = (element.text or "").strip() if element is not None else ""
    return text or None


def _walk_packages(root: str) -> Iterator[tuple[str, str, bool]]:
    """``(name, dir, has_package_xml)`` below ``root`` (itself included), breadth first;
    packages are not descended into, nor hidden or ``*_IGNORE``-marked folders."""
    level = [root]
    for _ in range(_MAX_DEPTH + 1):
        below: list[str] = []
        for directory in level:
            try:
                entries = sorted(os.scandir(directory), key=lambda e: e.name)
            except OSError:
                continue
            names = {e.name for e in entries}
            if any(marker in names for marker in _IGNORE_MARKERS):
                continue
            base = os.path.basename(os.path.normpath(directory))
            if "package.xml" in names:
                yield _package_xml_name(directory) or base, directory, True
                continue
            if directory != root:
                yield base, directory, False
            below += [e.path for e in entries if not e.name.startswith(".") and e.is_dir()]
        if not below:
            return
        level = below


def _repository_package(pkg: str, near: str) -> str | None:
    """The package ``pkg`` of the repository that holds the file ``near``: a folder above
    it whose ``package.xml`` names pkg (the file's own package), else one anywhere in
    that repository (the folders up to the nearest ``.git``; none without one)."""
    directory = os.path.dirname(os.path.abspath(near))
    top = None
    while True:
        if os.path.isfile(os.path.join(directory, "package.xml")) and _package_xml_name(directory) == pkg:
            return directory
        if os.path.exists(os.path.join(directory, ".git")):
            top = directory
            break
        parent = os.path.dirname(directory)
        if parent == directory:
            break
        directory = parent
    if top is None:
        return None
    return next((d for name, d, has_xml in _walk_packages(top) if has_xml and name == pkg), None)


def find_package(
    pkg: str, package_paths: Mapping[str, str | os.PathLike] | None = None, ros_package_path: str | None = None,
    near: str | None = None,
) -> str:
    """The directory of package ``pkg``: an explicit mapping; else, for a file ``near``,
    the package of that name in the file's own repository (its enclosing package first:
    a revision's files resolve to that revision's tree, with no ``ROS_PACKAGE_PATH``);
    else the first ``ROS_PACKAGE_PATH`` entry (``ros_package_path``, default the
    environment's) that holds it. Raises `UnknownPackage` naming it and the packages found."""
    mapping = dict(package_paths or {})
    if pkg in mapping:
        directory = os.fsdecode(os.fspath(mapping[pkg]))
        if not os.path.isdir(directory):
            raise UnknownPackage(f"package {pkg!r} is mapped to {printable_name(directory)!r}, not a directory")
        return os.path.abspath(directory)
    if near is not None:
        found_near = _repository_package(pkg, near)
        if found_near is not None:
            return os.path.abspath(found_near)
    if ros_package_path is None:
        ros_package_path = os.environ.get("ROS_PACKAGE_PATH", "")
    roots = [p for p in ros_package_path.split(os.pathsep) if p]
    found: dict[str, None] = dict.fromkeys(mapping)
    for root in roots:
        by_folder = None
        for name, directory, has_xml in _walk_packages(root):
            if name == pkg and has_xml:
                return os.path.abspath(directory)
            if name == pkg and by_folder is None:
                by_folder = directory
            if has_xml or os.path.dirname(os.path.normpath(directory)) == os.path.normpath(root):
                found[name] = None  # the packages, and the folders right below the entry
        if by_folder is not None:
            return os.path.abspath(by_folder)
    names = sorted(found)
    shown = ", ".join(repr(n) for n in names[:8]) + (f" (and {len(names) - 8} more)" if len(names) > 8 else "")
    searched = f"ROS_PACKAGE_PATH={ros_package_path!r}" if roots else "ROS_PACKAGE_PATH is not set"
    raise UnknownPackage(
        f"$(find {pkg}): unknown package {pkg!r} ({searched}; packages found: {shown or 'none'}; "
        f"map it with --package-path {pkg}=DIR)"
    )


# --- expansion ----------------------------------------------------------------------


def _one_line(text: str) -> str:
    return re.sub(r"[ \t]*(?:\r\n|\r|\n)[ \t]*", " ", text).strip()


def _cause(exc: BaseException) -> UnknownPackage | None:
    """The package resolver's error that xacro wrapped, if any."""
    seen: set[int] = set()
    todo: list[BaseException | None] = [exc]
    while todo:
        item = todo.pop()
        if item is None or id(item) in seen:
            continue
        seen.add(id(item))
        if isinstance(item, UnknownPackage):
            return item
        inner = getattr(item, "exc", None)
        todo += [inner if isinstance(inner, BaseException) else None, item.__cause__, item.__context__]
    return None


def _where(xacro: Any, filename: str | None) -> str:
    """Where xacro was when it failed: the macros being expanded, an included file."""
    parts = []
    macros = [m.body.getAttribute("name") for m in (xacro.macrostack or [])]
    if macros:
        parts.append("in macro " + " < ".join(repr(m) for m in reversed(macros)))
    files = [f for f in (xacro.filestack or [])[1:] if f]
    if files and files[-1] != filename:
        parts.append(f"in included file {printable_name(files[-1])}")
    return f" ({'; '.join(parts)})" if parts else ""


# --- tracing the expansion back to the user's lines ------------------------------------
# Before xacro runs, each element a URDF reader looks at gets an attribute saying where it
# is written (file index, line, column); xacro keeps it through macros (a macro's body is
# cloned with its attributes) and includes, so an element of the expansion says which
# line of which .xacro made it. Only these tags: on a xacro element an extra attribute
# would be a macro parameter.
_TRACED = frozenset({
    "link", "joint", "inertial", "mass", "inertia", "origin", "axis", "limit", "mimic", "parent", "child", "visual",
    "collision", "geometry", "mesh", "box", "cylinder", "sphere", "calibration", "dynamics", "safety_controller",
})
_AT = "_fkref_at"
_AT_WRITTEN = re.compile(rb' _fkref_at="[0-9]+:[0-9]+:[0-9]+"')


def _annotate(text: str, index: int) -> str:
    """``text`` with every traced start tag marked ``_fkref_at="index:line:column"``
    (unchanged when expat cannot read it: xacro's parser will say why)."""
    import xml.parsers.expat

    data = text.encode("utf-8")
    parser = xml.parsers.expat.ParserCreate()
    marks: list[tuple[int, bytes]] = []

    def start(tag: str, attributes: object) -> None:
        if tag in _TRACED:
            end_of_name = parser.CurrentByteIndex + 1 + len(tag.encode("utf-8"))
            marks.append((end_of_name, f' {_AT}="{index}:{parser.CurrentLineNumber}:'
                                       f'{parser.CurrentColumnNumber + 1}"'.encode()))

    parser.StartElementHandler = start
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError:
        return text
    pieces, last = [], 0
    for offset, mark in marks:
        pieces += [data[last:offset], mark]
        last = offset
    pieces.append(data[last:])
    return b"".join(pieces).decode("utf-8")


def _shown(path: str) -> str:
    """An included file's name for messages: relative to the working directory when inside it."""
    relative = os.path.relpath(path)
    return printable_name(path if relative.startswith("..") else relative)


def _untrace(output: bytes, files: list[str]) -> tuple[bytes, Trace]:
    """The expansion without the marks, and each element's `Location` (None: unmarked)."""
    import xml.parsers.expat

    parser = xml.parsers.expat.ParserCreate()
    trace: list[Location | None] = []

    def start(tag: str, attributes: dict[str, str]) -> None:
        mark = attributes.get(_AT)
        if mark is None:
            trace.append(None)
            return
        index, line, column = (int(n) for n in mark.split(":"))
        trace.append(Location(files[index], line, column))

    parser.StartElementHandler = start
    with contextlib.suppress(xml.parsers.expat.ExpatError):  # the reader will name what is wrong
        parser.Parse(output, True)
    return _AT_WRITTEN.sub(b"", output), tuple(trace)


def expand_xacro(
    path_or_bytes: str | bytes | os.PathLike,
    name: str | None = None,
    args: Mapping[str, str] | None = None,
    package_paths: Mapping[str, str | os.PathLike] | None = None,
    *,
    filename: str | bytes | os.PathLike | None = None,
) -> bytes:
    """Expand a xacro file with the xacro processor into URDF text (UTF-8 bytes).

    ``path_or_bytes``: a path (read here), or the file's bytes; then ``filename`` (its
    path, if any) is where relative includes resolve from (else the working directory).
    ``name`` names it in messages (default: the path, or ``<string>``). ``args`` are the
    ``name:=value`` xacro arguments; ``package_paths`` maps package names to folders for
    ``$(find ...)``, ahead of ``ROS_PACKAGE_PATH``.

    Raises `XacroError` (one line, naming the file) on anything xacro rejects.
    """
    return expand_xacro_traced(path_or_bytes, name, args, package_paths, filename=filename)[0]


def expand_xacro_traced(
    path_or_bytes: str | bytes | os.PathLike,
    name: str | None = None,
    args: Mapping[str, str] | None = None,
    package_paths: Mapping[str, str | os.PathLike] | None = None,
    *,
    filename: str | bytes | os.PathLike | None = None,
) -> tuple[bytes, Trace]:
    """`expand_xacro`, and where each element of the expansion is written (its `Trace`):
    the line of the .xacro file, or of the included file, that made it."""
    if isinstance(path_or_bytes, bytes):
        data = path_or_bytes
        base = os.fsdecode(os.fspath(filename)) if filename is not None else None
        name = name or (printable_name(base) if base else "<string>")
    else:
        base = os.fsdecode(os.fspath(path_or_bytes))
        name = name or printable_name(base)
        try:
            data = read_bounded(base, name, error=URDFError)
        except OSError as exc:
            raise URDFError(f"{name}: cannot read: {exc.strerror or exc}") from None
    text = decode_xml(data, name).text  # fkref's decoding rules; XML errors name the file
    try:
        import xacro
        import xacro.substitution_args as substitution_args
    except ImportError as exc:
        raise XacroError(f"{name}: cannot expand xacro: the xacro package is not installed ({exc})") from None
    import xml.dom.minidom
    import xml.parsers.expat

    def find(pkg: str) -> str:
        return find_package(str(pkg), package_paths, near=base)

    mappings = {str(k): str(v) for k, v in (args or {}).items()}

    files = [name]  # the traced files, by the index their marks carry
    parse = xacro.parse

    def parse_traced(inp: Any, included: str | None = None) -> Any:
        """xacro's parse, the included file marked (`_annotate`); xacro's own errors as they were."""
        if inp is not None or included is None:
            return parse(inp, included)
        path = os.path.join(xacro.root_dir or "", included)
        try:
            with open(path, "rb") as f:
                marked = _annotate(decode_xml(f.read(), printable_name(path)).text, len(files))
        except (OSError, URDFError):
            return parse(inp, included)
        files.append(_shown(path))
        return parse(marked, included)

    def expand() -> tuple[bytes, list[str]]:
        captured = io.StringIO()
        with contextlib.redirect_stderr(captured), contextlib.redirect_stdout(captured):
            saved = (substitution_args._eval_find, substitution_args._eval_dict.get("find"), xacro.verbosity)
            substitution_args._eval_find = find
            substitution_args._eval_dict["find"] = find
            xacro.parse = parse_traced
            try:
                xacro.init_stacks(base)
                xacro.all_includes = []
                try:
                    doc = xml.dom.minidom.parseString(_annotate(text, 0))
                except xml.parsers.expat.ExpatError as exc:
                    hint = ""
                    if "unbound prefix" in str(exc):
                        hint = ' (declare xmlns:xacro="http://www.ros.org/wiki/xacro" on the root element)'
                    raise XacroError(f"{name}: not well-formed XML: {exc}{hint}") from None
                try:
                    xacro.process_doc(doc, mappings=mappings, verbosity=0)
                    output = doc.toprettyxml(indent="  ", encoding="utf-8")
                except Exception as exc:  # noqa: BLE001 - xacro raises XacroException, and whatever its evals raise
                    if isinstance(exc, MemoryError) or isinstance(exc.__context__, MemoryError):
                        raise MemoryError from None  # the memory bound: _bounded names it
                    unknown = _cause(exc)
                    if unknown is not None:
                        raise XacroError(f"{name}: {_one_line(str(unknown))}{_where(xacro, base)}") from None
                    message = _one_line(str(exc)) or type(exc).__name__
                    if isinstance(exc, xml.parsers.expat.ExpatError):  # an included file
                        message = f"not well-formed XML: {message}"
                    raise XacroError(f"{name}: xacro: {message}{_where(xacro, base)}") from None
            finally:
                xacro.parse = parse
                substitution_args._eval_find, find_before, xacro.verbosity = saved
                if find_before is not None:
                    substitution_args._eval_dict["find"] = find_before
                xacro.substitution_args_context["arg"] = {}
                xacro.init_stacks(None)
        return output, files

    with _LOCK:  # xacro's module globals: one expansion at a time, each in a bounded child
        output, traced = _bounded(expand, name)
    return _untrace(output, traced)

