"""ikpy: a serial-chain engine; ``Chain.from_urdf_file`` per root-to-leaf path, ``forward_kinematics``.

How it is driven, and why:
- ikpy builds one serial chain following one path of the URDF tree (its users pick it
  with ``base_elements``); a tree is checked whole as one chain per root-to-leaf path,
  each built with ``base_elements = [root, joint, link, ..., leaf]`` from a temporary
  copy of the URDF, with its default symbolic (sympy) joint matrices, in float64;
  every link lies on some path, so every link gets a pose (from the first path that
  reaches it);
- ``chain.forward_kinematics(joints, full_kinematics=True)`` per pose (it takes one
  configuration): entry 0 is its origin link (the root link's frame), entry k the child
  link of the k-th URDF joint on the path; ``active_links_mask`` marks the fixed joints
  inactive (FK reads every entry either way);
- mimic joints are read as ordinary joints (``<mimic>`` is ignored): the adapter drives
  them with their values;
- it has no floating base: the adapter composes the base pose onto its link poses.
Not adapted, so measured: an axis is used as written, not normalized (a non-unit axis
scales prismatic motion and skews revolute rotations). Unsupported: planar and floating
joints (its parser raises "Unknown joint type").
The engine is imported by `IkpyEngine.load` only.
"""

from __future__ import annotations

import math
import os
import tempfile
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    FLOATING_BASE_COMPOSED,
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    compose_floating_base,
    ignored_mimics,
    names,
    one_line,
)
from fkref.engines.findings import load_findings
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["IkpyEngine"]


FINDINGS = load_findings(Path(__file__).with_suffix(".findings.toml"), "ikpy")

ONE_CHAIN_PER_PATH = Adaptation("one_chain_per_path", "one ikpy chain per root-to-leaf path")


@dataclass
class IkpyModel(EngineModel):
    # Per chain: the chain, the fkref joint driving each of its entries (None: origin
    # link or fixed joint), and the links it provides as (link, entry index).
    chains: list[tuple[Any, list[str | None], list[tuple[str, int]]]] = field(default_factory=list)

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        out: dict[str, np.ndarray] = {}
        for chain, drivers, provided in self.chains:
            joints = np.zeros((batch_size, len(drivers)))
            for k, name in enumerate(drivers):
                if name is not None:
                    joints[:, k] = values[name][:, 0]
            poses = {link: np.empty((batch_size, 4, 4)) for link, _ in provided}
            for b in range(batch_size):
                frames = chain.forward_kinematics(list(joints[b]), full_kinematics=True)
                for link, k in provided:
                    poses[link][b] = frames[k]
            out.update(poses)
        return compose_floating_base(self.robot, values, out)


def root_to_leaf_paths(robot: Robot) -> list[list[Any]]:
    """Every root-to-leaf path as its joints, in document order of the children."""
    children: dict[str, list[Any]] = {}
    for joint in robot.joints:
        children.setdefault(joint.parent, []).append(joint)
    paths: list[list[Any]] = []
    stack: list[tuple[str, list[Any]]] = [(robot.root_link, [])]
    while stack:
        link, path = stack.pop()
        below = children.get(link, [])
        if not below:
            paths.append(path)
        for joint in reversed(below):
            stack.append((joint.child, path + [joint]))
    return paths


class IkpyEngine(Engine):
    name = "ikpy"
    distribution = "ikpy"
    module = "ikpy"
    imports = ("ikpy.chain", "ikpy.logs")
    extra = "ikpy"
    findings = FINDINGS.corpus
    rules = FINDINGS.rules
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out planar and floating joints (unsupported) and non-unit
    # axes (used as written: edge/axes).
    support = Support(lacks=PLANAR_AND_FLOATING, why="a serial chain of revolute, continuous, prismatic and fixed joints",
                      non_unit_axes=False)
    driven = "`Chain.from_urdf_file(base_elements=path)` per root-to-leaf path, `forward_kinematics(full_kinematics=True)` per pose"
    adapts = "one chain per root-to-leaf path, mimic joints driven by the adapter, floating base composed"

    def notes(self, robot: Robot) -> list[str]:
        non_unit = [
            f"{j.name} (|axis| = {math.sqrt(sum(v * v for v in j.axis_written)):.3g})"
            for j in robot.joints
            if j.type.has_axis and j.axis_written is not None
            and abs(math.sqrt(sum(v * v for v in j.axis_written)) - 1) > 1e-9
        ]
        notes = []
        if non_unit:
            notes.append(f"uses axes as written, not normalized: {names(non_unit)}")
        notes += ignored_mimics(robot)
        notes += self.support.notes(robot, self.formats)
        notes.append(f"a serial-chain engine: {len(root_to_leaf_paths(robot))} chains, one per root-to-leaf path")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> IkpyModel:
        self.support.check(robot, self.name)
        import ikpy.chain
        import ikpy.logs

        ikpy.logs.logger.setLevel("ERROR")
        chains = []
        seen: set[str] = set()
        with tempfile.TemporaryDirectory(prefix="fkref_ikpy_") as tmp:
            path = os.path.join(tmp, "model.urdf")
            with open(path, "w", encoding="utf-8") as f:
                f.write(source.text)
            for joints in root_to_leaf_paths(robot):
                elements = [robot.root_link]
                for joint in joints:
                    elements += [joint.name, joint.child]
                mask = [False] + [j.type is not JointType.FIXED for j in joints]
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        chain = ikpy.chain.Chain.from_urdf_file(
                            path, base_elements=elements, active_links_mask=mask,
                            name=joints[-1].child if joints else robot.root_link,
                        )
                except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
                    raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
                got = [link.name for link in chain.links[1:]]
                if got != [j.name for j in joints]:
                    raise LoadFailed(f"ikpy followed {got[:5]}, not the path {[j.name for j in joints][:5]}")
                drivers: list[str | None] = [None, *(None if j.type is JointType.FIXED else j.name for j in joints)]
                links = [robot.root_link] + [j.child for j in joints]
                provided = [(link, k) for k, link in enumerate(links) if link not in seen]
                seen.update(link for link, _ in provided)
                chains.append((chain, drivers, provided))
        adaptations = [ONE_CHAIN_PER_PATH]
        if robot.mimics:
            adaptations.append(MIMIC_DRIVEN)
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_COMPOSED)
        missing = {link: "on no root-to-leaf chain" for link in robot.link_names if link not in seen}
        return IkpyModel(robot=robot, adaptations=adaptations, missing_links=missing, chains=chains)
