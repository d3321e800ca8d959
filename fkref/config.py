"""The canonical configuration: what every adapter translates to and from.

A configuration maps each independent joint's name (not fixed, not mimic) to its value:
- revolute, continuous: angle [rad]; prismatic: displacement [m] along the unit axis;
- planar: ``(x, y, theta)``: [m] along ``plane_basis(axis)``, then [rad] about the axis;
- floating (and the optional floating base): ``(x, y, z, qw, qx, qy, qz)``, [m] and a
  quaternion, scalar first (normalized before use; a zero quaternion is an error).
Unbatched values have shapes ``()``, ``(3,)``, ``(7,)``; batched ``(B,)``, ``(B, 3)``,
``(B, 7)``. A joint left out takes its neutral value (0, or the identity pose).

The flat vector concatenates the joints' values in ``robot.joint_names`` order.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .errors import ConfigurationError, format_choices
from .model import JointType, Limits

__all__ = [
    "Coordinate",
    "Configuration",
    "CONTINUOUS_RANGE",
    "UNBOUNDED_TRANSLATION",
    "normalize",
    "neutral",
    "random",
    "edge_cases",
    "scalar_range",
    "LARGE_ANGLES",
    "N_EDGE_CASES",
    "to_vector",
    "from_vector",
]

Configuration = Mapping[str, ArrayLike]

# Random configurations draw joints without finite limits from these ranges.
CONTINUOUS_RANGE = np.pi  # continuous joints, planar theta: uniform in [-pi, pi] rad
UNBOUNDED_TRANSLATION = 1.0  # planar x, y and floating x, y, z: uniform in [-1, 1] m


@dataclass(frozen=True)
class Coordinate:
    """One independent joint's coordinates: what the configuration holds for it."""

    name: str
    type: JointType
    limits: Limits

    @property
    def nq(self) -> int:
        return self.type.nq


def _neutral_value(coord: Coordinate) -> np.ndarray:
    if coord.type is JointType.FLOATING:
        return np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    return np.zeros(coord.nq)


def normalize(
    coords: tuple[Coordinate, ...], q: Configuration, robot: str, batch_size: int | None = None
) -> tuple[dict[str, np.ndarray], tuple[int, ...]]:
    """Check ``q`` against ``coords``; return values of shape ``(B, nq)`` and the batch shape.

    The batch shape is ``()`` when every value is unbatched and no ``batch_size`` is
    given, else ``(B,)``.
    """
    if not isinstance(q, Mapping):
        raise ConfigurationError(f"{robot}: a configuration is a mapping from joint name to value, got {type(q).__name__}")
    by_name = {c.name: c for c in coords}
    unknown = [name for name in q if name not in by_name]
    if unknown:
        raise ConfigurationError(
            f"{robot}: {unknown[0]!r} is not an independent joint "
            f"({format_choices(str(unknown[0]), by_name)}; fixed and mimic joints take no value)"
        )
    values: dict[str, np.ndarray] = {}
    batch: int | None = batch_size
    for name, raw in q.items():
        coord = by_name[name]
        try:
            value = np.asarray(raw, dtype=np.float64)
        except (TypeError, ValueError):
            raise ConfigurationError(f"{robot}: joint {name!r}: value is not numeric: {raw!r}") from None
        unbatched_ndim = 0 if coord.nq == 1 else 1
        if value.ndim not in (unbatched_ndim, unbatched_ndim + 1) or (coord.nq > 1 and value.shape[-1] != coord.nq):
            expected = "()" if coord.nq == 1 else f"({coord.nq},)"
            batched = "(B,)" if coord.nq == 1 else f"(B, {coord.nq})"
            raise ConfigurationError(
                f"{robot}: joint {name!r} ({coord.type.value}): value of shape {value.shape}, "
                f"expected {expected} or {batched}"
            )
        if not np.all(np.isfinite(value)):
            raise ConfigurationError(f"{robot}: joint {name!r}: value is not finite")
        if coord.type is JointType.FLOATING and np.any(np.linalg.norm(value[..., 3:], axis=-1) == 0.0):
            raise ConfigurationError(f"{robot}: joint {name!r}: quaternion (qw, qx, qy, qz) is zero")
        if value.ndim == unbatched_ndim + 1:
            if batch is not None and value.shape[0] != batch:
                raise ConfigurationError(
                    f"{robot}: joint {name!r}: batch of {value.shape[0]} values, expected {batch}"
                )
            batch = value.shape[0]
        values[name] = value
    batch_shape: tuple[int, ...] = () if batch is None else (batch,)
    B = 1 if batch is None else batch
    full = {}
    for coord in coords:
        value = values.get(coord.name)
        if value is None:
            value = _neutral_value(coord)
        full[coord.name] = np.broadcast_to(value.reshape(-1, coord.nq), (B, coord.nq))
    return full, batch_shape


