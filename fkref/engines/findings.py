"""Known discrepancies: what an engine does differently from the URDF specification.

Each `Finding` is expected, and matched exactly (`match_finding`: the same status, the
same links, the message fragment) by the corpus, ``check`` and the conformance suite
alike, for one quantity (``"fk"``, ``"jacobian"``, ``"com"``; a load failure, an
unsupported feature or an invalid model is every quantity's): a finding that disappears fails the run (so we learn an engine was fixed) just
as a new disagreement does. ``links`` lists exactly the links that disagree; every
other link must still agree. ``seen_with`` is the engine version where it was observed.
An engine's findings live in its adapter (`Engine.findings`); the corpus's own (files
fkref rejects) are `CORPUS_FINDINGS` here.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from fkref.corpus.registry import FLOATING_BASE_SUFFIX
from fkref.engines.status import Match, Status

__all__ = ["Finding", "CORPUS_FINDINGS", "all_findings", "finding_for", "match_finding", "with_floating_base",
           "each", "disagreements", "FLOATING_BASE"]

FLOATING_BASE = FLOATING_BASE_SUFFIX  # suffix of a case whose robot has a floating base


@dataclass(frozen=True)
class Finding:
    engine: str
    robot: str  # registry name, with FLOATING_BASE appended for floating-base variants
    status: str  # "disagree", "load_failed", "unsupported", "invalid"; "outside_corpus": a test reproduces it
    summary: str
    seen_with: str
    links: tuple[str, ...] = ()  # for "disagree": exactly the links that disagree
    message: str = ""  # for load_failed / unsupported / invalid: a fragment of the message
    quantity: str = "fk"  # what disagrees: "fk", "jacobian" (links named "LINK [FRAME]") or "com"

    @property
    def version(self) -> str:
        """The engine version of ``seen_with`` ("pin 4.1.0" -> "4.1.0")."""
        return self.seen_with.rsplit(" ", 1)[-1]


def match_finding(
    finding: Finding, status: str, links: Iterable[str], message: str, engine_version: str
) -> tuple[Match, str]:
    """How a case's result relates to ``finding``: the one matcher for the corpus,
    ``check`` and the tests. Explained only by the same status and, for a disagreement,
    exactly the same links, else the message fragment; a result that no longer shows
    the finding at all (the engine now agrees) is resolved, with the same engine
    version (the findings are out of date) or another one (the engine may be fixed)."""
    links = set(links)
    if status == finding.status:
        if status == Status.DISAGREE:
            if links == set(finding.links):
                return Match.EXPLAINED, f"links {sorted(links)} as recorded with {finding.seen_with}"
            extra, gone = sorted(links - set(finding.links)), sorted(set(finding.links) - links)
            return Match.UNEXPLAINED, (
                f"links disagreeing now {sorted(links)}, recorded {sorted(finding.links)} with {finding.seen_with}"
                + (f"; new: {extra}" if extra else "") + (f"; no longer: {gone}" if gone else "")
            )
        if finding.message in message:
            return Match.EXPLAINED, f"message contains {finding.message!r}, as recorded with {finding.seen_with}"
        return Match.UNEXPLAINED, f"message no longer contains {finding.message!r} (recorded with {finding.seen_with})"
    if status == Status.AGREE:
        if engine_version == finding.version:
            return Match.RESOLVED, (
                f"recorded as {finding.status} with {finding.seen_with}, agrees now with the same version: "
                "the findings are out of date"
            )
        return Match.RESOLVED_IN_NEWER, f"resolved in {engine_version} (recorded as {finding.status} with {finding.seen_with})"
    return Match.UNEXPLAINED, f"now {status}, recorded as {finding.status} with {finding.seen_with}"


def with_floating_base(finding: Finding) -> list[Finding]:
    """The finding on the robot and on its floating-base variant."""
    return [finding, Finding(**{**finding.__dict__, "robot": finding.robot + FLOATING_BASE})]


# (robot, links whose pose disagrees, links whose world_aligned Jacobian does)
DisagreementCase = tuple[str, tuple[str, ...], tuple[str, ...]]


def each(engine: str, seen_with: str, status: str, summary: str, message: str,
         robots: tuple[str, ...]) -> tuple[Finding, ...]:
    """One finding per robot: a load failure or an unsupported feature, by its message."""
    return tuple(Finding(engine, robot, status, summary, seen_with, message=message) for robot in robots)


def disagreements(engine: str, seen_with: str, summary: str, jacobian: str,
                  cases: tuple[DisagreementCase, ...]) -> tuple[Finding, ...]:
    """Per case: the FK finding, and the Jacobian's that follows from it (if any link's)."""
    found: list[Finding] = []
    for robot, fk_links, jacobian_links in cases:
        found.append(Finding(engine, robot, "disagree", summary, seen_with, links=fk_links))
        if jacobian_links:
            found.append(Finding(engine, robot, "disagree", jacobian, seen_with, quantity="jacobian",
                                 links=tuple(f"{link} [world_aligned]" for link in jacobian_links)))
    return tuple(found)


# fkref itself rejects these files of the corpus (engine "fkref"): broken upstream.
_ERD = "example-robot-data 6.0.0"
CORPUS_FINDINGS: tuple[Finding, ...] = (
    Finding("fkref", "ur3", "invalid", "an empty <robot/> without a name", _ERD, message="<robot>: missing attribute 'name'"),
    Finding(
        "fkref", "alex_psyonic_hands", "invalid", "its mimics name a joint, index_q1, that does not exist", _ERD,
        message="<mimic joint='index_q1'>: no such joint",
    ),
    # Every gearbox joint of cassie.sdf closes a four-bar loop; fkref's SDFormat reader
    # implements revolute, continuous, prismatic, fixed and ball joints only.
    Finding(
        "fkref", "sdf/cassie", "invalid", "fkref's SDFormat reader does not implement gearbox joints", _ERD,
        message="joint type 'gearbox' is not supported",
    ),
)


def all_findings(outside_corpus: bool = False) -> list[Finding]:
    """The corpus's findings and every registered engine's (`Engine.findings`), and with
    ``outside_corpus`` those a test reproduces instead (`Engine.findings_outside_corpus`)."""
    from fkref.engines.registry import ENGINES, get_engine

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
        from fkref.engines.registry import get_engine

        candidates = get_engine(engine).findings
    return next(
        (f for f in candidates
         if f.engine == engine and f.robot == robot and (f.quantity == quantity or f.status in _CASE_STATUSES)),
        None,
    )
