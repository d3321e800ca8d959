"""Known engine behaviours as rules that apply to any model: a recorded finding names the
corpus robots it was seen on; a rule says what sets it off (a trigger computed from the
parsed model, `fkref.engines.triggers`) and so explains the same disagreement on a
user's model, naming the finding, the joints that trigger it and the links it moves.

A rule explains a result only when the engine, the status and the quantity are the
rule's, its trigger fires on the model, and (a disagreement) every disagreeing link is
one the trigger predicts; anything else stays unexplained. Rules live in each engine's
findings file as ``[[rule]]`` tables:

    [[rule]]
    name = "CLIPS_TO_LIMITS"
    status = "disagree"               # or load_failed (then `message` must appear)
    quantities = ["fk"]               # default: every quantity
    trigger = "limits_exclude_zero"   # a name of fkref.engines.triggers.TRIGGERS
    summary = "what the engine does differently"
    message = "..."                   # load_failed: a fragment of the engine's message
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from fkref.engines.status import Match, Status
from fkref.engines.triggers import TRIGGERS, Trigger, fire

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["Rule", "RulesError", "parse_rules", "explain"]

_FIELDS = {"name", "status", "quantities", "trigger", "summary", "message"}


class RulesError(ValueError):
    """A ``[[rule]]`` table that is not one."""


@dataclass(frozen=True)
class Rule:
    engine: str
    name: str
    status: str
    trigger: str
    summary: str
    quantities: tuple[str, ...] = ("fk", "jacobian", "com")
    message: str = ""


def parse_rules(entries: Iterable[Mapping[str, Any]], engine: str, where: str) -> tuple[Rule, ...]:
    """The ``[[rule]]`` tables of ``engine``'s findings file (``where`` names it)."""
    rules = []
    for i, entry in enumerate(entries):
        at = f"{where}: rule {i + 1}" + (f" ({entry['name']})" if "name" in entry else "")
        unknown = set(entry) - _FIELDS
        if unknown:
            raise RulesError(f"{at}: unknown fields {sorted(unknown)} (known: {', '.join(sorted(_FIELDS))})")
        missing = [k for k in ("name", "status", "trigger", "summary") if not entry.get(k)]
        if missing:
            raise RulesError(f"{at}: {', '.join(missing)} required")
        if entry["trigger"] not in TRIGGERS:
            raise RulesError(f"{at}: no trigger {entry['trigger']!r} (triggers: {', '.join(TRIGGERS)})")
        if entry["status"] not in (Status.DISAGREE, Status.LOAD_FAILED):
            raise RulesError(f"{at}: status {entry['status']!r}: a rule explains a disagree or a load_failed")
        if entry["status"] == Status.LOAD_FAILED and not entry.get("message"):
            raise RulesError(f"{at}: a load_failed rule needs the message fragment it explains")
        rules.append(Rule(engine, entry["name"], entry["status"], entry["trigger"], entry["summary"],
                          tuple(entry.get("quantities", ("fk", "jacobian", "com"))), entry.get("message", "")))
    return tuple(rules)


def _link_of(entry: str) -> str:
    """A disagreeing entry's link: ``"arm [world]"`` (a Jacobian's) -> ``"arm"``."""
    return entry.rsplit(" [", 1)[0] if entry.endswith("]") else entry


def explain(rules: Iterable[Rule], robot: Robot, status: str, quantity: str, links: Iterable[str],
            reason: str) -> dict[str, Any] | None:
    """The result's explanation (a report's ``finding`` entry, matched), or None:
    unexplained. A load failure: the first rule whose trigger fires and whose message
    fragment the engine's message holds. A disagreement: the rules whose triggers fire,
    together, when every disagreeing link is one of the links they predict (the centre
    of mass, which sums every link, by any of them)."""
    links = list(links)
    fired: list[tuple[Rule, Trigger]] = []
    for rule in rules:
        if rule.status != status or quantity not in rule.quantities:
            continue
        trigger = fire(rule.trigger, robot)
        if trigger is None:
            continue
        if status == Status.LOAD_FAILED:
            if rule.message in reason:
                fired = [(rule, trigger)]
                break
            continue
        fired.append((rule, trigger))
    if not fired or (status == Status.DISAGREE and not links):
        return None
    if status == Status.DISAGREE and not all(e in ("com", "com_jacobian") for e in links):
        wanted = {_link_of(e) for e in links}
        if not wanted <= set().union(*(t.links for _, t in fired)):
            return None  # some link no known behaviour predicts: unexplained
        # The fewest rules that cover them, the widest first: a rule whose links the others
        # already cover (a mimic within its limits under a clipped joint) explains nothing.
        left, chosen = set(wanted), []
        for rule, trigger in sorted(fired, key=lambda rt: -len(rt[1].links & wanted)):
            if trigger.links & left:
                chosen.append((rule, trigger))
                left -= trigger.links
        fired = chosen
    engine = fired[0][0].engine
    return {"summary": "; ".join(r.summary for r, _ in fired), "seen_with": "", "match": str(Match.EXPLAINED),
            "rule": ", ".join(r.name for r, _ in fired),
            "detail": f"{engine}'s known behaviour{'s' if len(fired) > 1 else ''} "
                      + "; ".join(f"{r.name}, set off by {t.text()}" for r, t in fired),
            "trigger": sorted({name for _, t in fired for name, _ in t.joints}),
            "trigger_kind": fired[0][1].kind if len({t.kind for _, t in fired}) == 1 else "element"}

