"""One exception hierarchy for everything fkref rejects.

Catch `FkrefError` to handle any bad input; the subclasses say which kind.
Every message is one line naming the source (file), the element and the problem.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable

__all__ = [
    "FkrefError",
    "ModelError",
    "URDFError",
    "MJCFError",
    "SDFError",
    "URDFSyntaxError",
    "URDFStructureError",
    "XacroError",
    "ConfigurationError",
    "UnknownNameError",
    "NonFiniteError",
    "LintError",
    "format_choices",
]


class FkrefError(Exception):
    """Root of every error fkref raises on bad input."""


class ModelError(FkrefError):
    """A model file or text, of any format, that fkref cannot accept."""


class URDFError(ModelError):
    """A URDF file or text that fkref cannot accept (also: a file that cannot be read)."""


class MJCFError(ModelError):
    """An MJCF (MuJoCo XML) file that fkref's MJCF reader cannot accept."""


class SDFError(ModelError):
    """An SDFormat file that fkref's SDFormat reader cannot accept."""


class URDFSyntaxError(URDFError):
    """Not XML, or an element or attribute that does not follow the URDF specification."""


class URDFStructureError(URDFError):
    """Well-formed elements that do not make one kinematic tree (cycles, roots, names)."""


class XacroError(URDFError):
    """A xacro file the xacro processor cannot expand (undefined property or macro, bad
    include, unknown ``$(find pkg)``, ...), or xacro itself missing."""


class ConfigurationError(FkrefError):
    """A joint configuration that does not fit the robot (names, shapes, values)."""


class NonFiniteError(FkrefError):
    """A model of finite numbers whose FK overflows (NaN or inf) on some pose: FK is
    undefined there, so fkref rejects the model; the message names where it first overflows."""


class LintError(URDFError):
    """A specification violation that leaves FK defined (see `fkref.readers.lint`), raised under ``--strict``."""


class UnknownNameError(FkrefError, KeyError):
    """A link or joint name the robot does not have."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


def format_choices(name: str, choices: Iterable[str], limit: int = 8) -> str:
    """Name the closest existing names (or the first few), for 'did you mean' messages."""
    choices = list(choices)
    if not choices:
        return "there are none"
    close = difflib.get_close_matches(name, choices, n=3)
    shown = close or choices[:limit]
    text = ", ".join(repr(c) for c in shown)
    more = len(choices) - len(shown)
    prefix = "closest: " if close else "existing: "
    return prefix + text + (f" (and {more} more)" if more > 0 else "")
