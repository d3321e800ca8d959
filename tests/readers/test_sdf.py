"""fkref's SDFormat reader (`fkref.readers.sdf.reader`) against Drake, an independent implementation
(its parser is libsdformat), on fkref's edge-case models (fkref/corpus/models/sdf_*.sdf), the
SDF files of example-robot-data and random models; plus its semantics in closed form,
its errors, and fuzzing.

Drake's MultibodyPlant refuses closed loops, so it is given the file without the joints
fkref leaves out (the ``closed_loop`` warnings): FK of the spanning tree on both sides.
"""

from __future__ import annotations

import contextlib
import importlib.metadata
import logging
import math
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import fkref
from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.model.elements import JointType
from fkref.readers.sdf.frames import matrix_to_rpy
from fkref.readers.sdf.reader import AUXILIARY_SUFFIXES, CLOSED_LOOP, parse_sdf
from fkref.readers.source import load_sdf
from fkref.spatial import quat_wxyz_to_matrix, rpy_to_matrix
from tests.mutations import mutated

ROBOTS = EDGE_CASES_DIR.parent
MODELS = ROBOTS / "models"
SEARCH = (str(ROBOTS),)  # model://models/... is fkref/corpus/models/...
PACKAGES = {"models": str(MODELS)}  # the same for Drake's package map
TOLERANCE = 1e-12
# Edge-case models on which Drake disagrees with the specification (findings, below).
DRAKE_FINDINGS = {"sdf_quat_not_unit.sdf"}
EDGE_MODELS = sorted(p.name for p in MODELS.glob("sdf_*.sdf"))


def _erd_sdf_files() -> list[str]:
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:  # pragma: no cover - a test dependency
        return []
    return sorted(str(dist.locate_file(f)) for f in dist.files or () if str(f).endswith(".sdf"))


ERD_SDF = _erd_sdf_files()


def sdf(body: str, version: str = "1.9", name: str = "m") -> str:
    return f'<sdf version="{version}"><model name="{name}">{body}</model></sdf>'


def named(robot: fkref.Robot) -> list[str]:
    """The links the file names (not fkref's auxiliary frames)."""
    return [link.name for link in robot.links if not link.auxiliary]


# -- Drake ---------------------------------------------------------------------------------
pydrake: ModuleType | None
try:
    pydrake = importlib.import_module("pydrake")
except ImportError:  # the reader's own tests still run; those that compare with Drake skip
    pydrake = None
needs_pydrake = pytest.mark.skipif(pydrake is None, reason="Drake (the independent SDFormat implementation) is "
                                                           "not installed")


@contextlib.contextmanager
def _quiet_drake() -> Iterator[None]:
    """Drake's parser warnings (ignored elements, ball axes) off the terminal."""
    logger = logging.getLogger("drake")
    handlers, propagate = logger.handlers[:], logger.propagate
    logger.handlers[:] = [logging.NullHandler()]
    logger.propagate = False
    try:
        yield
    finally:
        logger.handlers[:] = handlers
        logger.propagate = propagate


def drake_plant(text: str, packages: dict[str, str] | None = None):
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(time_step=0.0)
    parser = Parser(plant)
    for name, directory in (PACKAGES if packages is None else packages).items():
        parser.package_map().Add(name, Path(directory))
    with _quiet_drake():
        instances = parser.AddModelsFromString(text, "sdf")
        plant.Finalize()
    return plant, instances[0]


def _scoped_joints(root: ET.Element) -> list[tuple[str, ET.Element, ET.Element]]:
    """Every ``<joint>`` of the file's model and its nested models: (scoped name, the
    joint, its model element)."""
    found = []

    def walk(model: ET.Element, prefix: str) -> None:
        for element in model:
            if element.tag == "joint":
                found.append((prefix + element.get("name", ""), element, model))
            elif element.tag == "model":
                walk(element, f"{prefix}{element.get('name')}::")

    top = next(root.iter("model"), None)
    if top is not None:
        walk(top, "")
    return found


def without_joints(text: str, names: set[str]) -> str:
    """The SDF text without the joints of these scoped names (for Drake, which refuses loops)."""
    root = ET.fromstring(text)
    for name, joint, model in _scoped_joints(root):
        if name in names:
            model.remove(joint)
    return ET.tostring(root, encoding="unicode")


def drake_poses(robot: fkref.Robot, text: str, q: dict[str, np.ndarray], batch: int,
                packages: dict[str, str] | None = None) -> dict[str, np.ndarray]:
    """Drake's pose of every body of the model in fkref's frame (the root body's, or the
    world's), fkref's joint values set through each Drake joint's positions. fkref's
    scoped name ``arm::link`` is body ``link`` of model instance ``<top>::arm``."""
    from pydrake.math import RollPitchYaw, RotationMatrix
    from pydrake.multibody.tree import BodyIndex, JointIndex, RigidBody

    kept = {j.name for j in robot.joints}
    cut = {name for name in _sdf_joint_names(text) if name not in kept}
    plant, instance = drake_plant(without_joints(text, cut) if cut else text, packages)
    top = plant.GetModelInstanceName(instance)
    bodies: dict[str, RigidBody] = {}
    names: dict[int, str] = {}
    for i in range(plant.num_bodies()):
        body = plant.get_body(BodyIndex(i))
        scope = plant.GetModelInstanceName(body.model_instance())
        if body.index() == plant.world_body().index():
            name = "world"
        elif scope == top:
            name = body.name()
        elif scope.startswith(top + "::"):
            name = f"{scope[len(top) + 2:]}::{body.name()}"
        else:
            continue
        bodies[name], names[int(body.index())] = body, name
    # Drake's joint for each fkref joint: the one between the same two bodies.
    by_bodies = {}
    for i in range(plant.num_joints()):
        joint = plant.get_joint(JointIndex(i))
        by_bodies[names.get(int(joint.parent_body().index())), names.get(int(joint.child_body().index()))] = joint
    fixed_child = {j.parent: j.child for j in robot.joints if j.type is JointType.FIXED and robot.link(j.parent).auxiliary}
    context = plant.CreateDefaultContext()
    q0 = plant.GetPositions(context).copy()
    root = bodies[robot.root_link].body_frame()
    out = {name: np.empty((batch, 4, 4)) for name in bodies if name != "world" or robot.root_link == "world"}
    for b in range(batch):
        positions = q0.copy()
        for joint in robot.joints:
            if joint.name not in robot.joint_names:
                continue
            drake_joint = by_bodies[joint.parent, fixed_child.get(joint.child, joint.child)]
            start, value = drake_joint.position_start(), q[joint.name][b]
            if joint.type is JointType.BALL:  # Drake's BallRpyJoint: roll, pitch, yaw of R_FM
                rotation = RotationMatrix(quat_wxyz_to_matrix(np.asarray(value)))
                positions[start:start + 3] = RollPitchYaw(rotation).vector()
            else:
                positions[start] = value
        plant.SetPositions(context, positions)
        for name in out:
            out[name][b] = plant.CalcRelativeTransform(context, root, bodies[name].body_frame()).GetAsMatrix4()
    return out


def _sdf_joint_names(text: str) -> set[str]:
    return {name for name, _, _ in _scoped_joints(ET.fromstring(text))}


