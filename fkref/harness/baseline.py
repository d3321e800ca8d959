"""Compare a run with a baseline report: regressions and improvements.

A regression is a case that agreed (or loaded) in the baseline and now disagrees, fails
to load or crashes, or whose largest error grew by more than ``factor`` (errors below
`NOISE_FLOOR` count as the floor, so float64 rounding never looks like a regression).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

DEFAULT_FACTOR = 10.0
NOISE_FLOOR = 1e-12  # [m] and [rad]: float64 rounding on robot-sized models
_RANK = {"agree": 0, "disagree": 1, "unsupported": 2, "load_failed": 2, "crashed": 3, "invalid": 3}


@dataclass(frozen=True)
class Change:
    robot: str
    engine: str
    kind: str  # "regression" or "improvement"
    what: str

    def __str__(self) -> str:
        return f"{self.kind}: {self.engine} on {self.robot}: {self.what}"


def compare(baseline: dict[str, Any], current: dict[str, Any], factor: float = DEFAULT_FACTOR) -> list[Change]:
    old = {(r["robot"], r["engine"]): r for r in baseline["results"]}
    changes = []
    for r in current["results"]:
        key = (r["robot"], r["engine"])
        before = old.get(key)
        if before is None:
            continue
        a, b = before["status"], r["status"]
        if a != b:
            kind = "regression" if _RANK.get(b, 3) > _RANK.get(a, 3) else "improvement"
            changes.append(Change(*key, kind, f"{a} -> {b} ({r['reason'] or 'ok'})"))
            continue
        for quantity, unit in (("max_position_error", "m"), ("max_rotation_error", "rad")):
            x, y = before.get(quantity), r.get(quantity)
            if x is None or y is None:
                continue
            x, y = max(x, NOISE_FLOOR), max(y, NOISE_FLOOR)
            if y > factor * x:
                changes.append(Change(*key, "regression", f"{quantity} {x:.3g} -> {y:.3g} {unit} (more than {factor:g}x)"))
            elif x > factor * y:
                changes.append(Change(*key, "improvement", f"{quantity} {x:.3g} -> {y:.3g} {unit}"))
    return changes
