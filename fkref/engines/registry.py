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
from collections.abc import Iterable

from fkref.engines.base import (
    Engine,
    EngineUnavailable,
    one_line,
)
from fkref.engines.findings import CORPUS_FINDINGS, Finding
from fkref.engines.status import Status
from fkref.engines.tolerances import Tolerance

__all__ = ["ENGINES", "ENTRY_POINT_GROUP", "available_engines", "get_engine", "tolerance_for", "all_findings",
           "finding_for", "rules_coverage"]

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


def tolerance_for(engine: str) -> Tolerance:
    """The tolerance of a registered engine (its adapter's `Engine.tolerance`)."""
    return get_engine(engine).tolerance


def all_findings(outside_corpus: bool = False) -> list[Finding]:
    """The corpus's findings and every registered engine's (`Engine.findings`), and with
    ``outside_corpus`` those a test reproduces instead (`Engine.findings_outside_corpus`)."""
    found = list(CORPUS_FINDINGS)
    for name in ENGINES:
        try:
            engine = get_engine(name)
        except Exception:  # noqa: BLE001 - an adapter that cannot even be imported has no findings to offer
            continue
        found += engine.findings
        if outside_corpus:
            found += engine.findings_outside_corpus
    return found


# Statuses of the whole case, whichever quantity: the model does not load at all.
_CASE_STATUSES = frozenset({Status.LOAD_FAILED, Status.UNSUPPORTED, Status.INVALID})


def finding_for(engine: str, robot: str, quantity: str = "fk") -> Finding | None:
    """The recorded finding of one case and quantity (engine ``"fkref"``: the corpus's
    own); a finding of a model that does not load holds for every quantity."""
    if engine == "fkref":
        candidates: Iterable[Finding] = CORPUS_FINDINGS
    else:
        candidates = get_engine(engine).findings
    return next(
        (f for f in candidates
         if f.engine == engine and f.robot == robot and (f.quantity == quantity or f.status in _CASE_STATUSES)),
        None,
    )


def rules_coverage(engine: str) -> tuple[int, int, list[str]]:
    """How far ``engine``'s rules reach: of its recorded corpus disagreements (each on a
    robot the registry can load), how many the rules explain from the model alone, and
    the cases they do not (``"ROBOT QUANTITY"``): where a rule is still to be written."""
    from fkref.corpus.registry import FLOATING_BASE_SUFFIX, get
    from fkref.engines.rules import explain
    from fkref.engines.status import Status
    from fkref.errors import FkrefError

    found = get_engine(engine)
    explained, total, missing = 0, 0, []
    for f in found.findings:
        if f.status != Status.DISAGREE:
            continue
        base = f.robot.removesuffix(FLOATING_BASE_SUFFIX)
        try:
            robot = get(base).load()
        except (FkrefError, KeyError):
            continue
        robot = robot.with_floating_base() if base != f.robot else robot
        total += 1
        if explain(found.rules, robot, Status.DISAGREE, f.quantity, f.links, "") is not None:
            explained += 1
        else:
            missing.append(f"{f.robot} {f.quantity}")
    return explained, total, missing