def configurations(robot: fkref.Robot, n: int = 24, seed: int = 0) -> tuple[dict[str, np.ndarray], int]:
    """Random configurations, then the edge cases (limits, large angles)."""
    random = robot.random_configuration(seed, n)
    edges = robot.edge_configurations()
    q = {name: np.concatenate([random[name], edges[name]]) for name in robot.joint_names}
    return q, n + len(next(iter(edges.values()))) if edges else n


def assert_matches_drake(robot: fkref.Robot, text: str, packages: dict[str, str] | None = None) -> float:
    q, batch = configurations(robot)
    if not robot.joint_names:
        batch = 1
    ours = robot.fk(q, batch_size=batch)
    theirs = drake_poses(robot, text, q, batch, packages)
    assert sorted(theirs) == sorted(named(robot)), "Drake's bodies are the file's links"
    worst = 0.0
    for name, T in theirs.items():
        error = float(np.max(np.abs(ours[name] - T)))
        assert error <= TOLERANCE, f"{name}: off by {error:.3g} from Drake"
        worst = max(worst, error)
    return worst


@needs_pydrake
@pytest.mark.parametrize("name", [n for n in EDGE_MODELS if n not in DRAKE_FINDINGS])
def test_edge_model_matches_drake(name):
    robot = load_sdf(MODELS / name)  # valid without search paths: the registry reads them so
    # Drake resolves includes through its package map only (relative paths fail: "Unable to
    # find uri"): the same file, through the package "models".
    text = re.sub(r"<uri>(sdf_[a-z_]+\.sdf)</uri>", r"<uri>model://models/\1</uri>", (MODELS / name).read_text())
    assert_matches_drake(robot, text)


@needs_pydrake
def test_include_through_search_paths_matches_drake(tmp_path):
    """``model://`` through fkref's search paths, and the same package in Drake's map."""
    (tmp_path / "fingers").mkdir()
    (tmp_path / "fingers" / "finger.sdf").write_text((MODELS / "sdf_include_part.sdf").read_text())
    text = sdf('<link name="palm"><pose>0 0 0.1 0 0 0.2</pose></link>'
               '<include><uri>model://fingers/finger.sdf</uri><name>f</name><pose>0.1 0 0 0 0.3 0</pose></include>'
               '<include><uri>model://fingers/finger.sdf</uri></include>'
               '<joint name="j" type="revolute"><parent>palm</parent><child>f::proximal</child>'
               "<axis><xyz>1 0 0</xyz></axis></joint>"
               '<joint name="k" type="fixed"><parent>f::distal</parent><child>finger::proximal</child></joint>')
    robot = parse_sdf(text, search_paths=[tmp_path])
    assert {"f::distal", "finger::distal"} <= set(robot.link_names)
    assert_matches_drake(robot, text, {"fingers": str(tmp_path / "fingers")})


TEXT_CASES = {  # small cases the edge-case models leave out
    "top placement frame and world joint": (
        '<sdf version="1.9"><model name="m" placement_frame="b"><pose>1 2 3 0.1 0.2 0.3</pose>'
        '<link name="a"><pose>0.2 0 0 0 0 0.4</pose></link><link name="b"><pose>0 0.5 0 0.3 0 0</pose></link>'
        '<joint name="w" type="revolute"><parent>world</parent><child>a</child><axis><xyz>0 0 1</xyz></axis></joint>'
        '<joint name="j" type="fixed"><parent>a</parent><child>b</child></joint></model></sdf>'),
    "1.5 nested model": (
        '<sdf version="1.5"><model name="m"><link name="a"><pose>0.2 0 0 0 0 0.4</pose></link>'
        '<model name="n"><pose>1 0 0 0 0.5 0</pose><link name="b"><pose>0 0.5 0 0.3 0 0</pose></link></model>'
        '<joint name="j" type="revolute"><parent>a</parent><child>n::b</child><pose>0.1 0 0 0 0 0</pose><axis>'
        "<xyz>0 1 0</xyz><use_parent_model_frame>true</use_parent_model_frame></axis></joint></model></sdf>"),
    "1.6 use_parent_model_frame in a nested model": (
        '<sdf version="1.6"><model name="m"><link name="a"><pose>0.2 0 0 0 0 0.4</pose></link>'
        '<model name="n"><pose>1 0 0 0 0.5 0</pose><link name="b"><pose>0 0.5 0 0.3 0 0</pose></link>'
        '<link name="c"><pose>0 0.5 0.2 0.3 0.1 0</pose></link><joint name="k" type="revolute"><parent>b</parent>'
        "<child>c</child><axis><xyz>0 1 0</xyz><use_parent_model_frame>true</use_parent_model_frame></axis></joint>"
        '</model><joint name="j" type="revolute"><parent>a</parent><child>n::b</child><axis><xyz>0 1 0</xyz></axis>'
        "</joint></model></sdf>"),
    "1.4 explicit use_parent_model_frame false": (
        '<sdf version="1.4"><model name="m"><link name="a"/><link name="b"><pose>0 0 0 0 0 1.5707963267948966</pose>'
        '</link><joint name="j" type="revolute"><parent>a</parent><child>b</child><axis><xyz>1 0 0</xyz>'
        "<use_parent_model_frame>false</use_parent_model_frame></axis></joint></model></sdf>"),
    "world joints of a nested model": (
        '<sdf version="1.9"><world name="w"><model name="m"><pose>0 0 1 0 0 0.3</pose><link name="a"/>'
        '<model name="n"><pose>1 0 0 0 0.5 0</pose><link name="b"/><joint name="k" type="revolute">'
        "<parent>world</parent><child>b</child><axis><xyz>0 1 0</xyz></axis></joint></model>"
        '<joint name="j" type="prismatic"><parent>world</parent><child>a</child><axis><xyz>0 0 1</xyz></axis>'
        "</joint></model></world></sdf>"),
    "1.8 child frame and joint pose": (
        '<sdf version="1.8"><model name="m"><link name="a"/><link name="b"><pose>1 0 0 0 0 1</pose></link>'
        '<frame name="f" attached_to="b"><pose>0 0.2 0 0.5 0 0</pose></frame><joint name="j" type="revolute">'
        "<parent>a</parent><child>f</child><pose>0.1 0 0 0 0 0</pose><axis><xyz>0 1 0</xyz></axis></joint>"
        "</model></sdf>"),
    "canonical link and __model__ parent": (
        '<sdf version="1.9"><model name="m" canonical_link="b"><link name="a"/><link name="b"><pose>1 0 0 0 0 1'
        '</pose></link><joint name="j" type="revolute"><parent>__model__</parent><child>a</child><axis>'
        "<xyz>0 1 0</xyz></axis></joint></model></sdf>"),
}


@needs_pydrake
@pytest.mark.parametrize("name", list(TEXT_CASES))
def test_text_case_matches_drake(name):
    text = TEXT_CASES[name]
    assert_matches_drake(parse_sdf(text), text)


@needs_pydrake
@pytest.mark.skipif(not ERD_SDF, reason="example-robot-data has no SDF files here")
@pytest.mark.parametrize("path", ERD_SDF, ids=os.path.basename)
def test_example_robot_data_sdf_matches_drake(path):
    text = Path(path).read_text()
    if ' type="gearbox"' in text:  # cassie.sdf: both refuse gearbox joints
        with pytest.raises(fkref.SDFError, match="joint type 'gearbox' is not supported"):
            load_sdf(path)
        with pytest.raises(RuntimeError, match="gearbox"):
            drake_plant(text)
        return
    robot = load_sdf(path)
    assert_matches_drake(robot, text)


