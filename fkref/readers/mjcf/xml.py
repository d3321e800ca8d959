"""The MJCF reader's XML layer: messages, numbers and keywords, ``<include>``,
``<compiler>`` and ``<default>`` classes (semantics: `fkref.readers.mjcf.reader`).

Rules followed (MuJoCo's src/xml/xml.cc, xml_util.cc, xml_native_reader.cc):
- ``<include file>`` is replaced by the children of the included file's root element
  (whatever its name), recursively, before anything else is read. The file is looked
  for relative to the model's directory (``base_dir``) first, then relative to the
  including file's directory; a file included twice is an error, and so is an include
  with children or an included file without elements;
- every ``<compiler>`` is read before every ``<default>``, and both before the
  ``<worldbody>`` sections, wherever they are in the file; a later attribute overrides
  an earlier one;
- the top-level ``<default>`` is the class "main" (it cannot be renamed; a second
  top-level ``<default>`` adds to it); a nested class starts as a copy of its parent as
  the parent stands once its own elements are read, then its own attributes override;
- numbers are ASCII decimal literals (MuJoCo's ``strtod`` would also take ``0x10``,
  ``nan`` and ``inf``: rejected), separated by XML white space, exactly as many as the
  attribute takes; keywords are exact ("true", "hinge", ...);
- attributes and elements MuJoCo's schema does not know are errors (MuJoCo rejects the
  file), so that a misspelt ``eulr`` is never silently a wrong pose.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field

from fkref.errors import FkrefError, MJCFError, format_choices
from fkref.readers.bounds import read_bounded
from fkref.readers.lint import LintCollector, Location
from fkref.readers.numbers import NumberError, parse_numbers
from fkref.readers.xml import ElementLocator, decode_xml, printable_name

__all__ = ["Context", "Compiler", "DefaultClass", "read_compiler", "read_defaults",
           "expand_includes", "parse_xml", "label", "find_class", "JOINT_VALUE_ATTRIBUTES"]


# Attributes MuJoCo's schema allows (4.0.1 and the current sources, united): others are errors.
_ORIENTATION = ("quat", "axisangle", "xyaxes", "zaxis", "euler")
_JOINT_SETTINGS = (
    "type", "group", "pos", "axis", "springdamper", "limited", "actuatorfrclimited", "solreflimit", "solimplimit",
    "solreffriction", "solimpfriction", "stiffness", "range", "actuatorfrcrange", "actuatorgravcomp", "margin",
    "ref", "springref", "armature", "damping", "frictionloss", "user", "springyield",
)
ATTRIBUTES: dict[str, tuple[str, ...]] = {
    "mujoco": ("model",),
    "compiler": (
        "autolimits", "boundmass", "boundinertia", "settotalmass", "balanceinertia", "strippath", "coordinate",
        "angle", "fitaabb", "eulerseq", "meshdir", "texturedir", "discardvisual", "usethread", "fusestatic",
        "inertiafromgeom", "inertiagrouprange", "saveinertial", "assetdir", "alignfree", "conflict", "passthrough",
        "savecanonical", "savecompiled",
    ),
    "worldbody": (),
    "body": ("name", "childclass", "pos", *_ORIENTATION, "mocap", "gravcomp", "sleep", "simple", "user", "fuse"),
    "frame": ("name", "childclass", "pos", *_ORIENTATION),
    "joint": ("name", "class", *_JOINT_SETTINGS),
    "default joint": _JOINT_SETTINGS,
    "freejoint": ("name", "group", "align"),
    "inertial": ("pos", "mass", "diaginertia", "fullinertia", *_ORIENTATION),
    "default": ("class",),
    "include": ("file",),
}
# The joint attributes kinematics reads (the others are dynamics).
JOINT_VALUE_ATTRIBUTES = ("type", "pos", "axis", "ref", "range", "limited")
_DEFAULT_CHILDREN = frozenset({
    "default", "mesh", "material", "texture", "joint", "geom", "site", "camera", "light", "pair", "equality",
    "tendon", "general", "motor", "position", "velocity", "intvelocity", "orientation", "pid", "damper", "cylinder",
    "muscle", "adhesion", "dcmotor",
})


def label(element: ET.Element, extra: str = "") -> str:
    """``<body name='arm'>``, or ``<body>`` and ``extra`` (e.g. fkref's name for it)."""
    name = element.get("name")
    if name:
        return f"<{element.tag} name={name!r}>"
    return f"<{element.tag}>" + (f" ({extra})" if extra else "")


class Context:
    """The file being read, for messages (``file: where: problem``; an element from an
    included file names that file), and the warnings collected so far."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.lint = LintCollector(source)
        self.files: dict[int, str] = {}  # id(element) -> the included file it comes from
        self.order: dict[int, int] = {}  # id(element) -> document order, once includes are in
        self.locators: list[ElementLocator] = []  # one per file read: where its elements are written

    def error(self, element: ET.Element | None, where: str, problem: str) -> MJCFError:
        file = self.source if element is None else self.files.get(id(element), self.source)
        return MJCFError(f"{file}: {where}: {problem}")

    def warn(self, code: str, element: ET.Element, where: str, problem: str, action: str) -> None:
        location = next((found for locator in self.locators if (found := locator.locate(element))), None)
        self.lint.warn(code, where, problem, action, self.order.get(id(element), -1), location)

    def check_attributes(self, element: ET.Element, kind: str, where: str) -> None:
        allowed = ATTRIBUTES[kind]
        for key in element.attrib:
            if key not in allowed:
                choices = format_choices(key, allowed) if allowed else "it takes none"
                raise self.error(element, where, f"unknown attribute {key!r} ({choices})")

    def numbers(self, element: ET.Element, key: str, count: int, where: str) -> tuple[float, ...] | None:
        """The attribute's ``count`` numbers, or None when it is absent."""
        text = element.get(key)
        if text is None:
            return None
        return self.parse_numbers(element, text, count, f"{where} {key}={text!r}")

    def parse_numbers(self, element: ET.Element, text: str, count: int, where: str) -> tuple[float, ...]:
        try:
            return parse_numbers(text, count, not_a_number="is not a decimal number")
        except NumberError as exc:
            raise self.error(element, where, str(exc)) from None

    def keyword(self, element: ET.Element, key: str, choices: Iterable[str], where: str) -> str | None:
        text = element.get(key)
        if text is None:
            return None
        choices = tuple(choices)
        if text not in choices:
            raise self.error(element, f"{where} {key}={text!r}",
                             f"{text!r} is not one of {', '.join(repr(c) for c in choices)}")
        return text

    def boolean(self, element: ET.Element, key: str, where: str) -> bool | None:
        value = self.keyword(element, key, ("false", "true"), where)
        return None if value is None else value == "true"


def parse_xml(data: str | bytes, name: str, ctx: Context | None) -> ET.Element:
    """Decode (`fkref.readers.source.decode_xml`) and parse; a failure is an `MJCFError`."""
    try:
        decoded = decode_xml(data, name)
    except FkrefError as exc:  # decode_xml's errors are URDFSyntaxError: the same line, as MJCF's
        raise MJCFError(str(exc)) from None
    try:
        root = ET.fromstring(decoded.text)
    except (ET.ParseError, ValueError, UnicodeError, TypeError) as exc:
        raise MJCFError(f"{name}: not well-formed XML: {exc}") from None
    if ctx is not None:
        ctx.locators.append(ElementLocator(name, decoded.text, root))
    if decoded.dropped and ctx is not None:
        ctx.lint.warn("text_before_declaration", "<?xml ...?>",
                      f"{decoded.dropped} before the XML declaration, which must open the file",
                      "fkref drops what precedes it", location=Location(name, 1, 1))
    return root


def expand_includes(ctx: Context, root: ET.Element, base_dir: str | os.PathLike[str] | None) -> None:
    """Replace every ``<include file>`` by the included file's elements (module docstring)."""
    top = os.getcwd() if base_dir is None else os.fsdecode(base_dir)
    included: set[str] = set()
    stack = [(root, "")]  # (element, the directory of its file relative to top); no recursion: trees are deep
    while stack:
        parent, subdir = stack.pop()
        children = _splice(ctx, parent, top, subdir, included)
        parent[:] = [element for element, _ in children]
        stack += children


def _splice(ctx: Context, parent: ET.Element, top: str, subdir: str, included: set[str]
            ) -> list[tuple[ET.Element, str]]:
    """``parent``'s children with its includes replaced, each with its file's directory."""
    out = []
    for element in list(parent):
        if element.tag != "include":
            out.append((element, subdir))
            continue
        ctx.check_attributes(element, "include", "<include>")
        file = element.get("file")
        if not file:
            raise ctx.error(element, "<include>", "missing attribute 'file'")
        where = f"<include file={file!r}>"
        if len(element):
            raise ctx.error(element, where, "an <include> cannot have child elements")
        # MuJoCo's order: relative to the model's directory, then to the including file's.
        candidates = [file]
        if subdir and not os.path.isabs(file):
            candidates.append(os.path.join(subdir, file))
        rel = next((c for c in candidates if os.path.isfile(os.path.join(top, c))), candidates[-1])
        path = os.path.join(top, rel)
        key = os.path.realpath(path)
        if key in included:
            raise ctx.error(element, where, f"{file!r} is already included (MuJoCo includes a file once)")
        included.add(key)
        try:
            data = read_bounded(path, printable_name(path), "file a model includes",
                                error=lambda message: ctx.error(element, where, message))
        except OSError as exc:
            raise ctx.error(element, where, f"cannot read {printable_name(path)}: {exc.strerror or exc}") from None
        shown = printable_name(os.path.normpath(os.path.join(os.path.dirname(ctx.source), rel)))
        sub_root = parse_xml(data, shown, ctx)
        if not len(sub_root):
            raise ctx.error(element, where, f"the included file {shown} has no elements")
        for descendant in sub_root.iter():
            ctx.files[id(descendant)] = shown
        out += _splice(ctx, sub_root, top, os.path.dirname(rel), included)  # its includes: relative to it
    return out


@dataclass
class Compiler:
    """The ``<compiler>`` settings that kinematics and masses depend on."""

    degree: bool = True  # MuJoCo's default angle unit
    eulerseq: str = "xyz"
    autolimits: bool = True
    inertiafromgeom: str = "auto"
    alignfree: bool = False
    boundmass: float = 0.0
    settotalmass: float = -1.0
    fusestatic: bool = False

    def angle(self, value: float) -> float:
        """An angle in the compiler's unit, in radians (as MuJoCo converts: ``v / 180 * pi``)."""
        return value / 180.0 * math.pi if self.degree else value


def read_compiler(ctx: Context, root: ET.Element) -> Compiler:
    compiler = Compiler()
    for element in root:
        if element.tag != "compiler":
            continue
        where = "<compiler>"
        ctx.check_attributes(element, "compiler", where)
        if ctx.keyword(element, "coordinate", ("local", "global"), where) == "global":
            raise ctx.error(element, f"{where} coordinate='global'",
                            "global coordinates are no longer supported by MuJoCo (since 2.3.4), nor by fkref")
        angle = ctx.keyword(element, "angle", ("degree", "radian"), where)
        if angle is not None:
            compiler.degree = angle == "degree"
        sequence = element.get("eulerseq")
        if sequence is not None:
            if len(sequence) != 3:
                raise ctx.error(element, f"{where} eulerseq={sequence!r}", "expected exactly 3 characters")
            compiler.eulerseq = sequence  # its letters are checked where an euler uses them, as MuJoCo does
        for key in ("autolimits", "alignfree", "fusestatic"):
            value = ctx.boolean(element, key, where)
            if value is not None:
                setattr(compiler, key, value)
        inertia = ctx.keyword(element, "inertiafromgeom", ("false", "true", "auto"), where)
        if inertia is not None:
            compiler.inertiafromgeom = inertia
        for key in ("boundmass", "settotalmass"):
            values = ctx.numbers(element, key, 1, where)
            if values is not None:
                setattr(compiler, key, values[0])
    return compiler


@dataclass
class DefaultClass:
    """One ``<default>`` class: its joint attributes, as written (checked when read)."""

    name: str
    joint: dict[str, str] = field(default_factory=dict)


JointCheck = Callable[[ET.Element, str], None]


def read_defaults(ctx: Context, root: ET.Element, check_joint: JointCheck) -> dict[str, DefaultClass]:
    """Every class, "main" first; ``check_joint(element, where)`` checks a ``<joint>``'s values."""
    classes: dict[str, DefaultClass] = {"main": DefaultClass("main")}
    for element in root:
        if element.tag == "default":
            _read_default(ctx, element, None, classes, check_joint)
    return classes


def _read_default(ctx: Context, element: ET.Element, parent: DefaultClass | None,
                  classes: dict[str, DefaultClass], check_joint: JointCheck) -> None:
    name = element.get("class")
    where = f"<default class={name!r}>" if name is not None else "<default>"
    ctx.check_attributes(element, "default", where)
    if parent is None:
        if name and name != "main":
            raise ctx.error(element, where, "the top-level default class is 'main'; it cannot be renamed")
        cls = classes["main"]
    else:
        if not name:
            raise ctx.error(element, where, "a nested <default> needs a class name")
        if name in classes:
            raise ctx.error(element, where, f"repeated default class name {name!r}")
        cls = classes[name] = DefaultClass(name, dict(parent.joint))
    joints = [child for child in element if child.tag == "joint"]
    if len(joints) > 1:
        raise ctx.error(joints[1], f"{where} <joint>", f"{len(joints)} <joint> elements where MuJoCo allows one")
    for child in element:
        if child.tag not in _DEFAULT_CHILDREN:
            raise ctx.error(child, f"{where} <{child.tag}>",
                            f"unknown element in <default> ({format_choices(child.tag, sorted(_DEFAULT_CHILDREN))})")
    if joints:
        joint_where = f"{where} <joint>"
        ctx.check_attributes(joints[0], "default joint", joint_where)
        check_joint(joints[0], joint_where)
        cls.joint.update({k: v for k, v in joints[0].attrib.items() if k in JOINT_VALUE_ATTRIBUTES})
    for child in element:  # nested classes copy this one as it now stands
        if child.tag == "default":
            _read_default(ctx, child, cls, classes, check_joint)


def find_class(ctx: Context, element: ET.Element, key: str, classes: Mapping[str, DefaultClass], where: str,
               inherited: DefaultClass) -> DefaultClass:
    """The class ``element`` names in ``key`` (``class`` or ``childclass``), else ``inherited``."""
    name = element.get(key)
    if name is None:
        return inherited
    if name not in classes:
        raise ctx.error(element, f"{where} {key}={name!r}",
                        f"unknown default class {name!r} ({format_choices(name, classes)})")
    return classes[name]
