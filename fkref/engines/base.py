"""The contract every engine adapter follows.

An `Engine` loads a fkref robot (and its model source: bytes, format, name) into its
engine and returns an `EngineModel`; the model translates batches of canonical
configurations into the engine's own coordinates and returns every link's pose
``T_frame_link`` as float64 ``(B, 4, 4)`` arrays keyed by URDF link name, in the same
frame fkref uses (the root link's, or the world's with a floating base).

An engine's facts live on its `Engine` class, so that adding an engine is its module
plus one entry point (``[project.entry-points."fkref.engines"]`` in a pyproject):
the distribution that carries its version, the formats it reads, its tolerance, its
recorded findings, what its random models leave out, and the notes ``fkref check``
prints. Adapters import their engine lazily (inside `Engine.load`), so importing an
adapter, listing engines or reading versions never imports an engine.

Everything an adapter does to get URDF semantics out of its engine is an `Adaptation`,
listed on the model, so reports can say what was changed. What the engine does
differently from the specification, and no adaptation removes, is left visible: the
harness measures it and reports it as a finding.
"""

from __future__ import annotations

import abc
import importlib.metadata
import importlib.util
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from fkref.engines.findings import Finding
from fkref.engines.rules import Rule
from fkref.engines.tolerances import FLOAT64, Tolerance
from fkref.model.config import Configuration
from fkref.model.elements import JointType
from fkref.model.joints import JOINT_KINDS
from fkref.readers.source import ModelSource
from fkref.robot import Robot
from fkref.spatial import make_transform, quat_wxyz_to_matrix

__all__ = [
    "Adaptation",
    "Engine",
    "EngineModel",
    "EngineError",
    "EngineUnavailable",
    "LoadFailed",
    "Unsupported",
    "Support",
    "RANDOM_JOINT_TYPES",
    "one_line",
    "names",
    "mimic_chains",
    "compose_floating_base",
    "strip_geometry",
    "require_joint_types",
    "PLANAR_AND_FLOATING",
    "ignored_mimics",
    "FLOATING_BASE_COMPOSED",
    "FLOATING_BASE_JACOBIAN_COMPOSED",
    "compose_floating_base_jacobians",
    "MIMIC_DRIVEN",
    "GEOMETRY_STRIPPED",
    "MIMIC_COLUMNS_FOLDED",
    "COM_ENTRIES",
    "column_map",
]


@dataclass(frozen=True)
class Adaptation:
    """A named workaround, e.g. ``Adaptation("fusestatic_disabled", "fixed-joint children kept as bodies")``.
    ``refused``: what the engine says of the file as written, when this adaptation
    changes the file so that the engine loads it (a model author's file is not what the
    engine compared); empty for workarounds that leave the file's meaning alone."""

    name: str
    description: str
    refused: str = ""

    def __str__(self) -> str:
        return self.description


class EngineError(Exception):
    """Base of what an adapter raises on load; the message is one line."""


class EngineUnavailable(EngineError):
    """The engine is not installed (or fails to import)."""


class LoadFailed(EngineError):
    """The engine could not load the model; the message condenses the engine's own."""


class Unsupported(EngineError):
    """The model uses a feature the engine lacks (e.g. a planar joint)."""


# For engines without a floating base: the adapter moves every link by the base pose.
FLOATING_BASE_COMPOSED = Adaptation("floating_base_composed", "floating base pose composed by the adapter")
# For engines that ignore <mimic>: the adapter sets each mimic joint from its master.
MIMIC_DRIVEN = Adaptation("mimic_driven_by_adapter", "mimic joints driven by the adapter")
# For engines that load meshes they cannot find: link frames do not depend on geometry.
GEOMETRY_STRIPPED = Adaptation("geometry_stripped", "visual and collision geometry stripped")