def test_cassie_loops_are_cut_and_reported():
    path = next((p for p in ERD_SDF if p.endswith("cassie_v2.sdf")), None)
    if path is None:
        pytest.skip("example-robot-data's cassie_v2.sdf is not installed")
    robot = load_sdf(path)
    loops = [w for w in robot.warnings if w.code == CLOSED_LOOP]
    assert len(loops) == 1, "one warning naming every joint left out"
    cut = {"left-pitch-rod-joint", "right-pitch-rod-joint", "left-plantar-foot-joint", "right-plantar-foot-joint"}
    assert not cut & {j.name for j in robot.joints}
    assert "closes a kinematic loop" in loops[0].message and "(and 1 more)" in loops[0].message
    assert robot.root_link == "pelvis"


@needs_pydrake
def test_drake_finding_non_unit_quaternion_moves_the_origin():
    """A finding: ``@rotation_format="quat_xyzw"`` with a quaternion that is not unit.

    The specification (1.9 pose.sdf): "The first three components (x, y, z) represent the
    position of the element's origin (in the @relative_to frame)", the rotation "a
    quaternion (x, y, z, w)"; no unit length is required, so the rotation is the
    normalized quaternion's and the origin is (x, y, z) whatever the quaternion's length.
    fkref does that. Drake (libsdformat's pose graph, with gz-math's ``Quaternion *
    Vector3``, whose formula holds for unit quaternions only) moves the origin: measured,
    Drake's position is ``R @ gz_rotate(q^-1, p)`` with R the normalized rotation, 0.0106 m
    off here. Drake's rotation is the normalized one (both agree on it).
    """
    text = (MODELS / "sdf_quat_not_unit.sdf").read_text()
    robot = load_sdf(MODELS / "sdf_quat_not_unit.sdf")
    qx, qy, qz, qw = 0.2, -0.1, 0.3, 0.9
    expected = np.eye(4)
    expected[:3, :3] = quat_wxyz_to_matrix(np.array([qw, qx, qy, qz]))
    expected[:3, 3] = (0.4, 0.1, 0.2)
    np.testing.assert_allclose(robot.fk()["tilted"], expected, rtol=0, atol=1e-15)
    theirs = drake_poses(robot, text, {}, 1)["tilted"][0]
    np.testing.assert_allclose(theirs[:3, :3], expected[:3, :3], rtol=0, atol=1e-12)  # the same rotation

    def gz_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:  # gz::math::Quaternion::operator*(Vector3)
        u = q[1:]
        uv = np.cross(u, v)
        return v + 2 * q[0] * uv + 2 * np.cross(u, uv)

    q = np.array([qw, qx, qy, qz])
    q_inverse = np.array([qw, -qx, -qy, -qz]) / (q @ q)
    drake_position = expected[:3, :3] @ gz_rotate(q_inverse, expected[:3, 3])
    np.testing.assert_allclose(theirs[:3, 3], drake_position, rtol=0, atol=1e-12)  # the mechanism, measured
    assert np.linalg.norm(theirs[:3, 3] - expected[:3, 3]) > 1e-2  # still there: update this finding if not


@needs_pydrake
def test_drake_finding_subnormal_numbers():
    """A finding: a subnormal number (below 2.2e-308, e.g. 1e-310) in a ``<pose>``. The
    specification's type is a double, and a subnormal is one; fkref reads it. Drake's
    parser (libsdformat, whose ``std::stod`` throws out_of_range on underflow) rejects
    the file: "Error reading element <pose>"."""
    text = sdf('<link name="a"/><link name="b"><pose>1e-310 0 0 0 0 0</pose></link>'
               '<joint name="j" type="fixed"><parent>a</parent><child>b</child></joint>')
    assert parse_sdf(text).fk()["b"][0, 3] == 1e-310
    with pytest.raises(RuntimeError, match="Error reading element <pose>"):
        drake_plant(text)


@needs_pydrake
@pytest.mark.parametrize("kind", ["revolute", "prismatic"])
def test_drake_finding_axis_near_a_coordinate_axis(kind):
    """A finding: an axis within about 1.8e-8 of a coordinate axis. By the specification
    the axis is ``<xyz>`` normalized: (0, 1, 1e-9) is not y, and fkref moves about it.
    Drake (measured: its revolute and prismatic joints, from SDFormat as from URDF) moves
    about y exactly, so a link 1 m out at 1 rad is 8.4e-10 m off; at 1e-7 it does not
    round. Below any engine tolerance, but above fkref's 1e-12 against Drake."""
    text = sdf(f'<link name="a"/><link name="b"/><joint name="j" type="{kind}"><parent>a</parent>'
               "<child>b</child><axis><xyz>0 1 1e-9</xyz></axis></joint>")
    robot = parse_sdf(text)
    assert robot.joint("j").axis == (0.0, 1.0, 1e-9)
    ours = robot.fk({"j": 1.0})["b"]
    theirs = drake_poses(robot, text, {"j": np.array([1.0])}, 1)["b"][0]
    exact_y = parse_sdf(text.replace("0 1 1e-9", "0 1 0")).fk({"j": 1.0})["b"]
    np.testing.assert_array_equal(theirs, exact_y)  # Drake: about (along) y itself
    assert 5e-10 < np.max(np.abs(ours - exact_y)) < 2e-9


# -- random models against Drake -----------------------------------------------------------
_MOVING = ("revolute", "prismatic", "continuous", "ball", "fixed")


