"""What a case can end in (`Status`) and how a result relates to its recorded finding
(`Match`): the vocabulary of the findings, the harness and every report. What each
means for a run's verdict is `fkref.harness.verdict`."""

from __future__ import annotations

import enum

__all__ = ["Status", "Match"]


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
