"""fkref: a from-scratch reference forward kinematics for cross-checking robot engines.

    import fkref
    robot = fkref.load_urdf("robot.urdf")
    poses = robot.fk({"shoulder_pan_joint": 0.3})
    poses["tool0"]          # (4, 4) float64, in the root link's frame
"""

from .config import CONTINUOUS_RANGE, UNBOUNDED_TRANSLATION, Configuration, Coordinate
from .constraints import JointResidual
from .errors import (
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
from .frames import LinkPoses
from .lint import LintWarning
from .metrics import position_error, rotation_error
from .mjcf import load_mjcf, parse_mjcf
from .model import Joint, JointType, Limits, Link, Mimic, Origin
from .robot import DEFAULT_FLOATING_BASE, Robot
from .sdf import load_sdf, parse_sdf
from .source import ModelSource, read_source
from .urdf import load_urdf, parse_urdf

__version__ = "0.1.0"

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
