"""Specification violations that leave FK defined: parsed, with one warning each (fkref.readers.lint)."""

from __future__ import annotations

import pytest

import fkref
from fkref.readers.lint import CODES, LintCollector, LintWarning, Location, xacro_marker

LINKS = '<link name="base"/><link name="arm"/><link name="hand"/>'
LIMIT = '<limit lower="-1" upper="1" effort="10" velocity="2"/>'
J1 = f'<joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>{LIMIT}</joint>'
J2 = '<joint name="j2" type="continuous"><parent link="arm"/><child link="hand"/></joint>'
CLEAN = f'<robot name="r">{LINKS}{J1}{J2}</robot>'


def parse(text: str | bytes) -> fkref.Robot:
    return fkref.parse_urdf(text, source="lint.urdf")


def only(robot: fkref.Robot, code: str) -> str:
    """The single warning's message, after checking it is the only one and well formed."""
    assert [w.code for w in robot.warnings] == [code], robot.warnings
    message = robot.warnings[0].message
    assert message.startswith("lint.urdf: ") and "\n" not in message, message
    assert message.endswith(")"), message  # "(<what fkref does>)"
    return message


def test_a_clean_model_has_no_warnings():
    assert parse(CLEAN).warnings == ()


def test_codes_are_documented_in_one_line_each():
    assert set(CODES) == {
        "lower_above_upper", "missing_effort", "missing_velocity", "duplicate_element",
        "text_before_declaration", "mimic_on_fixed", "xacro_leftover", "continuous_limits", "xacro_in_urdf",
        "mass_negative", "inertia_invalid", "inertia_without_mass", "range_single_point", "axis_not_unit", "axis_noisy",
        "mesh_missing", "moving_link_massless", "inertia_full_tiny",
        "mass_from_geometry", "range_ignored",  # MJCF
        "closed_loop",  # SDFormat
    }
    for code, description in CODES.items():
        assert description and "\n" not in description, code


def test_limits_on_a_continuous_joint_are_a_warning_and_kept_as_written():
    text = CLEAN.replace('type="revolute"', 'type="continuous"', 1)
    robot = parse(text)
    j = next(j for j in robot.joints if j.type.value == "continuous")
    message = only(robot, "continuous_limits")
    assert f"<joint name='{j.name}'> <limit>: lower and upper on a continuous joint" in message
    assert j.limits.lower is None and j.limits.upper is None  # the specification ignores them...
    assert j.limits_written is not None  # ...and the rules of engines that clip to them need them


