"""Known engine discrepancies: what each engine does differently from the URDF spec.

Each `Finding` is expected, and asserted strictly by the conformance suite: a finding
that disappears fails the suite (so we learn an engine was fixed) just as a new
disagreement does. ``links`` lists exactly the links that disagree; every other link
must still agree. ``seen_with`` is the engine version where it was observed.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from fkref.harness.verdict import Match, Status

__all__ = ["Finding", "FINDINGS", "finding_for", "match_finding", "YOURDFPY_STALE_UPDATE"]

FLOATING_BASE = "+floating_base"  # suffix of a case whose robot has a floating base


@dataclass(frozen=True)
class Finding:
    engine: str
    robot: str  # registry name, with FLOATING_BASE appended for floating-base variants
    status: str  # "disagree", "load_failed" or "unsupported"
    summary: str
    seen_with: str
    links: tuple[str, ...] = ()  # for "disagree": exactly the links that disagree
    message: str = ""  # for load_failed / unsupported / invalid: a fragment of the message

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


def _both(finding: Finding) -> list[Finding]:
    """The finding on the robot and on its floating-base variant."""
    return [finding, Finding(**{**finding.__dict__, "robot": finding.robot + FLOATING_BASE})]


_PK = "pytorch-kinematics 0.10.0"
_YOURDFPY = "yourdfpy 0.0.60"
_PIN = "pin 4.1.0"
_MUJOCO = "mujoco 4.0.1"
_ERD = "example-robot-data 6.0.0"

FINDINGS: list[Finding] = [
    # fkref itself rejects these files of the corpus (engine "fkref"): broken upstream.
    Finding("fkref", "ur3", "invalid", "an empty <robot/> without a name", _ERD, message="<robot>: missing attribute 'name'"),
    Finding(
        "fkref", "alex_psyonic_hands", "invalid", "its mimics name a joint, index_q1, that does not exist", _ERD,
        message="<mimic joint='index_q1'>: no such joint",
    ),
    # pytorch-kinematics
    Finding("pytorch-kinematics", "edge/floating_then_mimic", "unsupported", "floating joints are not supported", _PK, message="floating"),
    *_both(
        Finding(
            "pytorch-kinematics", "edge/axes", "disagree",
            "a missing <axis> defaults to (0, 0, 1), not the specification's (1, 0, 0)",
            _PK, links=("l4", "l5"),
        )
    ),
    *_both(
        Finding("pytorch-kinematics", "edge/floating_inside", "unsupported", "floating joints are not supported", _PK, message="floating")
    ),
    *_both(
        Finding("pytorch-kinematics", "edge/planar_tilted", "unsupported", "planar joints are not supported", _PK, message="planar")
    ),
    Finding(
        "pytorch-kinematics", "icub", "load_failed",
        "its parser rejects a <material><texture> without a filename", _PK, message="texture",
    ),
    Finding(
        "pytorch-kinematics", "icub_reduced", "load_failed",
        "its parser rejects a <material><texture> without a filename", _PK, message="texture",
    ),
    Finding(
        "pytorch-kinematics", "pr2", "load_failed",
        "its parser fails on a <transmission> it does not know (pr2_mechanism_model)", _PK, message="transmission",
    ),
    Finding(
        "pytorch-kinematics", "romeo_laas_small", "load_failed",
        "its parser rejects a <material><texture> without filename", _PK, message="texture",
    ),
    Finding(
        "pytorch-kinematics", "quadrotor_base", "load_failed",
        "a URDF with no joint at all crashes its parser (UnboundLocalError)", _PK, message="UnboundLocalError",
    ),
    # yourdfpy
    *_both(
        Finding(
            "yourdfpy", "edge/axes", "disagree",
            "prismatic motion scales with |axis|: a non-unit axis is not normalized", _YOURDFPY,
            links=("l2", "l3", "l4", "l5"),
        )
    ),
    *_both(
        Finding(
            "yourdfpy", "edge/floating_inside", "disagree",
            "floating joint values are ignored (the child stays at the joint origin)", _YOURDFPY,
            links=("free_body", "free_arm"),
        )
    ),
    *_both(
        Finding(
            "yourdfpy", "edge/planar_tilted", "disagree",
            "planar joint values are ignored (the child stays at the joint origin)", _YOURDFPY,
            links=("slider", "arm"),
        )
    ),
    *_both(
        Finding(
            "yourdfpy", "edge/mimic_chain", "disagree",
            "a mimic of a mimic is not followed: the joint takes 0 + offset", _YOURDFPY, links=("c",),
        )
    ),
    Finding(
        "yourdfpy", "edge/floating_then_mimic", "disagree",
        "floating joint values are ignored; and a mimic reads its master's value at the master's index among the "
        "actuated joints, not at its coordinate's index, so after a floating or planar joint it reads the wrong one",
        _YOURDFPY, links=("free", "b"),
    ),
    # Pinocchio
    *_both(
        Finding(
            "pinocchio", "edge/planar_tilted", "disagree",
            "JointModelPlanar ignores the URDF axis: the plane's normal is always z", _PIN,
            links=("slider", "arm"),
        )
    ),
    Finding(
        "pinocchio", "edge/mimic_continuous", "disagree",
        "a mimic of a continuous joint sees the master's angle only modulo 2 pi (stored as cos, sin), "
        "so with a non-integer multiplier the follower is wrong beyond +-pi", _PIN, links=("follower",),
    ),
    # MuJoCo
    *_both(
        Finding(
            "mujoco", "edge/floating_inside", "unsupported",
            "a free joint is only allowed at the top of the tree", _MUJOCO, message="free joint can only be used on top level",
        )
    ),
    Finding(
        "mujoco", "edge/floating_then_mimic", "unsupported",
        "a free joint is only allowed at the top of the tree", _MUJOCO, message="free joint can only be used on top level",
    ),
    Finding(
        "mujoco", "ur5_robot" + FLOATING_BASE, "unsupported",
        "a root link named 'world' becomes MuJoCo's world body, which cannot float", _MUJOCO, message="world body",
    ),
]


def finding_for(engine: str, robot: str) -> Finding | None:
    for finding in FINDINGS:
        if finding.engine == engine and finding.robot == robot:
            return finding
    return None


# Found by this suite's Hypothesis search (a1, FR_hip_joint moved from ~1e-9 to 1e-300):
# yourdfpy's scene graph is trimesh's EnforcedForest, whose add_edge keeps the old edge
# when the new matrix is allclose (atol 1e-8) to it. A joint moved by less than ~1e-8
# rad or m keeps its previous pose, so get_transform depends on the previous pose. The
# adapter bypasses the scene graph (see adapters/yourdfpy.py); tests/test_adapters.py
# reproduces the finding through yourdfpy's public API on a fresh model.
YOURDFPY_STALE_UPDATE = Finding(
    "yourdfpy", "edge/joint_types", "stale_update",
    "update_cfg drops a joint motion within 1e-8 of the previous transform (trimesh add_edge allclose)",
    _YOURDFPY,
)
