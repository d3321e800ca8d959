"""Bad input gets one clear error from fkref's hierarchy, never a bare traceback."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fkref
from fkref.testing.strategies import urdf_models
from tests.mutations import mutated

LINKS = '<link name="base"/><link name="arm"/><link name="hand"/>'
J1 = '<joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><limit lower="-1" upper="1"/></joint>'
J2 = '<joint name="j2" type="continuous"><parent link="arm"/><child link="hand"/></joint>'


def robot_xml(body: str, name: str = "r") -> str:
    return f'<robot name="{name}">{body}</robot>'


CASES = {
    "not XML": ("<robot name='r'><link", fkref.URDFSyntaxError, ["not well-formed XML"]),
    "empty text": ("", fkref.URDFSyntaxError, ["not well-formed XML"]),
    "no robot": ("<model name='r'/>", fkref.URDFSyntaxError, ["<model>", "must be <robot>"]),
    "missing robot name": ("<robot>" + LINKS + "</robot>", fkref.URDFSyntaxError, ["<robot>", "'name'"]),
    "no links": (robot_xml(""), fkref.URDFStructureError, ["no <link>"]),
    "duplicate link": (robot_xml(LINKS + '<link name="arm"/>' + J1 + J2), fkref.URDFStructureError, ["duplicate link", "'arm'"]),
    "duplicate joint": (robot_xml(LINKS + J1 + J2.replace('"j2"', '"j1"')), fkref.URDFStructureError, ["duplicate joint", "'j1'"]),
    "unknown parent": (
        robot_xml(LINKS + J1 + J2.replace('link="arm"', 'link="armm"')),
        fkref.URDFStructureError,
        ["<joint name='j2'>", "parent link 'armm' does not exist", "'arm'"],
    ),
    "unknown child": (
        robot_xml(LINKS + J1 + J2.replace('link="hand"', 'link="hands"')),
        fkref.URDFStructureError,
        ["child link 'hands' does not exist", "'hand'"],
    ),
    "two parents": (
        robot_xml(LINKS + J1 + J2 + J2.replace('"j2"', '"j3"').replace('link="arm"', 'link="base"')),
        fkref.URDFStructureError,
        ["'hand' has two parents", "'j2'", "'j3'"],
    ),
    "cycle without root": (
        robot_xml(
            '<link name="a"/><link name="b"/>'
            '<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>'
            '<joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>'
        ),
        fkref.URDFStructureError,
        ["no root link", "cycle"],
    ),
    "detached cycle": (
        robot_xml(
            '<link name="root"/><link name="a"/><link name="b"/>'
            '<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>'
            '<joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>'
        ),
        fkref.URDFStructureError,
        ["not reachable from root 'root'", "cycle"],
    ),
    "self loop": (
        robot_xml(LINKS + J1 + J2.replace('link="arm"', 'link="hand"')),
        fkref.URDFStructureError,
        ["joins link 'hand' to itself"],
    ),
    "several roots": (robot_xml(LINKS + J1), fkref.URDFStructureError, ["2 root links", "'base'", "'hand'"]),
    "unknown joint type": (
        robot_xml(LINKS + J1 + J2.replace("continuous", "spherical")),
        fkref.URDFSyntaxError,
        ["<joint name='j2'>", "unknown joint type 'spherical'", "revolute"],
    ),
    "malformed number": (
        robot_xml(LINKS + J1.replace('xyz="0 0 1"', 'xyz="0 0 one"') + J2),
        fkref.URDFSyntaxError,
        ["<joint name='j1'> <axis> xyz", "'one' is not a number"],
    ),
    "wrong count": (
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<origin xyz="1 2"/></joint>')),
        fkref.URDFSyntaxError,
        ["<joint name='j2'> <origin> xyz", "expected 3 numbers, got 2"],
    ),
    "nan": (
        robot_xml(LINKS + J1.replace('lower="-1"', 'lower="nan"') + J2),
        fkref.URDFSyntaxError,
        ["<limit>", "'nan' is not a number"],
    ),
    "infinite": (
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<origin rpy="0 1e999 0"/></joint>')),
        fkref.URDFSyntaxError,
        ["<origin> rpy", "'1e999' is not finite"],
    ),
    "python float syntax": (
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<origin xyz="1_0 0 0"/></joint>')),
        fkref.URDFSyntaxError,
        ["'1_0' is not a number"],
    ),
    # float() takes all of these; the specification's numbers are ASCII decimals.
    "arabic-indic digit": (
        robot_xml(LINKS + J1.replace('upper="1"', 'upper="\u0663"') + J2),
        fkref.URDFSyntaxError,
        ["<joint name='j1'> <limit> upper=", "'\u0663' is not a number"],
    ),
    "fullwidth digit": (
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<origin xyz="0 \uff13 0"/></joint>')),
        fkref.URDFSyntaxError,
        ["<joint name='j2'> <origin> xyz", "'\uff13' is not a number"],
    ),
    "fullwidth digit in an exponent": (
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<origin xyz="0 1e\uff13 0"/></joint>')),
        fkref.URDFSyntaxError,
        ["'1e\uff13' is not a number"],
    ),
    "inf": (
        robot_xml(LINKS + J1.replace('lower="-1"', 'lower="-inf"') + J2),
        fkref.URDFSyntaxError,
        ["'-inf' is not a number"],
    ),
    "hex": (
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<origin xyz="0x1 0 0"/></joint>')),
        fkref.URDFSyntaxError,
        ["'0x1' is not a number"],
    ),
    "no-break space between numbers": (  # str.split() would split there
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<origin xyz="0\u00a01 0"/></joint>')),
        fkref.URDFSyntaxError,
        ["<joint name='j2'> <origin> xyz", "expected 3 numbers, got 2"],
    ),
    "not text": (None, fkref.URDFSyntaxError, ["expected URDF text (str or bytes), got NoneType"]),
    "xacro that does not parse": (
        robot_xml(LINKS + J1.replace('upper="1"', 'upper="${pi/2}"') + J2),
        fkref.URDFSyntaxError,
        ["'${pi/2}' is not a number", "(this looks like xacro: expand it with `xacro` first)"],
    ),
    "xacro element without its namespace": (
        robot_xml(LINKS + '<xacro:include filename="arm.xacro"/>' + J1 + J2),
        fkref.URDFSyntaxError,
        ["not well-formed XML: unbound prefix", "(this looks like xacro: expand it with `xacro` first)"],
    ),
    "zero axis": (
        robot_xml(LINKS + J1.replace('xyz="0 0 1"', 'xyz="0 0 0"') + J2),
        fkref.URDFSyntaxError,
        ["<joint name='j1'> <axis>", "zero length"],
    ),
    "limit missing": (
        robot_xml(LINKS + J1.replace('<limit lower="-1" upper="1"/>', "") + J2),
        fkref.URDFSyntaxError,
        ["<joint name='j1'>", "needs a <limit>"],
    ),
    "missing child element": (
        robot_xml(LINKS + J1 + J2.replace('<child link="hand"/>', "")),
        fkref.URDFSyntaxError,
        ["<joint name='j2'>", "missing <child>"],
    ),
    "mimic of unknown joint": (
        robot_xml(LINKS + J1 + J2.replace("</joint>", '<mimic joint="j0"/></joint>')),
        fkref.URDFStructureError,
        ["<joint name='j2'> <mimic joint='j0'>", "no such joint", "'j1'"],
    ),
    "mimic cycle": (
        robot_xml(
            LINKS
            + J1.replace("</joint>", '<mimic joint="j2"/></joint>')
            + J2.replace("</joint>", '<mimic joint="j1"/></joint>')
        ),
        fkref.URDFStructureError,
        ["mimic cycle", "j1 -> j2 -> j1"],
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_urdf_gets_a_clear_one_line_error(case):
    text, error, fragments = CASES[case]
    with pytest.raises(error) as info:
        fkref.parse_urdf(text, source="bad.urdf")  # type: ignore[arg-type]  # "not text" passes None on purpose
    message = str(info.value)
    assert isinstance(info.value, fkref.FkrefError)
    assert message.startswith("bad.urdf: "), message
    assert "\n" not in message
    for fragment in fragments:
        assert fragment in message, (fragment, message)


def test_lower_above_upper_is_kept_as_written_with_a_warning():
    # FK is defined at any value, so this is lint (fkref.readers.lint), no longer an error.
    robot = fkref.parse_urdf(robot_xml(LINKS + J1.replace('lower="-1" upper="1"', 'lower="1" upper="-1"') + J2),
                             source="bad.urdf")
    assert robot.joint("j1").limits.lower == 1.0 and robot.joint("j1").limits.upper == -1.0
    codes = [w.code for w in robot.warnings]
    assert "lower_above_upper" in codes
    message = robot.warnings[codes.index("lower_above_upper")].message
    assert message.startswith("bad.urdf: <joint name='j1'> <limit>: lower 1.0 is greater than upper -1.0"), message


def test_errors_on_text_without_xacro_get_no_xacro_hint():
    # Only xacro's own syntax triggers the hint: not the word in a comment, nor '$' alone.
    text = "<!-- autogenerated by xacro from $(find pkg)/r.xacro -->" + robot_xml(
        '<link name="$base"/>' + J1.replace('upper="1"', 'upper="one"'))
    with pytest.raises(fkref.URDFSyntaxError) as info:
        fkref.parse_urdf(text, source="bad.urdf")
    assert "'one' is not a number" in str(info.value)
    assert "xacro" not in str(info.value)


def test_axis_is_kept_as_written_for_engine_notes():
    robot = fkref.parse_urdf(robot_xml(LINKS + J1.replace('xyz="0 0 1"', 'xyz="0 0 2"') + J2))
    assert robot.joint("j1").axis == (0.0, 0.0, 1.0) and robot.joint("j1").axis_written == (0.0, 0.0, 2.0)
    assert robot.joint("j2").axis_written is None  # no <axis> element


def test_load_urdf_of_none_says_what_it_expects():
    with pytest.raises(fkref.URDFError, match=r"expected .*path.*got NoneType"):
        fkref.load_urdf(None)  # type: ignore[arg-type]


def test_missing_file_names_the_file(tmp_path):
    path = tmp_path / "nope.urdf"
    with pytest.raises(fkref.URDFError, match="nope.urdf: cannot read"):
        fkref.load_urdf(path)


def test_unknown_names_list_what_exists():
    robot = fkref.parse_urdf(robot_xml(LINKS + J1 + J2))
    with pytest.raises(fkref.ConfigurationError, match=r"'j3' is not an independent joint \(existing: 'j1', 'j2'"):
        robot.fk({"j3": 0.0})
    with pytest.raises(fkref.UnknownNameError, match=r"no link 'hands' \(closest: 'hand'"):
        robot.fk()["hands"]
    with pytest.raises(KeyError):  # still a KeyError, as a Mapping's users expect
        robot.fk()["hands"]


@pytest.mark.parametrize(
    "q, fragment",
    [
        ({"j1": "abc"}, "not numeric"),
        ({"j1": [[0.1]]}, "shape (1, 1)"),
        ({"j1": float("nan")}, "not finite"),
        ({"j1": [0.1, 0.2], "j2": [0.1, 0.2, 0.3]}, "batch of 3 values, expected 2"),
    ],
)
def test_bad_configurations_are_rejected(q, fragment):
    robot = fkref.parse_urdf(robot_xml(LINKS + J1 + J2))
    with pytest.raises(fkref.ConfigurationError) as info:
        robot.fk(q)
    assert fragment in str(info.value)


def test_zero_quaternion_is_rejected():
    robot = fkref.parse_urdf(robot_xml(LINKS + J1 + J2)).with_floating_base()
    with pytest.raises(fkref.ConfigurationError, match="quaternion"):
        robot.fk({"root_joint": [0, 0, 0, 0, 0, 0, 0]})


def test_ignores_what_kinematics_does_not_need():
    extras = (
        '<material name="m"><color rgba="1 0 0 1"/></material>'
        '<transmission name="t"><type>x</type></transmission><gazebo reference="arm"/>'
        '<ros2_control name="c" type="system"/><sensor name="s"/>'
    )
    link = '<link name="base"><visual><geometry><mesh filename="package://x/y.stl"/></geometry></visual><collision/></link>'
    robot = fkref.parse_urdf(robot_xml(extras + link + '<link name="arm"/><link name="hand"/>' + J1 + J2))
    assert robot.link_names == ("base", "arm", "hand")


def test_mimic_on_fixed_joint_is_ignored():
    # talos_reduced.urdf has such mimics; a fixed joint has no value to copy.
    fixed = '<joint name="f" type="fixed"><parent link="hand"/><child link="tip"/><mimic joint="j1"/></joint>'
    robot = fkref.parse_urdf(robot_xml(LINKS + '<link name="tip"/>' + J1 + J2 + fixed))
    assert robot.joint_names == ("j1", "j2")
    assert "f" not in robot.mimics


# -- fuzzing: mutated and truncated URDF text -----------------------------------------

TOKENS = [
    "<", ">", "/>", '"', "'", "=", " ", "<link name=\"base\"/>", "<joint", "</joint>", 'type="planar"',
    'type="floating"', "<mimic joint=\"j1\"/>", "<mimic joint=\"j2\" multiplier=\"nan\"/>", 'xyz="0 0 0"',
    'rpy="1e308 1e308 1e308"', "1e999", "-0", "nan", "&amp;", "&bogus;", "<!DOCTYPE r [<!ENTITY e 'x'>]>",
    "<?xml version='1.0'?>", "\x00", "\ud800", "é", "<axis/>", '<axis xyz="0 0 0"/>', "<limit/>",
    '<parent link="hand"/>', '<child link="base"/>', "<origin/>", "<robot>", "</robot>",
]


def mutated_urdf() -> st.SearchStrategy[str]:
    return mutated(st.one_of(st.just(robot_xml(LINKS + J1 + J2)), urdf_models(max_links=5).map(lambda m: m.urdf)), TOKENS)


@settings(max_examples=300)
@given(text=mutated_urdf(), as_bytes=st.booleans())
def test_fuzzed_urdf_raises_only_fkref_errors(text, as_bytes):
    data: str | bytes = text
    if as_bytes:
        data = text.encode("utf-8", errors="surrogatepass")
    try:
        robot = fkref.parse_urdf(data, source="fuzz.urdf")
    except fkref.FkrefError as exc:
        message = str(exc)
        assert message.startswith("fuzz.urdf: ") and "\n" not in message, message
        return
    # What parses must also run: FK on neutral and random configurations.
    poses = robot.fk(robot.random_configuration(0, 3))
    assert np.all(np.isfinite(poses.array))
