"""XML text decoded the way an XML processor decodes it: the leaf every reader shares.

Rules followed (XML 1.0, section 4.3.3 and appendix F):
- the encoding is the byte order mark's (UTF-8, UTF-16, UTF-32) when there is one;
  else UTF-16 when the bytes open with ``<?`` in UTF-16; else the one the XML
  declaration names (ISO-8859-1, windows-1252, ...); else UTF-8. A declaration that
  contradicts the byte order mark, an unknown encoding or undecodable bytes are errors;
- anything before the declaration (blank lines, stray text, comments: expat rejects the
  file) is dropped and reported (lint code ``text_before_declaration``); elements
  before it are not dropped, so such a file stays an error;
- the declaration is checked (``version="1.x"``, ``encoding``, ``standalone``) and
  removed from the text: engines take a str and re-encode it as UTF-8, so a declaration
  of another encoding would be wrong there (lxml even refuses it). Line breaks of what
  is removed are kept, so that line numbers in messages match the file.
"""

from __future__ import annotations

import codecs
import contextlib
import os
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from fkref.errors import URDFSyntaxError
from fkref.readers.lint import Location

__all__ = ["DecodedXML", "decode_xml", "printable_name", "ElementLocator"]


_BOMS = (  # UTF-32 first: its little-endian mark starts like UTF-16's
    (codecs.BOM_UTF32_BE, "utf-32-be"),
    (codecs.BOM_UTF32_LE, "utf-32-le"),
    (codecs.BOM_UTF8, "utf-8"),
    (codecs.BOM_UTF16_BE, "utf-16-be"),
    (codecs.BOM_UTF16_LE, "utf-16-le"),
)
_S = "[ \t\r\n]"  # XML's white space; \s would also match Unicode spaces
_QUOTED = r"""(?:"([^"]*)"|'([^']*)')"""
_DECLARATION = re.compile(
    rf"<\?xml{_S}+version{_S}*={_S}*{_QUOTED}"
    rf"(?:{_S}+encoding{_S}*={_S}*{_QUOTED})?"
    rf"(?:{_S}+standalone{_S}*={_S}*{_QUOTED})?{_S}*\?>"
)
_DECLARATION_START = re.compile(rf"<\?xml{_S}")
_VERSION = re.compile(r"1\.[0-9]+", re.ASCII)
_ENCODING_NAME = re.compile(r"[A-Za-z][A-Za-z0-9._-]*", re.ASCII)
_NOT_CHARSETS = frozenset({"idna", "punycode", "unicode-escape", "raw-unicode-escape", "undefined"})
_LINE_BREAK = re.compile(r"\r\n|\r|\n")


def printable_name(name: str | bytes | os.PathLike) -> str:
    """A file name for messages: bytes that are not UTF-8 (surrogate escapes) as ``\\xNN``."""
    raw = os.fspath(name) if isinstance(name, os.PathLike) else name
    if isinstance(raw, str):
        try:
            data = os.fsencode(raw)
        except UnicodeError:  # lone surrogates that are no escaped bytes
            return raw.encode("utf-8", errors="backslashreplace").decode("ascii")
    else:
        data = raw
    return data.decode("utf-8", errors="backslashreplace")


def _family(encoding: str) -> str:
    name = codecs.lookup(encoding).name
    return name[:6] if name.startswith(("utf-16", "utf-32")) else name


def _find_declaration(text: str) -> int | None:
    """Where the XML declaration starts, when only text or comments precede it."""
    i = 0
    while True:
        j = text.find("<", i)
        if j < 0:
            return None
        if text.startswith("<!--", j):
            end = text.find("-->", j + 4)
            if end < 0:
                return None
            i = end + 3
            continue
        return j if _DECLARATION_START.match(text, j) else None


