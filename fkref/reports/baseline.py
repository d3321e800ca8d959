"""Compare a run with a baseline report: regressions and improvements.

A regression is a case that agreed (or loaded) in the baseline and now disagrees, fails
to load or crashes, or whose largest error grew by more than ``factor`` (errors below
`NOISE_FLOOR` count as the floor, so float64 rounding never looks like a regression),
or became NaN or infinite where it was finite. Errors may be null (not computed) or,
in a loaded report, null with a ``_nonfinite`` flag; both are handled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fkref.harness.schema import Report
from fkref.reports.document import number

DEFAULT_FACTOR = 10.0
NOISE_FLOOR = 1e-12  # [m] and [rad]: float64 rounding on robot-sized models
_RANK = {"agree": 0, "disagree": 1, "unsupported": 2, "load_failed": 2, "crashed": 3, "invalid": 3, "fkref_error": 3}


@dataclass(frozen=True)
class Change:
    robot: str
    engine: str
    quantity: str  # "fk", "jacobian", "com"
    kind: str  # "regression" or "improvement"
    what: str

    def __str__(self) -> str:
        what = "" if self.quantity == "fk" else f" ({self.quantity})"
        return f"{self.kind}: {self.engine} on {self.robot}{what}: {self.what}"


def _show(x: float) -> str:
    return f"{x:.3g}" if math.isfinite(x) else ("nan" if math.isnan(x) else ("inf" if x > 0 else "-inf"))


def _error_change(quantity: str, unit: str, x: float, y: float, factor: float) -> tuple[str, str] | None:
    """(kind, what) for an error that went from ``x`` to ``y``, or None."""
    if not math.isfinite(x) or not math.isfinite(y):
        if math.isfinite(x):
            return "regression", f"{quantity} {_show(x)} -> {_show(y)} {unit} (no longer finite)"
        if math.isfinite(y):
            return "improvement", f"{quantity} {_show(x)} -> {_show(y)} {unit} (finite again)"
        return None  # not finite in both
    x, y = max(x, NOISE_FLOOR), max(y, NOISE_FLOOR)
    if y > factor * x:
        return "regression", f"{quantity} {_show(x)} -> {_show(y)} {unit} (more than {factor:g}x)"
    if x > factor * y:
        return "improvement", f"{quantity} {_show(x)} -> {_show(y)} {unit}"
    return None


def compare(baseline: Report, current: Report, factor: float = DEFAULT_FACTOR) -> list[Change]:
    old = {(r["robot"], r["engine"], r.get("quantity", "fk")): r for r in baseline["results"]}
    changes = []
    for r in current["results"]:
        key = (r["robot"], r["engine"], r.get("quantity", "fk"))
        before = old.get(key)
        if before is None:
            continue
        a, b = before["status"], r["status"]
        if a != b:
            kind = "regression" if _RANK.get(b, 3) > _RANK.get(a, 3) else "improvement"
            changes.append(Change(*key, kind, f"{a} -> {b} ({' '.join(str(r.get('reason') or 'ok').split())})"))
            continue
        for quantity, unit in (("max_position_error", "m"), ("max_rotation_error", "rad")):
            x, y = number(before, quantity), number(r, quantity)
            if x is None or y is None:
                continue
            change = _error_change(quantity, unit, x, y, factor)
            if change is not None:
                changes.append(Change(*key, *change))
    return changes
