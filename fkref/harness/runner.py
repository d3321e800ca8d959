"""Runs one robot x engine case, in steps: poses and the reference (fkref's part), load
(the engine's), compare, summarise, match the recorded finding, reproduce.

A case's status is a `fkref.harness.verdict.Status`:
- ``agree``: every link of the robot compared on every pose, all within tolerance;
- ``disagree``: some link outside it, NaN, or not provided by the engine at all;
- ``load_failed``: the engine could not load the model (its message, one line);
- ``unsupported``: the model uses a feature the engine lacks;
- ``crashed``: the engine (or its adapter) raised, or its worker process died or hung
  (set by `fkref.harness.isolation`);
- ``invalid``: fkref rejects the model, or its reference FK overflows on a sampled pose;
- ``fkref_error``: fkref's own part of the case failed: never blamed on the engine.
Whether a result fails the run is `fkref.harness.verdict.is_failure`'s to say.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..config import N_EDGE_CASES
from ..errors import FkrefError, NonFiniteError
from ..robot import Robot
from ..robots.registry import FLOATING_BASE_SUFFIX
from .verdict import Status

if TYPE_CHECKING:
    from ..adapters.base import Engine, EngineModel
    from ..adapters.findings import Finding
    from ..adapters.tolerances import Tolerance
    from ..source import ModelSource

__all__ = ["BATCH", "MAX_POSES", "FLOATING_BASE_SUFFIX", "CaseResult", "LinkStats", "poses_for", "run_case",
           "invalid_result", "apply_finding"]

BATCH = 1024  # poses per engine call: bounded memory on big robots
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
    links: dict[str, LinkStats] = field(default_factory=dict)
    worst: dict[str, Any] | None = None  # link, pose index, configuration, errors
    disagreeing_links: list[str] = field(default_factory=list)
    adaptations: list[dict[str, str]] = field(default_factory=list)
    missing_links: dict[str, str] = field(default_factory=dict)
    reproducer: dict[str, Any] | None = None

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


def poses_for(robot: Robot, n_random: int, seed: int) -> tuple[dict[str, np.ndarray], int]:
    """The edge-case poses (neutral, limits, large angles), then ``n_random`` uniform ones."""
    edge = robot.edge_configurations()
    rand = robot.random_configuration(rng=seed, batch_size=n_random)
    q = {name: np.concatenate([edge[name], rand[name]]) for name in robot.joint_names}
    return q, N_EDGE_CASES + n_random


def _slice(q: dict[str, np.ndarray], start: int, stop: int) -> dict[str, np.ndarray]:
    return {name: v[start:stop] for name, v in q.items()}


def _one_line(exc: BaseException, limit: int = 240) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text[:limit]}"


class _Stop(Exception):
    """Ends a case early; the result's status and reason are already set."""


def _load(engine: Engine, robot: Robot, source: ModelSource, result: CaseResult) -> EngineModel:
    """The engine's part: load the model. Sets the status unless it loads."""
    import fkref.adapters as adapters

    if source.format not in engine.formats:
        result.status = Status.UNSUPPORTED
        result.reason = f"{engine.name} reads {', '.join(engine.formats)}, not {source.format}"
        raise _Stop
    t0 = time.perf_counter()
    try:
        return engine.load(robot, source)
    except adapters.Unsupported as exc:
        result.status, result.reason = Status.UNSUPPORTED, str(exc)
    except adapters.LoadFailed as exc:
        result.status, result.reason = Status.LOAD_FAILED, str(exc)
    except Exception as exc:  # noqa: BLE001 - an engine (or adapter) raising is the engine's crash
        result.status, result.reason = Status.CRASHED, f"raised during load: {_one_line(exc)}"
    finally:
        result.load_time_s = time.perf_counter() - t0
        result.engine_time_s += result.load_time_s
    raise _Stop


def _reference(robot: Robot, q: dict[str, np.ndarray], B: int, result: CaseResult) -> Any:
    """fkref's part: the reference poses of one batch, which must be finite."""
    from ..finite import check_finite

    try:
        ref = robot.fk(q, batch_size=B)
        check_finite(robot, ref)
        return ref
    except NonFiniteError as exc:
        result.status, result.reason = Status.INVALID, str(exc)
    except Exception as exc:  # noqa: BLE001 - fkref's own failure, never the engine's
        result.status, result.reason = Status.FKREF_ERROR, f"fkref failed computing the reference: {_one_line(exc)}"
    raise _Stop


def _engine_poses(model: EngineModel, links: frozenset[str], q: dict[str, np.ndarray], B: int,
                  result: CaseResult) -> dict:
    """The engine's part: the pose of each of ``links`` it returns for one batch, checked for shape."""
    t0 = time.perf_counter()
    try:
        got = model.fk(q, batch_size=B)
        for link, T in got.items():
            if np.shape(T) != (B, 4, 4):
                raise ValueError(f"pose of link {link!r} has shape {np.shape(T)}, expected ({B}, 4, 4)")
        return {link: np.asarray(T, dtype=np.float64) for link, T in got.items() if link in links}
    except Exception as exc:  # noqa: BLE001 - an engine raising mid-run is recorded, not fatal
        result.status, result.reason = Status.CRASHED, f"raised during FK: {_one_line(exc)}"
        raise _Stop from None
    finally:
        result.engine_time_s += time.perf_counter() - t0


