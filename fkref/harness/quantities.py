"""What a case compares: each quantity the reference and an engine both compute.

A `Quantity` says, for one robot loaded into one engine, which entries must be compared
(FK: every link; Jacobian: every link in every frame the engine computes, named
``"LINK [FRAME]"``; COM: ``"com"`` and ``"com_jacobian"``), how to compute a batch of
them on both sides, and how to measure the error of each entry per pose as a
`LinkError`, whose two components (``position``, ``rotation``) mean:

- ``fk``: position [m] and rotation [rad] of each link's pose;
- ``jacobian``: the worst column's linear velocity error [m/s per unit rate] and
  angular velocity error [rad/s per unit rate] (rows ``[linear; angular]``);
- ``com``: the centre of mass's position error [m], and its Jacobian's worst column
  [m/s per unit rate]; no rotation (0).

The engine's `Tolerance` applies to every quantity (its ``position`` to the first
component, its ``rotation`` to the second), since each is a float64 chain of the same
products and lever arms. Engines that compute none of a quantity are ``unsupported``
for it, named in the verdict, as is a quantity the model does not define (no mass, no
velocity coordinate).
"""

from __future__ import annotations

import abc
from collections.abc import Mapping
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from fkref.kinematics.finite import check_finite
from fkref.kinematics.jacobian import FRAMES

if TYPE_CHECKING:
    from fkref.engines.base import EngineModel
    from fkref.engines.compare import LinkError
    from fkref.robot import Robot

__all__ = ["QUANTITIES", "TITLES", "SHORT_TITLES", "NOUNS", "UNITS", "FK_BATCH", "Quantity", "get_quantity", "jacobian_entry", "split_jacobian_entry"]

Values = dict[str, np.ndarray]
FK_BATCH = 1024  # poses per engine call: bounded memory on big robots (Jacobians: fewer)


def jacobian_entry(link: str, frame: str) -> str:
    """The name of one link's Jacobian in one frame, in results and findings."""
    return f"{link} [{frame}]"


def split_jacobian_entry(entry: str) -> tuple[str, str]:
    """``"LINK [FRAME]"`` -> ``(LINK, FRAME)``."""
    link, _, frame = entry.rpartition(" [")
    return link, frame.removesuffix("]")


def _checked(got: Mapping[str, np.ndarray], wanted: frozenset[str], shape: dict[str, tuple[int, ...]]) -> Values:
    """The engine's ``wanted`` entries as float64, each of its expected shape (else ValueError)."""
    out = {}
    for key, value in got.items():
        if key not in wanted:
            continue
        if np.shape(value) != shape[key]:
            raise ValueError(f"{key!r} has shape {np.shape(value)}, expected {shape[key]}")
        out[key] = np.asarray(value, dtype=np.float64)
    return out


class Quantity(abc.ABC):
    name: ClassVar[str]
    title: ClassVar[str]  # in tables and messages: "FK", "Jacobian", "COM"
    short: ClassVar[str]  # in a matrix cell: "FK", "J", "COM"
    noun: ClassVar[str]  # in prose: "FK", "Jacobian", "centre of mass"
    units: ClassVar[tuple[str, str]]  # of the two error components ("" : there is no second)
    batch: ClassVar[int]  # poses per engine call: bounded memory on big robots

    def unsupported(self, robot: Robot, model: EngineModel, engine: str) -> str | None:
        """Why this quantity is not compared for ``model`` (None: it is)."""
        return None

    @abc.abstractmethod
    def entries(self, robot: Robot, model: EngineModel) -> frozenset[str]:
        """What must be compared; an entry the engine does not return disagrees."""

    @abc.abstractmethod
    def reference(self, robot: Robot, q: Values, B: int, entries: frozenset[str]) -> tuple[Values, Values]:
        """The reference's ``entries`` for a batch, and each one's distance from the origin [m]."""

    @abc.abstractmethod
    def engine(self, robot: Robot, model: EngineModel, q: Values, B: int, entries: frozenset[str]) -> Values:
        """What the engine returns of ``entries`` for the batch, shape-checked, float64."""

    @abc.abstractmethod
    def compare(self, reference: Values, distance: Values, got: Values) -> dict[str, LinkError]:
        """The per pose error of each entry the engine returned."""


class FK(Quantity):
    name, title, short, noun, units, batch = "fk", "FK", "FK", "FK", ("m", "rad"), FK_BATCH

    def entries(self, robot: Robot, model: EngineModel) -> frozenset[str]:
        return frozenset(robot.named_links)

    def reference(self, robot: Robot, q: Values, B: int, entries: frozenset[str]) -> tuple[Values, Values]:
        ref = robot.fk(q, batch_size=B)
        check_finite(robot, ref)
        return ({link: ref[link] for link in entries},
                {link: np.linalg.norm(ref[link][:, :3, 3], axis=-1) for link in entries})

    def engine(self, robot: Robot, model: EngineModel, q: Values, B: int, entries: frozenset[str]) -> Values:
        return _checked(model.fk(q, batch_size=B), entries, dict.fromkeys(entries, (B, 4, 4)))

    def compare(self, reference: Values, distance: Values, got: Values) -> dict[str, LinkError]:
        from fkref.engines.compare import compare_poses

        return compare_poses(reference, got)


