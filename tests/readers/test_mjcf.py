"""fkref's MJCF reader against MuJoCo itself, the authority: every body's pose at qpos0
and at random qpos, on fkref's MJCF edge-case models and on the MJCF MuJoCo writes when
it converts URDFs; its errors (one line, the file and the element); fuzzing."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fkref
from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.engines.mujoco.findings import FINDINGS as MUJOCO_FINDINGS
from fkref.errors import MJCFError
from fkref.model.elements import JointType
from fkref.readers.mjcf.reader import parse_mjcf
from fkref.readers.mjcf.rotations import matrix_to_rpy
from fkref.readers.source import load_mjcf
from fkref.spatial import quat_wxyz_to_matrix, rpy_to_matrix
from tests.mutations import mutated

try:
    import mujoco
except ImportError:  # the reader's own tests still run; those that compare with MuJoCo skip
    mujoco = None
needs_mujoco = pytest.mark.skipif(mujoco is None, reason="MuJoCo is not installed: the comparison with it")

MODELS_DIR = EDGE_CASES_DIR
MJCF_MODELS = sorted(MODELS_DIR.glob("mjcf_*.xml"))
URDF_MODELS = sorted(MODELS_DIR.glob("*.urdf"))
CONVERTED = sorted((MODELS_DIR / "mjcf_from_urdf").glob("*.xml"))  # fkref/corpus/mjcf_conversion.py's, if there
ERD_ROBOTS = ("panda", "ur5_robot", "a1", "solo12", "talos_reduced")
TOLERANCE = 1e-12
N_RANDOM = 32
FREE, BALL = (int(mujoco.mjtJoint.mjJNT_FREE), int(mujoco.mjtJoint.mjJNT_BALL)) if mujoco else (0, 1)
INERTIAL = '<inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>'


def mjcf(body: str, head: str = "") -> str:
    return f"<mujoco>{head}<worldbody>{body}</worldbody></mujoco>"


# -- MuJoCo as the oracle ----------------------------------------------------------------
def random_qpos(model, rng: np.random.Generator) -> np.ndarray:
    qpos = model.qpos0.copy()
    for j in range(model.njnt):
        adr, kind = model.jnt_qposadr[j], int(model.jnt_type[j])
        if kind == FREE:
            qpos[adr:adr + 3] = rng.uniform(-1.0, 1.0, 3)
            qpos[adr + 3:adr + 7] = rng.normal(size=4)
        elif kind == BALL:
            qpos[adr:adr + 4] = rng.normal(size=4)  # not normalized: both normalize
        else:
            qpos[adr] = rng.uniform(-4.0, 4.0)
    return qpos


def configuration(model, qpos: np.ndarray) -> dict[str, np.ndarray]:
    """MuJoCo's qpos ``(nq,)`` or ``(B, nq)`` as fkref's configuration: by joint name
    (``joint#<id>`` if unnamed)."""
    sizes = {FREE: 7, BALL: 4}
    q = {}
    for j in range(model.njnt):
        adr, n = model.jnt_qposadr[j], sizes.get(int(model.jnt_type[j]), 1)
        q[model.joint(j).name or f"joint#{j}"] = qpos[..., adr] if n == 1 else qpos[..., adr:adr + n].copy()
    return q


def body_names(model) -> list[str]:
    return [model.body(i).name or f"body#{i}" for i in range(model.nbody)]


def mujoco_poses(model, qpos: np.ndarray) -> np.ndarray:
    """``(nbody, 4, 4)`` for one qpos, ``(B, nbody, 4, 4)`` for a batch."""
    data = mujoco.MjData(model)
    rows = np.atleast_2d(qpos)
    T = np.zeros((len(rows), model.nbody, 4, 4))
    T[..., 3, 3] = 1.0
    for b, row in enumerate(rows):
        data.qpos[:] = row
        mujoco.mj_kinematics(model, data)
        T[b, :, :3, :3] = data.xmat.reshape(-1, 3, 3)
        T[b, :, :3, 3] = data.xpos
    return T if qpos.ndim == 2 else T[0]


def max_error(robot: fkref.Robot, model, q: dict, qpos: np.ndarray) -> float:
    poses = robot.fk(q)
    expected = mujoco_poses(model, qpos)
    return max(float(np.abs(poses[name] - expected[..., i, :, :]).max()) for i, name in enumerate(body_names(model)))


def check_against_mujoco(robot: fkref.Robot, model, seed: int = 0) -> None:
    """Every body's pose at qpos0 (the configuration left empty), then at random qpos."""
    named = [link.name for link in robot.links if not link.auxiliary]
    assert named == body_names(model)  # the same bodies, in MuJoCo's id order
    assert robot.nq == model.nq
    assert max_error(robot, model, {}, model.qpos0) < TOLERANCE
    rng = np.random.default_rng(seed)
    qpos = np.stack([random_qpos(model, rng) for _ in range(N_RANDOM)])
    assert max_error(robot, model, configuration(model, qpos), qpos) < TOLERANCE


@needs_mujoco
@pytest.mark.parametrize("path", MJCF_MODELS, ids=lambda p: p.stem)
def test_edge_model_matches_mujoco(path: Path):
    check_against_mujoco(load_mjcf(path), mujoco.MjModel.from_xml_path(str(path)))


@needs_mujoco
@pytest.mark.parametrize("path", MJCF_MODELS, ids=lambda p: p.stem)
def test_neutral_configuration_is_qpos0(path: Path):
    robot, model = load_mjcf(path), mujoco.MjModel.from_xml_path(str(path))
    expected = mujoco_poses(model, model.qpos0)
    poses = robot.fk(robot.neutral_configuration())
    for i, name in enumerate(body_names(model)):
        np.testing.assert_allclose(poses[name], expected[i], rtol=0, atol=TOLERANCE, err_msg=name)
    assert np.allclose(robot.configuration_to_vector(robot.neutral_configuration()), model.qpos0, rtol=0, atol=1e-15)


@needs_mujoco
@pytest.mark.parametrize("path", MJCF_MODELS, ids=lambda p: p.stem)
def test_masses_and_centres_of_mass_match_mujoco(path: Path):
    robot, model = load_mjcf(path), mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    data.qpos[:] = qpos = random_qpos(model, rng)
    mujoco.mj_kinematics(model, data)
    com = robot.com_positions(configuration(model, qpos))
    for i, name in enumerate(body_names(model)):
        link = robot.link(name)
        if link.mass is None:
            continue
        assert link.mass == pytest.approx(model.body_mass[i], rel=1e-15)
        np.testing.assert_allclose(com[name], data.xipos[i], rtol=0, atol=TOLERANCE, err_msg=name)


# MuJoCo's findings (fkref/engines/mujoco/findings.toml): edge/floating_inside, edge/mujoco_saved_inertia
FREE_JOINT_INSIDE = MUJOCO_FINDINGS["FREE_JOINT_INSIDE"].message
SAVED_INERTIA = MUJOCO_FINDINGS["SAVED_INERTIA"].message


def _mujoco_model(path: Path) -> mujoco.MjModel:
    """MuJoCo's compilation of a file it saved. Its writer's 6 digits can break A + B >= C
    (the recorded finding, checked here): then it compiles with balanceinertia, which
    changes inertias only, never frames, masses or centres of mass."""
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except ValueError as exc:
        assert SAVED_INERTIA in str(exc)
    spec = mujoco.MjSpec.from_file(str(path))
    spec.compiler.balanceinertia = True
    return spec.compile()


def _converted(urdf_text: str, tmp_path: Path) -> Path | None:
    """The MJCF MuJoCo saves for a URDF; None when MuJoCo rejects the URDF (its recorded finding)."""
    from fkref.engines.mujoco.urdf import prepare_urdf

    try:
        model = mujoco.MjModel.from_xml_string(prepare_urdf(urdf_text))
    except ValueError as exc:  # free joints below the top (edge/floating_inside, floating_then_mimic)
        assert FREE_JOINT_INSIDE in str(exc)
        return None
    path = tmp_path / "converted.xml"
    mujoco.mj_saveLastXML(str(path), model)
    return path


@needs_mujoco
@pytest.mark.parametrize("path", URDF_MODELS, ids=lambda p: p.stem)
def test_mujoco_converted_urdf_matches_mujoco(path: Path, tmp_path: Path):
    converted = _converted(path.read_text(encoding="utf-8"), tmp_path)
    if converted is not None:
        check_against_mujoco(load_mjcf(converted), _mujoco_model(converted))


@needs_mujoco
@pytest.mark.parametrize("name", ERD_ROBOTS)
def test_mujoco_converted_example_robot_matches_mujoco(name: str, tmp_path: Path):
    from fkref.corpus.registry import get

    converted = _converted(get(name).path.read_text(encoding="utf-8"), tmp_path)
    assert converted is not None
    check_against_mujoco(load_mjcf(converted), _mujoco_model(converted))


@needs_mujoco
@pytest.mark.parametrize("path", CONVERTED, ids=lambda p: p.stem)
def test_committed_mujoco_conversion_matches_mujoco(path: Path):
    check_against_mujoco(load_mjcf(path), _mujoco_model(path))


# -- what the reader makes of a model ----------------------------------------------------
def test_unnamed_bodies_and_joints_get_mujocos_ids():
    robot = load_mjcf(MODELS_DIR / "mjcf_unnamed.xml")
    assert [link.name for link in robot.links if not link.auxiliary] == [
        "world", "body#1", "body#2", "body#3", "named_body", "body#5"]
    assert set(robot.joint_names) == {"joint#0", "joint#1", "named_joint", "joint#3", "joint#4", "joint#5"}
    # joint#0 and joint#1 are body 1's: its joint written after its child bodies is its second.
    assert robot.joint("joint#0").child == "joint#0#frame"
    assert (robot.joint("joint#1").parent, robot.joint("joint#1").child) == ("joint#0#frame", "body#1")


def test_joint_types_limits_and_defaults():
    robot = load_mjcf(MODELS_DIR / "mjcf_angle_degree.xml")
    hinge = robot.joint("hinge_limited")
    assert hinge.type is JointType.REVOLUTE
    assert (hinge.limits.lower, hinge.limits.upper) == pytest.approx((-math.pi / 2, 2 * math.pi / 3), abs=1e-15)
    assert hinge.default == pytest.approx((math.radians(15),))
    assert robot.joint("hinge_free_turning").type is JointType.CONTINUOUS
    slide = robot.joint("slide_limited")
    assert slide.type is JointType.PRISMATIC and (slide.limits.lower, slide.limits.upper) == (-0.2, 0.4)
    assert slide.default == (0.1,)
    free = load_mjcf(MODELS_DIR / "mjcf_free.xml")
    floater = free.joint("floater_free")
    assert floater.type is JointType.FLOATING and floater.parent == "world" and floater.origin == fkref.Origin()
    assert floater.default is not None and floater.default[:3] == (1.0, 2.0, 3.0)
    ball = load_mjcf(MODELS_DIR / "mjcf_ball.xml").joint("ball_origin")
    assert ball.type is JointType.BALL and ball.limits == fkref.Limits()


@needs_mujoco
def test_auxiliary_frames_only_where_needed():
    robot = load_mjcf(MODELS_DIR / "mjcf_multi_joint.xml")
    aux = {link.name for link in robot.links if link.auxiliary}
    # h1 .. b1 in body a (the ball has a pos: a weld after it); bh2 at b's origin joins b itself.
    assert aux == {"h1#frame", "s1#frame", "h2#frame", "b1#frame", "bh1#frame"}
    assert robot.joint("a#weld").type is JointType.FIXED and robot.joint("bh2").child == "b"
    plain = parse_mjcf(mjcf(f'<body name="b"><joint name="j"/>{INERTIAL}</body><body name="c"/>'))
    assert [j.name for j in plain.joints] == ["j", "c#weld"] and plain.joint("j").child == "b"


@needs_mujoco
def test_mass_from_geometry_is_unknown_and_warned():
    robot = load_mjcf(MODELS_DIR / "mjcf_ignored.xml")
    assert robot.link("link1").mass is None and robot.link("target").mass is None
    warnings = [w for w in robot.warnings if w.code == "mass_from_geometry"]
    assert len(warnings) == 1
    assert "<body name='link1'>" in warnings[0].message and "<body name='link2'>" in warnings[0].message
    assert "target" not in warnings[0].message  # no geoms: massless in MuJoCo too
    everywhere = parse_mjcf(mjcf(f'<body name="b">{INERTIAL}<geom size="1"/></body>', '<compiler inertiafromgeom="true"/>'))
    assert everywhere.link("b").mass is None and everywhere.warnings[0].code == "mass_from_geometry"


@needs_mujoco
def test_negative_mass_is_raised_to_boundmass_as_mujoco_does():
    xml = mjcf('<body name="b"><inertial pos="0 0 0" mass="-1"/></body>')  # boundmass defaults to 0
    assert parse_mjcf(xml).link("b").mass == 0.0 == mujoco.MjModel.from_xml_string(xml).body_mass[1]


@needs_mujoco
def test_inverted_range_is_unlimited_and_warned():
    xml = mjcf(f'<body><joint name="j" range="1 -1"/>{INERTIAL}</body>')
    robot = parse_mjcf(xml)
    model = mujoco.MjModel.from_xml_string(xml)
    assert not model.jnt_limited[0] and robot.joint("j").type is JointType.CONTINUOUS
    assert [w.code for w in robot.warnings] == ["range_ignored"]


@needs_mujoco
def test_compiler_mass_settings_match_mujoco(monkeypatch, tmp_path: Path):
    monkeypatch.chdir(tmp_path)  # MuJoCo 4 warns settotalmass is deprecated, into ./MUJOCO_LOG.TXT
    body = ('<body name="a"><inertial pos="0 0 0" mass="0.001" diaginertia="1 1 1"/><joint/></body>'
            '<body name="b"><inertial pos="0 0 0" mass="3" diaginertia="1 1 1"/></body>')
    for head in ('<compiler boundmass="0.5"/>', '<compiler settotalmass="10"/>'):
        robot, model = parse_mjcf(mjcf(body, head)), mujoco.MjModel.from_xml_string(mjcf(body, head))
        assert [robot.link(n).mass for n in ("a", "b")] == pytest.approx(model.body_mass[1:], rel=1e-15)


@needs_mujoco
def test_include_rules_match_mujoco(tmp_path: Path):
    """Relative to the model's directory first, then to the including file's; at body level."""
    (tmp_path / "parts" / "deeper").mkdir(parents=True)
    (tmp_path / "top.xml").write_text(
        f'<mujoco><compiler angle="radian"/><worldbody><body name="a">{INERTIAL}<joint/>'
        '<include file="parts/arm.xml"/></body></worldbody></mujoco>')
    (tmp_path / "parts" / "arm.xml").write_text(
        f'<mujocoinclude><body name="arm" pos="0 0 1" euler="0.1 0 0">{INERTIAL}<joint name="arm"/>'
        '<include file="deeper/hand.xml"/></body></mujocoinclude>')
    (tmp_path / "parts" / "deeper" / "hand.xml").write_text(
        f'<mujocoinclude><body name="hand" pos="0.2 0 0">{INERTIAL}<joint name="hand" axis="1 0 0"/></body>'
        '<include file="finger.xml"/></mujocoinclude>')
    (tmp_path / "parts" / "deeper" / "finger.xml").write_text(
        f'<m><body name="finger" pos="0 0.1 0">{INERTIAL}<joint name="finger"/></body></m>')
    path = tmp_path / "top.xml"
    robot, model = load_mjcf(path), mujoco.MjModel.from_xml_path(str(path))
    check_against_mujoco(robot, model)
    assert robot.link("finger").mass == 1.0
    # parse_mjcf: base_dir for the includes
    assert parse_mjcf(path.read_bytes(), "top.xml", base_dir=tmp_path).link_names == robot.link_names


@needs_mujoco
def test_include_looks_in_the_models_directory_first(tmp_path: Path):
    """MuJoCo's legacy rule: even a nested include is first looked for in the model's
    directory, and only then in the including file's."""
    (tmp_path / "parts").mkdir()
    (tmp_path / "top.xml").write_text('<mujoco><worldbody><include file="parts/arm.xml"/></worldbody></mujoco>')
    (tmp_path / "parts" / "arm.xml").write_text(f'<m><body name="arm">{INERTIAL}<joint/><include file="hand.xml"/></body></m>')
    for where in ("parts", "."):
        (tmp_path / where / "hand.xml").write_text(f'<m><body name="hand_in_{where.strip(".") or "top"}">{INERTIAL}'
                                                   '<joint/></body></m>')
        model = mujoco.MjModel.from_xml_path(str(tmp_path / "top.xml"))
        assert load_mjcf(tmp_path / "top.xml").link_names == tuple(body_names(model))
    assert body_names(model)[-1] == "hand_in_top"


@needs_mujoco
def test_include_errors_name_the_included_file(tmp_path: Path):
    (tmp_path / "part.xml").write_text('<m><body name="p"><joint type="spin"/></body></m>')
    (tmp_path / "top.xml").write_text('<mujoco><worldbody><include file="part.xml"/></worldbody></mujoco>')
    with pytest.raises(MJCFError) as info:
        parse_mjcf((tmp_path / "top.xml").read_bytes(), "models/top.xml", base_dir=tmp_path)
    message = str(info.value)
    assert message.startswith("models/part.xml: <body name='p'> <joint>") and "'spin'" in message
    (tmp_path / "twice.xml").write_text(
        '<mujoco><worldbody><include file="part.xml"/><include file="part.xml"/></worldbody></mujoco>')
    with pytest.raises(MJCFError, match=r"twice.xml: <include file='part.xml'>: 'part.xml' is already included"):
        load_mjcf(tmp_path / "twice.xml")


@needs_mujoco
def test_bytes_are_decoded_by_the_declaration():
    text = f'<?xml version="1.0" encoding="ISO-8859-1"?><mujoco><worldbody><body name="caf\u00e9">{INERTIAL}' \
           '<joint/></body></worldbody></mujoco>'
    robot = parse_mjcf(b"\n" + text.encode("latin-1"))
    assert "caf\u00e9" in robot.link_names
    assert [w.code for w in robot.warnings] == ["text_before_declaration"]


@needs_mujoco
def test_source_names_the_file_and_load_reads_once(tmp_path: Path):
    path = tmp_path / "r.xml"
    path.write_text(mjcf('<body name="b"/>'))
    assert load_mjcf(path).source.endswith("r.xml")
    with pytest.raises(MJCFError, match="missing.xml: cannot read"):
        load_mjcf(tmp_path / "missing.xml")
    with pytest.raises(MJCFError, match="expected MJCF text"):
        parse_mjcf(42)  # type: ignore[arg-type]


# -- matrix_to_rpy ----------------------------------------------------------------------------
def test_matrix_to_rpy_round_trip_near_gimbal_lock():
    rng = np.random.default_rng(0)
    rotations = list(quat_wxyz_to_matrix(rng.normal(size=(2000, 4))))
    for pitch in (math.pi / 2, -math.pi / 2):
        for offset in (0.0, 1e-15, -1e-15, 1e-12, -1e-9, 1e-6, 1e-4):
            for roll, yaw in rng.uniform(-math.pi, math.pi, (20, 2)):
                rotations.append(rpy_to_matrix(np.array([roll, pitch + offset, yaw])))
    rotations += [np.eye(3), np.diag([1.0, -1.0, -1.0]), np.diag([-1.0, 1.0, -1.0]), np.diag([-1.0, -1.0, 1.0])]
    for R in rotations:
        rpy = matrix_to_rpy(R)
        assert np.abs(rpy_to_matrix(np.array(rpy)) - R).max() < 1e-15, R


# -- errors --------------------------------------------------------------------------------------
B = f'<body name="b">{INERTIAL}'
ERRORS = {  # name: (xml, fragments of the message, whether MuJoCo rejects it too)
    "not XML": ("<mujoco><worldbody>", ["not well-formed XML"], True),
    "empty": ("", ["not well-formed XML"], True),
    "wrong root": ('<robot name="r"/>', ["<robot>", "must be <mujoco>"], False),  # MuJoCo reads URDF
    "unknown top element": ("<mujoco><wordlbody/></mujoco>", ["<wordlbody>", "'worldbody'"], True),
    "unknown attribute": (mjcf(B + '<joint axsi="1 0 0"/></body>'), ["<body name='b'> <joint>", "'axsi'", "'axis'"], True),
    "bad number": (mjcf('<body name="b" pos="0 0 one"/>'), ["<body name='b'> pos='0 0 one'", "'one' is not a decimal"], True),
    "wrong count": (mjcf('<body name="b" pos="1 2"/>'), ["pos='1 2'", "expected 3 numbers, got 2"], True),
    "comma": (mjcf('<body name="b" pos="1,2,3"/>'), ["pos='1,2,3'", "expected 3 numbers, got 1"], True),
    "nan": (mjcf('<body name="b" pos="nan 0 0"/>'), ["'nan' is not a decimal number"], None),  # MuJoCo: it depends
    "hex": (mjcf('<body name="b" pos="0x10 0 0"/>'), ["'0x10' is not a decimal number"], False),
    "huge": (mjcf('<body name="b" pos="1e999 0 0"/>'), ["'1e999' is not finite"], True),
    "unknown joint type": (mjcf(B + '<joint name="j" type="spherical"/></body>'),
                           ["<body name='b'> <joint name='j'> type='spherical'", "'hinge'"], True),
    "unknown class": ('<mujoco><default><default class="arm"/></default><worldbody>' + B
                      + '<joint class="amr"/></body></worldbody></mujoco>', ["class='amr'", "closest: 'arm'"], True),
    "unknown childclass": (mjcf('<body name="b" childclass="x"/>'), ["childclass='x'", "existing: 'main'"], True),
    "unknown geom class": (mjcf(B + '<geom class="x" size="1"/></body>'), ["<geom>", "class='x'"], True),
    "two orientations": (mjcf('<body name="b" quat="1 0 0 0" euler="0 0 0"/>'), ["quat and euler", "more than one"], True),
    "zero axis": (mjcf(B + '<joint name="j1" axis="0 0 0"/></body>'),
                  ["<body name='b'> <joint name='j1'> axis='0 0 0'", "zero"], True),
    "tiny axis": (mjcf(B + '<joint axis="0 0 1e-8"/></body>'), ["axis='0 0 1e-8'", "zero"], True),
    "zero quat": (mjcf('<body name="b" quat="0 0 0 0"/>'), ["quat='0 0 0 0'", "zero quaternion"], True),
    "zero axisangle": (mjcf('<body name="b" axisangle="0 0 0 1"/>'), ["axisangle=", "zero"], True),
    "zero zaxis": (mjcf('<body name="b" zaxis="0 0 0"/>'), ["zaxis=", "zero"], True),
    "parallel xyaxes": (mjcf('<body name="b" xyaxes="1 0 0 2 0 0"/>'), ["xyaxes=", "y axis"], True),
    "global coordinates": ('<mujoco><compiler coordinate="global"/></mujoco>', ["<compiler> coordinate='global'"], True),
    "angle keyword": ('<mujoco><compiler angle="grad"/></mujoco>', ["angle='grad'", "'degree'"], True),
    "eulerseq length": ('<mujoco><compiler eulerseq="xy"/></mujoco>', ["eulerseq='xy'", "3 characters"], True),
    "eulerseq letters": (mjcf('<body name="b" euler="0 0 1"/>', '<compiler eulerseq="xyw"/>'),
                         ["<body name='b'> euler='0 0 1'", "'xyw'"], True),
    "replicate": (mjcf('<replicate count="2"><body/></replicate>'), ["<worldbody> <replicate>", "not supported"], False),
    "attach": (mjcf('<body name="b"><attach model="m" prefix="p"/></body>'), ["<body name='b'> <attach>"], True),
    "composite": (mjcf('<body name="b"><composite type="cable" count="3 1 1"/></body>'), ["<composite>"], True),
    "flexcomp": (mjcf('<body name="b"><flexcomp type="grid" count="2 2 1" dim="2"/></body>'), ["<flexcomp>"], None),
    "unknown body element": (mjcf('<body name="b"><bdy/></body>'), ["<body name='b'> <bdy>", "'body'"], True),
    "joint in world": (mjcf("<joint/>"), ["<worldbody> <joint>", "world body cannot have joints"], True),
    "joint in world frame": (mjcf("<frame><joint/></frame>"), ["<worldbody> <frame> <joint>"], True),
    "inertial in world": (mjcf(INERTIAL), ["<worldbody> <inertial>"], True),
    "world attributes": ('<mujoco><worldbody name="w"/></mujoco>', ["<worldbody>", "'name'"], True),
    "free nested": (mjcf(B + '<body name="c"><freejoint name="f"/>' + INERTIAL + "</body></body>"),
                    ["<body name='c'> <freejoint name='f'>", "child of the world body"], True),
    "free not alone": (mjcf(B + '<freejoint/><joint/></body>'), ["<freejoint>", "only joint"], True),
    "free aligned": (mjcf(B + '<freejoint align="true"/></body>'), ["<freejoint>", "align"], False),
    "alignfree": (mjcf(B + '<joint type="free"/></body>', '<compiler alignfree="true"/>'), ["alignfree"], False),
    "ball then hinge": (mjcf(B + '<joint type="ball"/><joint/></body>'), ["<body name='b'>", "after a ball"], True),
    "seven dofs": (mjcf(B + '<joint type="ball"/>' + '<joint type="slide"/>' * 4 + "</body>"),
                   ["7 degrees of freedom"], True),
    "mocap with joint": (mjcf('<body name="b" mocap="true"><joint/>' + INERTIAL + "</body>"), ["mocap"], True),
    "repeated body": (mjcf('<body name="a"/><body name="a"/>'), ["<body name='a'>", "repeated body name 'a'"], True),
    "body named world": (mjcf('<body name="world"/>'), ["repeated body name 'world'", "world body"], True),
    "repeated joint": (mjcf(B + '<joint name="j"/></body><body name="c"><joint name="j"/>' + INERTIAL + "</body>"),
                       ["<body name='c'> <joint name='j'>", "repeated joint name 'j'"], True),
    "repeated frame": (mjcf('<frame name="f"/><frame name="f"/>'), ["repeated frame name 'f'"], True),
    "name like an auxiliary frame": (mjcf(B + '<joint name="j" pos="1 0 0"/><body name="j#frame"/></body>'),
                                     ["<body name='j#frame'>", "the frame after the joint"], False),
    "name like an unnamed body": (mjcf(f"<body>{INERTIAL}</body><body name='body#1'/>"),
                                  ["<body name='body#1'>", "unnamed body 1"], False),
    "name like a weld": (mjcf(f'<body name="b"/><body name="c">{INERTIAL}<joint name="b#weld"/></body>'),
                         ["<joint name='b#weld'>", "fixed joint"], False),
    "limited inverted range": (mjcf(B + '<joint name="j" limited="true" range="1 -1"/></body>'),
                               ["<joint name='j'> range='1 -1'", "lower is not below upper"], True),
    "limited without range": (mjcf(B + '<joint name="j" limited="true"/></body>'),
                              ["<joint name='j'>: limited='true' without a range"], True),
    "range without autolimits": (mjcf(B + '<joint range="0 1"/></body>', '<compiler autolimits="false"/>'),
                                 ["range='0 1'", "autolimits='false'"], True),
    "ball range start": (mjcf(B + '<joint type="ball" range="10 30"/></body>'), ["ball joint's range starts at 0"], True),
    "limited keyword": (mjcf(B + '<joint limited="yes"/></body>'), ["limited='yes'", "'auto'"], True),
    "inertial without mass": (mjcf('<body name="b"><inertial pos="0 0 0"/></body>'), ["<inertial>", "'mass'"], True),
    "inertial without pos": (mjcf('<body name="b"><inertial mass="1"/></body>'), ["<inertial>", "'pos'"], True),
    "two inertials": (mjcf(f'<body name="b">{INERTIAL}{INERTIAL}</body>'), ["second <inertial>"], True),
    "negative mass": (mjcf('<body name="b"><inertial pos="0 0 0" mass="-1"/></body>', '<compiler boundmass="-2"/>'),
                      ["mass='-1'", "negative"], True),
    "main renamed": ('<mujoco><default class="x"/></mujoco>', ["<default class='x'>", "'main'"], True),
    "class without name": ("<mujoco><default><default/></default></mujoco>", ["<default>", "class name"], True),
    "repeated class": ('<mujoco><default><default class="a"/><default class="a"/></default></mujoco>',
                       ["repeated default class name 'a'"], True),
    "two default joints": ('<mujoco><default><joint/><joint/></default></mujoco>', ["2 <joint> elements"], True),
    "bad default value": ('<mujoco><default><default class="a"><joint axis="1 0"/></default></default></mujoco>',
                          ["<default class='a'> <joint> axis='1 0'", "expected 3 numbers"], True),
    "unknown default element": ("<mujoco><default><jiont/></default></mujoco>", ["<jiont>", "'joint'"], True),
    "missing include": (mjcf('<include file="nope.xml"/>'), ["<include file='nope.xml'>", "cannot read"], True),
    "include with children": (mjcf('<include file="x.xml"><body/></include>'), ["cannot have child elements"], True),
    "include without file": (mjcf("<include/>"), ["<include>", "'file'"], True),
}


@pytest.mark.parametrize("name", ERRORS)
def test_error_is_one_line_naming_file_and_element(name: str, tmp_path: Path):
    xml, fragments, _ = ERRORS[name]
    with pytest.raises(MJCFError) as info:
        parse_mjcf(xml, source="bad.xml", base_dir=tmp_path)
    message = str(info.value)
    assert message.startswith("bad.xml: ") and "\n" not in message, message
    for fragment in fragments:
        assert fragment in message, message


@needs_mujoco
@pytest.mark.parametrize("name", [n for n, (_, _, rejects) in ERRORS.items() if rejects])
def test_mujoco_rejects_them_too(name: str, tmp_path: Path):
    xml = ERRORS[name][0]
    path = tmp_path / "bad.xml"
    path.write_text(xml)
    with pytest.raises(ValueError):
        mujoco.MjModel.from_xml_path(str(path))


@needs_mujoco
def test_what_fkref_rejects_and_mujoco_accepts_is_deliberate():
    """Non-decimal numbers, a frame-moving free joint alignment, fkref's own names: each
    accepted by MuJoCo, rejected by fkref rather than read into a pose it cannot vouch for."""
    accepted = [n for n, (xml, _, rejects) in ERRORS.items() if rejects is False and n != "wrong root"]
    for name in accepted:
        mujoco.MjModel.from_xml_string(ERRORS[name][0])  # loads


# -- fuzzing -------------------------------------------------------------------------------------
TOKENS = [
    "<", ">", "/>", '"', "'", "=", " ", "<body>", "</body>", '<body name="b">', "<joint/>", '<joint type="ball"/>',
    '<joint type="slide" ref="1"/>', "<freejoint/>", "<frame>", "</frame>", '<frame euler="1 2 3">',
    'pos="0 0 0"', 'quat="0 0 0 0"', 'euler="1e308 0 0"', 'axis="0 0 0"', 'range="1 -1"', 'class="x"',
    'childclass="main"', "<default>", "</default>", '<default class="x"><joint axis="1 0 0"/></default>',
    '<compiler angle="radian"/>', '<compiler eulerseq="XyZ"/>', '<include file="a.xml"/>', INERTIAL, "1e999",
    "nan", "-0", "&amp;", "&bogus;", "<?xml version='1.0'?>", "\x00", "\ud800", "\u00e9", "<worldbody>",
    "</worldbody>", "<mujoco>", "</mujoco>", 'name="world"', 'name="j#frame"', "<replicate/>",
]
SEEDS = [path.read_text(encoding="utf-8") for path in MJCF_MODELS]


def mutated_mjcf() -> st.SearchStrategy[str]:
    return mutated(st.sampled_from(SEEDS), TOKENS)


@settings(max_examples=300)
@given(text=mutated_mjcf(), as_bytes=st.booleans())
def test_fuzzed_mjcf_raises_only_fkref_errors(text: str, as_bytes: bool):
    data: str | bytes = text.encode("utf-8", errors="surrogatepass") if as_bytes else text
    try:
        robot = parse_mjcf(data, source="fuzz.xml", base_dir="/nonexistent/fkref-mjcf-fuzz")
    except fkref.FkrefError as exc:
        message = str(exc)
        assert message.startswith("fuzz.xml: ") and "\n" not in message, message
        return
    poses = robot.fk(robot.random_configuration(0, 3))  # what parses must also run
    assert np.all(np.isfinite(poses.array))


@settings(max_examples=100)
@given(data=st.binary(max_size=200))
def test_random_bytes_raise_only_fkref_errors(data: bytes):
    try:
        parse_mjcf(data, source="fuzz.xml")
    except fkref.FkrefError as exc:
        assert str(exc).startswith("fuzz.xml: ") and "\n" not in str(exc)
