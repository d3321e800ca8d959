"""Runs one robot x engine case: load (timed), poses, comparison, aggregation, reproducer.

A case's status is one of:
- ``agree``: every link within the engine's tolerance on every pose;
- ``disagree``: some link outside it (``known_finding`` says when it is expected);
- ``load_failed``: the engine could not load the model (its message, one line);
- ``unsupported``: the model uses a feature the engine lacks;
- ``crashed``: the engine raised while computing, or its worker process died or hung
  (set by `fkref.harness.isolation`);
- ``invalid``: fkref itself rejects the file (engine ``"fkref"``, one entry per robot).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ..config import N_EDGE_CASES
from ..errors import FkrefError
from ..robot import Robot

BATCH = 1024  # poses per engine call: bounded memory on big robots
FLOATING_BASE_SUFFIX = "+floating_base"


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
    known_finding: str | None = None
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
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "CaseResult":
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


def run_case(
    robot: Robot,
    urdf: str,
    case_name: str,
    engine_name: str,
    n_poses: int = 256,
    seed: int = 0,
    tolerance: Any = None,
    find_reproducer: bool = True,
) -> CaseResult:
    """Load ``robot`` into one engine, compare every link on every pose, aggregate."""
    import adapters  # the harness drives the engines; fkref's reference never imports them
    from adapters.compare import compare_poses
    from adapters.findings import finding_for
    from adapters.tolerances import tolerance_for

    started = time.perf_counter()
    tol = tolerance or tolerance_for(engine_name)
    result = CaseResult(case_name, engine_name, "agree", floating_base=robot.floating_base is not None)
    finding = finding_for(engine_name, case_name)
    engine = adapters.get_engine(engine_name)
    result.engine_version = engine.version()
    t0 = time.perf_counter()
    try:
        model = engine.load(robot, urdf)
    except adapters.Unsupported as exc:
        result.status, result.reason = "unsupported", str(exc)
    except adapters.LoadFailed as exc:
        result.status, result.reason = "load_failed", str(exc)
    result.load_time_s = time.perf_counter() - t0
    result.engine_time_s = result.load_time_s
    if result.status != "agree":
        if finding is not None and finding.status == result.status:
            result.known_finding = finding.summary
        result.total_time_s = time.perf_counter() - started
        return result
    result.adaptations = [{"name": a.name, "description": a.description} for a in model.adaptations]
    result.missing_links = dict(model.missing_links)

    q, n = poses_for(robot, n_poses, seed)
    result.poses = n
    per_link_pos: dict[str, list[np.ndarray]] = {}
    per_link_rot: dict[str, list[np.ndarray]] = {}
    exceeded: dict[str, np.ndarray] = {}
    for start in range(0, n, BATCH):
        stop = min(n, start + BATCH)
        qb = _slice(q, start, stop)
        ref = robot.fk(qb, batch_size=stop - start)
        t0 = time.perf_counter()
        try:
            got = model.fk(qb, batch_size=stop - start)
        except Exception as exc:  # noqa: BLE001 - an engine raising mid-run is recorded, not fatal
            result.engine_time_s += time.perf_counter() - t0
            result.status = "crashed"
            result.reason = f"{type(exc).__name__} during FK: {' '.join(str(exc).split())[:200]}"
            result.total_time_s = time.perf_counter() - started
            return result
        result.engine_time_s += time.perf_counter() - t0
        for link, err in compare_poses(ref, got).items():
            per_link_pos.setdefault(link, []).append(err.position)
            per_link_rot.setdefault(link, []).append(err.rotation)
            bad = err.exceeds(tol)
            exceeded[link] = np.concatenate([exceeded.get(link, np.zeros(0, bool)), bad])

    worst_score, worst = -1.0, None
    for link in per_link_pos:
        pos = np.concatenate(per_link_pos[link])
        rot = np.concatenate(per_link_rot[link])
        result.links[link] = LinkStats(
            float(pos.max()), float(pos.mean()), float(np.percentile(pos, 99)),
            float(rot.max()), float(rot.mean()), float(np.percentile(rot, 99)),
        )
        score = np.maximum(pos / tol.position, rot / tol.rotation)
        b = int(np.argmax(score))
        if score[b] > worst_score:
            worst_score = float(score[b])
            worst = {"link": link, "pose": b, "position_error": float(pos[b]), "rotation_error": float(rot[b]),
                     "configuration": _config_row(q, b)}
    if result.links:
        all_pos = np.concatenate([np.concatenate(v) for v in per_link_pos.values()])
        all_rot = np.concatenate([np.concatenate(v) for v in per_link_rot.values()])
        result.max_position_error = float(all_pos.max())
        result.max_rotation_error = float(all_rot.max())
        result.mean_position_error = float(all_pos.mean())
        result.mean_rotation_error = float(all_rot.mean())
        result.p99_position_error = float(np.percentile(all_pos, 99))
        result.p99_rotation_error = float(np.percentile(all_rot, 99))
    result.worst = worst
    result.disagreeing_links = sorted(link for link, bad in exceeded.items() if bad.any())
    if result.disagreeing_links:
        result.status = "disagree"
        result.reason = f"{len(result.disagreeing_links)} links outside tolerance, worst {worst['link']!r}"  # type: ignore[index]
        if finding is not None and finding.status == "disagree":
            result.known_finding = finding.summary
        if find_reproducer and worst is not None:
            from .reproducer import minimal_reproducer

            result.reproducer = minimal_reproducer(robot, model, tol, worst["configuration"])
    result.total_time_s = time.perf_counter() - started
    return result


def invalid_result(name: str, error: FkrefError) -> CaseResult:
    return CaseResult(name, "fkref", "invalid", reason=str(error))