@st.composite
def random_sdf(draw: st.DrawFn) -> str:
    """A random tree of 2 to 6 links in SDFormat 1.9, 1.6 or 1.4, with random poses.

    1.9: link poses relative to earlier frames, ``<frame>`` elements, joints posed in
    their child or in other frames, axes expressed in random frames, rpy or quaternion
    poses, and the last links in a nested model ``sub`` (posed in the top model) joined
    to the first ones by joints of the top model. 1.6 and 1.4: link poses in the model
    frame, joint poses in the child, axes in the joint frame or (``<use_parent_model_frame>``
    in 1.6, always in 1.4) the model frame.
    """
    version = draw(st.sampled_from(["1.9", "1.6", "1.4"]))
    modern = version == "1.9"
    n = draw(st.integers(2, 6))
    split = draw(st.integers(1, n)) if modern else n  # links split.. are sub's (none when split == n)
    # No subnormal numbers: libsdformat rejects them (test_drake_finding_subnormal_numbers).
    angle = st.floats(-math.pi, math.pi, allow_nan=False, allow_subnormal=False)
    offset = st.floats(-1, 1, allow_nan=False, allow_subnormal=False)
    unit = st.floats(-1, 1, allow_nan=False, allow_subnormal=False)

    def pose(relative_to: str | None) -> str:
        attribute = f' relative_to="{relative_to}"' if relative_to and modern else ""
        xyz = " ".join(repr(draw(offset)) for _ in range(3))
        if modern and draw(st.booleans()):
            q = np.array([draw(unit) for _ in range(4)])
            if np.linalg.norm(q) < 0.1:
                q = np.array([0.0, 0.0, 0.0, 1.0])
            q[np.abs(q) < 1e-6] = 0.0  # no subnormal components once normalized
            q = q / np.linalg.norm(q)  # unit: see test_drake_finding_non_unit_quaternion_moves_the_origin
            return f'<pose{attribute} rotation_format="quat_xyzw">{xyz} {" ".join(repr(float(v)) for v in q)}</pose>'
        return f"<pose{attribute}>{xyz} {' '.join(repr(draw(angle)) for _ in range(3))}</pose>"

    top: list[str] = []
    sub: list[str] = []
    frames: dict[bool, list[str]] = {False: ["__model__"], True: ["__model__"]}  # by "in sub"
    for i in range(n):
        inner = i >= split
        out = sub if inner else top
        out.append(f'<link name="l{i}">{pose(draw(st.sampled_from(frames[inner])))}</link>')
        frames[inner].append(f"l{i}")
        if modern and draw(st.booleans()):
            out.append(f'<frame name="f{i}" attached_to="l{i}">{pose(draw(st.sampled_from(frames[inner])))}</frame>')
            frames[inner].append(f"f{i}")
    for i in range(1, n):
        # A sub link's parent: in sub (not its first link, which the top model joins), or in the top model.
        first_sub = i == split
        parent = draw(st.integers(0, split - 1)) if first_sub else draw(st.integers(0, i - 1))
        inner = parent >= split  # the joint is sub's when both its links are
        child_name = f"sub::l{i}" if i >= split and not inner else f"l{i}"
        kind = draw(st.sampled_from(_MOVING))
        where = draw(st.sampled_from([None, child_name, f"l{parent}", "__model__"]))
        joint_pose = pose(where) if draw(st.booleans()) else ""
        axis = ""
        if kind != "fixed":
            direction = [draw(unit) for _ in range(3)]
            if max(abs(v) for v in direction) < 0.1:
                direction = [0.0, 0.0, 1.0]
            # Not within 1e-6 of a coordinate axis: see test_drake_finding_axis_near_a_coordinate_axis.
            direction = [0.0 if abs(v) < 1e-6 else v for v in direction]
            extra, attribute = "", ""
            if modern:
                expressed = draw(st.sampled_from(["", "__model__", f"l{parent}", child_name]))
                attribute = f' expressed_in="{expressed}"' if expressed else ""
            elif version == "1.6" and draw(st.booleans()):
                extra = f"<use_parent_model_frame>{draw(st.sampled_from(['true', 'false']))}</use_parent_model_frame>"
            limit = "<limit><lower>-2</lower><upper>1.5</upper></limit>" if kind in ("revolute", "prismatic") else ""
            axis = f"<axis><xyz{attribute}>{' '.join(repr(v) for v in direction)}</xyz>{extra}{limit}</axis>"
        (sub if inner else top).append(
            f'<joint name="j{i}" type="{kind}"><parent>l{parent}</parent><child>{child_name}</child>'
            f"{joint_pose}{axis}</joint>"
        )
    if sub:
        top.append(f'<model name="sub">{pose(draw(st.sampled_from(frames[False])))}{"".join(sub)}</model>')
    return sdf("".join(top), version, "random")


@needs_pydrake
@settings(max_examples=40)
@given(text=random_sdf())
def test_random_models_match_drake(text):
    robot = parse_sdf(text)
    for joint in robot.joints:  # Drake rounds an axis this close to a coordinate axis (a finding, below)
        near = np.abs(np.abs(np.array(joint.axis)) - np.eye(3)).max(axis=1)
        assume(not np.any((near > 0) & (near < 1e-6)))
    assert_matches_drake(robot, text)


# -- semantics in closed form ------------------------------------------------------------
def test_joint_pose_in_child_adds_an_auxiliary_frame():
    robot = parse_sdf(sdf(
        '<link name="a"/><link name="b"><pose>0 0 1 0 0 0</pose></link>'
        '<joint name="j" type="revolute"><parent>a</parent><child>b</child><pose>0.5 0 0 0 0 0</pose>'
        "<axis><xyz>0 0 1</xyz></axis></joint>"
    ))
    assert robot.link_names == ("a", "j#frame", "b")
    assert [link.auxiliary for link in robot.links] == [False, False, True]
    assert robot.joint("j").child == "j#frame" and robot.joint("j#to_child").type is JointType.FIXED
    assert robot.joint_names == ("j",)
    # The child turns about the joint axis through (0.5, 0, 1), not about its own origin.
    T = robot.fk({"j": math.pi / 2})["b"]
    np.testing.assert_allclose(T[:3, 3], [0.5, -0.5, 1.0], atol=1e-15)


def test_joint_without_pose_has_no_auxiliary_frame():
    robot = parse_sdf(sdf(
        '<link name="a"/><link name="b"><pose>1 2 3 0 0 0.5</pose></link>'
        '<joint name="j" type="continuous"><parent>a</parent><child>b</child><axis><xyz>1 0 0</xyz></axis></joint>'
    ))
    assert robot.link_names == ("a", "b")
    np.testing.assert_allclose(robot.joint("j").origin.xyz, (1, 2, 3))
    np.testing.assert_allclose(robot.joint("j").origin.rpy, (0, 0, 0.5))


def test_auxiliary_names_avoid_collisions():
    robot = parse_sdf(sdf(
        '<link name="a"/><link name="j#frame"/><link name="b"><pose>0 0 1 0 0 0</pose></link>'
        '<joint name="j#to_child" type="fixed"><parent>a</parent><child>j#frame</child></joint>'
        '<joint name="j" type="revolute"><parent>a</parent><child>b</child><pose>0.5 0 0 0 0 0</pose>'
        "<axis><xyz>0 0 1</xyz></axis></joint>"
    ))
    assert robot.joint("j").child == "j#frame#"
    assert robot.joint("j#to_child#").child == "b"
    assert AUXILIARY_SUFFIXES == ("#frame", "#to_child")


def test_world_joint_makes_world_the_root_and_places_the_model():
    robot = load_sdf(MODELS / "sdf_world_joint.sdf")
    assert robot.root_link == "world" and robot.frame == "world"
    assert not robot.link("world").auxiliary and robot.link("world").mass is None
    T = robot.fk()["stand"]  # welded to the world where the model's pose puts it
    X_world_model = np.eye(4)
    X_world_model[:3, :3] = rpy_to_matrix(np.array([0, 0, 0.7]))
    X_world_model[:3, 3] = (1.0, -0.5, 0.8)
    X_model_stand = np.eye(4)
    X_model_stand[:3, :3] = rpy_to_matrix(np.array([0, 0, -0.4]))
    X_model_stand[:3, 3] = (0.3, 0.3, 0)
    np.testing.assert_allclose(T, X_world_model @ X_model_stand, atol=1e-15)


def test_without_world_joint_poses_are_in_the_root_link_frame():
    text = sdf('<pose>5 5 5 0 0 1</pose><link name="a"><pose>1 0 0 0 0 0</pose></link>'
               '<link name="b"><pose>1 0 2 0 0 0</pose></link>'
               '<joint name="j" type="fixed"><parent>a</parent><child>b</child></joint>')
    poses = parse_sdf(text).fk()
    np.testing.assert_array_equal(poses["a"], np.eye(4))
    np.testing.assert_allclose(poses["b"][:3, 3], (0, 0, 2))