def _compare(robot: Robot, model: EngineModel, q: dict[str, np.ndarray], n: int, tol: Tolerance,
             result: CaseResult) -> None:
    """Every link on every pose; a link the engine does not provide disagrees."""
    from ..adapters.compare import compare_poses

    pos: dict[str, list[np.ndarray]] = {}
    rot: dict[str, list[np.ndarray]] = {}
    ratio: dict[str, list[np.ndarray]] = {}
    absent: set[str] = set()
    links = frozenset(robot.link_names)
    for start in range(0, n, BATCH):
        stop = min(n, start + BATCH)
        qb = _slice(q, start, stop)
        ref = _reference(robot, qb, stop - start, result)
        got = _engine_poses(model, links, qb, stop - start, result)
        absent |= links - set(got)
        for link, err in compare_poses(ref, got).items():
            pos.setdefault(link, []).append(err.position)
            rot.setdefault(link, []).append(err.rotation)
            ratio.setdefault(link, []).append(err.ratio(tol))
    result.poses = n
    _summarise(robot, q, pos, rot, ratio, result)
    disagreeing = {link for link, r in ratio.items() if np.any(np.concatenate(r) > 1.0)}
    for link in sorted(absent):
        result.missing_links.setdefault(link, model.missing_links.get(link, "the engine returned no pose for it"))
    result.disagreeing_links = sorted(disagreeing | absent)
    if result.disagreeing_links:
        result.status = Status.DISAGREE
        parts = []
        if disagreeing:
            parts.append(f"{len(disagreeing)} links outside tolerance, worst {result.worst['link']!r}"
                         if result.worst else f"{len(disagreeing)} links outside tolerance")
        if absent:
            parts.append(f"{len(absent)} links not provided by the engine ({', '.join(sorted(absent)[:4])})")
        result.reason = "; ".join(parts)


def _summarise(robot: Robot, q: dict[str, np.ndarray], pos: dict[str, list[np.ndarray]],
               rot: dict[str, list[np.ndarray]], ratio: dict[str, list[np.ndarray]], result: CaseResult) -> None:
    """Per link and overall: max, mean, 99th percentile; the worst pose by tolerance ratio."""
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
    """Record how the result relates to its finding (`adapters.findings.match_finding`)."""
    if finding is None:
        return
    from ..adapters.findings import match_finding

    match, detail = match_finding(finding, str(result.status), result.disagreeing_links, result.reason,
                                  result.engine_version)
    result.finding = {"summary": finding.summary, "seen_with": finding.seen_with, "match": str(match),
                      "detail": detail}
    result.known_finding = finding.summary if match == "explained" else None


def run_case(
    robot: Robot,
    source: ModelSource,
    case_name: str,
    engine_name: str,
    n_poses: int = 256,
    seed: int = 0,
    tolerance: Tolerance | None = None,
    find_reproducer: bool = True,
    finding: Finding | None = None,
) -> CaseResult:
    """Load ``robot`` (read from ``source``) into one engine, compare every link on
    every pose, aggregate, and match ``finding`` (the case's recorded finding, if any);
    ``tolerance`` defaults to the engine's own."""
    import fkref.adapters as adapters

    started = time.perf_counter()
    result = CaseResult(case_name, engine_name, Status.AGREE, floating_base=robot.floating_base is not None)
    model = None
    try:
        try:
            q, n = poses_for(robot, n_poses, seed)
        except Exception as exc:  # noqa: BLE001 - fkref's part
            result.status, result.reason = Status.FKREF_ERROR, f"fkref failed sampling poses: {_one_line(exc)}"
            raise _Stop from None
        try:
            engine = adapters.get_engine(engine_name)
            result.engine_version = engine.version()
        except Exception as exc:  # noqa: BLE001 - an engine that fails to import or report
            result.status, result.reason = Status.CRASHED, f"engine unavailable in the worker: {_one_line(exc)}"
            raise _Stop from None
        tol = tolerance or engine.tolerance
        model = _load(engine, robot, source, result)
        result.adaptations = [{"name": a.name, "description": a.description} for a in model.adaptations]
        result.missing_links = dict(model.missing_links)
        _compare(robot, model, q, n, tol, result)
    except _Stop:
        pass
    apply_finding(result, finding)
    if result.status == Status.DISAGREE and find_reproducer and result.worst is not None and model is not None:
        try:
            from .reproducer import minimal_reproducer

            result.reproducer = minimal_reproducer(robot, model, tol, result.worst["configuration"])
        except Exception as exc:  # noqa: BLE001 - a reproducer is a bonus: its failure is said, not fatal
            result.reason += f"; no minimal reproducer ({_one_line(exc, 120)})"
    result.total_time_s = time.perf_counter() - started
    return result


def invalid_result(name: str, error: FkrefError | str, finding: Finding | None = None) -> CaseResult:
    """fkref rejects the model ``name``: one result with engine ``"fkref"``."""
    result = CaseResult(name, "fkref", Status.INVALID, reason=str(error))
    apply_finding(result, finding)
    return result
