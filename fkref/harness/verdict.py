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

from fkref.engines.status import Match, Status
from fkref.harness.schema import ResultJSON

__all__ = ["FAILING_STATUSES", "is_failure", "failure_reason"]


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
        if match == Match.EXPLAINED and (result.get("finding") or {}).get("accepted"):
            return False  # a known behaviour the project's fkref.toml accepts, with its reason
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
