"""xacro files are expanded by the real xacro processor (fkref.readers.xacro.expand)."""

from __future__ import annotations

import io
import sys
from types import SimpleNamespace

import numpy as np
import pytest

from fkref import URDFError
from fkref.errors import XacroError
from fkref.readers.source import read_source
from fkref.readers.urdf.reader import parse_urdf
from fkref.readers.xacro.expand import expand_xacro, is_xacro, parse_package_path, split_xacro_args

pytest.importorskip("xacro")

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'

ARM = f"""<?xml version="1.0"?>
<robot name="arm" {NS}>
  <xacro:arg name="reach" default="0.5"/>
  <xacro:property name="reach" value="$(arg reach)"/>
  <xacro:macro name="segment" params="name parent length">
    <link name="${{name}}"/>
    <joint name="${{name}}_joint" type="revolute">
      <parent link="${{parent}}"/>
      <child link="${{name}}"/>
      <origin xyz="${{length}} 0 0"/>
      <axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="10" velocity="1"/>
    </joint>
  </xacro:macro>
  <link name="base"/>
  <xacro:segment name="upper" parent="base" length="${{reach}}"/>
  <xacro:segment name="lower" parent="upper" length="${{reach * 2}}"/>
</robot>
"""

PART = f"""<?xml version="1.0"?>
<robot {NS}>
  <xacro:macro name="tool" params="parent">
    <link name="tool"/>
    <joint name="tool_joint" type="fixed">
      <parent link="${{parent}}"/>
      <child link="tool"/>
      <origin xyz="0 0 0.25"/>
    </joint>
  </xacro:macro>
</robot>
"""

WITH_INCLUDE = f"""<?xml version="1.0"?>
<robot name="r" {NS}>
  <xacro:include filename="$(find mypkg)/urdf/part.xacro"/>
  <link name="base"/>
  <xacro:tool parent="base"/>
</robot>
"""


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def make_package(root, folder="mypkg", package_xml_name=None):
    pkg = root / folder
    write(pkg / "urdf" / "part.xacro", PART)
    if package_xml_name is not None:
        write(pkg / "package.xml", f"<package format='3'><name>{package_xml_name}</name></package>")
    return pkg


def joint_xyz(source, joint):
    robot = source.load()
    found = [j for j in robot.joints if j.name == joint]
    assert found, [j.name for j in robot.joints]
    return np.asarray(found[0].origin.xyz, dtype=float)


def test_macro_arm_expands_and_loads(tmp_path):
    path = write(tmp_path / "arm.urdf.xacro", ARM)
    source = read_source(path)
    assert source.format == "urdf" and source.name == str(path)
    assert b"xacro:macro" not in source.data and b"${" not in source.data
    robot = source.load()
    assert set(robot.link_names) == {"base", "upper", "lower"}
    assert {j.name for j in robot.joints} == {"upper_joint", "lower_joint"}
    assert robot.warnings == ()
    # the same through expand_xacro directly
    assert set(parse_urdf(expand_xacro(path)).link_names) == {"base", "upper", "lower"}


def test_arg_default_and_override(tmp_path):
    path = write(tmp_path / "arm.xacro", ARM)
    np.testing.assert_allclose(joint_xyz(read_source(path), "lower_joint"), [1.0, 0, 0])
    overridden = read_source(path, xacro_args={"reach": "0.2"})
    np.testing.assert_allclose(joint_xyz(overridden, "upper_joint"), [0.2, 0, 0])
    np.testing.assert_allclose(joint_xyz(overridden, "lower_joint"), [0.4, 0, 0])
    args, rest = split_xacro_args(["reach:=0.3", "lower_joint=0.1"])
    np.testing.assert_allclose(joint_xyz(read_source(path, xacro_args=args), "upper_joint"), [0.3, 0, 0])
    assert rest == ["lower_joint=0.1"]


def test_find_through_ros_package_path(tmp_path, monkeypatch):
    make_package(tmp_path / "ws" / "src")
    monkeypatch.setenv("ROS_PACKAGE_PATH", f"{tmp_path / 'nothing'}:{tmp_path / 'ws'}")
    path = write(tmp_path / "robot" / "robot.xacro", WITH_INCLUDE)
    robot = read_source(path).load()
    assert set(robot.link_names) == {"base", "tool"}


def test_find_through_package_xml_name(tmp_path, monkeypatch):
    make_package(tmp_path / "ws", folder="some_folder", package_xml_name="mypkg")
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "ws"))
    path = write(tmp_path / "robot.xacro", WITH_INCLUDE)
    assert set(read_source(path).load().link_names) == {"base", "tool"}


