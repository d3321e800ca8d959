"""`fkref diff OLD NEW`: two models compared by their kinematics (fkref/diff.py)."""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import re

import pytest

from fkref import diff as fdiff
from fkref.cli import diff as diff_command
from fkref.cli.options import EXIT_FOUND, EXIT_OK, EXIT_USAGE, Parser, UsageError


def _joint(name, type_, parent, child, xyz="0 0 0", rpy="0 0 0", axis="0 0 1", limit=None, mimic=""):
    limit = limit if limit is not None else ('<limit lower="-1.5" upper="1.5" effort="10" velocity="2"/>'
                                             if type_ in ("revolute", "prismatic") else "")
    ax = f'<axis xyz="{axis}"/>' if type_ != "fixed" else ""
    return (f'<joint name="{name}" type="{type_}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}" rpy="{rpy}"/>{ax}{limit}{mimic}</joint>')


def _urdf(joints, links=None, name="arm"):
    names = links if links is not None else ["base", "l1", "l2", "tool", "tip", "side"]
    return (f'<?xml version="1.0"?>\n<robot name="{name}">\n'
            + "\n".join(f'<link name="{n}"/>' for n in names) + "\n" + "\n".join(joints) + "\n</robot>\n")


def _arm(**over):
    """base -j1(rev z)- l1 -j2(rev y)- l2 -tool_joint(fixed)- tool -tip_joint(fixed)- tip; base -side_joint- side."""
    spec = {
        "j1": ("revolute", "base", "l1", {"xyz": "0 0 0.1"}),
        "j2": ("revolute", "l1", "l2", {"xyz": "0 0 0.3", "axis": "0 1 0"}),
        "tool_joint": ("fixed", "l2", "tool", {"xyz": "0.2 0 0", "rpy": "0.3 0.2 0.1"}),
        "tip_joint": ("fixed", "tool", "tip", {"xyz": "0 0 0.05"}),
        "side_joint": ("fixed", "base", "side", {"xyz": "0 0.1 0"}),
    }
    for key, value in over.items():
        if value is None:
            spec.pop(key)
        else:
            t, p, c, kw = spec[key]
            spec[key] = (value.pop("type", t), value.pop("parent", p), value.pop("child", c), {**kw, **value})
    return [_joint(n, t, p, c, **kw) for n, (t, p, c, kw) in spec.items()]


def _parser():
    parser = Parser(prog="fkref")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    diff_command.add_parser(sub)
    return parser


def run(capsys, tmp_path, old_text, new_text, *extra):
    """Write both files, run `fkref diff` through a parser built here: (status, stdout, stderr)."""
    old, new = tmp_path / "old.urdf", tmp_path / "new.urdf"
    old.write_text(old_text)
    new.write_text(new_text)
    return run_args(capsys, str(old), str(new), *extra)


def run_args(capsys, *argv):
    try:
        args = _parser().parse_args(["diff", *argv])
        code = diff_command.run(args)
    except UsageError as exc:  # what fkref.cli.main does with it
        print(str(exc), file=__import__("sys").stderr)
        code = EXIT_USAGE
    out, err = capsys.readouterr()
    return code, out, err


def run_json(capsys, tmp_path, old_text, new_text, *extra):
    path = tmp_path / "d.json"
    code, out, err = run(capsys, tmp_path, old_text, new_text, "--json", str(path), *extra)
    data = json.loads(path.read_text(), parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))
    assert data["verdict"]["exit_status"] == code
    return code, out, data


def _links(data, differs=True):
    return {x["link"] for x in data["links"] if x["differs"] == differs}


def test_identical_files_are_equivalent(capsys, tmp_path):
    text = _urdf(_arm())
    code, out, data = run_json(capsys, tmp_path, text, text)
    assert code == EXIT_OK
    assert data["changes"] == [] and not _links(data)
    assert len(data["links"]) == 6
    assert "Verdict: equivalent" in out


def test_moved_tool_frame(capsys, tmp_path):
    old = _urdf(_arm())
    new = _urdf(_arm(tool_joint={"xyz": "0.24 0 0"}))
    code, out, data = run_json(capsys, tmp_path, old, new)
    assert code == EXIT_FOUND
    [change] = data["changes"]
    assert change["joint"] == "tool_joint" and change["field"] == "origin"
    assert change["before"]["xyz"] == [0.2, 0.0, 0.0] and change["after"]["xyz"] == [0.24, 0.0, 0.0]
    assert change["affects_fk"] == "placement"
    assert _links(data) == {"tool", "tip"}  # the tool and its descendants only
    for x in data["links"]:
        if x["link"] in ("tool", "tip"):
            assert x["max_position_error"] == pytest.approx(0.04, abs=1e-12)
            assert set(x["worst_pose"]["configuration"]) == {"j1", "j2"}
        else:
            assert x["max_position_error"] == 0.0 and x["max_rotation_error"] == 0.0
    assert "tool_joint: origin: xyz (0.2, 0, 0)" in out and "-> xyz (0.24, 0, 0)" in out
    assert "the models differ" in out