def test_nested_names_are_scoped():
    robot = load_sdf(MODELS / "sdf_nested.sdf")
    assert set(named(robot)) == {"base", "arm::upper", "arm::lower", "arm::hand::palm", "arm::hand::finger", "sensor"}
    assert set(robot.joint_names) == {"shoulder", "arm::elbow", "arm::wrist", "arm::hand::knuckle"}
    # arm::elbow's parent is arm's __model__ frame: its canonical link, arm::upper.
    assert robot.joint("arm::elbow").parent == "arm::upper"


def test_include_name_and_pose_override():
    robot = load_sdf(MODELS / "sdf_include.sdf")
    assert {"left::proximal", "left::distal", "right::proximal", "right::distal"} <= set(named(robot))
    assert {"left::flex", "right::flex"} <= set(robot.joint_names)
    part = load_sdf(MODELS / "sdf_include_part.sdf")
    # Inside each included model, the poses are the part's own.
    for side in ("left", "right"):
        T = np.linalg.inv(robot.fk()[f"{side}::proximal"]) @ robot.fk()[f"{side}::distal"]
        np.testing.assert_allclose(T, part.fk()["distal"], atol=1e-15)


def test_include_relative_path_and_model_directory(tmp_path):
    part = (MODELS / "sdf_include_part.sdf").read_text()
    (tmp_path / "finger").mkdir()
    (tmp_path / "finger" / "part_v17.sdf").write_text(part)
    (tmp_path / "finger" / "model.config").write_text(
        '<?xml version="1.0"?><model><name>finger</name><sdf version="1.5">old.sdf</sdf>'
        '<sdf version="1.7">part_v17.sdf</sdf></model>'
    )
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "part.sdf").write_text(part)
    main = sdf('<link name="palm"/><include><uri>sub/part.sdf</uri><name>a</name></include>'
               "<include><uri>model://finger</uri><name>b</name></include>"
               '<joint name="ja" type="fixed"><parent>palm</parent><child>a::proximal</child></joint>'
               '<joint name="jb" type="fixed"><parent>palm</parent><child>b::proximal</child></joint>')
    (tmp_path / "main.sdf").write_text(main)
    robot = load_sdf(tmp_path / "main.sdf", search_paths=[tmp_path])
    assert {"a::distal", "b::distal"} <= set(robot.link_names)
    # From a string: relative paths need base_dir (or a search path).
    with pytest.raises(fkref.SDFError, match=r"cannot find 'sub/part.sdf'"):
        parse_sdf(main, source="main.sdf")
    assert "a::distal" in parse_sdf(main, base_dir=tmp_path, search_paths=[tmp_path]).link_names


def test_ball_joint_values_are_quaternions():
    robot = load_sdf(MODELS / "sdf_ball.sdf")
    assert robot.joint("ball_at_origin").type is JointType.BALL
    q: fkref.Configuration = {"ball_at_origin": np.array([0.0, 0.0, 0.0, 1.0]), "hinge": 0.0,
                              "ball_offset": np.array([1.0, 0, 0, 0])}
    poses = robot.fk(q)
    rest = robot.fk()
    # A half turn about the joint frame's z (the child's own: no joint pose), about its origin.
    np.testing.assert_allclose(poses["a"][:3, 3], rest["a"][:3, 3], atol=1e-15)
    np.testing.assert_allclose(poses["a"][:3, :3], rest["a"][:3, :3] @ np.diag([-1.0, -1.0, 1.0]), atol=1e-15)


def test_axis_frames_by_version():
    def axis(version: str, extra: str = "", expressed: str = "") -> tuple[float, ...]:
        attribute = f' expressed_in="{expressed}"' if expressed else ""
        text = sdf('<link name="a"/><link name="b"><pose>0 0 0 0 0 1.5707963267948966</pose></link>'
                   f'<joint name="j" type="revolute"><parent>a</parent><child>b</child>'
                   f"<axis><xyz{attribute}>1 0 0</xyz>{extra}</axis></joint>", version)
        return parse_sdf(text).joint("j").axis

    in_model = (0.0, -1.0, 0.0)  # model x, in the joint frame turned by +90 deg about z
    np.testing.assert_allclose(axis("1.4"), in_model, atol=1e-15)  # 1.4: always the model frame
    np.testing.assert_allclose(axis("1.6"), (1, 0, 0))
    np.testing.assert_allclose(axis("1.6", "<use_parent_model_frame>true</use_parent_model_frame>"), in_model,
                               atol=1e-15)
    np.testing.assert_allclose(axis("1.5", "<use_parent_model_frame>1</use_parent_model_frame>"), in_model, atol=1e-15)
    np.testing.assert_allclose(axis("1.7"), (1, 0, 0))
    np.testing.assert_allclose(axis("1.7", expressed="__model__"), in_model, atol=1e-15)
    np.testing.assert_allclose(axis("1.7", expressed="a"), in_model, atol=1e-15)


def test_limits():
    def limits(kind: str, limit: str, version: str = "1.9") -> fkref.Limits:
        text = sdf(f'<link name="a"/><link name="b"/><joint name="j" type="{kind}"><parent>a</parent>'
                   f"<child>b</child><axis><xyz>0 0 1</xyz>{limit}</axis></joint>", version)
        return parse_sdf(text).joint("j").limits

    assert limits("revolute", "<limit><lower>-1</lower><upper>2</upper><effort>5</effort></limit>") == \
        fkref.Limits(-1.0, 2.0, 5.0, None)
    assert limits("revolute", "") == fkref.Limits()  # SDFormat's default: unlimited
    assert limits("revolute", "<limit><lower>-inf</lower><upper>inf</upper></limit>", "1.10") == fkref.Limits()
    huge = limits("prismatic", "<limit><lower>-1e16</lower><upper>1e16</upper></limit>")
    assert (huge.lower, huge.upper) == (-1e16, 1e16)  # as written; HUGE_LIMIT makes them unbounded to sample
    assert limits("continuous", "<limit><lower>-1</lower><upper>1</upper></limit>") == fkref.Limits()
    robot = parse_sdf(sdf('<link name="a"/><link name="b"/><joint name="j" type="prismatic"><parent>a</parent>'
                          "<child>b</child><axis><xyz>0 0 1</xyz><limit><lower>-1e16</lower><upper>1e16</upper>"
                          "</limit></axis></joint>"))
    assert np.all(np.abs(robot.random_configuration(0, 50)["j"]) <= 1.0)


def test_lower_above_upper_is_a_warning():
    robot = parse_sdf(sdf('<link name="a"/><link name="b"/><joint name="j" type="revolute"><parent>a</parent>'
                          "<child>b</child><axis><xyz>0 0 1</xyz><limit><lower>1</lower><upper>-1</upper></limit>"
                          "</axis></joint>"), source="x.sdf")
    assert [w.code for w in robot.warnings] == ["lower_above_upper"]
    assert robot.warnings[0].message.startswith("x.sdf: <joint name='j'> <axis> <limit>: lower 1.0")


