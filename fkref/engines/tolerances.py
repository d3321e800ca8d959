"""How far an engine may be from the reference and still agree: the `Tolerance` record."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Tolerance", "FLOAT64"]


@dataclass(frozen=True)
class Tolerance:
    """A link agrees when its position error is at most ``position + position_relative
    * |p|`` (``|p|`` the reference position's distance from the frame's origin, [m]) and
    its rotation error at most ``rotation`` [rad]."""

    position: float  # [m]
    rotation: float  # [rad]
    reason: str
    position_relative: float = 0.0  # [m/m]: rounding of a rotation, times the lever arm


# float64 end to end: measured agreement is ~1e-15 (3e-15 on a 240-joint chain); 1e-9
# leaves six orders of margin for long chains and large coordinates, yet catches any
# real convention error (those are millimetres and milliradians or worse). An engine's
# own tolerance is `Engine.tolerance` in its adapter, with its reason; this is the default.
FLOAT64 = Tolerance(1e-9, 1e-9, "float64 throughout: agrees to ~1e-15, 1e-9 leaves margin for long chains")