class Jacobian(Quantity):
    name, title, short, noun, units, batch = "jacobian", "Jacobian", "J", "Jacobian", ("m/s", "rad/s"), 128

    def unsupported(self, robot: Robot, model: EngineModel, engine: str) -> str | None:
        if not model.jacobian_frames:
            return model.not_computed.get("jacobian") or f"{engine} computes no Jacobian"
        if robot.nv == 0:  # nothing to compare (and Pinocchio crashes there: its NO_DOF_JACOBIAN finding)
            return "no velocity coordinate: the Jacobian is empty (6 x 0)"
        return None

    def entries(self, robot: Robot, model: EngineModel) -> frozenset[str]:
        return frozenset(jacobian_entry(link, f) for f in model.jacobian_frames for link in robot.named_links)

    @staticmethod
    def _frames(entries: frozenset[str]) -> list[str]:
        return [f for f in FRAMES if any(e.endswith(f" [{f}]") for e in entries)]

    def reference(self, robot: Robot, q: Values, B: int, entries: frozenset[str]) -> tuple[Values, Values]:
        poses = robot.fk(q, batch_size=B)
        check_finite(robot, poses)
        ref, distance = {}, {}
        for frame in self._frames(entries):
            for link, J in robot.jacobians(q, frame, batch_size=B).items():
                key = jacobian_entry(link, frame)
                if key in entries:
                    ref[key] = J
                    distance[key] = np.linalg.norm(poses[link][:, :3, 3], axis=-1)
        return ref, distance

    def engine(self, robot: Robot, model: EngineModel, q: Values, B: int, entries: frozenset[str]) -> Values:
        values, _ = robot.joint_values(q, B)
        out: Values = {}
        for frame in self._frames(entries):
            got = {jacobian_entry(link, frame): J for link, J in model.link_jacobians(values, B, frame).items()}
            out.update(_checked(got, entries, dict.fromkeys(got, (B, 6, robot.nv))))
        return out

    def compare(self, reference: Values, distance: Values, got: Values) -> dict[str, LinkError]:
        from fkref.engines.compare import compare_jacobians

        return compare_jacobians(reference, got, distance)


class CenterOfMass(Quantity):
    name, title, short, noun, units, batch = "com", "COM", "COM", "centre of mass", ("m", ""), FK_BATCH

    def unsupported(self, robot: Robot, model: EngineModel, engine: str) -> str | None:
        if not model.com_entries:
            return model.not_computed.get("com") or f"{engine} computes no centre of mass"
        if not robot.mass > 0.0:
            return "no link has a mass: the centre of mass is undefined"
        return None

    def entries(self, robot: Robot, model: EngineModel) -> frozenset[str]:
        return frozenset(model.com_entries)

    def reference(self, robot: Robot, q: Values, B: int, entries: frozenset[str]) -> tuple[Values, Values]:
        check_finite(robot, robot.fk(q, batch_size=B))
        com, jacobian = robot.center_of_mass_and_jacobian(q, batch_size=B)
        ref = {key: value for key, value in (("com", com), ("com_jacobian", jacobian)) if key in entries}
        return ref, dict.fromkeys(ref, np.linalg.norm(com, axis=-1))

    def engine(self, robot: Robot, model: EngineModel, q: Values, B: int, entries: frozenset[str]) -> Values:
        values, _ = robot.joint_values(q, B)
        return _checked(model.center_of_mass(values, B), entries, {"com": (B, 3), "com_jacobian": (B, 3, robot.nv)})

    def compare(self, reference: Values, distance: Values, got: Values) -> dict[str, LinkError]:
        from fkref.engines.compare import compare_com

        return compare_com(reference, got)


_QUANTITIES: dict[str, Quantity] = {q.name: q for q in (FK(), Jacobian(), CenterOfMass())}
QUANTITIES = tuple(_QUANTITIES)
# Each quantity's names and units by its name, for the command line and the reports.
TITLES = {name: q.title for name, q in _QUANTITIES.items()}
SHORT_TITLES = {name: q.short for name, q in _QUANTITIES.items()}
NOUNS = {name: q.noun for name, q in _QUANTITIES.items()}
UNITS = {name: q.units for name, q in _QUANTITIES.items()}


def get_quantity(name: str) -> Quantity:
    return _QUANTITIES[name]
