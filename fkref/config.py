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
    "HUGE_LIMIT",
    "normalize",
    "check_batch_size",
    "as_real_array",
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
# A limit beyond this magnitude [rad or m] counts as no limit on its side. No robot
# turns 1e4 rad (1600 turns) or travels 1e4 m; larger bounds are exporters' stand-ins
# for "unlimited" (1e16, 3.4e38, 1.8e308). Sampling them would overflow the range
# (+-1e308) or put angles where float64 keeps no digits (ulp(1e16) = 2 rad), and every
# engine would "disagree". Below it, q keeps ulp <= 2e-12, well inside engine tolerances.
HUGE_LIMIT = 1e4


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
    batch_size = check_batch_size(batch_size, robot)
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
        value = as_real_array(raw, f"{robot}: joint {name!r}")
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
        # Zero test, not the norm: the norm of a tiny quaternion (1e-200) underflows to 0.
        if coord.type is JointType.FLOATING and np.any(np.all(value[..., 3:] == 0.0, axis=-1)):
            raise ConfigurationError(
                f"{robot}: joint {name!r}: quaternion (qw, qx, qy, qz) is zero: it has no rotation "
                "(the identity is 1, 0, 0, 0)"
            )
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


def check_batch_size(batch_size: object, robot: str) -> int | None:
    """``batch_size`` as an int (None stays None): a non-negative integer, numpy's too."""
    if batch_size is None:
        return None
    # bool is an int subclass, and True as a batch size is surely a mistake.
    if isinstance(batch_size, (bool, np.bool_)) or not isinstance(batch_size, (int, np.integer)):
        raise ConfigurationError(
            f"{robot}: batch_size must be an int (the number of poses) or None, "
            f"got {type(batch_size).__name__} {batch_size!r}"
        )
    if batch_size < 0:
        raise ConfigurationError(f"{robot}: batch_size {int(batch_size)} is negative: pass the number of poses (>= 0) or None")
    return int(batch_size)


def as_real_array(raw: object, where: str) -> np.ndarray:
    """``raw`` as a float64 array, or a `ConfigurationError` prefixed by ``where`` that
    says what to pass instead (np.asarray alone would raise TypeError, OverflowError or
    RuntimeError, or silently drop an imaginary part)."""
    if getattr(raw, "requires_grad", False) is True:  # a torch tensor in an autograd graph
        raise ConfigurationError(f"{where}: value is a tensor that requires grad: call .detach() on it first")
    try:
        value = np.asarray(raw)
    except (TypeError, ValueError, RuntimeError, OverflowError) as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        hint = "call .detach() on it first" if "grad" in reason else "pass a number or an array of numbers"
        raise ConfigurationError(f"{where}: value {_short(raw)} is not numeric ({reason}): {hint}") from None
    kind = value.dtype.kind
    if kind in "iuf":
        return value.astype(np.float64, copy=False)
    if kind == "c":
        raise ConfigurationError(f"{where}: value {_short(raw)} is complex: pass real numbers")
    if kind == "b":
        raise ConfigurationError(f"{where}: value {_short(raw)} is boolean: pass numbers")
    # Python ints beyond int64, Fractions, Decimals, or anything at all; numpy would
    # turn None into NaN.
    if kind == "O" and not any(v is None for v in value.flat):
        try:
            return value.astype(np.float64)
        except OverflowError:
            raise ConfigurationError(
                f"{where}: value {_short(raw)} is too large for a float64 (beyond 1.8e308): pass a smaller number"
            ) from None
        except (TypeError, ValueError):
            pass
    raise ConfigurationError(f"{where}: value {_short(raw)} is not numeric: pass a number or an array of numbers")


def _short(raw: object) -> str:
    text = " ".join(repr(raw).split())
    return text if len(text) <= 60 else text[:57] + "..."


