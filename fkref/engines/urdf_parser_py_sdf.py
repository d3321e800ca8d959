"""The SDFormat parser kinpy and pytorch-kinematics both carry (a copy of
urdf_parser_py's ``sdf.py``, with each its own ``sdf.py`` chain builder): what it fails to
load, found once for both (`SDF_FINDINGS_FILE`, which `load_findings_with_sdf` appends to
an engine's own findings), and what its reader does with a model, in plain words
(`sdf_notes`)."""

from __future__ import annotations

from pathlib import Path

from fkref.engines.base import names
from fkref.engines.findings import Findings, load_findings
from fkref.model.elements import JointType
from fkref.robot import Robot

__all__ = ["SDF_FINDINGS_FILE", "load_findings_with_sdf", "sdf_notes"]

# Its parser's load failures, without a seen_with: each engine's own version applies.
SDF_FINDINGS_FILE = Path(__file__).with_suffix(".findings.toml")


def load_findings_with_sdf(path: Path, engine: str) -> Findings:
    """``engine``'s findings in its file at ``path``, then its SDFormat parser's load
    failures (`SDF_FINDINGS_FILE`, seen with the version ``path`` states in its top-level
    ``seen_with``); a group of both files' entries is one group, in that order."""
    own = load_findings(path, engine)
    shared = load_findings(SDF_FINDINGS_FILE, engine, seen_with=own.seen_with)
    named = dict(own.named)
    for name, found in shared.named.items():
        named[name] = named.get(name, ()) + found
    return Findings(own.corpus + shared.corpus, own.outside_corpus + shared.outside_corpus, named, own.seen_with,
                    own.rules + shared.rules)


def sdf_notes(robot: Robot) -> list[str]:
    """What its SDFormat reader does with ``robot``, read off fkref's model of it (`fkref.readers.sdf.reader`:
    a joint with a <pose> leads into the auxiliary link ``<joint>#frame``)."""
    posed = [j.name for j in robot.joints if robot.link(j.child).auxiliary]
    notes = []
    if posed:
        notes.append(f"ignores the <pose> of the joints {names(posed)}: their frames are their children's")
    continuous = [j.name for j in robot.joints if j.type is JointType.CONTINUOUS]
    if continuous:
        notes.append(f"fails on continuous joints ({names(continuous)})")
    nested = [link for link in robot.named_links if "::" in link]
    if nested:
        notes.append(f"reads no nested models (their links {names(nested)})")
    if robot.root_link == "world":
        notes.append("fails on a joint to the world")
    notes.append("ignores @relative_to, @expressed_in, <use_parent_model_frame> and 1.4's model-frame axes")
    return notes