# For engines whose mimic joints are independent coordinates: their Jacobian columns are
# added to the master's, times the multiplier (what the mimic relation means for velocities).
MIMIC_COLUMNS_FOLDED = Adaptation("mimic_columns_folded", "mimic joints' Jacobian columns folded into their masters'")

# What an engine may compute of the centre of mass (`EngineModel.com_entries`).
COM_ENTRIES = ("com", "com_jacobian")


def column_map(robot: Robot, engine_columns: Mapping[str, int], n_engine: int) -> np.ndarray:
    """``M`` ``(n_engine, robot.nv)`` with ``J_fkref = J_engine @ M``, for the velocity
    coordinates named ``engine_columns`` (fkref velocity name or mimic joint name ->
    the engine's column): each fkref coordinate from its engine column, each mimic joint
    the engine treats as independent added to its master's column times the multiplier
    (`MIMIC_COLUMNS_FOLDED`). Rows the adapter maps itself (e.g. a free flyer's, whose
    velocity is in another frame) it overwrites; a coordinate absent from
    ``engine_columns`` is left zero, so its absence shows as a disagreement."""
    columns = {name: i for i, name in enumerate(robot.velocity_names)}
    M = np.zeros((n_engine, robot.nv))
    for name, j in engine_columns.items():
        if name in robot.mimics:
            mimic = robot.mimics[name]
            M[j, columns[mimic.master]] += mimic.multiplier
        elif name in columns:
            M[j, columns[name]] = 1.0
    return M


def strip_geometry(urdf: str, tags: tuple[str, ...] = ("visual", "collision")) -> ET.Element:
    """The URDF's root element with each link's ``tags`` removed (`GEOMETRY_STRIPPED`)."""
    root = ET.fromstring(urdf)
    for link in root.iter("link"):
        for tag in tags:
            for element in link.findall(tag):
                link.remove(element)
    return root


# The joint types engines most often lack (every serial-chain and tree engine here but
# Pinocchio, MuJoCo and Drake); ball joints come from MJCF and SDFormat only.
PLANAR_AND_FLOATING = (JointType.PLANAR, JointType.FLOATING, JointType.BALL)


def require_joint_types(robot: Robot, engine: str, lacking: tuple[JointType, ...], why: str = "") -> None:
    """Raise `Unsupported` when ``robot`` has a joint of a type in ``lacking``; called
    first in `Engine.load`, before the engine is imported or reads anything."""
    found = sorted({j.type.value for j in robot.joints if j.type in lacking})
    if found:
        raise Unsupported(f"{' and '.join(found)} joints are not supported by {engine}" + (f" ({why})" if why else ""))


# The joint types of random models, in the order they are drawn from: URDF's.
RANDOM_JOINT_TYPES = (JointType.REVOLUTE, JointType.FIXED, JointType.PRISMATIC, JointType.CONTINUOUS,
                      JointType.PLANAR, JointType.FLOATING)
# Which of the types an engine may lack each format can hold (a URDF has no ball joint,
# MJCF and SDFormat no planar one): a note names only those its formats can bring.
_HELD_BY = {"urdf": {JointType.PLANAR, JointType.FLOATING}, "mjcf": {JointType.FLOATING, JointType.BALL},
            "sdf": {JointType.BALL}}