def test_masses_default_to_sdformat_inertial():
    robot = parse_sdf(sdf('<link name="a"/><link name="b"><inertial><mass>2</mass>'
                          "<pose>0.1 0 0 0 0 0</pose></inertial></link>"
                          '<link name="c"><inertial><pose>0 0.2 0 0 0 0</pose></inertial></link>'
                          '<joint name="j" type="fixed"><parent>a</parent><child>b</child></joint>'
                          '<joint name="k" type="fixed"><parent>a</parent><child>c</child></joint>'))
    assert [link.mass for link in robot.links] == [1.0, 2.0, 1.0]  # libsdformat's and Drake's default
    origin = robot.link("b").inertial_origin
    assert origin is not None and origin.xyz == (0.1, 0.0, 0.0)
    np.testing.assert_allclose(robot.center_of_mass(), [0.05, 0.05, 0.0])


def test_inertial_pose_relative_to():
    robot = parse_sdf(sdf('<link name="a"/><link name="b"><pose>1 0 0 0 0 0</pose>'
                          '<inertial><pose relative_to="a">0 0.5 0 0 0 0</pose></inertial></link>'
                          '<joint name="j" type="fixed"><parent>a</parent><child>b</child></joint>'))
    origin = robot.link("b").inertial_origin
    assert origin is not None
    np.testing.assert_allclose(origin.xyz, (-1.0, 0.5, 0.0))


def test_mimic_of_sdformat_1_11():
    robot = parse_sdf(sdf('<link name="a"/><link name="b"/><link name="c"/>'
                          '<joint name="j" type="revolute"><parent>a</parent><child>b</child><axis><xyz>0 0 1</xyz>'
                          "</axis></joint>"
                          '<joint name="k" type="revolute"><parent>b</parent><child>c</child><axis><xyz>0 0 1</xyz>'
                          '<mimic joint="j"><multiplier>2</multiplier><offset>0.5</offset><reference>0.1</reference>'
                          "</mimic></axis></joint>", "1.11"))
    assert robot.joint_names == ("j",)
    values, _ = robot.joint_values({"j": 0.3})
    assert values["k"][0, 0] == pytest.approx(2 * (0.3 - 0.1) + 0.5)


def test_degrees_and_quaternions():
    robot = parse_sdf(sdf('<link name="a"/><link name="b"><pose degrees="true">0 0 0 90 0 0</pose></link>'
                          '<link name="c"><pose rotation_format="quat_xyzw">0 0 0 0 0 2 0</pose></link>'
                          '<joint name="j" type="fixed"><parent>a</parent><child>b</child></joint>'
                          '<joint name="k" type="fixed"><parent>a</parent><child>c</child></joint>'))
    np.testing.assert_allclose(robot.fk()["b"][:3, :3], rpy_to_matrix(np.array([math.pi / 2, 0, 0])), atol=1e-15)
    np.testing.assert_allclose(robot.fk()["c"][:3, :3], np.diag([-1.0, -1.0, 1.0]), atol=1e-15)  # normalized


def test_empty_pose_is_identity():
    robot = parse_sdf(sdf('<link name="a"><pose/></link><link name="b"><pose> </pose></link>'
                          '<joint name="j" type="fixed"><parent>a</parent><child>b</child></joint>'))
    np.testing.assert_array_equal(robot.fk()["b"], np.eye(4))


@needs_pydrake
def test_world_file_with_one_included_model():
    text = ('<sdf version="1.9"><world name="w"><include><uri>model://models/sdf_include_part.sdf</uri>'
            "<name>f</name><pose>1 2 3 0 0 0</pose></include></world></sdf>")
    robot = parse_sdf(text, search_paths=SEARCH)
    assert robot.name == "f" and robot.root_link == "proximal"
    assert_matches_drake(robot, text)


def test_closed_loop_model_cuts_the_later_joint():
    robot = load_sdf(MODELS / "sdf_closed_loop.sdf")
    assert "coupler_rocker" not in {j.name for j in robot.joints}
    (warning,) = robot.warnings
    assert warning.code == CLOSED_LOOP
    assert warning.message.startswith(f"{MODELS / 'sdf_closed_loop.sdf'}: <joint name='coupler_rocker'>: closes")
    (loop,) = robot.loop_joints  # kept as the model, for fkref diff
    assert (loop.name, loop.parent, loop.child) == ("coupler_rocker", "coupler", "rocker")
    assert robot.with_floating_base().loop_joints == robot.reroot("tip").loop_joints == robot.loop_joints


def test_bytes_are_decoded_by_their_declaration():
    text = sdf('<link name="caf\u00e9"/>')
    data = ('<?xml version="1.0" encoding="ISO-8859-1"?>' + text).encode("latin-1")
    assert parse_sdf(data).link_names == ("caf\u00e9",)
    robot = parse_sdf(b"\n\n" + data, source="x.sdf")
    assert [w.code for w in robot.warnings] == ["text_before_declaration"]


@pytest.mark.parametrize("pitch", [math.pi / 2, -math.pi / 2])
@pytest.mark.parametrize("delta", [0.0, 1e-16, -1e-16, 1e-12, -1e-12, 1e-8, -1e-8, 1e-5])
def test_matrix_to_rpy_round_trip_near_gimbal_lock(pitch, delta):
    rng = np.random.default_rng(int(abs(delta) * 1e16) % 1000)
    for roll, yaw in rng.uniform(-math.pi, math.pi, (200, 2)):
        R = rpy_to_matrix(np.array([roll, pitch + delta, yaw]))
        back = rpy_to_matrix(np.array(matrix_to_rpy(R)))
        assert np.max(np.abs(back - R)) <= 1e-15


def test_matrix_to_rpy_round_trip_everywhere():
    rng = np.random.default_rng(1)
    q = rng.normal(size=(2000, 4))
    for R in quat_wxyz_to_matrix(q):
        back = rpy_to_matrix(np.array(matrix_to_rpy(R)))
        assert np.max(np.abs(back - R)) <= 2e-15  # R itself is orthonormal to ~1e-16 only
    for R in (np.eye(3), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1])):
        assert np.max(np.abs(rpy_to_matrix(np.array(matrix_to_rpy(R))) - R)) <= 2e-16


# -- errors ------------------------------------------------------------------------------
AB = '<link name="a"/><link name="b"/>'


def joint(kind: str = "revolute", body: str = "<axis><xyz>0 0 1</xyz></axis>", parent: str = "a",
          child: str = "b", name: str = "j1") -> str:
    return f'<joint name="{name}" type="{kind}"><parent>{parent}</parent><child>{child}</child>{body}</joint>'


