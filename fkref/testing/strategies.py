"""Hypothesis strategies for robots and configurations, for fkref's tests and yours.

    from fkref.testing.strategies import configurations, urdf_models

    @given(data=st.data())
    def test_mine(data):
        model = data.draw(urdf_models())          # a GeneratedModel: URDF text + robot
        q = data.draw(configurations(model.robot))

Everything shrinks towards simple cases: few links, revolute joints, zero origins,
unit axes along x, zero joint values.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from hypothesis import strategies as st

from fkref.model.config import Coordinate
from fkref.model.elements import JointType
from fkref.model.joints import JOINT_KINDS
from fkref.readers.urdf.reader import URDF_JOINT_TYPES, parse_urdf
from fkref.robot import Robot

__all__ = [
    "ALL_JOINT_TYPES",
    "GeneratedModel",
    "urdf_models",
    "configurations",
    "joint_values",
    "as_batch",
    "MODES",
]

# The table's order: revolute first, as Hypothesis shrinks sampled_from towards the
# first element.
ALL_JOINT_TYPES = tuple(t for t in JOINT_KINDS if t in URDF_JOINT_TYPES)  # what URDF text can hold
# Gimbal lock (pitch = +-pi/2) and half turns, where rpy conversions go wrong.
_SPECIAL_ANGLES = (0.0, math.pi / 2, -math.pi / 2, math.pi, -math.pi)
_UNIT_AXES = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, -1.0))


@dataclass(frozen=True)
class GeneratedModel:
    """A random model: its URDF text (what every engine reads) and fkref's robot."""

    urdf: str
    robot: Robot


def _finite(lo: float, hi: float) -> st.SearchStrategy[float]:
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


_angle = st.one_of(st.sampled_from(_SPECIAL_ANGLES), _finite(-math.pi, math.pi))
_length = _finite(-1.0, 1.0)


@st.composite
def _axis(draw: st.DrawFn, allow_missing: bool, non_unit: bool) -> tuple[float, float, float] | None:
    if allow_missing and draw(st.booleans()):
        return None  # URDF default: (1, 0, 0)
    kind = draw(st.sampled_from(["unit", "scaled", "random"] if non_unit else ["unit"]))
    if kind == "unit":
        return draw(st.sampled_from(_UNIT_AXES))
    if kind == "scaled":  # non-unit axes must be normalized by every reader
        base = draw(st.sampled_from(_UNIT_AXES))
        scale = draw(st.sampled_from([0.5, 2.0, 3.0, 10.0]))
        return (base[0] * scale, base[1] * scale, base[2] * scale)
    v = draw(st.tuples(_length, _length, _length).filter(lambda v: math.sqrt(sum(c * c for c in v)) > 0.1))
    return v


def _fmt(values: Sequence[float]) -> str:
    return " ".join(repr(float(v)) for v in values)  # repr round-trips a float exactly