def test_axis_sign_flip(capsys, tmp_path):
    code, out, data = run_json(capsys, tmp_path, _urdf(_arm()), _urdf(_arm(j2={"axis": "0 -1 0"})))
    assert code == EXIT_FOUND
    [change] = data["changes"]
    assert change["field"] == "axis" and change["after"] == [0.0, -1.0, 0.0] and change["affects_fk"] == "motion"
    assert "sign is flipped" in change["note"]
    assert _links(data) == {"l2", "tool", "tip"}


def test_axis_written_differently_is_the_same(capsys, tmp_path):
    code, _, data = run_json(capsys, tmp_path, _urdf(_arm()), _urdf(_arm(j2={"axis": "0 2.5 0"})))
    assert code == EXIT_OK and data["changes"] == []


def test_type_change(capsys, tmp_path):
    code, out, data = run_json(capsys, tmp_path, _urdf(_arm()), _urdf(_arm(j1={"type": "prismatic"})))
    assert code == EXIT_FOUND
    assert [(c["field"], c["before"], c["after"]) for c in data["changes"]] == [("type", "revolute", "prismatic")]
    assert "j1" in data["poses"]["sampled_joints"]


def test_revolute_to_continuous_has_no_effect_on_fk(capsys, tmp_path):
    new = _urdf(_arm(j1={"type": "continuous", "limit": ""}))
    code, _, data = run_json(capsys, tmp_path, _urdf(_arm()), new)
    assert code == EXIT_OK
    assert {c["field"]: c["affects_fk"] for c in data["changes"]} == {"type": "none", "limits": "none"}
    assert run(capsys, tmp_path, _urdf(_arm()), new, "--strict")[0] == EXIT_FOUND


def test_renamed_joint_without_and_with_map(capsys, tmp_path):
    old = _urdf(_arm())
    new = _urdf(_arm()).replace('"j2"', '"elbow"')
    code, out, data = run_json(capsys, tmp_path, old, new)
    assert code == EXIT_FOUND  # a moving joint in only one model: the poses cannot see it
    assert data["only_in_old"]["joints"] == ["j2"] and data["only_in_new"]["joints"] == ["elbow"]
    assert "--map j2=elbow" in out
    code, out, data = run_json(capsys, tmp_path, old, new, "--map", "j2=elbow")
    assert code == EXIT_OK, out
    assert data["changes"] == [] and data["joint_map"]["j2"] == "elbow"
    assert "j2" in data["poses"]["sampled_joints"]


def test_limits_only_change(capsys, tmp_path):
    limit = '<limit lower="-1.0" upper="1.2" effort="99" velocity="2"/>'
    old, new = _urdf(_arm()), _urdf(_arm(j1={"limit": limit}))
    code, out, data = run_json(capsys, tmp_path, old, new)
    assert code == EXIT_OK
    [change] = data["changes"]
    assert change["field"] == "limits" and change["affects_fk"] == "none"
    assert change["before"]["effort"] == 10.0 and change["after"]["effort"] == 99.0
    assert "limits" in out and "Verdict: equivalent" in out
    # drawn within both models' limits: the intersection [-1.0, 1.2]
    values = [x["worst_pose"]["configuration"]["j1"] for x in data["links"]]
    assert all(-1.0 <= v <= 1.2 for v in values)
    assert run(capsys, tmp_path, old, new, "--strict")[0] == EXIT_FOUND


def test_poses_are_drawn_within_both_models_limits(tmp_path):
    from fkref import parse_urdf

    old = parse_urdf(_urdf(_arm()))
    new = parse_urdf(_urdf(_arm(j1={"limit": '<limit lower="-0.2" upper="2" effort="1" velocity="1"/>'})))
    result = fdiff.diff(old, new, poses=300, seed=3)
    q = result.poses["j1"]
    assert q.shape == (305,) and q.min() == -0.2 and q.max() == 1.5  # edge cases at the intersection's ends
    assert result.pose_kind(1) == "lower limits" and q[1] == -0.2 and q[2] == 1.5


def test_element_order_whitespace_and_rpy_alias(capsys, tmp_path):
    old = _urdf(_arm())
    r, p, y = 0.3, 0.2, 0.1
    alias = f"{r + math.pi!r}   {math.pi - p!r}\n {y + math.pi!r}"  # the same rotation
    joints = _arm(tool_joint={"rpy": alias})
    text = _urdf(list(reversed(joints)), links=["side", "tip", "tool", "l2", "l1", "base"])
    text = text.replace("<parent", "\n   <parent").replace('"/><', '"/>\n\t<')
    code, out, data = run_json(capsys, tmp_path, old, text)
    assert code == EXIT_OK, out
    assert data["changes"] == [] and not _links(data)


