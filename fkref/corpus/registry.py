"""The corpus: every robot model fkref checks, one `RobotModel` entry each.

Sources:
- every URDF the installed example-robot-data package ships, found through the
  package's own file list (``importlib.metadata``), never a hard-coded path;
- every SDFormat file it ships (named ``sdf/<stem>``);
- the MJCF MuJoCo writes when it converts each of those URDFs (``mjcf/<robot>``,
  committed in ``fkref/corpus/models/mjcf_from_urdf/`` by `fkref.corpus.mjcf_conversion`);
- dm_control's suite models, when dm-control is installed (``dm_control/<stem>``);
- fkref's own edge-case models in ``fkref/corpus/models/`` (URDF ``*.urdf``, MJCF ``*.xml``,
  SDFormat ``*.sdf``), each opening with a comment that says what it exercises.
A file fkref rejects stays in the registry, marked ``invalid`` with the reason.
"""

from __future__ import annotations

import importlib.metadata
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from fkref.errors import FkrefError, UnknownNameError, format_choices
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource, read_source
from fkref.robot import Robot

__all__ = ["RobotModel", "Case", "registry", "get", "select", "EDGE_CASES_DIR", "FLOATING_BASE_VARIANTS",
           "FLOATING_BASE_SUFFIX"]

EDGE_CASES_DIR = Path(__file__).parent / "models"
# Robots also checked with a floating base (the root on a free joint): legged robots and
# arms as users float them, and the edge cases whose findings a free root could change.
FLOATING_BASE_VARIANTS = (
    "a1", "anymal-anymal_b_simple", "solo12", "talos_reduced", "panda", "ur5_robot",
    "edge/axes", "edge/floating_inside", "edge/joint_types", "edge/mimic_chain", "edge/planar_tilted",
)
FLOATING_BASE_SUFFIX = "+floating_base"  # a case name's suffix when the robot floats
_ERD = "example-robot-data"
_EDGE_SUFFIXES = (".urdf", ".xml", ".sdf")  # URDF, MJCF, SDFormat
# Links and joints beyond which a model counts as deep or wide, for the features list.
_DEEP_LINKS = 100
_WIDE_CHILDREN = 10


@dataclass(frozen=True)
class RobotModel:
    """One registered model.

    Attributes:
        name: unique id, used in test ids and reports.
        path: the model file.
        source: where it comes from, with the version ("example-robot-data 6.0.0").
        license: the license where known.
        description: what the model is, or for edge cases what it exercises.
        dof: size of the configuration vector (``Robot.nq``), None if invalid.
        joint_types: joint types it uses.
        features: what else it exercises (mimic, non_unit_axis, deep, ...).
        invalid: why fkref rejects the file, or None; it names the file as
            ``example-robot-data:robots/...`` or ``fkref/corpus/models/...``, not a local path.
    """

    name: str
    path: Path
    source: str
    license: str | None
    description: str
    dof: int | None
    joint_types: tuple[str, ...]
    features: tuple[str, ...]
    invalid: str | None = None
    format: str = "urdf"  # `fkref.readers.formats.FORMATS`

    @property
    def floating_base_variant(self) -> bool:
        """Whether the corpus also checks this robot with a floating base."""
        return self.name in FLOATING_BASE_VARIANTS and self.invalid is None

    @property
    def model_source(self) -> ModelSource:
        """The model's bytes, read once, with its format and a portable name."""
        return read_source(self.path, self.format)

    @property
    def urdf(self) -> str:
        """The model's text as every engine reads it (decoded by its XML declaration)."""
        return read_source(self.path, self.format).text

    def load(self) -> Robot:
        return self.model_source.load()


def _features(path: Path, robot: Robot) -> tuple[tuple[str, ...], tuple[str, ...]]:
    types = sorted({j.type.value for j in robot.joints})
    features = set()
    if robot.mimics:
        features.add("mimic")
    if any(j.mimic is not None and j.type is JointType.FIXED for j in robot.joints):
        features.add("mimic_on_fixed")
    root = ET.parse(path).getroot()
    for element in root.findall("joint") if root.tag == "robot" else ():  # not iter(): <transmission> has <joint>s too
        if element.get("type") in ("fixed", "floating"):
            continue
        axis = element.find("axis")
        if axis is None:
            features.add("missing_axis")
        else:
            values = [float(v) for v in (axis.get("xyz") or "").split()]
            if len(values) == 3 and abs(sum(v * v for v in values) - 1.0) > 1e-9:
                features.add("non_unit_axis")
    for joint in robot.joints:
        if abs(abs(joint.origin.rpy[1]) - 1.5707963267948966) < 1e-9:
            features.add("gimbal_lock_origin")
        lim = joint.limits
        if joint.type is JointType.PRISMATIC and lim.upper is not None and lim.upper - lim.lower > 10:  # type: ignore[operator]
            features.add("large_travel")
    if not robot.joint_names:
        features.add("no_moving_joint")
    if len(robot.links) > _DEEP_LINKS:
        features.add("deep")
    if sum(j.parent == robot.root_link for j in robot.joints) > _WIDE_CHILDREN:
        features.add("wide")
    if {j.name for j in robot.joints} & {link.name for link in robot.links}:
        features.add("shared_names")
    if any(j.type is JointType.FIXED for j in robot.joints):
        features.add("fixed")
    return tuple(types), tuple(sorted(features))