@st.composite
def urdf_models(
    draw: st.DrawFn,
    max_links: int = 8,
    joint_types: Sequence[JointType] = ALL_JOINT_TYPES,
    mimic: bool = True,
    missing_axes: bool = True,
    non_unit_axes: bool = True,
    mimic_chains: bool = True,
    mimic_of_continuous: bool = True,
    inertials: bool = False,
    tiny_com_offsets: bool = True,
    far_links: bool = True,
) -> GeneratedModel:
    """Valid URDF trees of random shape.

    Args:
        max_links: at most this many links (at least 1).
        joint_types: the joint types to draw from (e.g. without planar and floating for
            an engine that lacks them).
        mimic: whether scalar joints may mimic an earlier scalar joint (with random
            multiplier and offset).
        missing_axes: whether some joints omit ``<axis>`` (URDF default: x).
        non_unit_axes: whether axes may have any length (else unit axes along x, y, z).
        mimic_chains: whether a mimic joint may follow another mimic joint.
        mimic_of_continuous: whether a mimic joint may follow a continuous joint.
        inertials: whether links may carry an ``<inertial>`` (mass, offset centre of
            mass, a physically valid diagonal inertia), for the centre of mass.
        tiny_com_offsets: whether a centre of mass may lie closer than 1e-5 m to its
            link's origin without being at it (MuJoCo takes such a frame for the link's).
        far_links: whether a prismatic joint may follow a continuous joint (directly
            or through mimics), which at large angles puts its link tens of metres out.
    """
    n_links = draw(st.integers(1, max_links))
    lines = ['<robot name="generated">']
    for i in range(n_links):
        if inertials and draw(st.booleans()):
            mass = draw(st.floats(0.01, 10.0))
            coms = st.tuples(*[st.floats(-0.5, 0.5)] * 3)
            if not tiny_com_offsets:
                coms = coms.filter(lambda c: not any(c) or max(abs(v) for v in c) >= 1e-5)
            com = draw(coms)
            # Equal principal moments: the triangle inequality holds, every engine accepts it.
            moment = draw(st.floats(1e-3, 1.0))
            lines.append(f'  <link name="link{i}"><inertial><origin xyz="{_fmt(com)}"/><mass value="{mass!r}"/>'
                         f'<inertia ixx="{moment!r}" iyy="{moment!r}" izz="{moment!r}" ixy="0" ixz="0" iyz="0"/>'
                         '</inertial></link>')
        else:
            lines.append(f'  <link name="link{i}"/>')
    scalar_joints: list[str] = []
    masters: list[str] = []  # scalar joints that are not mimics
    unbounded: set[str] = set()  # continuous joints and the mimics that follow them
    for i in range(1, n_links):
        parent = draw(st.integers(0, i - 1))
        joint_type = draw(st.sampled_from(list(joint_types)))
        kind = joint_type.kind
        name = f"joint{i}"
        xyz = draw(st.tuples(_length, _length, _length))
        rpy = draw(st.tuples(_angle, _angle, _angle))
        lines.append(f'  <joint name="{name}" type="{joint_type.value}">')
        lines.append(f'    <parent link="link{parent}"/>')
        lines.append(f'    <child link="link{i}"/>')
        lines.append(f'    <origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>')
        if kind.has_axis:
            axis = draw(_axis(missing_axes, non_unit_axes))
            if axis is not None:
                lines.append(f'    <axis xyz="{_fmt(axis)}"/>')
        if kind.bounded:  # such joints need <limit>
            lower = draw(_finite(-3.0, 0.0))
            upper = draw(_finite(0.0, 3.0))
            lines.append(f'    <limit lower="{lower!r}" upper="{upper!r}" effort="10" velocity="1"/>')
        if kind.mimic:
            candidates = scalar_joints if mimic_chains else masters
            if not far_links and joint_type is JointType.PRISMATIC:
                candidates = [c for c in candidates if c not in unbounded]
            if mimic and candidates and draw(st.booleans()):
                master = draw(st.sampled_from(candidates))
                if master in unbounded:
                    unbounded.add(name)
                multiplier = draw(st.one_of(st.just(1.0), _finite(-2.0, 2.0)))
                offset = draw(st.one_of(st.just(0.0), _finite(-1.0, 1.0)))
                lines.append(f'    <mimic joint="{master}" multiplier="{multiplier!r}" offset="{offset!r}"/>')
            elif joint_type is not JointType.CONTINUOUS or mimic_of_continuous:
                masters.append(name)
            if joint_type is JointType.CONTINUOUS:
                unbounded.add(name)
            if joint_type is not JointType.CONTINUOUS or mimic_of_continuous:
                scalar_joints.append(name)
        lines.append("  </joint>")
    lines.append("</robot>")
    text = "\n".join(lines) + "\n"
    return GeneratedModel(text, parse_urdf(text, source="<generated>"))


MODES = ("zero", "uniform", "limits", "near_zero", "large")


def joint_values(coord: Coordinate, mode: str) -> st.SearchStrategy[object]:
    """One joint's value under ``mode``: "zero", "near_zero", "uniform", "limits", "large"
    (each type's `fkref.model.joints.JointKind.strategy`)."""
    return coord.kind.strategy(coord.limits, mode)


@lru_cache(maxsize=256)
def _configuration_strategy(robot: Robot, modes: tuple[str, ...]) -> st.SearchStrategy[dict[str, object]]:
    # Built once per robot: a one_of per joint is far cheaper to draw than nested
    # composites, which matters on robots with hundreds of joints.
    return st.fixed_dictionaries(
        {c.name: st.one_of(*[joint_values(c, mode) for mode in modes]) for c in robot.coordinates}
    )


def configurations(robot: Robot, modes: Sequence[str] | None = None) -> st.SearchStrategy[dict[str, object]]:
    """A configuration for ``robot``: each joint drawn by a mode picked per joint.

    Modes: "zero", "uniform" (within limits), "limits" (at and near the limits),
    "near_zero", "large" (continuous joints far beyond +-pi). By default a mixture,
    which shrinks towards every joint at zero (the first mode).
    """
    return _configuration_strategy(robot, tuple(modes or MODES))


def as_batch(configs: Sequence[dict[str, object]]) -> dict[str, np.ndarray]:
    """Stack single configurations into one batched configuration."""
    if not configs:
        return {}
    return {name: np.array([c[name] for c in configs], dtype=np.float64) for name in configs[0]}
