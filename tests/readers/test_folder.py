"""The model files of a folder (`fkref.readers.folder`): every file of a model suffix is
either a model or named with the reason it is left out; only real include elements that
resolve to a file make it a part."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fkref.readers.folder import MODEL_SUFFIXES, scan_folder

ARM = ('<robot name="arm"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/>'
       '<child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>')
MJCF = ('<mujoco model="m"><worldbody><body name="b"><joint name="j" type="hinge"/><geom size="0.1"/></body>'
        '</worldbody></mujoco>')
XACRO = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def _write(root: Path, files: dict[str, str | bytes]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text)


def _names(root: Path, paths) -> list[str]:
    return [Path(p).relative_to(root).as_posix() for p in paths]


def test_an_include_in_a_comment_excludes_nothing(tmp_path):
    _write(tmp_path, {"arm.urdf": ARM.replace("<link", '<!-- <xacro:include filename="hand.urdf"/> --><link', 1),
                      "hand.urdf": ARM, "scene.xml": MJCF.replace("<worldbody>", '<!--<include file="x.xml"/>--><worldbody>'),
                      "x.xml": MJCF})
    scan = scan_folder(tmp_path)
    assert _names(tmp_path, scan.models) == ["arm.urdf", "hand.urdf", "scene.xml", "x.xml"] and not scan.left_out


def test_an_include_of_a_file_elsewhere_excludes_only_that_file(tmp_path):
    # scene.xml includes ../other/part.xml: the part.xml beside it stays a model, and so does
    # arm.urdf, though a xacro include names a file of that name in a folder that is not there.
    _write(tmp_path, {"mjcf/scene.xml": MJCF.replace("<worldbody>", '<include file="../other/part.xml"/><worldbody>'),
                      "mjcf/part.xml": MJCF, "other/part.xml": "<mujocoinclude><body name='p'/></mujocoinclude>",
                      "robot.urdf.xacro": f'<robot name="r" {XACRO}><xacro:include filename="missing/arm.urdf"/></robot>',
                      "arm.urdf": ARM})
    scan = scan_folder(tmp_path)
    assert _names(tmp_path, scan.models) == ["arm.urdf", "mjcf/part.xml", "mjcf/scene.xml", "robot.urdf.xacro"]
    assert {_names(tmp_path, [p])[0]: why for p, why in scan.left_out.items()} == {
        "other/part.xml": f"included by {tmp_path / 'mjcf/scene.xml'} (a part of that model)"}


def test_xacro_includes_resolve_through_find_and_dirname_but_not_properties(tmp_path):
    _write(tmp_path, {
        "pkg/package.xml": "<package><name>my_description</name></package>",
        "pkg/urdf/robot.urdf.xacro": (f'<robot name="r" {XACRO}><xacro:include filename="$(find my_description)/urdf/'
                                      'macro.xacro"/><xacro:include filename="$(dirname)/more.xacro"/>'
                                      '<xacro:include filename="${prefix}/prop.xacro"/>'
                                      '<xacro:include filename="$(find other_pkg)/x.xacro"/></robot>'),
        "pkg/urdf/macro.xacro": f'<robot {XACRO}><xacro:macro name="m"/></robot>',
        "pkg/urdf/more.xacro": f'<robot {XACRO}/>', "pkg/urdf/prop.xacro": f'<robot {XACRO}/>'})
    scan = scan_folder(tmp_path)
    assert _names(tmp_path, scan.models) == ["pkg/urdf/prop.xacro", "pkg/urdf/robot.urdf.xacro"]
    assert _names(tmp_path, scan.left_out) == ["pkg/package.xml", "pkg/urdf/macro.xacro", "pkg/urdf/more.xacro"]


def test_a_find_include_is_a_part_when_the_folder_is_given_relative(tmp_path, monkeypatch):
    _write(tmp_path, {"pkg/package.xml": "<package><name>d</name></package>",
                      "pkg/robot.urdf.xacro": f'<robot name="r" {XACRO}><xacro:include filename="$(find d)/m.xacro"/></robot>',
                      "pkg/m.xacro": f'<robot {XACRO}/>'})
    monkeypatch.chdir(tmp_path)
    scan = scan_folder(Path("pkg"))
    assert [p.as_posix() for p in scan.models] == ["pkg/robot.urdf.xacro"]
    assert scan.left_out[Path("pkg/m.xacro")] == "included by pkg/robot.urdf.xacro (a part of that model)"


@pytest.mark.parametrize("data", [
    b"\xef\xbb\xbf" + MJCF.encode(),  # a byte-order mark
    ('<?xml version="1.0" encoding="UTF-16"?>' + MJCF).encode("utf-16"),  # UTF-16, its mark
    ('<?xml version="1.0" encoding="UTF-16BE"?>' + MJCF).encode("utf-16-be"),  # UTF-16 without a mark
    ("<!-- " + "licence text " * 20000 + "-->\n" + MJCF).encode(),  # a 240 kB comment before the root
    ("<?xml version='1.0'?>\n<!DOCTYPE mujoco>\n<?pi x?>\n" + MJCF).encode(),
], ids=["bom", "utf16", "utf16be", "long_comment", "prolog"])
def test_an_mjcf_file_is_found_whatever_precedes_its_root(tmp_path, data):
    (tmp_path / "model.xml").write_bytes(data)
    assert _names(tmp_path, scan_folder(tmp_path).models) == ["model.xml"]


def test_other_xml_files_are_named_with_their_root(tmp_path):
    _write(tmp_path, {"package.xml": "<package/>", "launch/a.xml": "<launch/>", "empty.xml": "", "bin.xml": b"\x00\xff"})
    scan = scan_folder(tmp_path)
    assert not scan.models
    why = {_names(tmp_path, [p])[0]: w for p, w in scan.left_out.items()}
    assert why["package.xml"] == "an .xml file whose root element is <package>, not <mujoco>"
    assert why["empty.xml"] == why["bin.xml"] == "an .xml file with no XML root element"
    assert set(why) == {"package.xml", "launch/a.xml", "empty.xml", "bin.xml"}


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symbolic links here")
def test_a_symlink_whose_target_is_gone_is_a_model_to_check(tmp_path):
    (tmp_path / "gone.urdf").symlink_to(tmp_path / "nowhere.urdf")
    (tmp_path / "gone.xml").symlink_to(tmp_path / "nowhere.xml")
    assert _names(tmp_path, scan_folder(tmp_path).models) == ["gone.urdf", "gone.xml"]


def test_exclude_globs_match_the_relative_path_or_the_name(tmp_path):
    _write(tmp_path, {"a/test_arm.urdf": ARM, "a/arm.urdf": ARM, "b/arm.urdf": ARM})
    scan = scan_folder(tmp_path, exclude=["test_*", "b/*"])
    assert _names(tmp_path, scan.models) == ["a/arm.urdf"]
    assert {_names(tmp_path, [p])[0]: w for p, w in scan.left_out.items()} == {
        "a/test_arm.urdf": "excluded by --exclude test_*", "b/arm.urdf": "excluded by --exclude b/*"}


_KINDS = {"urdf": ARM, "xml": MJCF, "part": "<mujocoinclude/>", "launch": "<launch/>", "comment": "<!-- -->" + ARM}


@given(st.lists(st.tuples(st.sampled_from(["", "a/", "a/b/", ".hidden/"]), st.sampled_from(sorted(_KINDS)),
                          st.integers(0, 3), st.booleans()), min_size=1, max_size=8))
def test_every_file_of_a_model_suffix_outside_hidden_folders_is_a_model_or_named(tmp_path_factory, files):
    root = tmp_path_factory.mktemp("tree")
    written = set()
    for folder, kind, n, include in files:
        name = f"{folder}f{n}.{'urdf' if kind in ('urdf', 'comment') else 'xml'}"
        text = _KINDS[kind]
        if include and kind == "xml":  # a real include of a sibling
            text = text.replace("<worldbody>", f'<include file="f{(n + 1) % 4}.xml"/><worldbody>')
        _write(root, {name: text})
        written.add(name)
    scan = scan_folder(root)
    models, left = set(_names(root, scan.models)), set(_names(root, scan.left_out))
    assert not models & left
    assert models | left == {n for n in written if not n.startswith(".") and Path(n).suffix in MODEL_SUFFIXES}


# -- --changed-since: the models whose files changed -------------------------------------
def test_keep_changed_keeps_exactly_the_models_whose_files_or_includes_changed(tmp_path):
    from fkref.readers.folder import keep_changed
    from fkref.readers.revision import changed_files
    from tests.git_repository import Repository

    repo = Repository(tmp_path / "repo")
    macro = f'<robot {XACRO}><xacro:macro name="hand"><link name="h"/></xacro:macro></robot>'
    base = repo.commit("base", {
        "desc/package.xml": "<package><name>desc</name></package>",
        "desc/urdf/left.urdf.xacro": f'<robot name="l" {XACRO}><xacro:include filename="$(find desc)/urdf/hand.xacro"/>'
                                     '<xacro:hand/></robot>',
        "desc/urdf/right.urdf.xacro": f'<robot name="r" {XACRO}><xacro:include filename="arm.xacro"/></robot>',
        "desc/urdf/hand.xacro": macro, "desc/urdf/arm.xacro": f'<robot {XACRO}><link name="a"/></robot>',
        "desc/urdf/plain.urdf": ARM, "desc/urdf/edited.urdf": ARM,
        "desc/mjcf/scene.xml": MJCF.replace("<worldbody>", '<include file="parts/body.xml"/><worldbody>'),
        "desc/mjcf/parts/body.xml": "<mujocoinclude><body name='p'/></mujocoinclude>",
        "desc/urdf/by_property.urdf.xacro": f'<robot name="p" {XACRO}><xacro:include filename="${{x}}.xacro"/></robot>',
    })
    repo.commit("the hand", {"desc/urdf/hand.xacro": macro.replace('"h"', '"h2"')})  # left includes it
    repo.write({"desc/urdf/edited.urdf": ARM.replace('"b"', '"c"'),  # unstaged
                "desc/mjcf/parts/body.xml": "<mujocoinclude><body name='q'/></mujocoinclude>",
                "desc/urdf/new.urdf": ARM})  # untracked
    folder = repo.top / "desc"
    scan = scan_folder(folder)
    assert "desc/urdf/hand.xacro" in _names(repo.top, scan.left_out)  # a part: its model counts its changes
    kept = keep_changed(scan, changed_files(folder, base[:8]))
    assert _names(folder, kept.models) == ["mjcf/scene.xml", "urdf/by_property.urdf.xacro", "urdf/edited.urdf",
                                           "urdf/left.urdf.xacro", "urdf/new.urdf"]
    why = {_names(folder, [p])[0]: w for p, w in kept.left_out.items()}
    assert why["urdf/plain.urdf"] == why["urdf/right.urdf.xacro"] == \
        f"not changed since {base[:8]} (nor any file it includes)"
    assert why["urdf/hand.xacro"].startswith("included by")  # what the scan left out stays as it was
    assert list(kept.unknown) == [folder / "urdf/by_property.urdf.xacro"]  # checked: its includes cannot be told
    assert "a filename built from a property" in kept.unknown[folder / "urdf/by_property.urdf.xacro"]
    nothing = keep_changed(scan_folder(folder), changed_files(folder, "HEAD"))  # the working tree's changes only
    assert "urdf/plain.urdf" in _names(folder, nothing.left_out) and "urdf/edited.urdf" in _names(folder, nothing.models)