def _describe(prefix: str) -> str:
    if not prefix.strip():
        lines = len(_LINE_BREAK.findall(prefix))
        return f"{lines} blank line{'s' if lines != 1 else ''}" if lines else "white space"
    if not re.sub(r"<!--.*?-->", "", prefix, flags=re.S).strip():
        return "a comment"
    shown = " ".join(prefix.split())
    return f"text {shown[:40]!r}" + ("..." if len(shown) > 40 else "")


def _check_encoding_name(declared: str, name: str) -> None:
    if not _ENCODING_NAME.fullmatch(declared):
        raise URDFSyntaxError(f"{name}: <?xml ...?>: encoding {declared!r} is not an encoding name")


def _declared_encoding(head: str) -> str | None:
    """The declaration's encoding, read from text decoded just well enough to see it."""
    start = _find_declaration(head)
    if start is None:
        return None
    match = _DECLARATION.match(head, start)
    if match is None or match.group(3) is None and match.group(4) is None:
        return None  # a malformed declaration is reported once the text is decoded
    return match.group(3) if match.group(3) is not None else match.group(4)


def _decode_error(data: bytes, offset: int, codec: str, label: str, name: str) -> URDFSyntaxError:
    before = data[:offset].decode(codec, errors="replace")  # to count lines in any codec
    line = before.count("\n") + 1
    column = len(before) - (before.rfind("\n") + 1)
    return URDFSyntaxError(
        f"{name}: cannot decode as {label}: byte 0x{data[offset]:02x} at line {line}, column {column} "
        f"(declare the file's encoding in <?xml version=\"1.0\" encoding=\"...\"?>, or save it as UTF-8)"
    )


def _decode(data: bytes, name: str) -> str:
    bom = next(((mark, enc) for mark, enc in _BOMS if data.startswith(mark)), None)
    if bom is not None:
        mark, encoding = bom
        body = data[len(mark):]
        label = f"{_family(encoding).upper()} (byte order mark)"
    else:
        body = data
        if data.startswith(b"<\x00?\x00"):  # UTF-16 without a byte order mark
            encoding = "utf-16-le"
        elif data.startswith(b"\x00<\x00?"):
            encoding = "utf-16-be"
        else:
            encoding = "utf-8"
        label = None
    # The declaration is ASCII: decoding the head with the family's codec (or
    # ISO-8859-1, which maps every byte) is enough to read it.
    head_codec = encoding if encoding.startswith(("utf-16", "utf-32")) else "latin-1"
    declared = _declared_encoding(body[:4096].decode(head_codec, errors="replace"))
    if declared is not None:
        _check_encoding_name(declared, name)
        try:
            info = codecs.lookup(declared)
        except LookupError:
            raise URDFSyntaxError(f"{name}: <?xml ...?>: unknown encoding {declared!r}") from None
        # Python's bytes-to-bytes codecs (hex, base64) and its codecs that are no
        # character sets (unicode_escape would read the text "\u0041" as "A").
        if not getattr(info, "_is_text_encoding", True) or info.name in _NOT_CHARSETS:
            raise URDFSyntaxError(f"{name}: <?xml ...?>: {declared!r} is not a text encoding")
        family = _family(declared)
        if label is not None or encoding != "utf-8":
            if family != _family(encoding):
                found = label or f"{_family(encoding).upper()} (no byte order mark)"
                raise URDFSyntaxError(f"{name}: <?xml ...?>: declares encoding {declared!r} but the file is {found}")
        elif family in ("utf-16", "utf-32"):
            raise URDFSyntaxError(
                f"{name}: <?xml ...?>: declares encoding {declared!r} but the file is not {family.upper()} "
                "(no byte order mark, and the declaration reads as ASCII)"
            )
        else:
            encoding, label = declared, declared
    label = label or "UTF-8"
    try:
        return body.decode(encoding)
    except UnicodeDecodeError as exc:
        raise _decode_error(body, exc.start, encoding, label, name) from None
    except UnicodeError as exc:  # some codecs raise the base class, without a position
        raise URDFSyntaxError(f"{name}: cannot decode as {label}: {exc}") from None