ERRORS: dict[str, tuple[str | bytes, list[str]]] = {
    "not XML": ("<sdf version='1.9'><model", ["not well-formed XML"]),
    "empty": ("", ["not well-formed XML"]),
    "not sdf": ("<robot name='r'/>", ["<robot>: the root element must be <sdf>"]),
    "no version": ("<sdf><model name='m'/></sdf>", ["<sdf>: missing attribute 'version'"]),
    "old version": (sdf(AB, "1.3"), ["<sdf version='1.3'>: fkref reads SDFormat 1.4 to 1.11"]),
    "bad version": (sdf(AB, "one"), ["fkref reads SDFormat 1.4 to 1.11"]),
    "no model": ("<sdf version='1.9'/>", ["<sdf>: holds 0 <model> and 0 <world>"]),
    "two models": ("<sdf version='1.9'><model name='a'/><model name='b'/></sdf>", ["holds 2 <model>"]),
    "world of two": ("<sdf version='1.9'><world name='w'><model name='a'><link name='l'/></model>"
                     "<model name='b'><link name='l'/></model></world></sdf>", ["<world name='w'>: holds 2 models"]),
    "model without links": (sdf(""), ["<model name='m'>: has no <link>"]),
    "overflow": (sdf('<link name="a"><pose>1e308 0 0 0 0 0</pose></link><link name="b">'
                     '<pose relative_to="a">1e308 0 0 0 0 0</pose></link><link name="c"/>'
                     + joint(kind="fixed", body="", parent="c", child="b")
                     + joint(kind="fixed", body="", parent="b", child="a", name="j2")),
                 ["<joint name='j1'>: its pose, composed from the file's poses, overflows float64"]),
    "zero axis": (sdf(AB + joint(body="<axis><xyz>0 0 0</xyz></axis>")),
                  ["<joint name='j1'> <axis> <xyz>: '0 0 0' is zero"]),
    "bad number": (sdf(AB + joint(body="<axis><xyz>0 0 x</xyz></axis>")), ["<joint name='j1'> <axis> <xyz>: 'x' is not"]),
    "nan": (sdf('<link name="a"><pose>0 0 nan 0 0 0</pose></link>'), ["<link name='a'> <pose>: 'nan' is not a number"]),
    "inf pose": (sdf('<link name="a"><pose>0 0 1e999 0 0 0</pose></link>'), ["'1e999' is not finite"]),
    "short pose": (sdf('<link name="a"><pose>0 0 0 0 0</pose></link>'), ["expected 6 numbers, got 5"]),
    "non-ASCII digit": (sdf('<link name="a"><pose>0 0 \u0663 0 0 0</pose></link>'), ["is not a number"]),
    "unknown relative_to": (sdf('<link name="a"><pose relative_to="bb">0 0 0 0 0 0</pose></link><link name="b"/>'),
                            ["<link name='a'> <pose relative_to='bb'>: @relative_to 'bb' is no frame of "
                             "<model name='m'> (closest: 'b'"]),
    "relative to itself": (sdf('<link name="a"><pose relative_to="a"/></link>'), ["<link name='a'> <pose>: is "
                                                                                  "relative to itself"]),
    "frame cycle": (sdf('<link name="a"><pose relative_to="b"/></link><link name="b"><pose relative_to="a"/></link>'
                        + joint(kind="fixed", body="")), ["<link name='a'> <pose>: the poses form a cycle of "
                                                          "@relative_to (or of its default): 'a' -> 'b' -> 'a'"]),
    "attached_to cycle": (sdf('<link name="a"/><frame name="f" attached_to="g"/><frame name="g" attached_to="f"/>'),
                          ["<frame name='f'> <pose>: the poses form a cycle", "'f' -> 'g' -> 'f'"]),
    "attached_to cycle, posed apart": (
        sdf('<link name="a"/><frame name="f" attached_to="g"><pose relative_to="a"/></frame>'
            '<frame name="g" attached_to="f"><pose relative_to="a"/></frame>'),
        ["<frame name='f'>: the frames' @attached_to form a cycle: 'f' -> 'g' -> 'f'"]),
    "unknown attached_to": (sdf('<link name="a"/><frame name="f" attached_to="nope"/>'),
                            ["<frame name='f'> attached_to='nope': @attached_to 'nope' is no frame"]),
    "unknown expressed_in": (sdf(AB + joint(body='<axis><xyz expressed_in="c">0 0 1</xyz></axis>')),
                             ["<xyz expressed_in='c'>: @expressed_in 'c' is no frame"]),
    "unknown parent": (sdf(AB + joint(parent="aa")), ["<joint name='j1'> <parent>: parent 'aa' is no frame of "
                                                      "<model name='m'> (closest: 'a'"]),
    "child world": (sdf(AB + joint(child="world")), ["<joint name='j1'> <child>: 'world' cannot be a joint's child"]),
    "self joint": (sdf(AB + joint(child="a")), ["<joint name='j1'>: joins link 'a' to itself"]),
    "missing parent": (sdf(AB + '<joint name="j1" type="fixed"><child>b</child></joint>'),
                       ["<joint name='j1'>: missing <parent> element"]),
    "missing type": (sdf(AB + '<joint name="j1"><parent>a</parent><child>b</child></joint>'),
                     ["missing attribute 'type'"]),
    "missing axis": (sdf(AB + joint(body="")), ["<joint name='j1'>: a revolute joint needs an <axis>"]),
    "gearbox": (sdf(AB + joint(kind="gearbox")), ["<joint name='j1'>: joint type 'gearbox' is not supported"]),
    "universal": (sdf(AB + joint(kind="universal")), ["joint type 'universal' is not supported"]),
    "unknown type": (sdf(AB + joint(kind="hinge")), ["unknown joint type 'hinge'"]),
    "duplicate link": (sdf(AB + '<link name="a"/>'), ["<link name='a'>: another <link> in <model name='m'> has the"]),
    "link and joint share a name": (sdf(AB + joint(name="a")), ["<joint name='a'>: a <link> and a <joint>"]),
    "world name": (sdf('<link name="world"/>'), ["<link name='world'>: 'world' is a reserved name"]),
    "model frame name": (sdf('<link name="__model__"/>', "1.6"), ["'__model__' is a reserved name"]),
    "reserved name": (sdf('<link name="__x__"/>'), ["names that start and end with '__' are reserved"]),
    "scope delimiter": (sdf('<link name="a::b"/>'), ["'::' is the scope delimiter"]),
    "missing name": (sdf("<link/>"), ["<model name='m'> <link>: missing attribute 'name'"]),
    "two roots": (sdf(AB), ["<model name='m'>: 2 links are no joint's child ('a', 'b')"]),
    "use_parent_model_frame in 1.7": (
        sdf(AB + joint(body="<axis><xyz>0 0 1</xyz><use_parent_model_frame>true</use_parent_model_frame></axis>"),
            "1.7"), ["<use_parent_model_frame>: is SDFormat 1.5 and 1.6's"]),
    "bad boolean": (sdf(AB + joint(body="<axis><xyz>0 0 1</xyz><use_parent_model_frame>yes</use_parent_model_frame>"
                                        "</axis>"), "1.6"), ["'yes' is not a boolean"]),
    "relative_to in 1.6": (sdf('<link name="a"><pose relative_to="b"/></link>', "1.6"),
                           ["@relative_to is SDFormat 1.7 or later, and this file is 1.6"]),
    "frame attribute in 1.7": (sdf('<link name="a"><pose frame="b"/></link>', "1.7"), ["write @relative_to"]),
    "quaternion in 1.8": (sdf('<link name="a"><pose rotation_format="quat_xyzw">0 0 0 0 0 0 1</pose></link>', "1.8"),
                          ["@rotation_format is SDFormat 1.9 or later"]),
    "zero quaternion": (sdf('<link name="a"><pose rotation_format="quat_xyzw">0 0 0 0 0 0 0</pose></link>'),
                        ["the quaternion (x y z w) is zero"]),
    "degrees quaternion": (sdf('<link name="a"><pose rotation_format="quat_xyzw" degrees="true">0 0 0 0 0 0 1</pose>'
                               "</link>"), ["does not apply to @rotation_format='quat_xyzw'"]),
    "unknown rotation format": (sdf('<link name="a"><pose rotation_format="euler_xyz">0 0 0 0 0 0</pose></link>'),
                                ["unknown @rotation_format 'euler_xyz'"]),
    "nested in 1.4": (sdf('<link name="a"/><model name="n"><link name="b"/></model>', "1.4"),
                      ["a nested <model> is SDFormat 1.5 or later"]),
    "frame as parent in 1.7": (sdf(AB + '<frame name="f" attached_to="a"/>' + joint(parent="f"), "1.7"),
                               ["<joint name='j1'> <parent>: 'f' is a <frame>: before SDFormat 1.8"]),
    "canonical not a link": (sdf(AB + '<frame name="f"/>' + joint(kind="fixed", body=""), "1.9").replace(
        '<model name="m">', '<model name="m" canonical_link="f">'), ["@canonical_link='f' is a <frame>"]),
    "auto inertial": (sdf('<link name="a"><inertial auto="true"/></link>', "1.11"), ["auto='true'"]),
    "missing include": (sdf('<link name="a"/><include><uri>model://nothing/x.sdf</uri></include>'),
                        ["<model name='m'> <include uri='model://nothing/x.sdf'>: cannot find "
                         "'model://nothing/x.sdf' (looked in nowhere: no search paths)"]),
    "include without uri": (sdf('<link name="a"/><include/>'), ["<include>: missing <uri> element"]),
    "include scheme": (sdf('<link name="a"/><include><uri>https://x/y.sdf</uri></include>'), ["not https://"]),
    "merge include": (sdf('<link name="a"/><include merge="true"><uri>x.sdf</uri></include>'),
                      ["merge='true' is not supported"]),
    "mimic before 1.11": (sdf(AB + joint(body='<axis><xyz>0 0 1</xyz><mimic joint="j1"/></axis>')),
                          ["<mimic> is SDFormat 1.11 or later"]),
    "undecodable": (b'<?xml version="1.0" encoding="UTF-8"?>' + b"<sdf version='1.9'>\xff</sdf>",
                    ["cannot decode as UTF-8"]),
    "world-level joint": ("<sdf version='1.9'><world name='w'><model name='m'><link name='a'/></model>"
                          "<joint name='j' type='fixed'/></world></sdf>", ["<joint> elements of a world"]),
}