def test_fixed_joint_split_in_two(capsys, tmp_path):
    old = _urdf(_arm())
    joints = _arm(tool_joint={"xyz": "0.1 0 0", "rpy": "0 0 0", "child": "mid"})
    joints.append(_joint("mid_joint", "fixed", "mid", "tool", xyz="0.1 0 0", rpy="0.3 0.2 0.1"))
    new = _urdf(joints, links=["base", "l1", "l2", "mid", "tool", "tip", "side"])
    code, out, data = run_json(capsys, tmp_path, old, new)
    assert code == EXIT_OK, out
    assert data["only_in_new"] == {"links": ["mid"], "joints": ["mid_joint"]}
    assert {c["field"] for c in data["changes"]} == {"origin", "child"}
    assert "mid" not in {x["link"] for x in data["links"]}
    assert "links only in NEW (not compared): mid" in out
    assert run(capsys, tmp_path, old, new, "--strict")[0] == EXIT_FOUND


def test_link_only_in_one_model(capsys, tmp_path):
    old = _urdf(_arm(side_joint=None), links=["base", "l1", "l2", "tool", "tip"])
    code, out, data = run_json(capsys, tmp_path, old, _urdf(_arm()))
    assert code == EXIT_OK
    assert data["only_in_new"] == {"links": ["side"], "joints": ["side_joint"]}
    assert data["only_in_old"] == {"links": [], "joints": []}
    assert "links only in NEW (not compared): side" in out


def test_moving_joint_only_in_one_model(capsys, tmp_path):
    joints = _arm(side_joint={"type": "revolute"})
    code, out, _ = run(capsys, tmp_path, _urdf(_arm(side_joint=None), links=["base", "l1", "l2", "tool", "tip"]),
                       _urdf(joints))
    assert code == EXIT_FOUND and "moving joint(s) only in NEW: side_joint" in out


def test_different_roots_compare_relative_to_the_common_root_most_link(capsys, tmp_path):
    joints = _arm() + [_joint("world_joint", "fixed", "world", "base", xyz="1 2 3", rpy="0 0 1")]
    new = _urdf(joints, links=["world", "base", "l1", "l2", "tool", "tip", "side"])
    code, out, data = run_json(capsys, tmp_path, _urdf(_arm()), new)
    assert code == EXIT_OK, out
    assert data["relative_to"] == "base"
    assert "relative to the common link 'base' (the roots differ" in out


@pytest.mark.parametrize("moved", [True, False], ids=["mount_moved", "root_renamed_only"])
def test_a_renamed_root_with_a_moved_mounting_joint_is_a_difference(capsys, tmp_path, moved):
    # The poses are relative to the common link l1, so they cannot see the mounting joint
    # j1 move: the joint table judges it. Renaming the root alone changes no mechanism.
    new = _arm(j1={"parent": "root", "xyz": "1 0.5 0.1" if moved else "0 0 0.1"}, side_joint=None)
    code, out, data = run_json(capsys, tmp_path, _urdf(_arm(side_joint=None), links=["base", "l1", "l2", "tool", "tip"]),
                               _urdf(new, links=["root", "l1", "l2", "tool", "tip"]))
    assert data["relative_to"] == "l1" and not _links(data)  # no pose sees it...
    if moved:
        assert code == EXIT_FOUND, out
        (origin,) = [c for c in data["changes"] if c["joint"] == "j1" and c["field"] == "origin"]
        assert origin["affects_fk"] == "motion" and "no pose sees it" in origin["note"]
        assert "the models differ" in out
    else:
        assert code == EXIT_OK, out


def test_a_moved_joint_below_the_common_link_is_still_judged_by_the_poses(capsys, tmp_path):
    # j2 is below the common link l1: the poses see where it moves l2, so it is a placement.
    new = _arm(j1={"parent": "root"}, side_joint={"parent": "root"}, j2={"xyz": "0 0 0.31"})
    code, out, data = run_json(capsys, tmp_path, _urdf(_arm()), _urdf(new, links=["root", "l1", "l2", "tool", "tip",
                                                                                 "side"]))
    assert code == EXIT_FOUND and "l2" in _links(data)
    (origin,) = [c for c in data["changes"] if c["field"] == "origin"]
    assert origin["affects_fk"] == "placement"


