"""The MuJoCo adapter's Jacobian and centre-of-mass mappings, and the inertials it keeps.

`fkref.engines.mujoco`: ``mj_jacBody`` (world-aligned, at the body origin) with MuJoCo's
dofs mapped to fkref's columns (mimic joints folded, planar ``_TX/_TY/_RZ``, the free
joint's angular velocity from body to world axes); ``subtree_com[0]`` and
``mj_jacSubtreeCom(..., 0)``; the URDF's inertials kept, repaired only where MuJoCo's
compiler rejects them. Also reproduces the ``edge/mujoco_world_link_mass`` finding
through MuJoCo's own API.
"""

from __future__ import annotations

import numpy as np
import pytest

import fkref
from fkref import corpus
from fkref.engines import registry
from fkref.engines.compare import compare_com, compare_jacobians, disagreeing_links
from fkref.readers.source import ModelSource

mujoco = pytest.importorskip("mujoco")
from fkref.engines.mujoco.common import MujocoModel  # needs MuJoCo installed
from fkref.engines.mujoco.urdf import prepare_urdf

ENGINE = registry.get_engine("mujoco")
TOL = ENGINE.tolerance


def _load(name: str, floating: bool = False) -> tuple[fkref.Robot, MujocoModel]:
    m = corpus.get(name)
    robot = m.load().with_floating_base() if floating else m.load()
    model = ENGINE.load(robot, m.model_source)
    assert isinstance(model, MujocoModel)
    return robot, model


def _poses(robot: fkref.Robot, B: int = 6) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    q = robot.random_configuration(rng=1, batch_size=B)
    return q, robot.joint_values(q, B)[0]


@pytest.mark.parametrize(
    ("name", "floating"),
    [("panda", False), ("panda", True), ("edge/joint_types", False), ("edge/planar_tilted", True),
     ("edge/mimic_chain", True), ("edge/axes", True)],
)
def test_jacobians_match_the_reference(name, floating):
    robot, model = _load(name, floating)
    assert model.jacobian_frames == ("world_aligned",)
    q, values = _poses(robot)
    got = model.link_jacobians(values, 6, "world_aligned")
    ref = robot.jacobians(q, "world_aligned", batch_size=6)
    fk = robot.fk(q, batch_size=6)
    assert all(J.shape == (6, 6, robot.nv) for J in got.values())
    errors = compare_jacobians(ref, got, {link: np.linalg.norm(fk[link][:, :3, 3], axis=-1) for link in got})
    assert not disagreeing_links(errors, TOL)
    names = [a.name for a in model.adaptations]
    assert ("mimic_columns_folded" in names) == bool(robot.mimics)
    assert ("free_joint_velocity_mapped" in names) == floating


def test_free_joint_angular_velocity_is_in_body_axes():
    # Why the adapter rotates the free joint's angular columns: MuJoCo's own Jacobian of
    # the root body has R (the body's axes in the world) there, fkref's the identity.
    robot, model = _load("panda", floating=True)
    q, values = _poses(robot, 1)
    m, d = model.model, model.data
    d.qpos[:] = model.to_engine(values, 1)[0]
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    root = model.body_ids[robot.root_link]
    mujoco.mj_jacBody(m, d, jacp, jacr, root)
    R = d.xmat[root].reshape(3, 3)
    assert np.allclose(jacr[:, 3:6], R) and not np.allclose(R, np.eye(3))
    assert np.allclose(jacp[:, :3], np.eye(3))  # linear: the origin's velocity in world axes
    J = model.link_jacobians(values, 1, "world_aligned")[robot.root_link][0]
    assert np.allclose(J[3:, :6], np.hstack([np.zeros((3, 3)), np.eye(3)]))


def test_a_model_without_a_degree_of_freedom_has_empty_jacobians():
    robot, model = _load("edge/no_moving_joint")
    _, values = _poses(robot, 2)
    assert all(J.shape == (2, 6, 0) for J in model.link_jacobians(values, 2, "world_aligned").values())


@pytest.mark.parametrize(("name", "floating"), [("panda", False), ("panda", True), ("romeo_laas_small", False)])
def test_center_of_mass_matches_the_reference(name, floating):
    robot, model = _load(name, floating)
    assert model.com_entries == ("com", "com_jacobian")
    q, values = _poses(robot)
    got = model.center_of_mass(values, 6)
    assert got["com"].shape == (6, 3) and got["com_jacobian"].shape == (6, 3, robot.nv)
    ref = {"com": robot.center_of_mass(q, batch_size=6), "com_jacobian": robot.center_of_mass_jacobian(q, batch_size=6)}
    assert not disagreeing_links(compare_com(ref, got), TOL)


def test_the_urdf_inertials_are_kept():
    robot, model = _load("panda")
    assert "inertias_replaced" not in [a.name for a in model.adaptations]
    for link in robot.links:
        bid = model.body_ids[link.name]
        assert model.model.body_mass[bid] == link.mass
        assert link.inertial_origin is not None
        assert np.array_equal(model.model.body_ipos[bid], link.inertial_origin.xyz)