@dataclass(frozen=True)
class DecodedXML:
    """XML text ready for a str-taking parser; ``dropped`` describes what preceded the
    declaration (None when nothing did)."""

    text: str
    dropped: str | None = None


def decode_xml(data: str | bytes, name: str) -> DecodedXML:
    """Decode ``data`` (bytes per the rules above; a str is already decoded, its
    declaration's encoding is moot), drop what precedes the declaration and remove it.

    Raises `URDFSyntaxError` naming ``name`` for undecodable bytes or a bad declaration.
    """
    text = _decode(data, name) if isinstance(data, bytes) else data
    text = text.removeprefix("\ufeff")
    start = _find_declaration(text)
    if start is None:
        return DecodedXML(text)
    match = _DECLARATION.match(text, start)
    if match is None:
        shown = text[start:start + 60].split("?>")[0]
        raise URDFSyntaxError(
            f"{name}: <?xml ...?>: malformed XML declaration {shown + '?>'!r} "
            "(expected <?xml version=\"1.0\" encoding=\"...\"?>)"
        )
    version = match.group(1) if match.group(1) is not None else match.group(2)
    encoding = match.group(3) if match.group(3) is not None else match.group(4)
    standalone = match.group(5) if match.group(5) is not None else match.group(6)
    if encoding is not None:  # already used for bytes; for a str only its syntax matters
        _check_encoding_name(encoding, name)
    if not _VERSION.fullmatch(version):
        raise URDFSyntaxError(f"{name}: <?xml ...?>: version {version!r} is not an XML 1.x version")
    if standalone is not None and standalone not in ("yes", "no"):
        raise URDFSyntaxError(f"{name}: <?xml ...?>: standalone {standalone!r} is neither 'yes' nor 'no'")
    prefix = text[:start]
    kept_lines = "\n" * len(_LINE_BREAK.findall(text, 0, match.end()))
    return DecodedXML(kept_lines + text[match.end():], _describe(prefix) if prefix else None)


class ElementLocator:
    """Where each element of a parsed tree starts in its text (`Location`), by a second,
    expat-only pass over the same text, made on first use (files without warnings pay
    nothing). ElementTree keeps no line numbers; both passes meet every element in
    document order, so the n-th start tag is ``root.iter()``'s n-th element. Build it
    before the tree changes (MJCF splices its includes in)."""

    def __init__(self, file: str, text: str, root: ET.Element) -> None:
        self.file = file
        self._text = text
        self._order = {id(e): i for i, e in enumerate(root.iter())}
        self._starts: list[tuple[int, int]] | None = None

    def position(self, element: ET.Element) -> int:
        """The element's index in document order (-1: not of this tree)."""
        return self._order.get(id(element), -1)

    def __contains__(self, element: ET.Element) -> bool:
        return id(element) in self._order

    def at(self, position: int) -> Location | None:
        """The `Location` of the element at ``position`` in document order; the file's
        start for what precedes the root (-1: the declaration, text before it)."""
        if position < 0:
            return Location(self.file, 1, 1)
        if self._starts is None:
            self._starts = _start_tags(self._text)
        if position >= len(self._starts):
            return Location(self.file)
        line, column = self._starts[position]
        return Location(self.file, line, column)

    def locate(self, element: ET.Element) -> Location | None:
        return self.at(self.position(element)) if element in self else None


def _start_tags(text: str) -> list[tuple[int, int]]:
    """(line, column) of every start tag, in document order, both counted from 1."""
    import xml.parsers.expat

    parser = xml.parsers.expat.ParserCreate()  # no namespace processing: the order is all it needs
    starts: list[tuple[int, int]] = []

    def start(name: str, attributes: object) -> None:
        starts.append((parser.CurrentLineNumber, parser.CurrentColumnNumber + 1))

    parser.StartElementHandler = start
    with contextlib.suppress(xml.parsers.expat.ExpatError):  # ElementTree parsed it: what was seen stands
        parser.Parse(text, True)
    return starts