_LOOP = """<?xml version="1.0"?>
<sdf version="1.7"><model name="four_bar">
  <link name="ground"/><link name="crank"/><link name="coupler"><pose>0 0 0.2 0 0 0</pose></link>
  <link name="rocker"><pose>0.5 0 0 0 0 0</pose></link>
  <joint name="ground_crank" type="revolute"><parent>ground</parent><child>crank</child>
    <axis><xyz>0 1 0</xyz></axis></joint>
  <joint name="ground_rocker" type="revolute"><parent>ground</parent><child>rocker</child>
    <axis><xyz>0 1 0</xyz></axis></joint>
  <joint name="crank_coupler" type="revolute"><parent>crank</parent><child>coupler</child>
    <axis><xyz>0 1 0</xyz></axis></joint>
  {loop}
</model></sdf>"""
_CLOSE = """<joint name="coupler_rocker" type="{type}"><parent>coupler</parent><child>rocker</child>
    <pose>0 0 {z} 0 0 0</pose><axis><xyz>0 1 0</xyz></axis></joint>"""


@pytest.mark.parametrize("old_loop, new_loop, differs", [
    ("", _CLOSE.format(type="revolute", z=0.4), True),  # NEW closes the loop
    (_CLOSE.format(type="revolute", z=0.4), "", True),  # NEW opens it
    (_CLOSE.format(type="revolute", z=0.4), _CLOSE.format(type="revolute", z=0.5), True),  # the loop joint moved
    (_CLOSE.format(type="revolute", z=0.4), _CLOSE.format(type="ball", z=0.4), True),  # ...changed type
    ("", _CLOSE.format(type="fixed", z=0.4), True),  # a weld that closes it: a rigid mechanism
    (_CLOSE.format(type="revolute", z=0.4), _CLOSE.format(type="revolute", z=0.4), False),
], ids=["added", "removed", "moved", "retyped", "welded", "same"])
def test_a_joint_that_closes_a_loop_is_compared_though_no_pose_sees_it(capsys, tmp_path, old_loop, new_loop,
                                                                       differs):
    old, new = tmp_path / "old.sdf", tmp_path / "new.sdf"
    old.write_text(_LOOP.replace("{loop}", old_loop))
    new.write_text(_LOOP.replace("{loop}", new_loop))
    path = tmp_path / "d.json"
    code, out, _ = run_args(capsys, str(old), str(new), "--json", str(path))
    data = json.loads(path.read_text())
    assert not _links(data)  # the tree's poses are the same in every case
    assert code == (EXIT_FOUND if differs else EXIT_OK), out
    if differs:
        assert "coupler_rocker" in json.dumps(data["changes"]) + json.dumps(data["verdict"]["reasons"]), data


def test_a_joint_moved_from_the_tree_into_the_loop_is_a_change(capsys, tmp_path):
    # The same four joints; NEW lists ground_rocker last, so it is the one that closes the loop.
    old, new = tmp_path / "old.sdf", tmp_path / "new.sdf"
    closing = _CLOSE.format(type="revolute", z=0.4)
    old.write_text(_LOOP.replace("{loop}", closing))
    rocker = ('<joint name="ground_rocker" type="revolute"><parent>ground</parent><child>rocker</child>\n'
              '    <axis><xyz>0 1 0</xyz></axis></joint>')
    assert rocker in _LOOP
    new.write_text(_LOOP.replace(rocker, closing).replace("{loop}", rocker))
    path = tmp_path / "d.json"
    code, out, _ = run_args(capsys, str(old), str(new), "--json", str(path))
    changes = json.loads(path.read_text())["changes"]
    assert code == EXIT_FOUND, out
    assert {c["joint"] for c in changes if c["field"] == "loop"} == {"coupler_rocker", "ground_rocker"}


def test_mimic_change(capsys, tmp_path):
    old = _urdf(_arm(j2={"mimic": '<mimic joint="j1" multiplier="2"/>'}))
    new = _urdf(_arm(j2={"mimic": '<mimic joint="j1" multiplier="-2"/>'}))
    code, _, data = run_json(capsys, tmp_path, old, new)
    assert code == EXIT_FOUND
    assert [c["field"] for c in data["changes"]] == ["mimic"]


@pytest.mark.parametrize(
    ("case", "message"),
    [
        ("missing", "cannot read"),
        ("invalid", "old.urdf"),
        ("map_syntax", "--map"),
        ("map_unknown", "no joint 'nope'"),
        ("map_twice", "mapped twice"),
        ("tolerance", "--tolerance"),
        ("tolerance_negative", "--tolerance"),
        ("poses", "--poses"),
    ],
)
def test_bad_input_is_one_line_exit_2(capsys, tmp_path, case, message):
    good = tmp_path / "good.urdf"
    good.write_text(_urdf(_arm()))
    bad = tmp_path / "old.urdf"
    bad.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'></robot>")
    argv = {
        "missing": [str(tmp_path / "nope.urdf"), str(good)],
        "invalid": [str(bad), str(good)],
        "map_syntax": [str(good), str(good), "--map", "j1"],
        "map_unknown": [str(good), str(good), "--map", "nope=j1"],
        "map_twice": [str(good), str(good), "--map", "j1=j1", "--map", "j1=j2"],
        "tolerance": [str(good), str(good), "--tolerance", "1e-9"],
        "tolerance_negative": [str(good), str(good), "--tolerance", "1e-9,-1"],
        "poses": [str(good), str(good), "--poses", "0"],
    }[case]
    code, out, err = run_args(capsys, *argv)
    assert code == EXIT_USAGE
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and message in err and "Traceback" not in err


