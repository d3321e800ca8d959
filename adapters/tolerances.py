"""How far each engine may be from the reference and still agree: one place, with reasons."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Tolerance", "TOLERANCES", "tolerance_for"]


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
# real convention error (those are millimetres and milliradians or worse).
_FLOAT64 = Tolerance(1e-9, 1e-9, "float64 throughout: agrees to ~1e-15, 1e-9 leaves margin for long chains")

TOLERANCES: dict[str, Tolerance] = {
    "pinocchio": _FLOAT64,
    "mujoco": _FLOAT64,
    "yourdfpy": _FLOAT64,
    # Its joint origins are built in float32 at parse time (even after .to(float64)):
    # measured up to 3e-7 m and 5e-7 rad on example-robot-data; float32 epsilon is 1.2e-7.
    # A float32 rotation (e.g. sin(pi) = -8.7e-8) moves a point 115 m away by 1e-5 m, so
    # the position bound also grows with distance: 1e-6 m per m, 8 float32 epsilons.
    "pytorch-kinematics": Tolerance(
        1e-5, 1e-5, "joint origins built in float32 (eps 1.2e-7): measured up to 5e-7", position_relative=1e-6
    ),
}


def tolerance_for(engine: str) -> Tolerance:
    return TOLERANCES.get(engine, _FLOAT64)
