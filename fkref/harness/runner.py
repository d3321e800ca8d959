"""Runs one robot x engine case, in steps: poses (fkref's part), load (the engine's),
then for each quantity (FK, Jacobians, centre of mass: `fkref.harness.quantities`) the
reference and the engine's values, compare, summarise, match the recorded finding,
reproduce. A case gives one result per quantity; a model that does not load gives the
same status for every quantity.

A result's status is a `fkref.engines.status.Status`:
- ``agree``: every link of the robot compared on every pose, all within tolerance;
- ``disagree``: some link (entry) outside it, NaN, or not provided by the engine at all;
- ``load_failed``: the engine could not load the model (its message, one line);
- ``unsupported``: the model uses a feature the engine lacks, the engine does not
  compute the quantity, or the model does not define it (no mass, no velocity);
- ``crashed``: the engine (or its adapter) raised, or its worker process died or hung
  (set by `fkref.harness.pool`);
- ``invalid``: fkref rejects the model, or its reference FK overflows on a sampled pose;
- ``fkref_error``: fkref's own part of the case failed: never blamed on the engine.
Whether a result fails the run is `fkref.harness.verdict.is_failure`'s to say.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from fkref.corpus.registry import FLOATING_BASE_SUFFIX
from fkref.engines.status import Status
from fkref.errors import FkrefError, NonFiniteError
from fkref.harness.quantities import FK_BATCH, QUANTITIES, Quantity, get_quantity
from fkref.model.config import N_EDGE_CASES
from fkref.robot import Robot

if TYPE_CHECKING:
    from fkref.engines.base import Engine, EngineModel
    from fkref.engines.findings import Finding
    from fkref.engines.tolerances import Tolerance
    from fkref.readers.source import ModelSource

__all__ = ["BATCH", "MAX_POSES", "FLOATING_BASE_SUFFIX", "CaseResult", "LinkStats", "poses_for", "run_case",
           "invalid_result", "apply_finding"]

BATCH = FK_BATCH  # poses per FK call: bounded memory on big robots
# Per-link errors of every pose are kept for the percentiles: 100 000 poses of a
# 130-link robot is about 200 MB. Above that, run several seeds.
MAX_POSES = 100_000


@dataclass
class LinkStats:
    max_position_error: float
    mean_position_error: float
    p99_position_error: float
    max_rotation_error: float
    mean_rotation_error: float
    p99_rotation_error: float


@dataclass
class CaseResult:
    """One robot x engine result; the JSON report's ``results`` entries are these."""

    robot: str
    engine: str
    status: str
    reason: str = ""
    quantity: str = "fk"  # what was compared (`fkref.harness.quantities`): "fk", "jacobian", "com"
    format: str = "urdf"  # the model file's format (`fkref.readers.formats`): "urdf", "mjcf", "sdf"
    engine_version: str = ""
    floating_base: bool = False
    known_finding: str | None = None  # the finding's summary, when it explains the result
    finding: dict[str, str] | None = None  # summary, seen_with, match, detail
    poses: int = 0
    max_position_error: float | None = None  # [m]
    max_rotation_error: float | None = None  # [rad]
    mean_position_error: float | None = None
    mean_rotation_error: float | None = None
    p99_position_error: float | None = None
    p99_rotation_error: float | None = None
    load_time_s: float | None = None
    engine_time_s: float = 0.0  # inside engine calls (load and FK)
    total_time_s: float = 0.0
    # Per entry (links; "LINK [FRAME]" for Jacobians; "com", "com_jacobian"): the
    # position/rotation errors mean what the quantity says (`fkref.harness.quantities`).
    links: dict[str, LinkStats] = field(default_factory=dict)
    worst: dict[str, Any] | None = None  # link (entry), pose index, configuration, errors
    disagreeing_links: list[str] = field(default_factory=list)
    adaptations: list[dict[str, str]] = field(default_factory=list)
    missing_links: dict[str, str] = field(default_factory=dict)
    reproducer: dict[str, Any] | None = None
    # FK disagreements: every link's origin at the worst pose, from the reference and the
    # engine, with its parent: the HTML report's stick figure (`_figure`).
    figure: dict[str, Any] | None = None

    def to_json(self) -> dict[str, Any]:
        data = asdict(self)
        data["status"] = str(self.status)
        return data

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> CaseResult:
        data = dict(data)
        data["links"] = {k: LinkStats(**v) for k, v in data.get("links", {}).items()}
        return cls(**data)