def _inertial(mass: str, inertia: str) -> str:
    values = dict(zip(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"), inertia.split()))
    attributes = " ".join(f'{k}="{v}"' for k, v in values.items())
    return CLEAN.replace('<link name="arm"/>', f'<link name="arm"><inertial><mass value="{mass}"/>'
                                               f'<inertia {attributes}/></inertial></link>')


@pytest.mark.parametrize("mass, inertia, code, problem", [
    ("-1", "1 0 0 1 0 1", "mass_negative", "mass -1 kg is negative"),
    ("1", "1 0 0 1 0 -1", "inertia_invalid", "not positive semi-definite"),
    ("1", "1 2 0 1 0 1", "inertia_invalid", "not positive semi-definite"),  # off-diagonal too large
    ("1", "0.1 0 0 0.1 0 0.3", "inertia_invalid", "break the triangle inequality A + B >= C"),
    ("1", "0 0 0 0 0 3e-6", "inertia_invalid", "break the triangle inequality"),  # a line's: Unitree's dummies
    ("0", "0.01 0 0 0.01 0 0.01", "inertia_without_mass", "mass 0 with a non-zero inertia"),
])
def test_an_inertial_no_rigid_body_has_is_named(mass, inertia, code, problem):
    robot = parse(_inertial(mass, inertia))
    if mass == "0":  # a moving link without mass: MuJoCo refuses it too, a second problem
        assert [w.code for w in robot.warnings] == ["moving_link_massless", code]  # file order
        robot.warnings = robot.warnings[1:]
    message = only(robot, code)
    assert "<link name='arm'> <inertial>" in message and problem in message, message


@pytest.mark.parametrize("inertia", ["1 0 0 1 0 1", "0.1 0 0 0.2 0 0.3", "0 0 0 0 0 0", "0.2 0.05 0 0.3 0 0.4"])
def test_a_rigid_bodys_inertia_and_a_massless_frame_are_clean(inertia):
    codes = [w.code for w in parse(_inertial("1", inertia)).warnings]
    assert codes == (["moving_link_massless"] if inertia == "0 0 0 0 0 0" else [])  # MuJoCo: no inertia, refused
    welded = _inertial("0", "0 0 0 0 0 0").replace('type="revolute"', 'type="fixed"')  # a frame: no joint moves it
    assert parse(welded).warnings == ()


def test_a_moving_link_that_weighs_nothing_is_named_unless_a_link_welded_to_it_weighs():
    message = only(parse(_inertial("0", "0 0 0 0 0 0")), "moving_link_massless")  # MuJoCo refuses it
    assert "<link name='arm'> <inertial> (joint 'j1')" in message and "MuJoCo refuses" in message
    carried = _inertial("0", "0 0 0 0 0 0").replace('type="continuous"', 'type="fixed"').replace(
        '<link name="hand"/>', '<link name="hand"><inertial><mass value="1"/>'
        '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>')
    assert parse(carried).warnings == ()


def test_a_range_that_is_one_point_is_named():
    message = only(parse(CLEAN.replace('lower="-1" upper="1"', 'lower="0.3" upper="0.3"')), "range_single_point")
    assert "<joint name='j1'> <limit>: lower = upper = 0.3: the joint cannot move" in message


@pytest.mark.parametrize("axis, code", [("0 0 2", "axis_not_unit"), ("0.6 0.8 0.1", "axis_not_unit"),
                                        ("0 6.12e-17 1", "axis_noisy"), ("1e-9 -1 0", "axis_noisy")])
def test_an_axis_engines_read_differently_is_named(axis, code):
    message = only(parse(CLEAN.replace('<axis xyz="0 0 1"/>', f'<axis xyz="{axis}"/>')), code)
    assert "<joint name='j1'> <axis>: axis " in message


@pytest.mark.parametrize("axis", ["0 0 1", "0.6 0.8 0", "0 -1 0", "0.7071067811865476 0.7071067811865476 0"])
def test_a_unit_or_truly_oblique_axis_is_clean(axis):
    assert parse(CLEAN.replace('<axis xyz="0 0 1"/>', f'<axis xyz="{axis}"/>')).warnings == ()


def test_lower_above_upper():
    robot = parse(CLEAN.replace('lower="-1" upper="1"', 'lower="0.5" upper="-0.5"'))
    message = only(robot, "lower_above_upper")
    assert "<joint name='j1'> <limit>: lower 0.5 is greater than upper -0.5" in message
    assert robot.joint("j1").limits.lower == 0.5 and robot.joint("j1").limits.upper == -0.5


@pytest.mark.parametrize("key", ["effort", "velocity"])
@pytest.mark.parametrize("joint_type", ["revolute", "prismatic", "continuous"])
def test_limit_without_effort_or_velocity(key, joint_type):
    limit = LIMIT.replace(f' {key}="10"' if key == "effort" else f' {key}="2"', "")
    if joint_type == "continuous":  # its lower and upper are another warning (continuous_limits)
        limit = limit.replace('lower="-1" upper="1" ', "")
    robot = parse(CLEAN.replace(LIMIT, limit).replace('"revolute"', f'"{joint_type}"'))
    message = only(robot, f"missing_{key}")
    assert f"<joint name='j1'> <limit>: no {key!r} attribute" in message
    assert getattr(robot.joint("j1").limits, key) is None


def test_no_limit_warning_where_the_specification_needs_none():
    # A fixed joint's <limit> means nothing, and a continuous joint may omit <limit>.
    fixed = '<joint name="f" type="fixed"><parent link="hand"/><child link="tip"/><limit lower="0" upper="1"/></joint>'
    robot = parse(CLEAN.replace("</robot>", f'<link name="tip"/>{fixed}</robot>'))
    assert robot.warnings == ()


def test_missing_effort_on_many_joints_is_one_warning_naming_the_first_few():
    joints = "".join(
        f'<link name="l{i}"/><joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
        f'<limit lower="-1" upper="1" velocity="1"/></joint>'
        for i in range(1, 6)
    )
    robot = parse(f'<robot name="r"><link name="l0"/>{joints}</robot>')
    message = only(robot, "missing_effort")
    assert "<joint name='j1'> <limit>, <joint name='j2'> <limit>, <joint name='j3'> <limit> (and 2 more):" in message


@pytest.mark.parametrize(
    "text, fragment",
    [
        (J1.replace("<axis", '<origin xyz="1 0 0"/><origin xyz="9 9 9"/><axis'), "<joint name='j1'>: 2 <origin> elements"),
        (J1.replace("<axis", '<axis xyz="1 0 0"/><axis'), "<joint name='j1'>: 2 <axis> elements"),
        (J1.replace(LIMIT, LIMIT + LIMIT + LIMIT), "<joint name='j1'>: 3 <limit> elements"),
        (J1.replace("</joint>", '<mimic joint="j2"/><mimic joint="j0"/></joint>'), "2 <mimic> elements"),
        (J1.replace('<child link="arm"/>', '<child link="arm"/><child link="hand"/>'), "2 <child> elements"),
        (J1.replace('<parent link="base"/>', '<parent link="base"/><parent link="hand"/>'), "2 <parent> elements"),
    ],
)
def test_duplicate_joint_elements_use_the_first(text, fragment):
    robot = parse(f'<robot name="r">{LINKS}{text}{J2}</robot>')
    message = only(robot, "duplicate_element")
    assert fragment in message and "fkref uses the first" in message
    joint = robot.joint("j1")
    assert joint.origin.xyz in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0))  # never the second origin
    assert joint.parent == "base" and joint.child == "arm"
    assert joint.axis == ((1.0, 0.0, 0.0) if "<axis> elements" in fragment else (0.0, 0.0, 1.0))
    assert joint.mimic is None or joint.mimic.joint == "j2"