def test_unwritable_report_is_exit_2_before_anything(capsys, tmp_path):
    text = _urdf(_arm())
    code, out, err = run(capsys, tmp_path, text, text, "--json", str(tmp_path))
    assert code == EXIT_USAGE and out == "" and "cannot write" in err


def test_json_markdown_html_escape_names(capsys, tmp_path):
    old = _urdf(_arm()).replace('"j2"', '"a|b"')
    new = _urdf(_arm(j2={"axis": "0 -1 0"})).replace('"j2"', '"a|b"').replace('"tip"', '"&lt;tip&gt;&amp;"')
    md, html, js = tmp_path / "d.md", tmp_path / "d.html", tmp_path / "d.json"
    code, out, err = run(capsys, tmp_path, old, new, "--markdown", str(md), "--html", str(html), "--json", str(js))
    assert code == EXIT_FOUND
    text = md.read_text()
    assert "a\\|b" in text
    for line in text.splitlines():
        if line.startswith("|"):
            assert "a|b" not in line
    page = html.read_text()
    assert page.startswith("<!DOCTYPE html>") and "&lt;tip&gt;&amp;" in page and "<tip>" not in page
    assert "<script" not in page and "http" not in page
    data = json.loads(js.read_text(), parse_constant=lambda c: pytest.fail(c))
    assert "NaN" not in js.read_text() and "Infinity" not in js.read_text()
    assert data["schema"] == "fkref-diff" and data["only_in_new"]["links"] == ["<tip>&"]
    assert {"wrote"} <= set(err.split())


def test_main_end_to_end(capsys, tmp_path):
    from fkref.cli.main import build_parser, main

    try:
        build_parser().parse_args(["diff", "a", "b"])
    except UsageError:
        pytest.skip("diff is not registered in fkref.cli.main.build_parser yet")
    text = _urdf(_arm())
    old = tmp_path / "old.urdf"
    old.write_text(text)
    assert main(["diff", str(old), str(old)]) == EXIT_OK
    assert main(["diff", str(old), str(tmp_path / "missing.urdf")]) == EXIT_USAGE
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_parser_registers_the_command():
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command")
    diff_command.add_parser(sub)
    args = parser.parse_args(["diff", "a", "b", "--map", "x=y", "--tolerance", "1e-6,2e-6", "--poses", "3"])
    assert args.func is diff_command.run and args.map == [("x", "y")] and args.tolerance == (1e-6, 2e-6)
    assert args.poses == 3 and args.seed == 0 and not args.strict


def test_html_draws_the_tree_coloured_by_what_changed(capsys, tmp_path):
    from fkref.reports.figures import CHANGED_COLOUR, ENGINE_COLOUR, MISSING_COLOUR, REFERENCE_COLOUR

    # tool_joint moved (tool and tip move); j1's limits changed (l1 does not move); a new link.
    limit = '<limit lower="-1.0" upper="1.2" effort="99" velocity="2"/>'
    old = _urdf(_arm())
    new = _urdf(_arm(tool_joint={"xyz": "0.24 0 0"}, j1={"limit": limit})
                + [_joint("extra_joint", "fixed", "base", "extra")], links=["base", "l1", "l2", "tool", "tip", "side",
                                                                            "extra"])
    page = tmp_path / "d.html"
    assert run(capsys, tmp_path, old, new, "--html", str(page))[0] == EXIT_FOUND
    (tree,) = re.findall(r"<svg[^>]*><title>[^<]*the kinematic tree</title>.*?</svg>", page.read_text(), re.S)
    colour_of = {link: c for c, link in re.findall(r'<circle [^>]*fill="(#\w+)"><title>([^<]+)</title>', tree)}
    assert colour_of == {"base": REFERENCE_COLOUR, "l1": CHANGED_COLOUR, "l2": REFERENCE_COLOUR,
                         "tool": ENGINE_COLOUR, "tip": ENGINE_COLOUR, "side": REFERENCE_COLOUR,
                         "extra": MISSING_COLOUR}


def _mjcf_free_body(pos: str) -> str:
    return (f'<mujoco model="m"><worldbody><body name="box" pos="{pos}"><freejoint name="float"/>'
            '<geom type="box" size="0.1 0.1 0.1"/><body name="lid" pos="0 0 0.2"><joint name="hinge" type="hinge" '
            'axis="0 1 0"/><geom type="sphere" size="0.05"/></body></body></worldbody></mujoco>')


