"""Known discrepancies: what an engine does differently from the URDF specification.

Each `Finding` is expected, and matched exactly (`match_finding`: the same status, the
same links, the message fragment) by the corpus, ``check`` and the conformance suite
alike, for one quantity (``"fk"``, ``"jacobian"``, ``"com"``; a load failure, an
unsupported feature or an invalid model is every quantity's): a finding that disappears fails the run (so we learn an engine was fixed) just
as a new disagreement does. ``links`` lists exactly the links that disagree; every
other link must still agree. ``seen_with`` is the engine version where it was observed.

Findings are data: each engine's live in a TOML file beside its adapter
(``fkref/engines/<engine>.findings.toml``, or ``findings.toml`` in an engine's package),
read by `load_findings` (`Engine.findings`); the corpus's own (files fkref rejects) are
`CORPUS_FINDINGS` (``fkref/corpus/findings.toml``). A file's entries, in order:

    [[finding]]
    name = "NO_DOF_JACOBIAN"        # optional: the adapter or a test refers to it
    group = "MJCF_SDF"              # optional: several entries referred to together
    robots = ["edge/planar_tilted", "edge/planar_tilted+floating_base"]  # one finding each
    status = "disagree"             # or load_failed, unsupported, invalid
    quantity = "fk"                 # default; or "jacobian" (links "LINK [FRAME]"), "com"
    summary = "what the engine does differently"
    seen_with = "pin 4.1.0"         # default: the file's top-level seen_with
    links = ["slider", "arm"]       # a disagreement: exactly the links that disagree
    message = "..."                 # otherwise: a fragment of the engine's message
    outside_corpus = true           # a test reproduces it, not a corpus case

and ``[[rule]]`` tables: what sets a behaviour off in any model (`fkref.engines.rules`).
"""

from __future__ import annotations

import sys
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fkref.corpus.registry import EDGE_CASES_DIR, FLOATING_BASE_SUFFIX
from fkref.engines.rules import Rule, RulesError, parse_rules
from fkref.engines.status import Match, Status

__all__ = ["Finding", "Findings", "FindingsError", "load_findings", "CORPUS_FINDINGS", "match_finding",
           "FLOATING_BASE"]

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


class FindingsError(ValueError):
    """A findings file that does not read as one (a bug of fkref's own data: one line)."""


@dataclass(frozen=True)
class Findings:
    """An engine's recorded findings, as its data file lists them."""

    corpus: tuple[Finding, ...]  # what the corpus's cases are matched against
    outside_corpus: tuple[Finding, ...] = ()  # each reproduced by a test instead
    named: Mapping[str, tuple[Finding, ...]] = field(default_factory=dict)
    seen_with: str | None = None  # the file's default: the engine version its findings were seen with
    rules: tuple[Rule, ...] = ()  # the file's [[rule]] tables: what sets its behaviours off (fkref.engines.rules)

    def __getitem__(self, name: str) -> Finding:
        """The finding called ``name`` (its first, when it names one per robot)."""
        try:
            return self.named[name][0]
        except KeyError:
            raise KeyError(f"no finding named {name!r} (named: {', '.join(self.named) or 'none'})") from None

    def group(self, name: str) -> tuple[Finding, ...]:
        """Every finding of the entry called ``name`` (one per robot)."""
        self[name]  # the error that lists the names
        return self.named[name]


_FIELDS = {"name", "group", "robots", "status", "quantity", "summary", "seen_with", "links", "message", "outside_corpus"}


def _toml(path: Path) -> dict[str, Any]:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - Python 3.10
        import tomli as tomllib
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise FindingsError(f"{path}: {exc}") from None


def load_findings(path: str | Path, engine: str, seen_with: str | None = None) -> Findings:
    """The findings of ``engine`` in the TOML file at ``path`` (the format: this module's
    docstring), in the file's order. ``seen_with``: the version an entry was seen with
    when neither it nor the file says (a file two engines share)."""
    path = Path(path)
    data = _toml(path)
    default_seen_with = data.get("seen_with", seen_with)
    corpus: list[Finding] = []
    outside: list[Finding] = []
    named: dict[str, tuple[Finding, ...]] = {}
    groups: set[str] = set()  # the names in `named` that are groups
    for i, entry in enumerate(data.get("finding", [])):
        where = f"{path}: finding {i + 1}" + (f" ({entry['name']})" if "name" in entry else "")
        unknown = set(entry) - _FIELDS
        if unknown:
            raise FindingsError(f"{where}: unknown fields {sorted(unknown)} (known: {', '.join(sorted(_FIELDS))})")
        seen_with = entry.get("seen_with", default_seen_with)
        if not entry.get("robots") or not entry.get("status") or not entry.get("summary") or not seen_with:
            raise FindingsError(f"{where}: robots, status, summary and seen_with are required")
        made = tuple(
            Finding(engine, robot, entry["status"], entry["summary"], seen_with, links=tuple(entry.get("links", ())),
                    message=entry.get("message", ""), quantity=entry.get("quantity", "fk"))
            for robot in entry["robots"]
        )
        (outside if entry.get("outside_corpus") else corpus).extend(made)
        if "name" in entry:
            if entry["name"] in named:
                raise FindingsError(f"{where}: a second finding named {entry['name']!r}")
            named[entry["name"]] = made
        if "group" in entry:
            if entry["group"] in named and entry["group"] not in groups:
                raise FindingsError(f"{where}: group {entry['group']!r} is also a finding's name")
            groups.add(entry["group"])
            named[entry["group"]] = named.get(entry["group"], ()) + made
    try:
        rules = parse_rules(data.get("rule", []), engine, str(path))
    except RulesError as exc:
        raise FindingsError(str(exc)) from None
    return Findings(tuple(corpus), tuple(outside), named, default_seen_with, rules)


# fkref itself rejects these files of the corpus (engine "fkref"): broken upstream.
CORPUS_FINDINGS: tuple[Finding, ...] = load_findings(
    EDGE_CASES_DIR.parent / "findings.toml", "fkref").corpus
