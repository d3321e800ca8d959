"""In plain words, what each engine does differently with a given model.

Each engine's adapter says it (`fkref.engines.base.Engine.notes`), read off the parsed
model (no engine runs, no second parser) from the behaviours recorded in its findings
and the adaptations it applies, so ``fkref check`` can warn about what an engine
*would* do even where the adapter works around it.
"""

from __future__ import annotations

from collections.abc import Iterable

from fkref.robot import Robot

__all__ = ["engine_notes"]


def engine_notes(robot: Robot, engines: Iterable[str]) -> dict[str, list[str]]:
    """Engine name -> sentences about this model, for each of ``engines``."""
    from fkref.engines import registry

    return {name: registry.get_engine(name).notes(robot) for name in engines}