def test_duplicate_inertial_elements_use_the_first():
    inertial = '<inertial><origin xyz="1 0 0"/><origin xyz="2 0 0"/><mass value="3"/><mass value="4"/></inertial>'
    robot = parse(CLEAN.replace('<link name="arm"/>', f'<link name="arm">{inertial}<inertial/></link>'))
    assert [w.code for w in robot.warnings] == ["duplicate_element"] * 3
    messages = [w.message for w in robot.warnings]
    # File order: the second <inertial> comes after the inertial's own duplicates.
    assert "<link name='arm'> <inertial>: 2 <origin> elements" in messages[0]
    assert "<link name='arm'> <inertial>: 2 <mass> elements" in messages[1]
    assert "<link name='arm'>: 2 <inertial> elements" in messages[2]
    arm = robot.link("arm")
    assert arm.inertial_origin is not None and arm.inertial_origin.xyz == (1.0, 0.0, 0.0) and arm.mass == 3.0


@pytest.mark.parametrize(
    "prefix, said",
    [("\n\n", "2 blank lines"), ("  ", "white space"), ("junk", "text 'junk'"), ("<!-- c -->\n", "a comment")],
)
@pytest.mark.parametrize("as_bytes", [False, True])
def test_text_before_declaration_is_dropped(prefix, said, as_bytes):
    text = prefix + '<?xml version="1.0" encoding="utf-8"?>\n' + CLEAN
    robot = parse(text.encode() if as_bytes else text)
    message = only(robot, "text_before_declaration")
    assert f"{said} before the XML declaration" in message
    assert robot.link_names == ("base", "arm", "hand")


def test_text_before_declaration_in_utf16():
    data = ("\n<?xml version='1.0' encoding='UTF-16'?>" + CLEAN.replace('"hand"', '"h\u00e4nd"')).encode("utf-16")
    robot = parse(data)
    only(robot, "text_before_declaration")
    assert "h\u00e4nd" in robot.link_names


def test_elements_before_the_declaration_stay_an_error():
    # Dropping an element would change the model: only text and comments are dropped.
    with pytest.raises(fkref.URDFSyntaxError, match="not well-formed XML"):
        parse('<robot name="x"/><?xml version="1.0"?>' + CLEAN)


def test_mimic_on_fixed_joint():
    fixed = '<joint name="f" type="fixed"><parent link="hand"/><child link="tip"/><mimic joint="j1"/></joint>'
    robot = parse(CLEAN.replace("</robot>", f'<link name="tip"/>{fixed}</robot>'))
    message = only(robot, "mimic_on_fixed")
    assert "<joint name='f'> <mimic joint='j1'>: a fixed joint has no value to copy (fkref ignores the mimic)" in message
    assert "f" not in robot.mimics


def test_xacro_leftover_in_mesh_filenames():
    mesh = '<visual><geometry><mesh filename="$(find pkg)/meshes/{}.stl"/></geometry></visual>'
    links = "".join(f'<link name="{n}">{mesh.format(n)}</link>' for n in ("base", "arm", "hand"))
    robot = parse(f'<robot name="r">{links}{J1}{J2}</robot>')
    message = only(robot, "xacro_leftover")
    assert message.startswith("lint.urdf: <link name='base'> <mesh>: filename='$(find pkg)/meshes/base.stl'")
    assert "this looks like xacro: expand it with `xacro` first" in message
    assert "2 more places" in message


@pytest.mark.parametrize(
    "body",
    [
        '<xacro:property name="pi" value="3.14"/>',  # a xacro element, namespace declared
        '<link name="${prefix}tip"/><joint name="t" type="fixed"><parent link="hand"/><child link="${prefix}tip"/></joint>',
        '<gazebo><plugin filename="$(arg plugin)"/></gazebo>',
    ],
)
def test_xacro_leftover_that_parses(body):
    text = CLEAN.replace('<robot name="r">', '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">')
    robot = parse(text.replace("</robot>", body + "</robot>"))
    only(robot, "xacro_leftover")