@dataclass(frozen=True)
class Support:
    """What an engine models, declared once (`Engine.support`); its load-time check
    (`check`), its note on a model that uses what it lacks (`notes`) and the options of
    the random models it is compared on (`random_models`) all follow from it.

    Attributes:
        lacks: joint types it does not model: a model with one is `Unsupported`.
        checked: whether fkref refuses them before the engine loads (`check`), or the
            engine's own loader does (its message, matched by a finding).
        why: appended to the `Unsupported` message (``"its loader makes them fixed"``).
        then: appended to the note, what the engine does with such joints.
        misreads: joint types it reads but gets wrong (each a recorded finding): left
            out of its random models, which test only what it reads right.
        missing_axes, non_unit_axes, mimic, mimic_chains, mimic_of_continuous,
        tiny_com_offsets, far_links: whether it reads these right (`fkref.testing.strategies.urdf_models`'
            options).
    """

    lacks: tuple[JointType, ...] = ()
    checked: bool = True
    why: str = ""
    then: str = ""
    misreads: tuple[JointType, ...] = ()
    missing_axes: bool = True
    non_unit_axes: bool = True
    mimic: bool = True
    mimic_chains: bool = True
    mimic_of_continuous: bool = True
    tiny_com_offsets: bool = True
    far_links: bool = True

    def random_models(self) -> dict[str, Any]:
        """`fkref.testing.strategies.urdf_models` options: only what it reads right."""
        options: dict[str, Any] = {
            "joint_types": tuple(t for t in RANDOM_JOINT_TYPES if t not in self.lacks and t not in self.misreads)}
        for flag in ("missing_axes", "non_unit_axes", "mimic", "mimic_chains", "mimic_of_continuous",
                     "tiny_com_offsets", "far_links"):
            if not getattr(self, flag):
                options[flag] = False
        return options

    def check(self, robot: Robot, engine: str) -> None:
        """`Unsupported` when ``robot`` has a joint type it lacks (and fkref checks them)."""
        if self.checked:
            require_joint_types(robot, engine, self.lacks, self.why)

    def notes(self, robot: Robot, formats: tuple[str, ...]) -> list[str]:
        """The note on a model with joints of a type it lacks, naming the types its
        ``formats`` can hold."""
        lacking = [j.name for j in robot.joints if j.type in self.lacks]
        if not lacking:
            return []
        kinds = [t.value for t in self.lacks if any(t in _HELD_BY.get(f, set()) for f in formats)]
        listed = kinds[0] if len(kinds) == 1 else ", ".join(kinds[:-1]) + " or " + kinds[-1]
        return [f"does not support {listed} joints ({names(lacking)}){self.then}"]


def ignored_mimics(robot: Robot) -> list[str]:
    """The note of an engine that reads mimic joints as ordinary joints."""
    mimics = sorted(robot.mimics)
    return [f"ignores the mimic on {names(mimics)} (the adapter drives them)"] if mimics else []


def compose_floating_base(
    robot: Robot, values: Mapping[str, np.ndarray], poses: dict[str, np.ndarray]
) -> dict[str, np.ndarray]:
    """``T_world_link = T_world_root @ T_root_link`` when ``robot`` has a floating base."""
    if not robot.floating_base:
        return poses
    v = values[robot.floating_base]
    T_world_root = make_transform(quat_wxyz_to_matrix(v[:, 3:7]), v[:, :3])
    return {name: T_world_root @ T for name, T in poses.items()}


# For engines without a floating base, the Jacobian's counterpart of FLOATING_BASE_COMPOSED.
FLOATING_BASE_JACOBIAN_COMPOSED = Adaptation(
    "floating_base_jacobian_composed",
    "floating base composed into the Jacobians by the adapter: joint columns turned into the world, base columns added",
)