def test_a_free_bodys_starting_pose_is_a_default_change(capsys, tmp_path):
    """MJCF places a free body by its qpos0 (the joint's default), not by an origin: a
    moved body changes no FK of a given configuration, but the change is listed."""
    old, new = tmp_path / "old.xml", tmp_path / "new.xml"
    old.write_text(_mjcf_free_body("0 0 1"))
    new.write_text(_mjcf_free_body("0.5 0 1"))
    path = tmp_path / "d.json"
    code, out, _ = run_args(capsys, str(old), str(new), "--json", str(path))
    data = json.loads(path.read_text())
    assert code == EXIT_OK, out
    [change] = data["changes"]
    assert change["field"] == "default" and change["affects_fk"] == "none"
    assert change["before"][:3] == [0.0, 0.0, 1.0] and change["after"][:3] == [0.5, 0.0, 1.0]
    assert "default" in out
    assert run_args(capsys, str(old), str(new), "--strict")[0] == EXIT_FOUND


def _with_inertial(mass: str = "1.5", com: str = "0.1 0 0") -> str:
    joints = _arm()
    text = _urdf(joints)
    return text.replace('<link name="l2"/>', f'<link name="l2"><inertial><origin xyz="{com}"/><mass value="{mass}"/>'
                        '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>')


@pytest.mark.parametrize("new, field", [(_with_inertial(com="0.1139 0 0"), "com"), (_with_inertial(mass="1.6"), "mass"),
                                        (_urdf(_arm()), "mass")])  # the inertial removed
def test_a_moved_centre_of_mass_or_a_new_mass_is_a_difference_no_pose_shows(capsys, tmp_path, new, field):
    code, out, data = run_json(capsys, tmp_path, _with_inertial(), new)
    assert code == EXIT_FOUND and not _links(data), out  # every link where it was...
    assert [(c["link"], c["field"]) for c in data["inertials"]][:1] == [("l2", field)]  # ...its mass moved
    assert "moves the centre of mass" in out and "mass or centre of mass" in out
    same_code, _, same = run_json(capsys, tmp_path, _with_inertial(), _with_inertial())
    assert same_code == EXIT_OK and same["inertials"] == []


# -- a joint judged as a whole ---------------------------------------------------------
def _hand(rpy, axis, limit='<limit lower="0" upper="0.04" effort="1" velocity="1"/>'):
    """Franka's hand: two prismatic fingers, the second mimicking the first."""
    return (f'<robot name="hand"><link name="hand"/><link name="left"/><link name="right"/>'
            f'<joint name="f1" type="prismatic"><parent link="hand"/><child link="left"/><origin xyz="0 0 0.0584"/>'
            f'<axis xyz="0 1 0"/>{limit}</joint>'
            f'<joint name="f2" type="prismatic"><parent link="hand"/><child link="right"/>'
            f'<origin xyz="0 0 0.0584" rpy="{rpy}"/><axis xyz="{axis}"/>{limit}<mimic joint="f1"/></joint></robot>')


def test_an_origin_turned_by_pi_with_its_axis_flipped_leaves_the_motion_unchanged(capsys, tmp_path):
    # Franka's commit: the right finger's frame turned by pi about z, its axis flipped: it
    # slides along the same line as before; only its frame turned, which the poses show.
    code, out, data = run_json(capsys, tmp_path, _hand("0 0 0", "0 -1 0"), _hand(f"0 0 {math.pi!r}", "0 1 0"))
    fields = {c["field"]: c for c in data["changes"]}
    assert set(fields) == {"origin", "axis"}  # the written fields still reported
    assert fields["axis"]["motion"] == "unchanged" and fields["axis"]["affects_fk"] == "placement"
    assert "moves its child 'right' the same way relative to 'hand'" in fields["axis"]["note"]
    [right] = [x for x in data["links"] if x["differs"]]
    assert right["link"] == "right" and right["max_rotation_error"] == pytest.approx(math.pi)
    assert right["max_position_error"] < 1e-12  # the same line of motion: no position moves
    assert data["verdict"]["reasons"] == ["1 common link(s) move (largest: right)"]  # no "change of motion"
    assert "[motion unchanged; judged by the poses;" in out and code == EXIT_FOUND


def test_an_axis_flipped_alone_changes_the_motion(capsys, tmp_path):
    code, out, data = run_json(capsys, tmp_path, _hand("0 0 0", "0 -1 0"), _hand("0 0 0", "0 1 0"))
    [axis] = data["changes"]
    assert axis["motion"] == "changed" and axis["affects_fk"] == "motion" and "moves otherwise" in axis["note"]
    assert code == EXIT_FOUND and "change(s) of joint motion" in out


