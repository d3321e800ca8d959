"""Known engine behaviours as rules (`fkref.engines.rules`, `fkref.engines.triggers`):
computed from the parsed model, they explain on any model what the findings recorded on
the corpus's robots, and nothing they do not predict."""

from __future__ import annotations

import pytest

from fkref.corpus.registry import FLOATING_BASE_SUFFIX, get
from fkref.engines import registry
from fkref.engines.findings import FindingsError, load_findings
from fkref.engines.rules import explain
from fkref.engines.triggers import TRIGGERS, fire
from tests.conftest import run_cli


def _robot(name: str):
    base = name.removesuffix(FLOATING_BASE_SUFFIX)
    robot = get(base).load()
    return robot.with_floating_base() if name != base else robot


def _recorded(engine: str, robot: str, quantity: str = "fk"):
    finding = registry.finding_for(engine, robot, quantity)
    assert finding is not None and finding.status == "disagree", (engine, robot)
    return finding


# Each rule explains, from the model alone, the disagreements recorded on its minimal
# model and on the corpus's real robots that have what sets it off.
@pytest.mark.parametrize("engine, robot, quantity, rule", [
    ("pytransform3d", "edge/pytransform3d_limits_exclude_zero", "fk", "CLIPS_TO_LIMITS"),
    ("pytransform3d", "edge/pytransform3d_continuous_limits", "fk", "CLIPS_CONTINUOUS"),
    ("pytransform3d", "edge/pytransform3d_mimic_limits", "fk", "CLIPS_MIMIC"),
    ("pytransform3d", "a1", "fk", "CLIPS_TO_LIMITS"),
    # Its first joint is continuous with limits: every link is after it, so that rule
    # alone covers every disagreeing link (the fewest rules that do are named).
    ("pytransform3d", "kinova", "fk", "CLIPS_CONTINUOUS"),
    ("roboticstoolbox", "edge/roboticstoolbox_oblique_axis", "fk", "MULTI_COMPONENT_AXIS"),
    ("roboticstoolbox", "icub", "fk", "MULTI_COMPONENT_AXIS"),
    ("roboticstoolbox", "icub", "jacobian", "MULTI_COMPONENT_AXIS"),
    ("ikpy", "romeo", "fk", "AXIS_NOT_NORMALIZED"),
    ("pybullet", "edge/pybullet_prismatic_axis", "fk", "PRISMATIC_AXIS_NOT_NORMALIZED"),
    ("yourdfpy", "edge/pybullet_prismatic_axis", "fk", "PRISMATIC_AXIS_NOT_NORMALIZED"),
    ("drake", "bolt", "com", "MASSLESS_LINK_WEIGHED"),
    ("drake", "edge/drake_massless_inertia", "com", "MASSLESS_LINK_WEIGHED"),
])
def test_a_rule_explains_what_its_finding_recorded_from_the_model_alone(engine, robot, quantity, rule):
    finding = _recorded(engine, robot, quantity)
    found = explain(registry.get_engine(engine).rules, _robot(robot), "disagree", quantity, finding.links, "")
    assert found is not None and found["rule"] == rule, found
    assert found["match"] == "explained" and found["trigger"]  # the joints that set it off


@pytest.mark.parametrize("engine, robot", [
    ("pytransform3d", "edge/pytransform3d_robot_named_like_link"),  # another behaviour: no rule for it
    ("yourdfpy", "edge/mimic_chain"),
    ("yourdfpy", "edge/planar_tilted"),
])
def test_what_no_rule_predicts_stays_unexplained(engine, robot):
    finding = _recorded(engine, robot)
    assert explain(registry.get_engine(engine).rules, _robot(robot), "disagree", "fk", finding.links, "") is None