_INERTIA = '<inertia ixx="{}" iyy="{}" izz="{}" ixy="0" ixz="0" iyz="0"/>'


def _link(name: str, mass: float | None = None, inertia: tuple[float, float, float] = (0.01, 0.01, 0.01)) -> str:
    if mass is None:
        return f'<link name="{name}"/>'
    return (f'<link name="{name}"><inertial><origin xyz="0.1 0 0"/><mass value="{mass}"/>'
            f"{_INERTIA.format(*inertia)}</inertial></link>")


def _joint(name: str, parent: str, child: str, kind: str = "revolute") -> str:
    limit = '<limit lower="-1" upper="1" effort="1" velocity="1"/>' if kind == "revolute" else ""
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>{limit}</joint>')


def _robot(*parts: str) -> tuple[fkref.Robot, MujocoModel]:
    text = '<robot name="t">' + "".join(parts) + "</robot>"
    robot = fkref.parse_urdf(text)
    model = ENGINE.load(robot, ModelSource(text.encode(), "t.urdf"))
    assert isinstance(model, MujocoModel)
    return robot, model


def test_only_what_mujoco_rejects_is_changed():
    robot, model = _robot(
        _link("base", 1.0),
        _link("massless"),  # moving, no inertial: MuJoCo rejects it
        _link("carried"),  # moving, but its fixed child has a mass: MuJoCo accepts it
        _link("payload", 0.5),
        _link("flat", 0.3, (0.1, 0.1, 0.0)),  # a zero eigenvalue: MuJoCo rejects it
        _link("thin", 0.2, (0.01, 0.01, 0.05)),  # A + B < C: MuJoCo's balanceinertia
        _joint("j1", "base", "massless"), _joint("j2", "base", "carried"), _joint("fix", "carried", "payload", "fixed"),
        _joint("j3", "base", "flat"), _joint("j4", "base", "thin"),
    )
    names = [a.name for a in model.adaptations]
    assert names == ["geometry_stripped", "inertia_eigenvalues_raised", "massless_moving_links_weighted",
                     "balanceinertia", "fusestatic_disabled"]
    mass = {link: model.model.body_mass[bid] for link, bid in model.body_ids.items()}
    assert mass == {"base": 1.0, "massless": 1e-12, "carried": 0.0, "payload": 0.5, "flat": 0.3, "thin": 0.2}
    q, values = _poses(robot)
    ref = {"com": robot.center_of_mass(q, batch_size=6), "com_jacobian": robot.center_of_mass_jacobian(q, batch_size=6)}
    assert not disagreeing_links(compare_com(ref, model.center_of_mass(values, 6)), TOL)


@pytest.mark.parametrize("link, refused_on", [
    (_link("arm", 1.0, (0.0, 0.0, 0.0)), "arm"),  # zero inertia on a moving link
    (_link("arm", 0.2, (0.01, 0.01, 0.05)), "arm"),  # A + B < C: balanced
    (_link("arm", 1.0), None),  # read as written: nothing refused
])
def test_a_repair_says_what_mujoco_says_of_the_file_as_written(link, refused_on):
    _, model = _robot(_link("base", 1.0), link, _joint("j", "base", "arm"))
    refused = {a.refused for a in model.adaptations if a.refused}
    if refused_on is None:
        assert refused == set()
        return
    [text] = refused  # one message, on every repair
    assert text.startswith("MuJoCo refuses the file as written: ") and f"'{refused_on}'" in text
    try:  # and it is MuJoCo's own word on the file (geometry aside)
        mujoco.MjModel.from_xml_string('<robot name="t">' + _link("base", 1.0) + link + _joint("j", "base", "arm")
                                       + '<mujoco><compiler fusestatic="false"/></mujoco></robot>')
    except ValueError as exc:
        assert " ".join(str(exc).split())[:60] in text
    else:
        raise AssertionError("MuJoCo compiled the file the adapter says it refuses")


def test_inertials_the_adapter_cannot_repair_are_replaced_and_no_com_is_compared():
    # An <inertial> without <mass>: fkref weighs it 0, MuJoCo's importer requires it.
    robot, model = _robot('<link name="a"><inertial><origin xyz="0 0 0"/></inertial></link>', _link("b", 1.0),
                          _joint("j", "a", "b"))
    assert "inertias_replaced" in [a.name for a in model.adaptations]
    assert model.com_entries == () and model.jacobian_frames == ("world_aligned",)