def compose_floating_base_jacobians(
    robot: Robot,
    values: Mapping[str, np.ndarray],
    jacobians: dict[str, np.ndarray],
    positions: Mapping[str, np.ndarray],
) -> dict[str, np.ndarray]:
    """"world_aligned" Jacobians ``(B, 6, nv)`` in the root link's frame (floating-base
    columns zero) made the world's, when ``robot`` has a floating base: rows turned by
    the base rotation ``R``, and the base's columns ``[I, -[R x]_x; 0, I]`` added (its
    linear and angular velocity, both in world axes), ``x`` ``(B, 3)`` each link's
    origin in the root link's frame (``positions``, from the engine's own FK)."""
    if not robot.floating_base:
        return jacobians
    v = values[robot.floating_base]
    R = quat_wxyz_to_matrix(v[:, 3:7])
    base = robot.velocity_names.index(JOINT_KINDS[JointType.FLOATING].velocity_names(robot.floating_base)[0])
    eye = np.eye(3)
    out = {}
    for link, J in jacobians.items():
        J = np.concatenate([R @ J[:, :3], R @ J[:, 3:]], axis=1)
        r = np.einsum("bij,bj->bi", R, positions[link])
        skew = np.zeros(r.shape + (3,))
        skew[:, 0, 1], skew[:, 0, 2], skew[:, 1, 2] = -r[:, 2], r[:, 1], -r[:, 0]
        skew[:, 1, 0], skew[:, 2, 0], skew[:, 2, 1] = r[:, 2], -r[:, 1], r[:, 0]
        J[:, :3, base : base + 3] = eye
        J[:, :3, base + 3 : base + 6] = -skew
        J[:, 3:, base : base + 3] = 0.0
        J[:, 3:, base + 3 : base + 6] = eye
        out[link] = J
    return out


def names(items: list[str], limit: int = 4) -> str:
    """A few names for a note: ``"a, b, c, d and 3 more"``."""
    shown = ", ".join(items[:limit])
    return shown + (f" and {len(items) - limit} more" if len(items) > limit else "")


def mimic_chains(robot: Robot) -> list[str]:
    """Mimic joints whose master is itself a mimic joint (several engines fail there)."""
    joints = {j.name: j for j in robot.joints}
    return [n for n in sorted(robot.mimics) if joints[n].mimic.joint in robot.mimics]  # type: ignore[union-attr]


