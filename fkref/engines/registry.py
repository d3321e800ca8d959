"""The engine registry: every engine registered as an entry point, found without importing it.

    from fkref.engines.registry import get_engine
    engine = get_engine("pinocchio")          # the adapter; imports no engine yet
    model = engine.load(robot, source)         # imports the engine; LoadFailed / Unsupported
    poses = model.fk(q)                        # {link: (B, 4, 4)}

Engines are registered as entry points of the group ``fkref.engines`` (name =
"module:Class"): fkref's own in its pyproject.toml, a third party's in theirs, so an
engine is one module plus one line. `ENGINES` maps each registered name to its
(module, class), read from package metadata without importing anything; tests may add
entries to it.
"""

from __future__ import annotations

import importlib
import importlib.metadata

from fkref.engines.base import (
    Adaptation,
    Engine,
    EngineError,
    EngineModel,
    EngineUnavailable,
    LoadFailed,
    Unsupported,
    one_line,
)

__all__ = [
    "ENGINES",
    "ENTRY_POINT_GROUP",
    "Adaptation",
    "Engine",
    "EngineError",
    "EngineModel",
    "EngineUnavailable",
    "LoadFailed",
    "Unsupported",
    "available_engines",
    "get_engine",
]

ENTRY_POINT_GROUP = "fkref.engines"


def _registered() -> dict[str, tuple[str, str]]:
    """Engine name -> (module, class) of every ``fkref.engines`` entry point, by name."""
    found: dict[str, tuple[str, str]] = {}
    for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        module, _, attr = ep.value.partition(":")
        found.setdefault(ep.name, (module.strip(), attr.strip()))
    return dict(sorted(found.items()))


ENGINES: dict[str, tuple[str, str]] = _registered()


def get_engine(name: str) -> Engine:
    """The adapter for engine ``name`` (its engine is imported only by `Engine.load`);
    `EngineUnavailable` for an unknown name or an adapter that cannot be imported."""
    if name not in ENGINES:
        known = ", ".join(ENGINES) or "none: is fkref installed (pip install -e .)?"
        raise EngineUnavailable(f"unknown engine {name!r} (known: {known})")
    module_name, class_name = ENGINES[name]
    try:
        module = importlib.import_module(module_name)
        return getattr(module, class_name)()
    except Exception as exc:  # noqa: BLE001 - ImportError, or an adapter failing at import
        raise EngineUnavailable(f"{name} is not available: {one_line(exc)}") from None


def available_engines() -> dict[str, Engine | str]:
    """Every registered engine: its adapter when installed, or why it is unavailable."""
    out: dict[str, Engine | str] = {}
    for name in ENGINES:
        try:
            engine = get_engine(name)
        except EngineUnavailable as exc:
            out[name] = str(exc)
            continue
        out[name] = engine.why_unavailable() or engine
    return out