def test_a_load_failure_is_explained_by_its_message_and_its_trigger():
    finding = registry.finding_for("drake", "talos_left_arm")
    assert finding is not None and finding.status == "load_failed"
    rules = registry.get_engine("drake").rules
    robot = _robot("talos_left_arm")
    found = explain(rules, robot, "load_failed", "fk", [], f"RuntimeError: ... {finding.message} ...")
    assert found is not None and found["rule"] == "MIMIC_ON_FIXED"
    assert explain(rules, robot, "load_failed", "fk", [], "RuntimeError: another failure") is None
    assert explain(rules, _robot("ur5_robot"), "load_failed", "fk", [], finding.message) is None  # no such mimic
    weighed = explain(rules, _robot("bolt"), "disagree", "com", ["com"], "")
    assert weighed is not None and weighed["trigger_kind"] == "link"  # massless links, named as links


def test_a_disagreement_beyond_the_links_a_trigger_predicts_is_unexplained():
    rules = registry.get_engine("pytransform3d").rules
    robot = _robot("edge/pytransform3d_limits_exclude_zero")
    links = list(_recorded("pytransform3d", "edge/pytransform3d_limits_exclude_zero").links)
    assert explain(rules, robot, "disagree", "fk", links, "") is not None
    above = robot.root_link  # no joint that clips moves the root
    assert explain(rules, robot, "disagree", "fk", [*links, above], "") is None
    assert explain(rules, robot, "disagree", "jacobian", links, "") is None  # not the rule's quantity
    assert explain(rules, robot, "load_failed", "fk", [], "whatever") is None
    assert explain(rules, _robot("edge/axes"), "disagree", "fk", links, "") is None  # nothing sets it off there


def test_every_trigger_fires_on_a_model_made_for_it_and_not_on_a_sound_arm():
    sound = _robot("solo12")  # unit axes along x, y, z, limits about 0, no mimic, every link weighs
    made_for = {"limits_exclude_zero": "edge/pytransform3d_limits_exclude_zero",
                "continuous_with_limits": "edge/pytransform3d_continuous_limits",
                "mimic_with_limits": "edge/pytransform3d_mimic_limits",
                "multi_component_axis": "edge/roboticstoolbox_oblique_axis",
                "non_unit_axis": "edge/axes", "non_unit_prismatic_axis": "edge/pybullet_prismatic_axis",
                "mimic_on_fixed": "talos_left_arm", "zero_mass_link": "edge/drake_massless_inertia",
                "missing_axis": "edge/axes"}  # l4: kinpy and pytorch-kinematics take z
    assert set(made_for) == set(TRIGGERS)
    for trigger, robot in made_for.items():
        fired = fire(trigger, _robot(robot))
        assert fired is not None and fired.joints and fired.links, trigger
        assert fire(trigger, sound) is None, trigger


@pytest.mark.parametrize("table, problem", [
    ('name = "R"\nstatus = "disagree"\ntrigger = "no_such"\nsummary = "s"', "no trigger 'no_such'"),
    ('name = "R"\nstatus = "disagree"\ntrigger = "non_unit_axis"\nsummary = "s"\ncolour = 1', "unknown fields"),
    ('name = "R"\nstatus = "load_failed"\ntrigger = "non_unit_axis"\nsummary = "s"', "needs the message"),
    ('name = "R"\nstatus = "crashed"\ntrigger = "non_unit_axis"\nsummary = "s"', "explains a disagree"),
    ('status = "disagree"\ntrigger = "non_unit_axis"\nsummary = "s"', "name required"),
])
def test_a_bad_rule_table_is_one_line_naming_the_file(tmp_path, table, problem):
    path = tmp_path / "e.findings.toml"
    path.write_text(f'seen_with = "e 1"\n[[rule]]\n{table}\n')
    with pytest.raises(FindingsError, match=problem) as caught:
        load_findings(path, "e")
    assert str(path) in str(caught.value)