def _config_row(q: dict[str, np.ndarray], b: int) -> dict[str, Any]:
    return {name: (v[b].tolist() if v.ndim > 1 else float(v[b])) for name, v in q.items()}


def poses_for(robot: Robot, n_random: int, seed: int, extra: Mapping[str, np.ndarray] | None = None
              ) -> tuple[dict[str, np.ndarray], int]:
    """The edge-case poses (neutral, limits, large angles), then ``n_random`` uniform ones,
    then ``extra`` (every joint's values, as `fkref.readers.trajectory.Trajectory.q` holds them)."""
    edge = robot.edge_configurations()
    rand = robot.random_configuration(rng=seed, batch_size=n_random)
    parts = (edge, rand) if extra is None else (edge, rand, extra)
    q = {name: np.concatenate([part[name] for part in parts]) for name in robot.joint_names}
    return q, N_EDGE_CASES + n_random + (0 if extra is None else len(next(iter(extra.values()), ())))


def slice_poses(q: dict[str, np.ndarray], start: int, stop: int) -> dict[str, np.ndarray]:
    return {name: v[start:stop] for name, v in q.items()}


def exception_line(exc: BaseException, limit: int = 240) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text[:limit]}"


class _Stop(Exception):
    """Ends a case early; the result's status and reason are already set."""


def _load(engine: Engine, robot: Robot, source: ModelSource, result: CaseResult) -> EngineModel:
    """The engine's part: load the model. Sets the status unless it loads."""
    from fkref.engines.base import LoadFailed, Unsupported

    if source.format not in engine.formats:
        result.status = Status.UNSUPPORTED
        result.reason = f"{engine.name} reads {', '.join(engine.formats)}, not {source.format}"
        raise _Stop
    t0 = time.perf_counter()
    try:
        return engine.load(robot, source)
    except Unsupported as exc:
        result.status, result.reason = Status.UNSUPPORTED, str(exc)
    except LoadFailed as exc:
        result.status, result.reason = Status.LOAD_FAILED, str(exc)
    except Exception as exc:  # noqa: BLE001 - an engine (or adapter) raising is the engine's crash
        result.status, result.reason = Status.CRASHED, f"raised during load: {exception_line(exc)}"
    finally:
        result.load_time_s = time.perf_counter() - t0
        result.engine_time_s += result.load_time_s
    raise _Stop


def _reference(quantity: Quantity, robot: Robot, q: dict[str, np.ndarray], B: int, entries: frozenset[str],
               result: CaseResult) -> tuple[dict, dict]:
    """fkref's part: the reference of one batch, whose poses must be finite."""
    try:
        return quantity.reference(robot, q, B, entries)
    except NonFiniteError as exc:
        result.status, result.reason = Status.INVALID, str(exc)
    except Exception as exc:  # noqa: BLE001 - fkref's own failure, never the engine's
        result.status, result.reason = Status.FKREF_ERROR, f"fkref failed computing the reference: {exception_line(exc)}"
    raise _Stop


def _engine_values(quantity: Quantity, robot: Robot, model: EngineModel, q: dict[str, np.ndarray], B: int,
                   entries: frozenset[str], result: CaseResult) -> dict:
    """The engine's part: what it returns of ``entries`` for one batch, checked for shape."""
    t0 = time.perf_counter()
    try:
        return quantity.engine(robot, model, q, B, entries)
    except Exception as exc:  # noqa: BLE001 - an engine raising mid-run is recorded, not fatal
        result.status, result.reason = Status.CRASHED, f"raised during {quantity.title}: {exception_line(exc)}"
        raise _Stop from None
    finally:
        result.engine_time_s += time.perf_counter() - t0