def neutral(
    coords: tuple[Coordinate, ...], batch_size: int | None = None, robot: str = "fkref"
) -> dict[str, np.ndarray]:
    """Every joint at 0 (floating joints at the identity pose); ``robot`` names it in errors."""
    batch_size = check_batch_size(batch_size, robot)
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
    at its upper limit, then continuous joints at each of `LARGE_ANGLES` (B = 5).

    "Lower" and "upper" are the ends of the joint's sampling window, `scalar_range`: the
    limits themselves when they are usable, min and max of inverted ones, and the
    window's ends on a side whose bound is beyond `HUGE_LIMIT` (a joint at 1e308 has no
    meaningful pose). Joints without any limit (continuous) stay at 0 in these rows.
    """
    rows: list[dict[str, np.ndarray]] = [neutral(coords)]
    for end in (0, 1):
        row = neutral(coords)
        for c in coords:
            if c.nq == 1 and (c.limits.lower is not None or c.limits.upper is not None):
                row[c.name] = np.array(scalar_range(c)[end])
        rows.append(row)
    for angle in LARGE_ANGLES:
        row = neutral(coords)
        for c in coords:
            if c.type is JointType.CONTINUOUS:
                row[c.name] = np.array(angle)
        rows.append(row)
    return {c.name: np.stack([np.asarray(r[c.name], dtype=np.float64) for r in rows]) for c in coords}


def _usable(bound: float | None) -> bool:
    return bound is not None and abs(bound) <= HUGE_LIMIT  # False for NaN and inf too


def scalar_range(coord: Coordinate) -> tuple[float, float]:
    """Where a one-coordinate joint is sampled: ``(lo, hi)``, always ``lo <= hi``, finite.

    - Inverted limits (``lower > upper``, which lint warns about and keeps as written)
      are swapped first: the joint is sampled between their min and max.
    - Both limits within +-`HUGE_LIMIT`: the limits.
    - A bound that is missing, not finite or beyond `HUGE_LIMIT` counts as no bound on
      its side. The joint is then sampled in a window of half-width ``w``:
      `CONTINUOUS_RANGE` [rad] for revolute and continuous joints,
      `UNBOUNDED_TRANSLATION` [m] for prismatic ones. The window is centred on the
      allowed value nearest 0 and cut at the usable bound: no usable bound gives
      ``(-w, w)``; a lower bound ``L`` alone gives ``(max(L, -w), max(L, 0) + w)``;
      an upper bound ``U`` alone ``(min(U, 0) - w, min(U, w))``. So ``[0, 1e308]`` on a
      prismatic joint samples ``[0, 1]`` m, ``[-1e308, 1e308]`` on a revolute one
      ``[-pi, pi]``.
    - Both bounds beyond `HUGE_LIMIT`, on opposite sides or on the same side (say
      ``lower = 1e20, upper = 1e30``): neither is usable, so ``(-w, w)``, even though
      that lies outside a same-side range: every value there is too large to mean
      anything in float64, and limits do not enter FK, which such samples check all
      the same.
    """
    lim = coord.limits
    w = UNBOUNDED_TRANSLATION if coord.type is JointType.PRISMATIC else CONTINUOUS_RANGE
    lower, upper = lim.lower, lim.upper
    if lower is not None and upper is not None and lower > upper:
        lower, upper = upper, lower  # inverted: the same interval, then the rules below
    if _usable(lower) and _usable(upper):
        return lower, upper  # type: ignore[return-value]
    if _usable(lower):
        assert lower is not None
        return max(lower, -w), max(lower, 0.0) + w
    if _usable(upper):
        assert upper is not None
        return min(upper, 0.0) - w, min(upper, w)
    return -w, w


def random(
    coords: tuple[Coordinate, ...],
    rng: np.random.Generator | int | None = None,
    batch_size: int | None = None,
    robot: str = "fkref",
) -> dict[str, np.ndarray]:
    """Uniform within `scalar_range` (the limits, when usable); planar and floating
    joints over ``CONTINUOUS_RANGE`` and ``UNBOUNDED_TRANSLATION``; floating rotations
    uniform over SO(3). ``robot`` names the robot in errors."""
    batch_size = check_batch_size(batch_size, robot)
    try:
        rng = np.random.default_rng(rng)
    except (TypeError, ValueError) as exc:
        raise ConfigurationError(
            f"{robot}: rng {_short(rng)} is not a seed ({str(exc).splitlines()[0]}): "
            "pass a numpy Generator, a non-negative int seed or None"
        ) from None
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
    v = as_real_array(vector, f"{robot}: configuration vector")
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