@pytest.mark.parametrize("name", list(ERRORS))
def test_errors_are_one_line_sdf_errors(name):
    text, fragments = ERRORS[name]
    with pytest.raises(fkref.SDFError) as info:
        parse_sdf(text, source="bad.sdf")
    message = str(info.value)
    assert message.startswith("bad.sdf: ") and "\n" not in message, message
    for fragment in fragments:
        assert fragment in message, message


def test_error_from_included_file_names_that_file(tmp_path):
    (tmp_path / "part.sdf").write_text(sdf('<link name="a"><pose>0 0 q 0 0 0</pose></link>', "1.7", "p"))
    with pytest.raises(fkref.SDFError) as info:
        parse_sdf(sdf('<link name="b"/><include><uri>part.sdf</uri></include>'), base_dir=tmp_path)
    assert str(info.value).startswith(f"{tmp_path / 'part.sdf'}: <link name='p::a'> <pose>: 'q' is not a number")


def test_include_cycle(tmp_path):
    (tmp_path / "a.sdf").write_text(sdf('<link name="l"/><include><uri>b.sdf</uri></include>', "1.9", "a"))
    (tmp_path / "b.sdf").write_text(sdf('<link name="l"/><include><uri>a.sdf</uri></include>', "1.9", "b"))
    with pytest.raises(fkref.SDFError) as info:
        load_sdf(tmp_path / "a.sdf")
    message = str(info.value)
    assert message.startswith(f"{tmp_path / 'b.sdf'}: <model name='b'> <include uri='a.sdf'>: "), message
    a, b = str(tmp_path / "a.sdf"), str(tmp_path / "b.sdf")
    assert message.endswith(f"include cycle: {a!r} -> {b!r} -> {a!r}"), message


def test_unreadable_file_and_wrong_types(tmp_path):
    with pytest.raises(fkref.SDFError, match="cannot read"):
        load_sdf(tmp_path / "missing.sdf")
    with pytest.raises(fkref.SDFError, match="expected SDFormat text"):
        parse_sdf(42)  # type: ignore[arg-type]
    assert issubclass(fkref.SDFError, fkref.FkrefError)


# -- fuzzing ------------------------------------------------------------------------------
TOKENS = [
    "<", ">", "/>", '"', "'", "=", " ", "<link name=\"x\"/>", "<joint", "</joint>", 'type="ball"', 'type="gearbox"',
    "<pose>", "</pose>", '<pose relative_to="a">', '<pose relative_to="__model__">', "1e308", "1e999", "-0", "nan",
    "inf", "&amp;", "&bogus;", "<?xml version='1.0'?>", "\x00", "\ud800", "\u00e9", "<axis/>", "<xyz>0 0 0</xyz>",
    "<limit/>", "<parent>world</parent>", "<child>world</child>", "<model name=\"n\">", "</model>", "<frame name=\"f\"/>",
    '<frame name="g" attached_to="g"/>', 'rotation_format="quat_xyzw"', 'degrees="true"', 'expressed_in="x"',
    "<include><uri>model://x/y.sdf</uri></include>", '<sdf version="1.4">', '<sdf version="1.11">', "::",
    "<use_parent_model_frame>1</use_parent_model_frame>", '<mimic joint="j1"/>', "<inertial><mass>q</mass></inertial>",
]
SEEDS = [(MODELS / n).read_text() for n in EDGE_MODELS]


def mutated_sdf() -> st.SearchStrategy[str]:
    return mutated(st.sampled_from(SEEDS), TOKENS)


@settings(max_examples=300)
@given(text=mutated_sdf(), as_bytes=st.booleans())
def test_fuzzed_sdf_raises_only_fkref_errors(text, as_bytes):
    data: str | bytes = text.encode("utf-8", errors="surrogatepass") if as_bytes else text
    try:
        robot = parse_sdf(data, source="fuzz.sdf")
    except fkref.FkrefError as exc:
        message = str(exc)
        assert isinstance(exc, fkref.SDFError), repr(exc)
        assert message.startswith("fuzz.sdf: ") and "\n" not in message, message
        return
    poses = robot.fk(robot.random_configuration(0, 3))
    assert np.all(np.isfinite(poses.array))


@settings(max_examples=100)
@given(data=st.binary(max_size=200))
def test_random_bytes_raise_only_sdf_errors(data):
    with pytest.raises(fkref.SDFError):
        parse_sdf(b"<sdf version='1.9'>" + data, source="fuzz.sdf")


def test_every_edge_model_is_documented():
    for name in EDGE_MODELS:
        head = (MODELS / name).read_text().split("<sdf", 1)[0]
        assert re.search(r"<!--.*\S.*-->", head, re.S), f"{name}: a leading comment says what it exercises"