def _entry(name: str, path: Path, source: str, license: str | None, description: str, label: str) -> RobotModel:
    model = read_source(path)
    fmt = model.format
    try:  # messages name the file portably
        robot = ModelSource(model.data, label, fmt, model.path).load()
    except FkrefError as exc:
        return RobotModel(name, path, source, license, description, None, (), (), invalid=str(exc), format=fmt)
    types, features = _features(path, robot)
    return RobotModel(name, path, source, license, description, robot.nq, types, features, format=fmt)


def _leading_comment(path: Path) -> str:
    match = re.search(r"<!--(.*?)-->", path.read_text(encoding="utf-8"), re.S)
    return " ".join(match.group(1).split()) if match else ""


def _example_robot_data() -> list[RobotModel]:
    try:
        dist = importlib.metadata.distribution(_ERD)
    except importlib.metadata.PackageNotFoundError:
        return []
    files = sorted(str(f) for f in dist.files or () if str(f).endswith(".urdf"))
    sdf_files = sorted(str(f) for f in dist.files or () if str(f).endswith(".sdf"))
    stems = [Path(f).stem for f in files]
    source = f"{_ERD} {dist.version}"
    license = (dist.metadata["License"] if "License" in dist.metadata else None) or "BSD-3-Clause"
    entries = []
    for file, stem in zip(files, stems):
        parts = Path(file).parts
        package = next((p for p in parts if p.endswith(("_description", "_data"))), parts[-3])
        name = stem if stems.count(stem) == 1 else f"{stem}-{package.removesuffix('_description')}"
        path = Path(str(dist.locate_file(file)))
        label = f"{_ERD}:{file.split('share/example-robot-data/', 1)[-1]}"
        entries.append(_entry(name, path, source, f"{license} (package; upstream models vary)", f"{package}/{Path(file).name}", label))
    for file in sdf_files:
        parts = Path(file).parts
        package = next((p for p in parts if p.endswith(("_description", "_data"))), parts[-3])
        label = f"{_ERD}:{file.split('share/example-robot-data/', 1)[-1]}"
        entries.append(_entry(f"sdf/{Path(file).stem}", Path(str(dist.locate_file(file))), source,
                              f"{license} (package; upstream models vary)", f"{package}/{Path(file).name}", label))
    return entries


def _mujoco_conversions() -> list[RobotModel]:
    entries = []
    for path in sorted((EDGE_CASES_DIR / "mjcf_from_urdf").glob("*.xml")):
        comment = _leading_comment(path)  # "<robot>: MuJoCo X's conversion of example-robot-data Y <file> (...)"
        match = re.search(r"MuJoCo (\S+)'s conversion of example-robot-data (\S+)", comment)
        source = f"MuJoCo {match.group(1)} conversion of example-robot-data {match.group(2)}" if match else "MuJoCo conversion"
        entries.append(_entry(f"mjcf/{path.stem}", path, source, "BSD-3-Clause (example-robot-data; upstream models vary)",
                              comment.split(": ", 1)[-1], f"fkref/corpus/models/mjcf_from_urdf/{path.name}"))
    return entries


def _dm_control() -> list[RobotModel]:
    try:
        dist = importlib.metadata.distribution("dm-control")
    except importlib.metadata.PackageNotFoundError:
        return []
    files = sorted(str(f) for f in dist.files or () if re.fullmatch(r"dm_control/suite/[^/]+\.xml", str(f)))
    return [_entry(f"dm_control/{Path(f).stem}", Path(str(dist.locate_file(f))), f"dm_control {dist.version}", "Apache-2.0",
                   f"dm_control suite: {Path(f).name}", f"dm-control:{f}") for f in files]


def _edge_cases() -> list[RobotModel]:
    return [
        _entry(f"edge/{path.stem}", path, "fkref edge cases", "BSD-3-Clause", _leading_comment(path), f"fkref/corpus/models/{path.name}")
        for path in sorted(p for p in EDGE_CASES_DIR.iterdir() if p.suffix in _EDGE_SUFFIXES)
    ]


@cache
def registry() -> tuple[RobotModel, ...]:
    """Every registered model, sorted by name."""
    models = _example_robot_data() + _mujoco_conversions() + _dm_control() + _edge_cases()
    return tuple(sorted(models, key=lambda m: m.name))


def get(name: str) -> RobotModel:
    """The model called ``name``; raises `UnknownNameError` listing close names."""
    for model in registry():
        if model.name == name:
            return model
    raise UnknownNameError(f"no robot {name!r} in the registry ({format_choices(name, [m.name for m in registry()])})")


@dataclass(frozen=True)
class Case:
    """One robot x engine x floating-base variant: what the corpus runs and the test
    suite parametrizes over (one test id each; the list: `fkref.harness.cases`)."""

    model: RobotModel
    engine: str
    floating_base: bool = False

    @property
    def name(self) -> str:
        """The case's robot name in reports: the registry name, plus the floating-base suffix."""
        return self.model.name + (FLOATING_BASE_SUFFIX if self.floating_base else "")

    @property
    def id(self) -> str:
        return f"{self.name}-{self.engine}"


def select(pattern: str | None = None, *, valid_only: bool = False) -> tuple[RobotModel, ...]:
    """Models whose name contains ``pattern`` (all when None)."""
    return tuple(
        m for m in registry() if (pattern is None or pattern in m.name) and (m.invalid is None or not valid_only)
    )
