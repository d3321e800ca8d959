"""The canonical configuration: what every adapter translates to and from.

A configuration maps each independent joint's name (not fixed, not mimic) to its value,
in its type's coordinates (`fkref.model.joints` states them: an angle [rad], a displacement
[m], planar ``(x, y, theta)``, floating and the optional floating base
``(x, y, z, qw, qx, qy, qz)``, ball ``(qw, qx, qy, qz)``). Unbatched values have shapes
``()``, ``(3,)``, ``(4,)``, ``(7,)``; batched ``(B,)``, ``(B, 3)``, ``(B, 4)``, ``(B, 7)``.
A joint left out takes its coordinate's ``default`` (the joint's, MJCF's qpos0) or, without
one, its type's neutral value (0, or the identity pose); so does the neutral
configuration, and the first edge-case row. Neutral values, sampling and edge cases are
each type's entry in `fkref.model.joints.JOINT_KINDS`; this module applies them joint by joint.

The flat vector concatenates the joints' values in ``robot.joint_names`` order.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from fkref.errors import ConfigurationError, format_choices
from fkref.model.elements import JointType, Limits
from fkref.model.joints import (
    CONTINUOUS_RANGE,
    HUGE_LIMIT,
    LARGE_ANGLES,
    N_EDGE_CASES,
    UNBOUNDED_TRANSLATION,
    JointKind,
)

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


@dataclass(frozen=True)
class Coordinate:
    """One independent joint's coordinates: what the configuration holds for it.

    ``default``: the joint's value when a configuration leaves it out, ``nq`` numbers
    (`fkref.model.Joint.default`); None: the type's neutral value.
    """

    name: str
    type: JointType
    limits: Limits
    default: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        if self.default is not None:
            if not isinstance(self.default, (tuple, list)):
                raise ConfigurationError(
                    f"joint {self.name!r} ({self.type.value}): default {self.default!r} is not a tuple of {self.nq} numbers"
                )
            problem = self.kind.default_problem(tuple(self.default))
            if problem is not None:
                raise ConfigurationError(f"joint {self.name!r} ({self.type.value}): {problem}")
            object.__setattr__(self, "default", tuple(float(v) for v in self.default))  # hashable, as Joint's

    @property
    def kind(self) -> JointKind:
        return self.type.kind

    @property
    def nq(self) -> int:
        return self.type.nq


def _neutral_value(coord: Coordinate) -> np.ndarray:
    """``(nq,)``: the joint's default, or its type's neutral value."""
    return np.array(coord.kind.neutral if coord.default is None else coord.default, dtype=np.float64)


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
        kind = coord.kind
        value = as_real_array(raw, f"{robot}: joint {name!r}")
        shape = kind.shape
        if value.ndim not in (len(shape), len(shape) + 1) or value.shape[value.ndim - len(shape):] != shape:
            expected = "()" if not shape else f"({shape[0]},)"
            batched = "(B,)" if not shape else f"(B, {shape[0]})"
            raise ConfigurationError(
                f"{robot}: joint {name!r} ({coord.type.value}): value of shape {value.shape}, "
                f"expected {expected} or {batched}"
            )
        # One number (a pose at a time, the common loop) without numpy's reductions,
        # which cost microseconds a joint.
        finite = math.isfinite(value.item()) if value.size == 1 else bool(np.isfinite(value).all())
        if not finite:
            raise ConfigurationError(f"{robot}: joint {name!r}: value is not finite")
        if kind.checks_values:
            problem = kind.problem(value.reshape(-1, kind.nq))
            if problem is not None:
                raise ConfigurationError(f"{robot}: joint {name!r}: {problem}")
        if value.ndim == len(shape) + 1:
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
        given = values.get(coord.name)
        value = (_neutral_value(coord) if given is None else given).reshape(-1, coord.nq)
        # Batched values are (B, nq) already: np.broadcast_to costs microseconds a joint.
        full[coord.name] = value if value.shape[0] == B else np.broadcast_to(value, (B, coord.nq))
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
    """Every joint at its default, or at 0 (floating and ball joints at the identity);
    ``robot`` names it in errors."""
    batch_size = check_batch_size(batch_size, robot)
    q = {}
    for coord in coords:
        value = _neutral_value(coord)
        if coord.nq == 1:
            value = value[0]
        q[coord.name] = value if batch_size is None else np.broadcast_to(value, (batch_size,) + value.shape).copy()
    return q


def edge_cases(coords: tuple[Coordinate, ...]) -> dict[str, np.ndarray]:
    """A batch of edge-case poses: neutral, every joint at its lower limit, every joint
    at its upper limit, then continuous joints at each of `LARGE_ANGLES` (B = 5).

    "Lower" and "upper" are the ends of the joint's sampling window, `scalar_range`: the
    limits themselves when they are usable, min and max of inverted ones, and the
    window's ends on a side whose bound is beyond `HUGE_LIMIT` (a joint at 1e308 has no
    meaningful pose). Joints without any limit (continuous) stay at 0 in these rows;
    planar, floating and ball joints stay neutral in every row (`JointKind.edge_values`).
    A joint with a default takes it in the neutral row (its other rows are as without).
    """
    out = {}
    for c in coords:
        rows = c.kind.edge_values(c.limits)
        if c.default is not None:
            rows = rows.copy()
            rows[0] = _neutral_value(c).reshape(c.kind.shape)
        out[c.name] = rows
    return out


def scalar_range(coord: Coordinate) -> tuple[float, float]:
    """Where a one-coordinate joint is sampled: ``(lo, hi)``, always ``lo <= hi``, finite.

    Its limits when usable, else a window around 0 (`fkref.model.joints.sampling_window` has
    the rules). Raises `ConfigurationError` for a joint of several coordinates.
    """
    if coord.kind.window is None:
        raise ConfigurationError(
            f"joint {coord.name!r}: a {coord.type.value} joint has {coord.nq} coordinates, "
            "not one: it has no sampling window"
        )
    return coord.kind.window(coord.limits)


def random(
    coords: tuple[Coordinate, ...],
    rng: np.random.Generator | int | None = None,
    batch_size: int | None = None,
    robot: str = "fkref",
) -> dict[str, np.ndarray]:
    """Uniform within `scalar_range` (the limits, when usable); planar and floating
    joints over ``CONTINUOUS_RANGE`` and ``UNBOUNDED_TRANSLATION``; floating and ball
    rotations uniform over SO(3) (`JointKind.sample`). ``robot`` names the robot in errors."""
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
    for coord in coords:  # in order: each joint's draws follow the previous joint's
        value = coord.kind.sample(coord.limits, rng, n)
        q[coord.name] = value if batch_size is not None else value[0]
    return q


def to_vector(coords: tuple[Coordinate, ...], q: Configuration, robot: str) -> np.ndarray:
    """Flat vector ``(nq,)`` or ``(B, nq)`` in ``joint_names`` order (omitted: the default, or neutral)."""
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


def value_text(value: Any) -> str:
    """A joint's value as the command line's ``joint=value`` reads it (several numbers
    joined by commas): how reproducers and diffs print a pose."""
    return ",".join(repr(float(v)) for v in value) if isinstance(value, list) else repr(float(value))
