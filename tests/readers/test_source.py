"""Model files are read once and decoded as an XML processor would (fkref.readers.source)."""

from __future__ import annotations

import io
import os
import sys
import threading
import xml.etree.ElementTree as ET
from types import SimpleNamespace

import pytest

import fkref
from fkref.readers.source import ModelSource, decode_xml, read_source

BODY = '<robot name="r"><link name="caf\u00e9"/><link name="arm"/>' \
       '<joint name="j" type="continuous"><parent link="caf\u00e9"/><child link="arm"/></joint></robot>'


def declared(encoding: str) -> str:
    return f'<?xml version="1.0" encoding="{encoding}"?>\n{BODY}'


ENCODED = {
    # 'é' is the single byte 0xE9 here: not UTF-8, so only the declaration makes it right.
    "iso-8859-1": declared("ISO-8859-1").encode("latin-1"),
    "windows-1252": declared("windows-1252").encode("cp1252"),
    "utf-16 (BOM, little-endian)": b"\xff\xfe" + declared("UTF-16").encode("utf-16-le"),
    "utf-16 (BOM, big-endian)": b"\xfe\xff" + declared("UTF-16").encode("utf-16-be"),
    "utf-16 without declaration (BOM)": b"\xff\xfe" + BODY.encode("utf-16-le"),
    "utf-8 with BOM": b"\xef\xbb\xbf" + declared("UTF-8").encode(),
    "utf-8 undeclared": BODY.encode(),
}


@pytest.mark.parametrize("case", list(ENCODED))
def test_declared_encodings_load_and_text_gives_the_same_names(case, tmp_path):
    path = tmp_path / "robot.urdf"
    path.write_bytes(ENCODED[case])
    robot = fkref.load_urdf(path)
    assert robot.link_names == ("caf\u00e9", "arm")
    assert robot.warnings == ()
    source = read_source(path)
    assert source.data == ENCODED[case] and source.name == str(path)
    # What engines get: a str without declaration, which any parser reads as UTF-8.
    text = source.text
    assert isinstance(text, str) and "<?xml" not in text and "\ufeff" not in text
    root = ET.fromstring(text)
    assert [e.get("name") for e in root.findall("link")] == ["caf\u00e9", "arm"]
    link = ET.fromstring(text.encode("utf-8")).find("link")
    assert link is not None and link.get("name") == "caf\u00e9"
    assert source.load().link_names == robot.link_names


def test_iso_8859_1_read_as_utf8_would_be_wrong():
    # The test above is meaningful: these bytes are not UTF-8.
    with pytest.raises(UnicodeDecodeError):
        ENCODED["iso-8859-1"].decode("utf-8")


def test_str_with_an_encoding_declaration_still_parses():
    for encoding in ("UTF-16", "ISO-8859-1", "utf-8"):
        assert fkref.parse_urdf(declared(encoding)).link_names == ("caf\u00e9", "arm")


@pytest.mark.parametrize(
    "data, fragments",
    [
        (BODY.encode("latin-1"), ["cannot decode as UTF-8: byte 0xe9 at line 1, column 31"]),
        (declared("us-ascii").encode("latin-1"), ["cannot decode as us-ascii: byte 0xe9 at line 2"]),
        (declared("klingon").encode(), ["<?xml ...?>: unknown encoding 'klingon'"]),
        (declared("base64").encode(), ["'base64' is not a text encoding"]),
        (declared("UTF-16").encode(), ["declares encoding 'UTF-16' but the file is not UTF-16"]),
        (b"\xef\xbb\xbf" + declared("ISO-8859-1").encode(), ["declares encoding 'ISO-8859-1' but the file is UTF-8 (byte order mark)"]),
        (b"\xff\xfe" + declared("ISO-8859-1").encode("utf-16-le"), ["but the file is UTF-16 (byte order mark)"]),
        (b'<?xml version="2.0"?>' + BODY.encode(), ["version '2.0' is not an XML 1.x version"]),
        (b'<?xml version="1.0" standalone="maybe"?>' + BODY.encode(), ["standalone 'maybe'"]),
        (b'<?xml encoding="utf-8"?>' + BODY.encode(), ["malformed XML declaration"]),
    ],
)
def test_undecodable_bytes_and_bad_declarations_are_one_line_errors(data, fragments, tmp_path):
    path = tmp_path / "enc.urdf"
    path.write_bytes(data)
    with pytest.raises(fkref.URDFSyntaxError) as info:
        fkref.load_urdf(path)
    message = str(info.value)
    assert message.startswith(f"{path}: ") and "\n" not in message, message
    for fragment in fragments:
        assert fragment in message, (fragment, message)
    with pytest.raises(fkref.URDFSyntaxError):  # the engines' text fails the same way
        _ = read_source(path).text


