"""Engine adapters: one module per engine, all behind `adapters.base.Engine`.

    from adapters import get_engine
    engine = get_engine("pinocchio")         # raises EngineUnavailable if not installed
    model = engine.load(robot, urdf_text)     # raises LoadFailed / Unsupported
    poses = model.fk(q)                       # {link: (B, 4, 4)}

Each engine module imports its engine at the top, so a missing engine breaks only its
own module; `get_engine` turns that into `EngineUnavailable`.
"""

from __future__ import annotations

import importlib

from .base import Adaptation, Engine, EngineError, EngineModel, EngineUnavailable, LoadFailed, Unsupported, one_line

__all__ = [
    "ENGINES",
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

# Engine name -> (module, class). A fifth engine is a module here and a line below.
ENGINES: dict[str, tuple[str, str]] = {
    "pinocchio": ("adapters.pinocchio", "PinocchioEngine"),
    "mujoco": ("adapters.mujoco", "MujocoEngine"),
    "pytorch-kinematics": ("adapters.pytorch_kinematics", "PytorchKinematicsEngine"),
    "yourdfpy": ("adapters.yourdfpy", "YourdfpyEngine"),
}


def get_engine(name: str) -> Engine:
    """The adapter for engine ``name``; `EngineUnavailable` if it cannot be imported."""
    if name not in ENGINES:
        raise EngineUnavailable(f"unknown engine {name!r} (known: {', '.join(ENGINES)})")
    module_name, class_name = ENGINES[name]
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # noqa: BLE001 - ImportError, or an engine failing at import
        raise EngineUnavailable(f"{name} is not available: {one_line(exc)}") from None
    return getattr(module, class_name)()


def available_engines() -> dict[str, Engine | str]:
    """Every known engine: its adapter, or why it is unavailable."""
    out: dict[str, Engine | str] = {}
    for name in ENGINES:
        try:
            out[name] = get_engine(name)
        except EngineUnavailable as exc:
            out[name] = str(exc)
    return out