def test_a_joint_no_pose_moves_is_not_judged_and_stays_a_motion_change(capsys, tmp_path):
    point = '<limit lower="0.02" upper="0.02" effort="1" velocity="1"/>'  # a range that is one point
    code, _, data = run_json(capsys, tmp_path, _hand("0 0 0", "0 -1 0", point), _hand(f"0 0 {math.pi!r}", "0 1 0", point))
    axis = next(c for c in data["changes"] if c["field"] == "axis")
    assert axis["motion"] is None and axis["affects_fk"] == "motion" and "no pose moves the joint" in axis["note"]
    assert code == EXIT_FOUND


# -- poses inside both models' limits --------------------------------------------------
def test_the_neutral_pose_lies_inside_both_models_limits(capsys, tmp_path):
    from fkref import parse_urdf

    old = parse_urdf(_urdf(_arm(j1={"limit": '<limit lower="0.5" upper="2" effort="1" velocity="1"/>'})))
    new = parse_urdf(_urdf(_arm(j1={"limit": '<limit lower="0.3" upper="1.5" effort="1" velocity="1"/>'})))
    result = fdiff.diff(old, new, poses=50)
    q = result.poses["j1"]
    assert result.pose_kind(0) == "neutral" and q[0] == 0.5  # 0 clipped into [0.5, 1.5]
    assert q.min() == 0.5 and q.max() == 1.5
    assert any("0 lies outside [0.5, 1.5]" in note for note in result.notes)


def test_ranges_that_do_not_intersect_are_said(capsys, tmp_path):
    old = _urdf(_arm(j1={"limit": '<limit lower="-1" upper="-0.5" effort="1" velocity="1"/>'}))
    new = _urdf(_arm(j1={"limit": '<limit lower="0.5" upper="1" effort="1" velocity="1"/>'}))
    md = tmp_path / "d.md"
    _, out, data = run_json(capsys, tmp_path, old, new, "--markdown", str(md))
    [note] = [n for n in data["notes"] if "j1" in n and "do not intersect" in n]
    assert "no pose lies inside both" in note and note in out
    assert "do not intersect: no pose lies inside both; sampled within OLD's" in md.read_text()


def test_a_joint_only_one_model_moves_is_held_inside_its_limits(capsys, tmp_path):
    from fkref import parse_urdf

    # NEW's side_joint moves (OLD's is fixed), its limits [0.5, 1] exclude its neutral 0.
    limit = '<limit lower="0.5" upper="1" effort="1" velocity="1"/>'
    new = parse_urdf(_urdf(_arm(side_joint={"type": "revolute", "limit": limit})))
    result = fdiff.diff(parse_urdf(_urdf(_arm())), new, poses=5)
    assert result.held == {"old": {}, "new": {"side_joint": 0.5}}
    side = next(e for e in result.effects if e.link == "side")
    assert side.max_rotation_error == pytest.approx(0.5)  # turned to 0.5 rad, at every pose


# -- the Markdown of a pull-request comment --------------------------------------------
def test_markdown_keeps_the_links_that_do_not_move_out_of_the_way(capsys, tmp_path):
    md = tmp_path / "d.md"
    run(capsys, tmp_path, _urdf(_arm()), _urdf(_arm(tool_joint={"xyz": "0.24 0 0"})), "--markdown", str(md))
    text = md.read_text()
    shown, _, hidden = text.partition("<details>")
    assert "2 of 6 common links move beyond 1e-09 m, 1e-09 rad; 4 stay within it." in shown
    moved_rows = {line.split("|")[1].strip() for line in shown.splitlines() if line.startswith("| ") and " m" not in line
                  and "link |" not in line and "joint |" not in line and "tool_joint" not in line}
    assert moved_rows == {"tool", "tip"}
    assert hidden.startswith("<summary>4 links within tolerance</summary>") and "</details>" in hidden
    assert {line.split("|")[1].strip() for line in hidden.splitlines() if line.startswith("| ")} - {"link"} == \
        {"base", "l1", "l2", "side"}


# -- REV:PATH: each side from its own revision's tree -------------------------------------
_MACRO = ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:macro name="tool" params="parent">'
          '<link name="tool"/><joint name="tool_joint" type="fixed"><parent link="${parent}"/><child link="tool"/>'
          '<origin xyz="{x} 0 0"/></joint></xacro:macro></robot>')
_ARM_XACRO = ('<?xml version="1.0"?>\n<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
              '<xacro:include filename="$(find arm_description)/urdf/tool.xacro"/>\n'
              '<link name="base"/><link name="l1"/>\n'
              '<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 {axis}"/>\n'
              '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>\n<xacro:tool parent="l1"/>\n</robot>\n')