def test_xacro_namespace_alone_or_in_comments_is_no_leftover():
    # xacro's own output keeps xmlns:xacro and says "autogenerated by xacro" in a comment.
    text = CLEAN.replace('<robot name="r">', '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                         "<!-- autogenerated by xacro from $(find pkg)/r.xacro: ${x} -->")
    assert parse(text).warnings == ()


def test_xacro_marker_sees_prefixes_bound_to_any_xacro_namespace():
    assert xacro_marker('<robot xmlns:x="http://wiki.ros.org/xacro"><x:if value="1"/></robot>') == "<x:if"
    assert xacro_marker('<robot><!-- <xacro:if> --><link name="a$(b)"/></robot>') is None


def test_warnings_come_in_file_order_and_survive_derived_robots():
    fixed = '<joint name="f" type="fixed"><parent link="hand"/><child link="tip"/><mimic joint="j1"/></joint>'
    j1 = J1.replace(LIMIT, '<limit lower="1" upper="0"/>')
    text = "\n<?xml version='1.0'?>" + f'<robot name="r">{LINKS}<link name="tip"/>{fixed}{j1}{J2}</robot>'
    robot = parse(text)
    assert [w.code for w in robot.warnings] == [
        "text_before_declaration", "mimic_on_fixed", "missing_effort", "missing_velocity", "lower_above_upper",
    ]
    assert robot.with_floating_base().warnings == robot.warnings
    assert robot.reroot("arm").warnings == robot.warnings


def test_collector_deduplicates_identical_warnings():
    lint = LintCollector("s.urdf")
    lint.warn("mimic_on_fixed", "<joint name='b'>", "p", "a", position=5)
    lint.warn("mimic_on_fixed", "<joint name='a'>", "p", "a", position=2)
    lint.warn("mimic_on_fixed", "<joint name='a'>", "p", "a", position=2)
    lint.warn("missing_effort", "<joint name='c'>", "q", "a", position=3)
    assert lint.warnings() == (
        LintWarning("mimic_on_fixed", "s.urdf: <joint name='a'>, <joint name='b'>: p (a)", Location("s.urdf")),
        LintWarning("missing_effort", "s.urdf: <joint name='c'>: q (a)", Location("s.urdf")),
    )  # no text to locate the elements in: the file alone
    with pytest.raises(ValueError, match="unknown lint code"):
        lint.warn("no_such_code", "<robot>", "p", "a")


# -- real files -------------------------------------------------------------------------

def _registry_model(name: str):
    from fkref import corpus

    try:
        return corpus.get(name)
    except fkref.UnknownNameError:
        pytest.skip(f"{name} is not in the registry (example-robot-data not installed?)")


def test_talos_reduced_warns_of_its_mimics_on_fixed_joints():
    robot = _registry_model("talos_reduced").load()
    assert [w.code for w in robot.warnings] == ["mimic_on_fixed"]  # 12 such joints, one warning
    message = robot.warnings[0].message
    assert "<joint name='gripper_left_inner_double_joint'> <mimic joint='gripper_left_joint'>" in message
    assert "(and 9 more)" in message
    assert sum(j.mimic is not None and j.type is fkref.JointType.FIXED for j in robot.joints) == 12


@pytest.mark.parametrize("name", ["panda", "ur5_robot", "tiago"])
def test_generated_models_with_xacro_namespace_have_no_warnings(name):
    # Expanded by xacro, they keep xmlns:xacro and mention xacro in comments.
    model = _registry_model(name)
    assert "xacro" in model.urdf
    # (tiago's own defects, an inertia no rigid body has, are other codes)
    assert [w for w in model.load().warnings if w.code == "xacro_leftover"] == []


@pytest.mark.parametrize("name, warned", [("husky.urdf", True), ("husky.urdf.xacro", False), ("husky.xacro", False)])
def test_a_file_named_urdf_that_holds_xacro_is_named_as_written(tmp_path, name, warned):
    from fkref.readers.source import read_source

    path = tmp_path / name
    path.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="l" value="0.5"/>'
                    '<link name="a"/><link name="b"/><joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
                    '<origin xyz="${l} 0 0"/></joint></robot>')
    robot = read_source(path).load()
    codes = [w.code for w in robot.warnings]
    assert codes == (["xacro_in_urdf"] if warned else []), robot.warnings
    assert robot.fk()["b"][0, 3] == 0.5  # expanded either way
    if warned:
        assert robot.warnings[0].message.startswith(f"{path}: holds xacro, yet is named .urdf")
