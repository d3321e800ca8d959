"""Lint names the user's file, line and column of the element at fault: in URDF, in the
.xacro line that wrote it (through macros and includes), in MJCF includes and SDFormat.

Expected lines are found by searching the test's own text, never read from fkref."""

from __future__ import annotations

from fkref.readers.lint import Location
from fkref.readers.mjcf.reader import parse_mjcf
from fkref.readers.sdf.reader import parse_sdf
from fkref.readers.source import read_source
from fkref.readers.urdf.reader import parse_urdf

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def where(text: str, needle: str, file: str) -> Location:
    """The line and column (from 1) of the start tag that ``needle`` begins, found once."""
    assert text.count(needle) == 1, needle
    before = text[: text.index(needle)]
    return Location(file, before.count("\n") + 1, len(before) - (before.rfind("\n") + 1) + 1)


URDF = """<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <link name="b">
    <inertial>
      <mass value="-1"/>
      <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="b"/>
       <axis xyz="0 0 2"/>
    <limit lower="0" upper="0" effort="1" velocity="1"/>
  </joint>
</robot>
"""


def test_urdf_warnings_name_the_line_and_column_of_their_element():
    robot = parse_urdf(URDF, "arm.urdf")
    located = {w.code: w.location for w in robot.warnings}
    assert located == {
        "mass_negative": where(URDF, '<mass value="-1"', "arm.urdf"),
        "axis_not_unit": where(URDF, '<axis xyz="0 0 2"', "arm.urdf"),
        "range_single_point": where(URDF, '<limit lower="0"', "arm.urdf"),
    }
    assert str(located["axis_not_unit"]) == f"arm.urdf:12:{URDF.splitlines()[11].index('<') + 1}"


def test_lines_count_from_the_file_not_from_after_its_declaration():
    text = '\n\n<?xml version="1.0"?>\n' + URDF.split("\n", 1)[1]  # blank lines before the declaration
    robot = parse_urdf(text, "arm.urdf")
    assert {w.code: w.location for w in robot.warnings}["axis_not_unit"] == where(text, "<axis", "arm.urdf")
    assert robot.warnings[0].code == "text_before_declaration" and robot.warnings[0].location == Location("arm.urdf", 1, 1)


PARTS = f"""<?xml version="1.0"?>
<robot {NS}>
  <xacro:macro name="segment" params="name parent axis">
    <link name="${{name}}"/>
    <joint name="${{name}}_j" type="continuous">
      <parent link="${{parent}}"/><child link="${{name}}"/>
      <axis xyz="${{axis}}"/>
    </joint>
  </xacro:macro>
</robot>
"""

ARM = f"""<?xml version="1.0"?>
<robot name="arm" {NS}>
  <xacro:include filename="parts.xacro"/>
  <link name="base"/>
  <xacro:segment name="s1" parent="base" axis="0 0 2"/>
  <joint name="tip" type="revolute">
    <parent link="s1"/><child link="tip"/>
    <limit lower="1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="tip"/>
  <xacro:element xacro:name="link" name="made"/>
  <joint name="made_j" type="revolute">
    <parent link="tip"/><child link="made"/>
    <limit lower="2" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>
"""


def test_xacro_warnings_name_the_xacro_line_through_macros_and_includes(tmp_path, monkeypatch):
    (tmp_path / "parts.xacro").write_text(PARTS)
    (tmp_path / "arm.urdf.xacro").write_text(ARM)
    monkeypatch.chdir(tmp_path)
    source = read_source("arm.urdf.xacro")
    robot = source.load()
    located = {(w.code, w.message.split(": ")[1]): w.location for w in robot.warnings}
    assert located == {
        # written in the macro's body, in the included file
        ("axis_not_unit", "<joint name='s1_j'> <axis>"): where(PARTS, '<axis xyz="${axis}"', "parts.xacro"),
        # written in the file itself (the expansion's own line differs)
        ("range_single_point", "<joint name='tip'> <limit>"): where(ARM, '<limit lower="1"', "arm.urdf.xacro"),
        ("range_single_point", "<joint name='made_j'> <limit>"): where(ARM, '<limit lower="2"', "arm.urdf.xacro"),
    }
    # The engines get the expansion without fkref's marks.
    assert "_fkref_at" not in source.text and "_fkref_at" not in source.data.decode()


def test_an_element_xacro_builds_itself_is_named_by_its_file_alone(tmp_path, monkeypatch):
    arm = ARM.replace('<limit lower="2" upper="2"', '<limit lower="0" upper="1"').replace(
        '<xacro:element xacro:name="link" name="made"/>',
        '<link name="made"><xacro:element xacro:name="inertial"><mass value="-3"/></xacro:element></link>')
    (tmp_path / "parts.xacro").write_text(PARTS)
    (tmp_path / "arm.urdf.xacro").write_text(arm)
    monkeypatch.chdir(tmp_path)
    robot = read_source("arm.urdf.xacro").load()
    negative = [w for w in robot.warnings if w.code == "mass_negative"]
    # <mass> was written (and marked) inside the <xacro:element>: traced; its parent was not.
    assert [w.location for w in negative] == [where(arm, '<mass value="-3"', "arm.urdf.xacro")]


MJCF_TOP = """<mujoco>
  <worldbody>
    <include file="arm.xml"/>
  </worldbody>
</mujoco>
"""
MJCF_ARM = """<mujoco>
  <body name="a">
    <joint name="j" type="hinge" range="1 1"/>
    <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
  </body>
</mujoco>
"""


def test_mjcf_warnings_in_an_included_file_name_that_file(tmp_path):
    (tmp_path / "arm.xml").write_text(MJCF_ARM)
    robot = parse_mjcf(MJCF_TOP, str(tmp_path / "top.xml"), str(tmp_path))
    [warning] = [w for w in robot.warnings if w.code == "range_ignored"]
    assert warning.location is not None and warning.location.file.endswith("arm.xml")
    expected = where(MJCF_ARM, '<joint name="j"', warning.location.file)
    assert (warning.location.line, warning.location.column) == (expected.line, expected.column)


SDF = """<?xml version="1.0"?>
<sdf version="1.9">
  <model name="m">
    <link name="a"/>
    <link name="b"/>
    <joint name="j" type="revolute">
      <parent>a</parent><child>b</child>
      <axis><xyz>0 0 1</xyz>
        <limit><lower>2</lower><upper>1</upper></limit></axis>
    </joint>
  </model>
</sdf>
"""


def test_sdformat_warnings_name_their_line():
    robot = parse_sdf(SDF, "m.sdf")
    [warning] = [w for w in robot.warnings if w.code == "lower_above_upper"]
    assert warning.location == where(SDF, "<limit>", "m.sdf")
