"""The report's types: what `build_report` makes, every renderer takes, and
`load_report` returns (mirroring report_schema.json, schema version 2).

They are TypedDicts, so a report is plain JSON data in memory and on disk alike, and
mypy checks every renderer's keys against them.
"""

from __future__ import annotations

from typing import Any, TypedDict

__all__ = ["LinkStatsJSON", "FindingMatchJSON", "WorstJSON", "ReproducerJSON", "ResultJSON", "SummaryJSON",
           "ToleranceJSON", "WarningJSON", "Report"]


class LinkStatsJSON(TypedDict):
    max_position_error: float | None  # [m]
    mean_position_error: float | None
    p99_position_error: float | None
    max_rotation_error: float | None  # [rad]
    mean_rotation_error: float | None
    p99_rotation_error: float | None


class FindingMatchJSON(TypedDict, total=False):
    summary: str
    seen_with: str
    match: str  # a `fkref.engines.status.Match` value
    detail: str
    rule: str  # the engine's rules that explain the result on this model (fkref.engines.rules), if any did
    trigger: list[str]  # ...and the joints (or links) that set them off
    trigger_kind: str  # "joint", "link", or "element" when both
    accepted: str  # why the project (fkref.toml) accepts those rules, and the file


class WorstJSON(TypedDict):
    link: str
    pose: int
    position_error: float | None
    rotation_error: float | None
    configuration: dict[str, Any]


class ReproducerJSON(TypedDict, total=False):
    configuration: dict[str, Any]
    joints_moved: list[str]
    link: str
    position_error: float | None
    rotation_error: float | None
    note: str
    command: str  # shell-quoted `fkref fk ...`


class ResultJSON(TypedDict, total=False):
    """One robot x engine case's result for one quantity (`fkref.harness.runner.CaseResult.to_json`)."""

    robot: str
    engine: str
    status: str  # a `fkref.engines.status.Status` value
    quantity: str  # "fk", "jacobian" or "com" (`fkref.harness.quantities`)
    format: str  # the model file's: "urdf", "mjcf" or "sdf" (`fkref.readers.formats`)
    reason: str
    engine_version: str
    floating_base: bool
    known_finding: str | None
    finding: FindingMatchJSON | None
    poses: int
    max_position_error: float | None
    max_rotation_error: float | None
    mean_position_error: float | None
    mean_rotation_error: float | None
    p99_position_error: float | None
    p99_rotation_error: float | None
    load_time_s: float | None
    engine_time_s: float
    total_time_s: float
    links: dict[str, LinkStatsJSON]
    worst: WorstJSON | None
    disagreeing_links: list[str]
    adaptations: list[dict[str, str]]
    missing_links: dict[str, str]
    reproducer: ReproducerJSON | None
    figure: FigureJSON | None  # optional: FK disagreements only


class FigureLinkJSON(TypedDict):
    link: str
    parent: str | None  # its nearest named ancestor
    reference: list[float] | None  # its origin at the worst pose [m]
    engine: list[float] | None  # the engine's (None: it has no such link)


class FigureJSON(TypedDict):
    links: list[FigureLinkJSON]


class SummaryJSON(TypedDict, total=False):
    cases: int
    planned: int
    by_status: dict[str, int]
    failures: int
    wall_time_s: float
    jobs: int  # timings.json only, as wall_time_s


class ToleranceJSON(TypedDict, total=False):
    position: float  # [m]
    position_relative: float  # [m per m of distance]
    rotation: float  # [rad]
    reason: str


class _WarningText(TypedDict):
    code: str
    message: str


class WarningJSON(_WarningText, total=False):
    # Where its element is written in the user's file (`fkref.readers.lint.Location`).
    file: str
    line: int
    column: int


class UnexercisedJSON(TypedDict):
    joints: list[str]
    links: list[str]
    poses: int


class NotCheckedJSON(TypedDict):
    status: str  # "unreadable" (a model that could not be read: the run fails) or "left_out"
    reason: str


class Report(TypedDict, total=False):
    schema: str
    schema_version: int
    fkref_version: str
    created: str
    command: str
    complete: bool
    interrupted: str | None
    strict: bool
    seed: int
    random_poses: int
    engines: dict[str, dict[str, str]]
    tolerances: dict[str, ToleranceJSON]
    warnings: dict[str, list[WarningJSON]]
    unexercised: dict[str, UnexercisedJSON]  # robot -> joints no pose moved (fkref.harness.coverage)
    not_checked: dict[str, NotCheckedJSON]  # check DIR: files found and not checked, with why
    against: dict[str, Any]  # check --against GOLDEN: the differences from the golden file (fkref.snapshot)
    model_files: dict[str, str]  # check: each model's file as the user named it
    summary: SummaryJSON
    results: list[ResultJSON]