@pytest.fixture
def repo(tmp_path, monkeypatch):
    """A description package: arm.urdf.xacro includes tool.xacro through $(find); the
    second commit moves the tool in the include only."""
    from tests.git_repository import Repository

    repo = Repository(tmp_path / "repo")
    repo.commit("one", {"arm_description/package.xml": "<package><name>arm_description</name></package>",
                        "arm_description/urdf/arm.urdf.xacro": _ARM_XACRO.replace("{axis}", "1"),
                        "arm_description/urdf/tool.xacro": _MACRO.replace("{x}", "0.2")})
    repo.commit("the tool moves", {"arm_description/urdf/tool.xacro": _MACRO.replace("{x}", "0.25")})
    monkeypatch.chdir(repo.top)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    return repo


ARM = "arm_description/urdf/arm.urdf.xacro"


def test_rev_path_reads_the_include_of_its_own_revision(capsys, tmp_path, repo):
    js = tmp_path / "d.json"
    code, out, _ = run_args(capsys, f"HEAD~1:{ARM}", f"HEAD:{ARM}", "--json", str(js))
    data = json.loads(js.read_text())
    assert code == EXIT_FOUND, out
    [change] = data["changes"]
    assert change["joint"] == "tool_joint" and (change["before"]["xyz"][0], change["after"]["xyz"][0]) == (0.2, 0.25)
    assert data["old"]["path"] == f"HEAD~1:{ARM}" and data["new"]["path"] == f"HEAD:{ARM}"
    assert f"fkref diff HEAD~1:{ARM} HEAD:{ARM}:" in out and str(tmp_path) not in out + js.read_text()
    # the working tree on one side: the same as HEAD's
    code, out, _ = run_args(capsys, f"HEAD~1:{ARM}", ARM)
    assert code == EXIT_FOUND and "tool_joint: origin" in out
    assert run_args(capsys, f"HEAD:{ARM}", ARM)[0] == EXIT_OK
    assert run_args(capsys, f"HEAD~1:./{ARM}", f"HEAD~1:{ARM}")[0] == EXIT_OK


def test_a_revisions_messages_and_lines_are_the_users(capsys, tmp_path, repo):
    from fkref.cli.diff import read_side

    repo.commit("an unknown macro", {"arm_description/urdf/tool.xacro": _MACRO.replace("{x}", "0.2").replace(
        '<link name="tool"/>', '<link name="tool"/><xacro:oops/>')})
    code, out, err = run_args(capsys, f"HEAD:{ARM}", f"HEAD~1:{ARM}")
    assert code == EXIT_USAGE and out == "" and err.count("\n") == 1
    assert err.startswith(f"HEAD:{ARM}: xacro: unknown macro name: xacro:oops") and "fkref-revision" not in err
    plain = "\n".join(_urdf(_arm(j2={"axis": "0 2 0"})).replace("><", ">\n<").splitlines()) + "\n"
    line = next(i for i, text in enumerate(plain.splitlines(), 1) if 'xyz="0 2 0"' in text)
    repo.commit("a long axis", {"arm_description/urdf/plain.urdf": plain})
    repo.write({"arm_description/urdf/plain.urdf": "\n" * 5 + plain})  # the working tree's lines are others
    with contextlib.ExitStack() as trees:
        _, robot = read_side("HEAD:arm_description/urdf/plain.urdf", trees)
    [warning] = [w for w in robot.warnings if w.code == "axis_not_unit"]
    assert warning.message.startswith("HEAD:arm_description/urdf/plain.urdf: ") and "fkref-revision" not in str(warning)
    assert warning.location is not None
    assert (warning.location.file, warning.location.line) == ("HEAD:arm_description/urdf/plain.urdf", line)


@pytest.mark.parametrize("old, message", [
    (f"HEAD~9:{ARM}", "'HEAD~9' is not a revision of the repository"),
    ("HEAD:arm_description/urdf/arm.urdf", "revision HEAD has no file arm_description/urdf/arm.urdf (closest: "),
    ("HEAD:arm_description", "arm_description is a folder in revision HEAD"),
])
def test_a_revision_or_path_git_cannot_give_is_one_line_exit_2(capsys, repo, old, message):
    code, out, err = run_args(capsys, old, ARM)
    assert code == EXIT_USAGE and out == "" and err.count("\n") == 1
    assert err.startswith(f"{old}: ") and message in err


def test_outside_a_repository_rev_path_is_one_line_exit_2(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a.urdf").write_text(_urdf(_arm()))
    code, _, err = run_args(capsys, "HEAD:a.urdf", "a.urdf")
    assert code == EXIT_USAGE and err.count("\n") == 1 and "is not in a git repository" in err


def test_an_existing_file_with_a_colon_in_its_name_is_that_file(capsys, tmp_path, repo):
    odd = repo.top / "HEAD:odd.urdf"
    odd.write_text(_urdf(_arm()))
    assert run_args(capsys, "HEAD:odd.urdf", str(odd))[0] == EXIT_OK  # not HEAD's odd.urdf, which is not there