def test_a_world_link_inertial_is_counted_at_the_origin():
    # The edge/mujoco_world_link_mass finding, through MuJoCo's API: the URDF link "world"
    # (2 kg at x = 1) becomes the world body with its inertial, whose mass subtree_com
    # weighs at xipos[0], which mj_kinematics sets to 0.
    m = corpus.get("edge/mujoco_world_link_mass")
    mj = mujoco.MjSpec.from_string(prepare_urdf(m.urdf)).compile()
    d = mujoco.MjData(mj)
    mujoco.mj_kinematics(mj, d)
    mujoco.mj_comPos(mj, d)
    assert mj.body_mass[0] == 2.0 and np.array_equal(mj.body_ipos[0], [1, 0, 0]) and mj.body_subtreemass[0] == 3.0
    assert np.array_equal(d.xipos[0], [0, 0, 0])
    assert np.allclose(d.subtree_com[0], [0.5 / 3, 0, 0.1 / 3])  # the arm's 1 kg only, over 3 kg
    robot = m.load()
    assert np.allclose(robot.center_of_mass(), [2.5 / 3, 0, 0.1 / 3])  # the reference: 2 kg at x = 1 too
    finding = registry.finding_for("mujoco", "edge/mujoco_world_link_mass", "com")
    assert finding is not None and finding.links == ("com",)


@pytest.mark.parametrize("offset, dropped", [(1e-10, True), (1e-7, True), (1e-6, False), (1e-3, False)])
def test_a_centre_of_mass_near_its_links_origin_is_moved_onto_it(offset: float, dropped: bool) -> None:
    # The finding COM_SAMEFRAME (outside the corpus: the full tier's random models found it),
    # through MuJoCo's API: the compiler's body_sameframe puts xipos at xpos.
    from fkref.engines.mujoco.findings import FINDINGS as MUJOCO_FINDINGS
    from fkref.engines.mujoco.urdf import prepare_urdf

    assert MUJOCO_FINDINGS["COM_SAMEFRAME"].quantity == "com"
    urdf = (f'<robot name="r"><link name="base"/><joint name="j" type="revolute"><parent link="base"/>'
            f'<child link="arm"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
            f'<link name="arm"><inertial><origin xyz="0 0 {offset!r}"/><mass value="1"/>'
            f'<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>')
    model = mujoco.MjSpec.from_string(prepare_urdf(urdf)).compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    arm = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "arm")
    assert model.body_ipos[arm][2] == offset  # compiled as written...
    assert data.xipos[arm][2] == (0.0 if dropped else pytest.approx(offset, rel=1e-12))  # ...and dropped below ~1e-6
    assert ENGINE.random_models.get("tiny_com_offsets") is False  # its random models leave such offsets out


def _massless_urdf(child_inertial: str, welded_inertial: str = "", collision: str = "") -> str:
    def inertial(mass_inertia: str) -> str:
        if not mass_inertia:
            return ""
        mass, moment, *off = mass_inertia.split()  # off: an ixz, which makes it MuJoCo's fullinertia
        return (f'<inertial><mass value="{mass}"/><inertia ixx="{moment}" iyy="{moment}" izz="{moment}" '
                f'ixy="0" ixz="{off[0] if off else 0}" iyz="0"/></inertial>')

    return f"""<robot name="r">
  <link name="base">{inertial("1 1")}</link>
  <link name="arm">{inertial(child_inertial)}{collision}</link>
  <link name="tool">{inertial(welded_inertial)}</link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="w" type="fixed"><parent link="arm"/><child link="tool"/></joint>
</robot>"""


@pytest.mark.parametrize("arm, tool, collision", [
    ("0 0", "", ""),  # nothing weighs: refused
    ("1e-16 1e-16", "", ""),  # below mjMINVAL
    ("1 1e-16", "", ""),  # the inertia alone below it
    ("0 1", "", ""),  # no mass
    ("1 1 0", "0 0 1e-20", ""),  # a welded link's full inertia of nearly nothing (icub's l_ankle_2)
    ("1 1e-14 1e-20", "", ""),  # a full inertia at mjEPS
    ("1 2e-14 1e-20", "", ""),  # and just above it
    ("1 1 1e-20", "", ""),
    ("0 0", "1 1", ""),  # carried by the link welded to it
    ("1 1", "", ""),
    ("", "", '<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>'),  # weighed from geometry
])
def test_lint_of_inertials_mujoco_refuses_says_what_mujocos_compiler_does(arm, tool, collision):
    """MuJoCo's compiler, fed the URDF as written, is the judge of the lint."""
    text = _massless_urdf(arm, tool, collision)
    linted = any(w.code in ("moving_link_massless", "inertia_full_tiny", "inertia_invalid")
                 for w in fkref.parse_urdf(text).warnings)
    try:
        mujoco.MjModel.from_xml_string(text.replace("</robot>", '<mujoco><compiler fusestatic="true"/></mujoco></robot>'))
        refused = False
    except ValueError as exc:  # two checks: the body's mass and inertia, the tensor's eigenvalues
        refused = "mass and inertia" in str(exc) or "inertia must have positive eigenvalues" in str(exc)
    assert linted == refused