def _compare(quantity: Quantity, robot: Robot, model: EngineModel, q: dict[str, np.ndarray], n: int,
             tol: Tolerance, result: CaseResult) -> None:
    """Every entry on every pose; an entry the engine does not provide disagrees."""
    pos: dict[str, list[np.ndarray]] = {}
    rot: dict[str, list[np.ndarray]] = {}
    ratio: dict[str, list[np.ndarray]] = {}
    absent: set[str] = set()
    entries = quantity.entries(robot, model)
    for start in range(0, n, quantity.batch):
        stop = min(n, start + quantity.batch)
        qb = slice_poses(q, start, stop)
        ref, distance = _reference(quantity, robot, qb, stop - start, entries, result)
        got = _engine_values(quantity, robot, model, qb, stop - start, entries, result)
        absent |= entries - set(got)
        for key, err in quantity.compare(ref, distance, got).items():
            pos.setdefault(key, []).append(err.position)
            rot.setdefault(key, []).append(err.rotation)
            ratio.setdefault(key, []).append(err.ratio(tol))
    result.poses = n
    _summarise(q, pos, rot, ratio, result)
    disagreeing = {key for key, r in ratio.items() if np.any(np.concatenate(r) > 1.0)}
    for key in sorted(absent):
        result.missing_links.setdefault(key, model.missing_links.get(key, "the engine returned nothing for it"))
    result.disagreeing_links = sorted(disagreeing | absent)
    if result.disagreeing_links:
        result.status = Status.DISAGREE
        noun = "links" if quantity.name != "com" else "entries"
        parts = []
        if disagreeing:
            parts.append(f"{len(disagreeing)} {noun} outside tolerance, worst {result.worst['link']!r}"
                         if result.worst else f"{len(disagreeing)} {noun} outside tolerance")
        if absent:
            parts.append(f"{len(absent)} {noun} not provided by the engine ({', '.join(sorted(absent)[:4])})")
        result.reason = "; ".join(parts)


def _summarise(q: dict[str, np.ndarray], pos: dict[str, list[np.ndarray]],
               rot: dict[str, list[np.ndarray]], ratio: dict[str, list[np.ndarray]], result: CaseResult) -> None:
    """Per entry and overall: max, mean, 99th percentile; the worst pose by tolerance ratio."""
    worst_score, worst = -1.0, None
    all_pos, all_rot = [], []
    for link in pos:
        p, r, s = np.concatenate(pos[link]), np.concatenate(rot[link]), np.concatenate(ratio[link])
        all_pos.append(p)
        all_rot.append(r)
        result.links[link] = LinkStats(
            float(p.max()), float(p.mean()), float(np.percentile(p, 99)),
            float(r.max()), float(r.mean()), float(np.percentile(r, 99)),
        )
        b = int(np.argmax(s))
        if s[b] > worst_score:
            worst_score = float(s[b])
            worst = {"link": link, "pose": b, "position_error": float(p[b]), "rotation_error": float(r[b]),
                     "configuration": _config_row(q, b)}
    if all_pos:
        P, R = np.concatenate(all_pos), np.concatenate(all_rot)
        result.max_position_error, result.max_rotation_error = float(P.max()), float(R.max())
        result.mean_position_error, result.mean_rotation_error = float(P.mean()), float(R.mean())
        result.p99_position_error = float(np.percentile(P, 99))
        result.p99_rotation_error = float(np.percentile(R, 99))
    result.worst = worst


def apply_finding(result: CaseResult, finding: Finding | None) -> None:
    """Record how the result relates to its finding (`engines.findings.match_finding`)."""
    if finding is None:
        return
    from fkref.engines.findings import match_finding

    match, detail = match_finding(finding, str(result.status), result.disagreeing_links, result.reason,
                                  result.engine_version)
    result.finding = {"summary": finding.summary, "seen_with": finding.seen_with, "match": str(match),
                      "detail": detail}
    result.known_finding = finding.summary if match == "explained" else None


def _reproduce(quantity: Quantity, robot: Robot, model: EngineModel, tol: Tolerance, result: CaseResult) -> None:
    """A minimal configuration that still disagrees (a bonus: its failure is said, not fatal)."""
    from fkref.harness.reproducer import minimal_reproducer

    entries = quantity.entries(robot, model)

    def errors(q: dict[str, np.ndarray]) -> tuple[dict, list[str]]:
        ref, distance = quantity.reference(robot, q, 1, entries)
        got = quantity.engine(robot, model, q, 1, entries)
        return quantity.compare(ref, distance, got), sorted(entries - set(got))

    try:
        result.reproducer = minimal_reproducer(robot, errors, tol, result.worst["configuration"])  # type: ignore[index]
    except Exception as exc:  # noqa: BLE001
        result.reason += f"; no minimal reproducer ({exception_line(exc, 120)})"


