"""What a case's status means for the run's verdict: one place, used by every command
and every report format.

A case fails the run when a user must act on it:
- a disagreement, a load failure, a crash, an invalid model or an fkref error, unless a
  recorded finding explains it wholly (same status, exactly the same links, the message
  fragment), and under ``--strict`` even then;
- a finding that no longer reproduces: with the engine version it was recorded with,
  the findings are out of date (``resolved``); with another version the engine may have
  been fixed (``resolved_in_newer``), which fails only under ``--strict``.
``agree`` and ``unsupported`` (a feature the engine lacks, said plainly) do not fail.
"""

from __future__ import annotations

import enum

from .schema import ResultJSON

__all__ = ["Status", "Match", "FAILING_STATUSES", "is_failure", "failure_reason"]


class Status(str, enum.Enum):
    """A case's status (its JSON value is the string)."""

    AGREE = "agree"
    DISAGREE = "disagree"
    LOAD_FAILED = "load_failed"
    UNSUPPORTED = "unsupported"
    CRASHED = "crashed"  # the engine raised mid-run, or its worker died or hung
    INVALID = "invalid"  # fkref rejects the model (engine "fkref"), or FK overflows on it
    FKREF_ERROR = "fkref_error"  # fkref's own part of a case failed: never blamed on the engine

    def __str__(self) -> str:
        return self.value


class Match(str, enum.Enum):
    """How a case's result relates to its recorded finding."""

    EXPLAINED = "explained"  # the finding explains the result wholly
    UNEXPLAINED = "unexplained"  # the result differs from the finding (other links, status, message)
    RESOLVED = "resolved"  # no longer reproduces, same engine version: the findings are out of date
    RESOLVED_IN_NEWER = "resolved_in_newer"  # no longer reproduces with another engine version

    def __str__(self) -> str:
        return self.value


FAILING_STATUSES = frozenset(
    {Status.DISAGREE, Status.LOAD_FAILED, Status.CRASHED, Status.INVALID, Status.FKREF_ERROR}
)


def _match(result: ResultJSON) -> str | None:
    finding = result.get("finding")
    return None if not finding else str(finding.get("match"))


def is_failure(result: ResultJSON, strict: bool = False) -> bool:
    """Whether one result (a report's ``results`` entry) fails the run."""
    match = _match(result)
    if result["status"] in FAILING_STATUSES:
        return strict or match != Match.EXPLAINED
    if match == Match.RESOLVED:
        return True
    return strict and match == Match.RESOLVED_IN_NEWER


def failure_reason(result: ResultJSON, strict: bool = False) -> str:
    """Why a failing result fails, in words (empty when it does not)."""
    if not is_failure(result, strict):
        return ""
    match = _match(result)
    finding = result.get("finding")
    detail = finding["detail"] if finding else ""
    if match == Match.RESOLVED:
        return f"known finding no longer reproduces with the same engine version: {detail}"
    if match == Match.RESOLVED_IN_NEWER:
        return f"known finding no longer reproduces (--strict): {detail}"
    if match == Match.UNEXPLAINED:
        return f"{result['status']} not explained by its known finding: {detail}"
    if match == Match.EXPLAINED:
        return f"{result['status']} (known finding, failing under --strict)"
    return str(result["status"])
