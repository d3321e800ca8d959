"""fkref: a from-scratch reference forward kinematics for cross-checking robot engines.

    import fkref
    robot = fkref.load_urdf("robot.urdf")
    poses = robot.fk({"shoulder_pan_joint": 0.3})
    poses["tool0"]          # (4, 4) float64, in the root link's frame
"""

from fkref.errors import (
    ConfigurationError,
    FkrefError,
    LintError,
    MJCFError,
    ModelError,
    NonFiniteError,
    SDFError,
    UnknownNameError,
    URDFError,
    URDFStructureError,
    URDFSyntaxError,
    XacroError,
)
from fkref.kinematics.constraints import JointResidual
from fkref.kinematics.frames import LinkPoses
from fkref.kinematics.metrics import position_error, rotation_error
from fkref.model.config import CONTINUOUS_RANGE, UNBOUNDED_TRANSLATION, Configuration, Coordinate
from fkref.model.elements import Joint, JointType, Limits, Link, Mimic, Origin
from fkref.readers.lint import LintWarning
from fkref.readers.mjcf.reader import parse_mjcf
from fkref.readers.sdf.reader import parse_sdf
from fkref.readers.source import ModelSource, load_mjcf, load_sdf, load_urdf, read_source
from fkref.readers.urdf.reader import parse_urdf
from fkref.robot import DEFAULT_FLOATING_BASE, Robot
from fkref.version import __version__

__all__ = [
    "CONTINUOUS_RANGE",
    "UNBOUNDED_TRANSLATION",
    "DEFAULT_FLOATING_BASE",
    "Configuration",
    "Coordinate",
    "ConfigurationError",
    "FkrefError",
    "Joint",
    "JointResidual",
    "JointType",
    "Limits",
    "Link",
    "LinkPoses",
    "LintError",
    "LintWarning",
    "MJCFError",
    "ModelError",
    "ModelSource",
    "NonFiniteError",
    "Mimic",
    "Origin",
    "Robot",
    "SDFError",
    "UnknownNameError",
    "URDFError",
    "URDFStructureError",
    "URDFSyntaxError",
    "XacroError",
    "load_urdf",
    "load_mjcf",
    "parse_mjcf",
    "load_sdf",
    "parse_sdf",
    "read_source",
    "parse_urdf",
    "position_error",
    "rotation_error",
    "__version__",
]
