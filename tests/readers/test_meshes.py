"""Mesh files that do not resolve are lint (``mesh_missing``), named by element and line."""

from __future__ import annotations

from fkref.readers.source import read_source
from fkref.readers.urdf.reader import parse_urdf


def model(meshes: list[str]) -> str:
    visuals = "".join(f'<visual><geometry><mesh filename="{m}"/></geometry></visual>' for m in meshes)
    return f'<robot name="r">\n<link name="a">\n{visuals}\n</link>\n</robot>\n'


def missing(path) -> list[str]:
    return [w.message for w in read_source(path).load().warnings if w.code == "mesh_missing"]


def package(root, name="arm_description"):
    (root / "meshes").mkdir(parents=True)
    (root / "meshes" / "base.stl").write_bytes(b"solid")
    (root / "package.xml").write_text(f"<package><name>{name}</name></package>")


def test_meshes_that_exist_pass_and_the_missing_one_is_named(tmp_path):
    package(tmp_path / "arm_description")
    urdf = tmp_path / "arm_description" / "urdf" / "arm.urdf"
    urdf.parent.mkdir()
    written = ["package://arm_description/meshes/base.stl", "../meshes/base.stl",
               f"file://{tmp_path}/arm_description/meshes/base.stl", "package://arm_description/meshes/gone.stl",
               "http://example.com/x.stl"]  # fetched by nobody: not checked
    urdf.write_text(model(written))
    [message] = missing(urdf)
    assert "'package://arm_description/meshes/gone.stl'" in message and "has no 'meshes/gone.stl'" in message
    [warning] = [w for w in read_source(urdf).load().warnings if w.code == "mesh_missing"]
    column = urdf.read_text().splitlines()[2].index('<mesh filename="package://arm_description/meshes/gone') + 1
    assert warning.location is not None and (warning.location.line, warning.location.column) == (3, column)


def test_an_installed_share_folder_counts_as_the_package(tmp_path):
    # example-robot-data installs as share/example-robot-data, its package.xml saying another name.
    package(tmp_path / "share" / "example-robot-data", name="example_robot_descriptions")
    urdf = tmp_path / "share" / "example-robot-data" / "robots" / "arm.urdf"
    urdf.parent.mkdir()
    urdf.write_text(model(["package://example-robot-data/meshes/base.stl"]))
    assert missing(urdf) == []


def test_unknown_and_empty_packages_and_relative_paths_are_named(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(model(["package://nowhere/a.stl", "package:///x/a.stl", "meshes/a.stl"]))
    texts = missing(urdf)  # three problems, one warning each
    assert len(texts) == 3
    assert "no package 'nowhere'" in texts[0]
    assert "the package name is empty" in texts[1]
    assert f"no file '{tmp_path / 'meshes' / 'a.stl'}'" in texts[2]


def test_text_with_no_file_behind_it_is_not_checked():
    assert [w.code for w in parse_urdf(model(["package://nowhere/a.stl"])).warnings] == []


def test_a_xacro_models_meshes_resolve_from_its_own_folder(tmp_path):
    package(tmp_path)
    xacro = tmp_path / "arm.urdf.xacro"
    xacro.write_text(model(["meshes/base.stl", "meshes/gone.stl"]).replace(
        '<robot name="r">', '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'))
    [message] = missing(xacro)
    assert "gone.stl" in message and "base.stl" not in message