def test_check_passes_a_model_whose_only_disagreement_a_rule_explains_and_strict_fails_it(capsys):
    model = str(get("edge/pytransform3d_limits_exclude_zero").path)
    code, out, _ = run_cli(capsys, "check", model, "--engines", "pytransform3d", "--poses", "4")
    verdict = next(line for line in out.splitlines() if line.startswith("Verdict:"))
    assert code == 0 and "explained: pytransform3d on FK by its known behaviour CLIPS_TO_LIMITS, set off by" in verdict
    assert "[explained: CLIPS_TO_LIMITS]" in out and "Known engine behaviours this model sets off" in out
    code, out, _ = run_cli(capsys, "check", model, "--engines", "pytransform3d", "--poses", "4", "--strict")
    assert code == 1 and "they fail under --strict" in out
    other = str(get("edge/pytransform3d_robot_named_like_link").path)
    code, out, _ = run_cli(capsys, "check", other, "--engines", "pytransform3d", "--poses", "4")
    assert code == 1 and "pytransform3d disagrees with the reference on FK" in out and "explained:" not in out


def test_two_behaviours_on_two_branches_explain_one_result_together():
    import fkref

    limit = '<limit lower="{}" upper="{}" effort="1" velocity="1"/>'
    robot = fkref.parse_urdf(
        '<robot name="r"><link name="base"/><link name="left"/><link name="right"/><link name="plain"/>'
        f'<joint name="clipped" type="revolute"><parent link="base"/><child link="left"/>{limit.format(0.2, 1)}</joint>'
        f'<joint name="wheel" type="continuous"><parent link="base"/><child link="right"/>{limit.format(-1, 1)}</joint>'
        f'<joint name="free" type="revolute"><parent link="base"/><child link="plain"/>{limit.format(-1, 1)}</joint>'
        '</robot>')
    rules = registry.get_engine("pytransform3d").rules
    found = explain(rules, robot, "disagree", "fk", ["left", "right"], "")
    assert found is not None and found["rule"] == "CLIPS_TO_LIMITS, CLIPS_CONTINUOUS"
    assert found["trigger"] == ["clipped", "wheel"]
    assert explain(rules, robot, "disagree", "fk", ["left"], "")["rule"] == "CLIPS_TO_LIMITS"  # type: ignore[index]
    assert explain(rules, robot, "disagree", "fk", ["left", "plain"], "") is None  # 'free' clips nothing


def test_engines_rules_says_how_far_each_engines_rules_reach(capsys):
    code, out, _ = run_cli(capsys, "engines", "--rules")
    lines = {line.split()[0]: line for line in out.splitlines()}
    assert code == 0 and set(lines) == set(registry.ENGINES)
    explained, total, missing = registry.rules_coverage("pytransform3d")
    assert f"{explained:>3} of {total:>3} recorded disagreements" in lines["pytransform3d"]
    assert "CLIPS_TO_LIMITS" in lines["pytransform3d"] and "none" in lines["idyntree"]
    # The one pytransform3d behaviour without a rule: a link named like its robot.
    assert missing == ["edge/pytransform3d_robot_named_like_link fk"] and explained == total - 1


@pytest.mark.parametrize("inertia, fires", [("0 0 0 0 0 0", False), ("1e-7 0 0 1e-7 0 1e-7", True)])
def test_a_massless_link_sets_drakes_rule_off_only_with_an_inertia(inertia, fires):
    import fkref

    ixx, ixy, ixz, iyy, iyz, izz = inertia.split()
    robot = fkref.parse_urdf(
        '<robot name="r"><link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" '
        'iyz="0" izz="1"/></inertial></link><link name="foot"><inertial><mass value="0"/>'
        f'<inertia ixx="{ixx}" ixy="{ixy}" ixz="{ixz}" iyy="{iyy}" iyz="{iyz}" izz="{izz}"/></inertial></link>'
        '<joint name="j" type="fixed"><parent link="base"/><child link="foot"/></joint></robot>')
    assert robot.link("foot").inertia is not None
    assert (fire("zero_mass_link", robot) is not None) == fires