def test_find_through_explicit_mapping_which_wins(tmp_path, monkeypatch):
    elsewhere = tmp_path / "elsewhere"
    write(elsewhere / "mypkg" / "urdf" / "part.xacro", "<robot><oops/></robot")  # broken: must not be used
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(elsewhere))
    pkg = make_package(tmp_path / "real")
    path = write(tmp_path / "robot.xacro", WITH_INCLUDE)
    source = read_source(path, package_paths={"mypkg": str(pkg)})
    assert set(source.load().link_names) == {"base", "tool"}
    name, directory = parse_package_path(f"mypkg={pkg}")
    assert (name, directory) == ("mypkg", str(pkg))
    assert set(read_source(path, package_paths=dict([(name, directory)])).load().link_names) == {"base", "tool"}


def test_unknown_package_is_one_line_naming_it(tmp_path, monkeypatch, capsys):
    make_package(tmp_path / "ws", folder="otherpkg")
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "ws"))
    path = write(tmp_path / "robot.urdf.xacro", WITH_INCLUDE)
    with pytest.raises(XacroError) as info:
        read_source(path)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: ")
    assert "unknown package 'mypkg'" in message and "'otherpkg'" in message
    assert capsys.readouterr() == ("", "")  # xacro printed nothing
    monkeypatch.delenv("ROS_PACKAGE_PATH")
    with pytest.raises(XacroError, match="unknown package 'mypkg'.*ROS_PACKAGE_PATH is not set"):
        read_source(path)


def test_undefined_property_is_one_line_naming_the_file(tmp_path, capsys):
    path = write(tmp_path / "robot.urdf.xacro", ARM.replace("${name}_joint", "${name}_${nope}"))
    with pytest.raises(XacroError) as info:
        read_source(path)
    message = str(info.value)
    assert isinstance(info.value, URDFError)
    assert "\n" not in message and "Traceback" not in message
    assert message.startswith(f"{path}: xacro: ")
    assert "nope" in message and "'segment'" in message
    assert capsys.readouterr() == ("", "")


@pytest.mark.parametrize(
    "body, fragment",
    [
        ('<link name="a"/><xacro:nosuch/>', "unknown macro name: xacro:nosuch"),
        ('<xacro:include filename="missing.xacro"/>', "missing.xacro"),
        ('<link name="${1/0}"/>', "division by zero"),
        ('<link name="$(arg undeclared)"/>', "undeclared"),
    ],
)
def test_other_xacro_errors_are_one_line(tmp_path, body, fragment, capsys):
    path = write(tmp_path / "r.xacro", f'<robot name="r" {NS}>{body}</robot>')
    with pytest.raises(XacroError) as info:
        read_source(path)
    message = str(info.value)
    assert "\n" not in message and message.startswith(f"{path}: ") and fragment in message
    assert capsys.readouterr() == ("", "")


def test_error_in_included_file_says_where(tmp_path):
    pkg = make_package(tmp_path)
    write(pkg / "urdf" / "part.xacro", PART.replace("${parent}", "${missing_parent}"))
    path = write(tmp_path / "robot.xacro", WITH_INCLUDE)
    with pytest.raises(XacroError, match=r"missing_parent.*in macro 'tool'"):
        read_source(path, package_paths={"mypkg": str(pkg)})


def test_is_xacro_by_extension_and_namespace(tmp_path):
    urdf = b'<robot name="r"><link name="a"/></robot>'
    assert is_xacro("robot.xacro", urdf) and is_xacro("robot.urdf.xacro", urdf) and is_xacro("R.XACRO", urdf)
    assert not is_xacro("robot.urdf", urdf) and not is_xacro(None, urdf) and not is_xacro("-", urdf)
    namespaced = f'<?xml version="1.0"?>\n<robot name="r" {NS}><link name="${{n}}"/></robot>'.encode()
    assert is_xacro("robot.urdf", namespaced) and is_xacro(None, namespaced)
    other_prefix = b'<robot name="r" xmlns:x="http://ros.org/wiki/xacro"><x:property name="n" value="a"/></robot>'
    assert is_xacro(None, other_prefix)
    assert is_xacro(None, b'<robot name="r"><xacro:include filename="a.xacro"/></robot>')
    # xacro's own output keeps the declaration: that is URDF, read as written
    output = f'<?xml version="1.0"?>\n<!-- made by xacro: ${{x}} -->\n<robot name="r" {NS}><link name="a"/></robot>'
    assert not is_xacro("robot.urdf", output.encode())
    # ${...} without the namespace: URDF with leftovers (linted), not expanded
    assert not is_xacro("robot.urdf", b'<robot name="r"><link name="${n}"/></robot>')


