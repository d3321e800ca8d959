"""Shrink a disagreement to a minimal configuration: fewest joints away from neutral.

A greedy pass first resets, one by one, every joint of the worst pose that the
disagreement does not need; if more than one joint is left, Hypothesis searches
configurations where each joint is neutral, at its worst-pose value, or uniform in its
limits, shrinking towards neutral, and the greedy pass runs again on what it finds.
The result still disagrees, by construction.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np
from hypothesis import HealthCheck, find, settings
from hypothesis import strategies as st
from hypothesis.errors import NoSuchExample

from fkref.robot import Robot

if TYPE_CHECKING:
    from fkref.engines.compare import LinkError
    from fkref.engines.tolerances import Tolerance
from fkref.testing.strategies import joint_values

_SETTINGS = settings(
    max_examples=300, database=None, derandomize=True, deadline=None,
    suppress_health_check=list(HealthCheck),
)


def _is_neutral(value: Any, neutral: Any) -> bool:
    return bool(np.allclose(np.asarray(value, dtype=float), np.asarray(neutral, dtype=float), atol=0.0, rtol=0.0))


# One pose in (a batch of 1), each entry's error and the entries the engine left out.
Errors = Callable[[dict[str, np.ndarray]], tuple[Mapping[str, "LinkError"], list[str]]]


def minimal_reproducer(
    robot: Robot, compare: Errors, tol: Tolerance, worst: Mapping[str, Any]
) -> dict[str, Any] | None:
    """A minimal configuration on which the engine still disagrees with ``robot``
    (``compare`` measures one pose of the case's quantity), or None."""
    neutral = {name: np.asarray(v).tolist() for name, v in robot.neutral_configuration().items()}

    def failure(q: Mapping[str, Any]) -> tuple[str, float, float] | None:
        batch = {name: np.asarray([v], dtype=float) for name, v in q.items()}
        errors, absent = compare(batch)
        if absent:  # an entry the engine does not provide disagrees on every pose
            return absent[0], float("nan"), float("nan")
        ratios = {link: float(e.ratio(tol)[0]) for link, e in errors.items()}
        link = max(ratios, key=ratios.__getitem__, default=None)
        if link is None or ratios[link] <= 1.0:
            return None
        return link, float(errors[link].position[0]), float(errors[link].rotation[0])

    if failure(worst) is None:  # not reproducible on its own (e.g. engine state): no reproducer
        return None

    def moved(q: Mapping[str, Any]) -> list[str]:
        return [name for name in robot.joint_names if not _is_neutral(q[name], neutral[name])]

    def greedy(q: Mapping[str, Any]) -> dict[str, Any]:
        q = {name: (list(v) if isinstance(v, tuple) else v) for name, v in q.items()}
        for name in moved(q):  # reset whatever the disagreement does not need
            trial = {**q, name: neutral[name]}
            if failure(trial) is not None:
                q = trial
        return q

    q = greedy(worst)
    if len(moved(q)) > 1:  # one joint is already the fewest; otherwise search for fewer
        strategy = st.fixed_dictionaries(
            {
                c.name: st.one_of(st.just(neutral[c.name]), st.just(worst[c.name]), joint_values(c, "uniform"))
                for c in robot.coordinates
            }
        )
        try:
            found = greedy(find(strategy, lambda q: failure(q) is not None, settings=_SETTINGS))
            if len(moved(found)) < len(moved(q)):
                q = found
        except NoSuchExample:
            pass
    link, pos, rot = failure(q)  # type: ignore[misc]
    joints = moved(q)
    return {
        "configuration": {name: q[name] for name in joints},
        "joints_moved": joints,
        "link": link,
        "position_error": pos,
        "rotation_error": rot,
        "note": "joints not listed are at their neutral value",
    }
