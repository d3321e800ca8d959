"""The kinematic model's parts: links, joints, limits, mimic relations (all immutable).

A joint joins a parent link and a child link. ``origin`` places the joint frame in the
parent's frame (``T_parent_joint``); the child's frame is the joint frame moved by the
joint's motion: ``T_parent_child = T_parent_joint @ M(q)``. What ``M(q)`` and the
coordinates are for each type is `fkref.model.joints`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fkref.errors import ModelError
from fkref.model.joints import JointType  # defined with its table of kinds; public here as before
from fkref.spatial import make_transform, rpy_to_matrix

__all__ = ["JointType", "Limits", "Mimic", "Joint", "Link", "Origin"]


@dataclass(frozen=True)
class Origin:
    """A pose given as URDF writes it: ``xyz`` [m] and fixed-axis ``rpy`` [rad]."""

    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def matrix(self) -> np.ndarray:
        """The (4, 4) transform, e.g. ``T_parent_joint`` for a joint origin."""
        return make_transform(rpy_to_matrix(np.array(self.rpy)), np.array(self.xyz))


@dataclass(frozen=True)
class Limits:
    """Joint limits as written in ``<limit>``: lower/upper in [rad] or [m].

    ``None`` means unbounded (continuous, floating and planar joints have no limits).
    """

    lower: float | None = None
    upper: float | None = None
    effort: float | None = None
    velocity: float | None = None


@dataclass(frozen=True)
class Mimic:
    """``value = multiplier * value(joint) + offset``, as URDF's ``<mimic>``."""

    joint: str
    multiplier: float = 1.0
    offset: float = 0.0


@dataclass(frozen=True)
class Joint:
    """One joint (URDF's, or MJCF's and SDFormat's). ``axis`` is already unit length
    (parsers normalize it).

    ``default``: the value the joint takes when a configuration leaves it out (MJCF's
    qpos0), ``nq`` numbers in the type's coordinates (`fkref.model.joints`), even for a
    one-coordinate joint; None: the type's neutral value (0, the identity). A mimic
    joint takes its master's value, so it has none. A wrong one raises `ModelError`
    naming the joint (readers check their files first, to name the file too).
    """

    name: str
    type: JointType
    parent: str
    child: str
    origin: Origin = field(default_factory=Origin)
    axis: tuple[float, float, float] = (1.0, 0.0, 0.0)
    limits: Limits = field(default_factory=Limits)
    mimic: Mimic | None = None
    # The <axis xyz> as written, before normalization (None when the element is missing):
    # engines differ exactly there (a missing axis, a non-unit one), so notes need it.
    axis_written: tuple[float, float, float] | None = None
    default: tuple[float, ...] | None = None
    # A continuous joint's <limit lower upper> as written: the specification ignores it
    # (`limits` has none), some engines clip to it, so their rules need it.
    limits_written: tuple[float | None, float | None] | None = None

    def __post_init__(self) -> None:
        if self.default is None:
            return
        if self.mimic is not None:
            raise ModelError(
                f"joint {self.name!r}: a mimic joint takes its value from joint {self.mimic.joint!r}: it has no default"
            )
        raw: object = self.default
        if isinstance(raw, np.ndarray) and raw.ndim == 1:
            raw = raw.tolist()
        if not isinstance(raw, (tuple, list)):
            raise ModelError(
                f"joint {self.name!r} ({self.type.value}): default {self.default!r} is not a tuple of "
                f"{self.type.nq} numbers"
            )
        default = tuple(raw)  # a list would make the joint unhashable
        problem = self.type.kind.default_problem(default)
        if problem is not None:
            raise ModelError(f"joint {self.name!r} ({self.type.value}): {problem}")
        object.__setattr__(self, "default", tuple(float(v) for v in default))

    @property
    def nq(self) -> int:
        """Number of canonical coordinates; a mimic joint has none of its own."""
        return 0 if self.mimic is not None else self.type.nq


@dataclass(frozen=True)
class Link:
    """One link; only what kinematics needs: the centre of mass (from ``<inertial>``).

    ``auxiliary``: a frame a reader adds that the model file does not name (e.g. between
    two joints of one MJCF body): FK computes it; comparisons with engines and reports
    leave it out.
    """

    name: str
    inertial_origin: Origin | None = None
    mass: float | None = None
    # The <inertia> as written (ixx, ixy, ixz, iyy, iyz, izz) [kg m^2], when a reader keeps
    # it: FK does not use it; the lint and the engines' rules do (Drake weighs a massless
    # link with an inertia).
    inertia: tuple[float, float, float, float, float, float] | None = None
    auxiliary: bool = False
