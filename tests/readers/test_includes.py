"""The files a model's reading opens (`fkref.readers.includes`): what each format's
include elements name, resolved as its reader resolves them; anything that cannot be
told says why (the model is then checked)."""

from __future__ import annotations

from pathlib import Path

import pytest

from fkref.readers.includes import files_read

XACRO = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def _write(root: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)


def _names(root: Path, files) -> set[str]:
    return {Path(f).relative_to(root).as_posix() for f in files}


def test_xacro_includes_through_find_dirname_args_and_literal_yaml(tmp_path):
    # Relative to the including file, as xacro resolves them; $(dirname) is that file's folder.
    _write(tmp_path, {
        ".git/HEAD": "",  # the repository's top: $(find pkg) searches below it
        "desc/package.xml": "<package><name>desc</name></package>",
        "desc/urdf/robot.urdf.xacro": f'<robot name="r" {XACRO}>'
        '<xacro:arg name="hand" default="hands/open.xacro"/>'
        '<xacro:include filename="$(find desc)/urdf/arm.xacro"/>'
        '<xacro:include filename="$(arg hand)"/>'
        '<xacro:property name="p" value="${xacro.load_yaml(\'$(find desc)/config/joints.yaml\')}"/>'
        '<link name="base"/></robot>',
        "desc/urdf/arm.xacro": f'<robot {XACRO}><xacro:include filename="$(dirname)/../macros/common.xacro"/>'
                               '<link name="arm"/></robot>',
        "desc/macros/common.xacro": f'<robot {XACRO}><link name="common"/></robot>',
        "desc/urdf/hands/open.xacro": f'<robot {XACRO}><link name="hand"/></robot>',
        "desc/urdf/hands/closed.xacro": f'<robot {XACRO}><link name="hand"/></robot>',
        "desc/config/joints.yaml": "a: 1\n",
    })
    model = tmp_path / "desc/urdf/robot.urdf.xacro"
    read = files_read(model)
    assert read.unknown == ""
    assert _names(tmp_path, read.files) == {"desc/urdf/robot.urdf.xacro", "desc/urdf/arm.xacro",
                                            "desc/macros/common.xacro", "desc/urdf/hands/open.xacro",
                                            "desc/config/joints.yaml"}
    by_argument = files_read(model, {"hand": "hands/closed.xacro"})  # the run's name:=value wins
    assert "desc/urdf/hands/closed.xacro" in _names(tmp_path, by_argument.files)
    assert "desc/urdf/hands/open.xacro" not in _names(tmp_path, by_argument.files)


@pytest.mark.parametrize("include, why", [
    ('<xacro:include filename="${prefix}.xacro"/>', "a filename built from a property"),
    ('<xacro:include filename="$(arg side).xacro"/>', "$(arg side) has no value"),
    ('<xacro:include filename="$(find nowhere_pkg)/a.xacro"/>', "$(find nowhere_pkg): unknown package"),
    ('<xacro:include filename="$(env HOME)/a.xacro"/>', "a filename with $(env ...)"),
    ('<xacro:include filename="parts/*.xacro"/>', "an include of a glob"),
    ('<xacro:property name="k" value="${xacro.load_yaml(path)}"/>', "load_yaml of an expression"),
])
def test_what_a_xacro_file_does_not_tell_is_named(tmp_path, monkeypatch, include, why):
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path))
    model = tmp_path / "robot.urdf.xacro"
    model.write_text(f'<robot name="r" {XACRO}>{include}<link name="a"/></robot>')
    read = files_read(model)
    assert why in read.unknown and "robot.urdf.xacro" in read.unknown
    assert read.files[0] == model


def test_mjcf_includes_count_in_both_places_mujoco_looks(tmp_path):
    # MuJoCo looks for a nested include relative to the model's folder first, then to the
    # including file's: both count, whichever exists.
    _write(tmp_path, {
        "scene.xml": '<mujoco model="m"><include file="parts/arm.xml"/><worldbody/></mujoco>',
        "parts/arm.xml": '<mujocoinclude><include file="hand.xml"/></mujocoinclude>',
        "parts/hand.xml": '<mujocoinclude><body name="hand"/></mujocoinclude>',
    })
    read = files_read(tmp_path / "scene.xml")
    assert read.unknown == ""
    assert _names(tmp_path, read.files) == {"scene.xml", "parts/arm.xml", "hand.xml", "parts/hand.xml"}


def test_sdformat_includes_by_path_and_model_uri(tmp_path, monkeypatch):
    _write(tmp_path, {
        "world.sdf": '<sdf version="1.9"><model name="m"><include><uri>parts/arm.sdf</uri></include>'
                     '<include><uri>model://gripper</uri></include></model></sdf>',
        "parts/arm.sdf": '<sdf version="1.9"><model name="arm"><link name="a"/></model></sdf>',
        "models/gripper/model.sdf": '<sdf version="1.9"><model name="g"><include><uri>finger.sdf</uri></include>'
                                    '</model></sdf>',
        "models/gripper/finger.sdf": '<sdf version="1.9"><model name="f"><link name="f"/></model></sdf>',
    })
    monkeypatch.setenv("SDF_PATH", str(tmp_path / "models"))
    monkeypatch.delenv("GZ_SIM_RESOURCE_PATH", raising=False)
    read = files_read(tmp_path / "world.sdf")
    assert read.unknown == ""
    names = _names(tmp_path, read.files)
    assert {"world.sdf", "parts/arm.sdf", "models/gripper", "models/gripper/finger.sdf"} <= names
    unknown = tmp_path / "odd.sdf"
    unknown.write_text('<sdf version="1.9"><model name="m"><include><uri>https://x/y</uri></include></model></sdf>')
    assert "a scheme fkref does not follow" in files_read(unknown).unknown


def test_a_urdf_reads_only_itself_and_a_file_that_is_not_xml_is_unknown(tmp_path):
    urdf = tmp_path / "a.urdf"
    urdf.write_text('<robot name="r"><link name="a"/></robot>')
    assert files_read(urdf).files == (urdf,) and files_read(urdf).unknown == ""
    broken = tmp_path / "b.xml"
    broken.write_text('<mujoco model="m"><worldbody>')
    assert files_read(broken).unknown.startswith(f"{broken}: ")