def _figure(quantity: Quantity, robot: Robot, model: EngineModel, result: CaseResult) -> None:
    """Every link's origin at the worst pose, the reference's and the engine's (None where
    it has no such link), each with its nearest named ancestor: a picture in which a wrong
    axis is seen at a glance. A bonus, like the reproducer: a failure leaves it out."""
    assert result.worst is not None
    config = result.worst["configuration"]
    q = {name: np.asarray(value, dtype=np.float64)[None] for name, value in config.items()}
    entries = quantity.entries(robot, model)
    try:
        reference, _ = quantity.reference(robot, q, 1, entries)
        got = quantity.engine(robot, model, q, 1, entries)
    except Exception:  # noqa: BLE001 - no picture then; the numbers stand
        return

    def origin(T: np.ndarray) -> list[float] | None:
        p = T[0, :3, 3]
        return [float(v) for v in p] if np.all(np.isfinite(p)) else None

    result.figure = {"links": [
        {"link": link, "parent": parent, "reference": origin(reference[link]),
         "engine": origin(got[link]) if link in got else None}
        for link, parent in robot.named_parents.items()  # FK's entries: the named links
    ]}


def _copy(case: CaseResult, quantity: str) -> CaseResult:
    """The load's part of a case (status, version, adaptations...) for one quantity: no
    container shared between results."""
    return CaseResult.from_json({**case.to_json(), "quantity": quantity})


def run_case(
    robot: Robot,
    source: ModelSource,
    case_name: str,
    engine_name: str,
    n_poses: int = 256,
    seed: int = 0,
    tolerance: Tolerance | None = None,
    find_reproducer: bool = True,
    findings: Mapping[str, Finding | None] | None = None,
    quantities: Sequence[str] = QUANTITIES,
    extra_poses: Mapping[str, np.ndarray] | None = None,
) -> list[CaseResult]:
    """Load ``robot`` (read from ``source``) into one engine once, then for each of
    ``quantities`` (`fkref.harness.quantities`) compare every entry on every pose,
    aggregate, and match the quantity's recorded finding (``findings``, by quantity);
    one result per quantity. ``tolerance`` defaults to the engine's own."""
    from fkref.engines import registry

    started = time.perf_counter()
    findings = findings or {}

    def new(quantity: str) -> CaseResult:
        return CaseResult(case_name, engine_name, Status.AGREE, quantity=quantity, format=source.format,
                          floating_base=robot.floating_base is not None)

    case = new(quantities[0])  # the load's part, copied into every quantity's result
    results: list[CaseResult] = []
    model = None
    try:
        try:
            q, n = poses_for(robot, n_poses, seed, extra_poses)
        except Exception as exc:  # noqa: BLE001 - fkref's part
            case.status, case.reason = Status.FKREF_ERROR, f"fkref failed sampling poses: {exception_line(exc)}"
            raise _Stop from None
        try:
            engine = registry.get_engine(engine_name)
            case.engine_version = engine.version()
        except Exception as exc:  # noqa: BLE001 - an engine that fails to import or report
            case.status, case.reason = Status.CRASHED, f"engine unavailable in the worker: {exception_line(exc)}"
            raise _Stop from None
        tol = tolerance or engine.tolerance
        model = _load(engine, robot, source, case)
        case.adaptations = [{"name": a.name, "description": a.description, **({"refused": a.refused} if a.refused else {})}
                            for a in model.adaptations]
    except _Stop:
        results = [_copy(case, name) for name in quantities]
        results[0].total_time_s = time.perf_counter() - started
        for result in results[1:]:  # the case's time is counted once, on its first result
            result.engine_time_s = 0.0
        for result in results:
            apply_finding(result, findings.get(result.quantity))
        return results
    for name in quantities:
        t0 = time.perf_counter()
        quantity = get_quantity(name)
        result = _copy(case, name)
        result.engine_time_s = case.engine_time_s if name == quantities[0] else 0.0
        if name == "fk":
            result.missing_links = dict(model.missing_links)
        try:
            why = quantity.unsupported(robot, model, engine_name)
            if why is not None:
                result.status, result.reason = Status.UNSUPPORTED, why
            else:
                _compare(quantity, robot, model, q, n, tol, result)
        except _Stop:
            pass
        apply_finding(result, findings.get(name))
        if result.status == Status.DISAGREE and find_reproducer and result.worst is not None:
            _reproduce(quantity, robot, model, tol, result)
            if name == "fk":
                _figure(quantity, robot, model, result)
        result.total_time_s = time.perf_counter() - t0 + (t0 - started if name == quantities[0] else 0.0)
        results.append(result)
    return results


def invalid_result(name: str, error: FkrefError | str, finding: Finding | None = None, format: str = "urdf"
                   ) -> CaseResult:
    """fkref rejects the model ``name`` (of ``format``): one result with engine ``"fkref"``."""
    result = CaseResult(name, "fkref", Status.INVALID, reason=str(error), format=format)
    apply_finding(result, finding)
    return result