def test_dropped_text_keeps_line_numbers_in_messages():
    text = '\n\n<?xml version="1.0"?>\n<robot name="r">\n<link name="a">\n</robot>'
    with pytest.raises(fkref.URDFSyntaxError, match="mismatched tag: line 6, column 2"):
        fkref.parse_urdf(text)
    assert decode_xml(text, "t").text.count("\n") == text.count("\n")


def test_stdin_is_read_once(monkeypatch):
    data = ENCODED["iso-8859-1"]
    monkeypatch.setattr(sys, "stdin", SimpleNamespace(buffer=io.BytesIO(data)))
    source = read_source("-")
    assert source == ModelSource(data, "<stdin>")
    assert source.load().link_names == ("caf\u00e9", "arm")
    assert sys.stdin.buffer.read() == b""  # consumed: nobody may read it again
    monkeypatch.setattr(sys, "stdin", SimpleNamespace(buffer=io.BytesIO(BODY.encode())))
    assert fkref.load_urdf("-").source == "<stdin>"


def test_a_pipe_like_process_substitution_is_read_once():
    # <(cmd) is /dev/fd/N: a pipe that can be read once, so the bytes must be kept.
    read_end, write_end = os.pipe()

    def write() -> None:
        os.write(write_end, BODY.encode())
        os.close(write_end)

    writer = threading.Thread(target=write)
    writer.start()
    try:
        source = read_source(f"/dev/fd/{read_end}")
    finally:
        writer.join()
        os.close(read_end)
    assert source.data == BODY.encode()
    assert source.load().link_names == ("caf\u00e9", "arm")
    assert source.text == BODY


def test_non_utf8_file_name_is_printable(tmp_path, capsys):
    path = tmp_path / os.fsdecode(b"bad\xff.urdf")
    path.write_bytes(BODY.encode())
    source = read_source(path)
    print(source.name)
    assert "bad\\xff.urdf" in capsys.readouterr().out
    source.name.encode("utf-8")  # no surrogates left: prints anywhere
    assert source.load().source == source.name
    path.write_bytes(b"<robot")
    with pytest.raises(fkref.URDFSyntaxError) as info:
        fkref.load_urdf(path)
    assert str(info.value).startswith(f"{tmp_path}/bad\\xff.urdf: not well-formed XML")
    str(info.value).encode("utf-8")
    with pytest.raises(fkref.URDFError, match=r"bad\\xffx\.urdf: cannot read: No such file"):
        read_source(tmp_path / os.fsdecode(b"bad\xffx.urdf"))


@pytest.mark.parametrize("bad", [None, 3, ["robot.urdf"]])
def test_read_source_of_a_non_path_says_what_it_expects(bad):
    with pytest.raises(fkref.URDFError, match=f"expected a URDF file path .*got {type(bad).__name__}"):
        read_source(bad)


def test_read_errors_name_the_file(tmp_path):
    (tmp_path / "robots").mkdir()
    with pytest.raises(fkref.URDFError, match=r"robots: cannot read: Is a directory"):
        read_source(tmp_path / "robots")