def neutral(coords: tuple[Coordinate, ...], batch_size: int | None = None) -> dict[str, np.ndarray]:
    """Every joint at 0 (floating joints at the identity pose)."""
    q = {}
    for coord in coords:
        value = _neutral_value(coord)
        if coord.nq == 1:
            value = value[0]
        q[coord.name] = value if batch_size is None else np.broadcast_to(value, (batch_size,) + value.shape).copy()
    return q


# Continuous joints are also driven far beyond +-pi, where angle wrapping goes wrong.
LARGE_ANGLES = (10 * np.pi + 0.3, -1000.0)
N_EDGE_CASES = 3 + len(LARGE_ANGLES)  # neutral, lower limits, upper limits, large angles


def edge_cases(coords: tuple[Coordinate, ...]) -> dict[str, np.ndarray]:
    """A batch of edge-case poses: neutral, every joint at its lower limit, every joint
    at its upper limit, then continuous joints at each of `LARGE_ANGLES` (B = 5)."""
    rows: list[dict[str, np.ndarray]] = [neutral(coords)]
    for bound in ("lower", "upper"):
        row = neutral(coords)
        for c in coords:
            value = getattr(c.limits, bound)
            if value is not None and c.nq == 1:
                row[c.name] = np.array(value)
        rows.append(row)
    for angle in LARGE_ANGLES:
        row = neutral(coords)
        for c in coords:
            if c.type is JointType.CONTINUOUS:
                row[c.name] = np.array(angle)
        rows.append(row)
    return {c.name: np.stack([np.asarray(r[c.name], dtype=np.float64) for r in rows]) for c in coords}


def scalar_range(coord: Coordinate) -> tuple[float, float]:
    """Where a one-coordinate joint is sampled: its limits, or +-`CONTINUOUS_RANGE`."""
    lim = coord.limits
    if lim.lower is not None and lim.upper is not None:
        return lim.lower, lim.upper
    return -CONTINUOUS_RANGE, CONTINUOUS_RANGE


def random(
    coords: tuple[Coordinate, ...], rng: np.random.Generator | int | None = None, batch_size: int | None = None
) -> dict[str, np.ndarray]:
    """Uniform within limits; unlimited joints over ``CONTINUOUS_RANGE`` and
    ``UNBOUNDED_TRANSLATION``; floating rotations uniform over SO(3)."""
    rng = np.random.default_rng(rng)
    n = 1 if batch_size is None else batch_size
    q: dict[str, np.ndarray] = {}
    for coord in coords:
        if coord.type is JointType.FLOATING:
            quat = rng.normal(size=(n, 4))
            quat /= np.linalg.norm(quat, axis=-1, keepdims=True)
            value = np.concatenate([rng.uniform(-UNBOUNDED_TRANSLATION, UNBOUNDED_TRANSLATION, (n, 3)), quat], axis=-1)
        elif coord.type is JointType.PLANAR:
            value = np.column_stack(
                [
                    rng.uniform(-UNBOUNDED_TRANSLATION, UNBOUNDED_TRANSLATION, (n, 2)),
                    rng.uniform(-CONTINUOUS_RANGE, CONTINUOUS_RANGE, n),
                ]
            )
        else:
            value = rng.uniform(*scalar_range(coord), n)
        q[coord.name] = value if batch_size is not None else value[0]
    return q


def to_vector(coords: tuple[Coordinate, ...], q: Configuration, robot: str) -> np.ndarray:
    """Flat vector ``(nq,)`` or ``(B, nq)`` in ``joint_names`` order (omitted: neutral)."""
    full, batch_shape = normalize(coords, q, robot)
    if not coords:
        return np.zeros(batch_shape + (0,))
    flat = np.concatenate([full[c.name] for c in coords], axis=-1)
    return flat.reshape(batch_shape + (flat.shape[-1],))


def from_vector(coords: tuple[Coordinate, ...], vector: ArrayLike, robot: str) -> dict[str, np.ndarray]:
    """Inverse of `to_vector`."""
    v = np.asarray(vector, dtype=np.float64)
    nq = sum(c.nq for c in coords)
    if v.ndim not in (1, 2) or v.shape[-1] != nq:
        raise ConfigurationError(f"{robot}: configuration vector of shape {v.shape}, expected ({nq},) or (B, {nq})")
    q = {}
    start = 0
    for coord in coords:
        part = v[..., start : start + coord.nq]
        q[coord.name] = part[..., 0].copy() if coord.nq == 1 else part.copy()
        start += coord.nq
    return q