def one_line(message: object, limit: int = 300) -> str:
    """An engine's (often multi-line) error message condensed to one line."""
    text = " ".join(str(message).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


@dataclass
class EngineModel(abc.ABC):
    """A robot loaded into one engine.

    Attributes:
        robot: the fkref robot it was loaded from (its joint and link names are the keys).
        adaptations: every workaround applied, in order.
        missing_links: links the engine cannot provide, with the reason.
    """

    robot: Robot
    adaptations: list[Adaptation] = field(default_factory=list)
    missing_links: dict[str, str] = field(default_factory=dict)
    # The frames (`fkref.kinematics.jacobian.FRAMES`) in which the engine computes link Jacobians,
    # through its own API; empty when it computes none (`link_jacobians`).
    jacobian_frames: tuple[str, ...] = ()
    # What it computes of the centre of mass, a subset of `COM_ENTRIES` (`center_of_mass`).
    com_entries: tuple[str, ...] = ()
    # Why the engine computes a quantity it usually does not for this model, by quantity
    # ("jacobian", "com"): said in the result instead of "computes no Jacobian".
    not_computed: dict[str, str] = field(default_factory=dict)

    @abc.abstractmethod
    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        """Every provided link's pose, ``(B, 4, 4)`` float64, for ``B = batch_size`` poses.

        ``values`` is `fkref.Robot.joint_values` output: ``(B, nq)`` canonical values
        for every moving joint, mimic joints included (an adapter whose engine follows
        mimic relations itself must not use the mimic entries).
        """

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        """Every provided link's geometric Jacobian at its origin, ``(B, 6, nv)`` float64,
        in ``frame`` (one of `jacobian_frames`), as `fkref.Robot.jacobians` defines it:
        rows ``[linear; angular]``, columns in ``robot.velocity_names`` order (the adapter
        maps the engine's velocity coordinates, e.g. with `column_map`)."""
        raise NotImplementedError(f"{type(self).__name__} computes no Jacobian")

    def center_of_mass(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        """What the engine computes of the centre of mass, one entry per `com_entries`:
        ``"com"`` ``(B, 3)`` [m] in the frame of the link poses, ``"com_jacobian"``
        ``(B, 3, nv)`` (columns as in `link_jacobians`), from the model's inertials."""
        raise NotImplementedError(f"{type(self).__name__} computes no centre of mass")

    def fk(self, q: Configuration, batch_size: int | None = None) -> dict[str, np.ndarray]:
        """Convenience: canonical configuration in, link poses ``(B, 4, 4)`` out."""
        values, shape = self.robot.joint_values(q, batch_size)
        return self.link_poses(values, 1 if not shape else shape[0])


class Engine(abc.ABC):
    """One established FK engine. Subclasses live one per module in ``fkref/engines/``.

    Class attributes (the engine's facts):
        name: the engine's name in fkref (``--engines``, reports).
        distribution: the PyPI distribution whose version is the engine's version.
        module: the Python module the adapter imports (whether the engine is installed).
        imports: every module `load` imports, what starting the engine costs (the
            engine server, `fkref serve`, imports them ahead; default: ``module``).
        extra: fkref's optional dependency that installs it (``pip install fkref[EXTRA]``).
        formats: the model formats it loads (`fkref.readers.source.ModelSource.format`).
        tolerance: how far it may be from the reference and still agree, with why.
        findings: what it does differently from the specification, each with a model.
        findings_outside_corpus: the same, found and reproduced outside a corpus run
            (status "outside_corpus"; a test reproduces each).
        rules: what sets its known behaviours off in any model (`fkref.engines.rules`):
            ``check`` explains a disagreement of a user's model by them.
        support: what it models (`Support`): its load-time check, its note on what it
            lacks and its random models follow from it.
        driven: how it is driven, one line for the README's engine table.
        adapts: its adaptations in short, one line for the same table.
        jacobians: which link Jacobians it computes (frames, API) and how its velocity
            coordinates are mapped, one line for the README's quantities table; empty
            when it computes none (its models' `EngineModel.jacobian_frames` say which).
        center_of_mass: the same for the centre of mass (`EngineModel.com_entries`).
    """

    name: ClassVar[str]
    distribution: ClassVar[str]
    module: ClassVar[str]
    imports: ClassVar[tuple[str, ...]] = ()
    extra: ClassVar[str]
    formats: ClassVar[tuple[str, ...]] = ("urdf",)
    tolerance: ClassVar[Tolerance] = FLOAT64
    findings: ClassVar[tuple[Finding, ...]] = ()
    findings_outside_corpus: ClassVar[tuple[Finding, ...]] = ()
    rules: ClassVar[tuple[Rule, ...]] = ()
    support: ClassVar[Support] = Support()
    driven: ClassVar[str] = ""
    adapts: ClassVar[str] = ""
    jacobians: ClassVar[str] = ""
    center_of_mass: ClassVar[str] = ""

    @property
    def random_models(self) -> dict[str, Any]:
        """`fkref.testing.strategies.urdf_models` options for its random models (`support`)."""
        return self.support.random_models()

    def engine_imports(self) -> tuple[str, ...]:
        """The modules that starting this engine imports (`imports`, else `module`)."""
        return self.imports or (self.module,)

    def version(self) -> str:
        """The installed engine's version, from package metadata (no import)."""
        try:
            return importlib.metadata.version(self.distribution)
        except importlib.metadata.PackageNotFoundError:
            raise EngineUnavailable(self.why_unavailable() or f"{self.name}: no version") from None

    def why_unavailable(self) -> str | None:
        """None when the engine is installed, else why not (without importing it)."""
        try:
            found = importlib.util.find_spec(self.module) is not None
        except (ImportError, ValueError):
            found = False
        if not found:
            return f"{self.name} is not installed (pip install 'fkref[{self.extra}]')"
        return None

    def notes(self, robot: Robot) -> list[str]:
        """What this engine does differently with ``robot``, in plain words (read off
        the parsed model, no engine runs), for ``fkref check``: by default what its
        `support` lacks."""
        return self.support.notes(robot, self.formats)

    @abc.abstractmethod
    def load(self, robot: Robot, source: ModelSource) -> EngineModel:
        """Load ``robot`` (read from ``source``); raise `LoadFailed` or `Unsupported`."""