def test_xacro_from_stdin_is_expanded_with_includes_from_the_working_directory(tmp_path, monkeypatch):
    pkg = make_package(tmp_path)
    monkeypatch.chdir(tmp_path)
    text = WITH_INCLUDE.replace("$(find mypkg)/urdf/part.xacro", "mypkg/urdf/part.xacro")
    monkeypatch.setattr(sys, "stdin", SimpleNamespace(buffer=io.BytesIO(text.encode())))
    source = read_source("-")
    assert source.name == "<stdin>"
    assert set(source.load().link_names) == {"base", "tool"}
    assert pkg.exists()


def test_lint_warnings_of_the_expansion_name_the_xacro_file(tmp_path):
    path = write(tmp_path / "robot.urdf.xacro", ARM.replace(' effort="10"', ""))
    robot = read_source(path).load()
    assert robot.warnings, "a <limit> without effort should warn"
    assert all(str(w.message).startswith(f"{path}: ") for w in robot.warnings)
    assert any("effort" in w.message for w in robot.warnings)


def test_split_xacro_args():
    args, rest = split_xacro_args(["arm:=left", "joint1=0.3", "prefix:=", "url:=a:=b", "j2=1,2", "arm:=right"])
    assert args == {"arm": "right", "prefix": "", "url": "a:=b"}
    assert rest == ["joint1=0.3", "j2=1,2"]
    assert split_xacro_args([]) == ({}, [])
    assert split_xacro_args([":=x", "1a:=2"]) == ({}, [":=x", "1a:=2"])


@pytest.mark.parametrize("text", ["mypkg", "=dir", "mypkg=", "my pkg=.", "mypkg=/no/such/dir"])
def test_parse_package_path_rejects_bad_input(text):
    with pytest.raises(ValueError, match="--package-path"):
        parse_package_path(text)


def test_urdf_reads_exactly_as_before(tmp_path):
    data = b'<?xml version="1.0"?>\n<robot name="r" ' + NS.encode() + b'>\n<link name="a"/>\n</robot>\n'
    path = tmp_path / "robot.urdf"
    path.write_bytes(data)
    source = read_source(path, xacro_args={"x": "1"}, package_paths={"p": str(tmp_path)})
    assert source.data == data and source.name == str(path) and source.format == "urdf"
    assert read_source(path) == source
    leftover = tmp_path / "leftover.urdf"
    leftover.write_bytes(b'<robot name="r"><link name="a"/><link name="${n}"/></robot>')
    assert read_source(leftover).data == leftover.read_bytes()


def _repository(root, reach="0.25"):
    """A repository: mypkg (its package.xml) with the model including its own part, and
    a sibling package the model includes too."""
    (root / ".git").mkdir(parents=True)
    pkg = make_package(root / "src", package_xml_name="mypkg")
    write(pkg / "urdf" / "part.xacro", PART.replace("0 0 0.25", f"0 0 {reach}"))
    other = make_package(root / "src", folder="other", package_xml_name="other_pkg")
    write(other / "urdf" / "part.xacro", PART.replace('name="tool"', 'name="other_tool"'))  # another macro
    model = WITH_INCLUDE.replace('<link name="base"/>',
                                 '<xacro:include filename="$(find other_pkg)/urdf/part.xacro"/><link name="base"/>', 1)
    return write(pkg / "urdf" / "robot.urdf.xacro", model)


def test_find_resolves_to_the_enclosing_package_and_its_repository_without_ros_package_path(tmp_path, monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    model = _repository(tmp_path / "repo")
    assert joint_xyz(read_source(model), "tool_joint") == pytest.approx((0, 0, 0.25))


def test_each_revision_resolves_to_its_own_tree_before_ros_package_path(tmp_path, monkeypatch):
    old, new = _repository(tmp_path / "old", "0.25"), _repository(tmp_path / "new", "0.5")
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "old" / "src"))  # another tree on the path
    assert joint_xyz(read_source(new), "tool_joint") == pytest.approx((0, 0, 0.5))
    assert joint_xyz(read_source(old), "tool_joint") == pytest.approx((0, 0, 0.25))


def test_outside_a_repository_only_the_enclosing_package_is_found(tmp_path, monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    model = _repository(tmp_path / "repo")
    (tmp_path / "repo" / ".git").rmdir()  # no repository: the sibling package is not searched for
    with pytest.raises(XacroError, match="unknown package 'other_pkg'"):
        read_source(model).load()
