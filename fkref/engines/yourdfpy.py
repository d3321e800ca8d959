"""yourdfpy: its own URDF parser and its own joint kinematics.

How it is driven, and why:
- loaded with ``load_meshes=False`` and no collision scene graph (FK needs no geometry);
- its public way, ``update_cfg`` then ``get_transform`` per link, costs about 1 ms per
  pose for Panda and 10 ms for Talos, mostly in the trimesh scene graph. The adapter
  computes what ``update_cfg`` computes, with yourdfpy's own
  ``URDF._forward_kinematics_joint`` for each moving joint (mimic joints included, which
  it resolves from the configuration just as ``update_cfg`` does), and composes the
  joint transforms down the tree once per pose;
- that also bypasses a flaw of the scene graph: trimesh's ``EnforcedForest.add_edge``
  keeps an edge's old transform when the new one is within 1e-8 of it, so results
  through ``get_transform`` depend on the previous pose. It is a finding of its own
  (``STALE_UPDATE`` in fkref/engines/yourdfpy.findings.toml, with a reproducer test);
- it has no floating base: the adapter composes the base pose onto its link poses.
Not adapted, so measured: it ignores the values of floating and planar joints, scales
prismatic motion by |axis| (no normalization), and does not follow chains of mimics.
The engine is imported by `YourdfpyEngine.load` only.
"""

from __future__ import annotations

import io
import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    FLOATING_BASE_COMPOSED,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    compose_floating_base,
    mimic_chains,
    names,
    one_line,
)
from fkref.engines.findings import load_findings
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["YourdfpyEngine"]

# yourdfpy logs a warning per pose for mimics of mimics; the harness measures the effect.
logging.getLogger("yourdfpy").setLevel(logging.ERROR)


FINDINGS = load_findings(Path(__file__).with_suffix(".findings.toml"), "yourdfpy")
# tests/engines/test_adapters.py reproduces it.
STALE_UPDATE = FINDINGS["STALE_UPDATE"]


@dataclass
class YourdfpyModel(EngineModel):
    urdf: Any = None  # yourdfpy.URDF
    actuated: list[str] = field(default_factory=list)  # yourdfpy's actuated joints, its order
    scalar: set[str] = field(default_factory=set)  # those that take a value (not planar/floating)
    dof_indices: list[Any] = field(default_factory=list)  # each actuated joint's entries of _cfg
    # Per pose, in update_cfg's order: actuated joints, then mimic joints.
    moving: list[Any] = field(default_factory=list)
    fixed: dict[str, np.ndarray] = field(default_factory=dict)  # child -> constant transform
    joint_of_child: dict[str, Any] = field(default_factory=dict)
    edges: list[tuple[str, str]] = field(default_factory=list)  # (child, parent), parents first
    root: str = ""

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        out = {self.root: np.broadcast_to(np.eye(4), (batch_size, 4, 4)).copy()}
        out.update({child: np.empty((batch_size, 4, 4)) for child, _ in self.edges})
        # One scalar per actuated joint; floating and planar joints get 0, which yourdfpy
        # ignores anyway (their values are lost either way: measured).
        columns = np.column_stack(
            [values[n][:, 0] if n in self.scalar else np.zeros(batch_size) for n in self.actuated]
            or [np.zeros(batch_size)]
        )
        urdf = self.urdf
        n_actuated = len(self.actuated)
        cfg = urdf._cfg
        for b in range(batch_size):
            for k, dofs in enumerate(self.dof_indices):  # what update_cfg stores, for mimics to read
                cfg[dofs] = columns[b, k]
            matrices = dict(self.fixed)
            for k, joint in enumerate(self.moving):
                q = float(columns[b, k]) if k < n_actuated else 0.0  # update_cfg passes 0.0 to mimics
                matrices[joint.child] = urdf._forward_kinematics_joint(joint, q=q)[0]
            for child, parent in self.edges:
                out[child][b] = out[parent][b] @ matrices[child]
        return compose_floating_base(self.robot, values, out)


class YourdfpyEngine(Engine):
    name = "yourdfpy"
    distribution = "yourdfpy"
    module = "yourdfpy"
    extra = "yourdfpy"
    findings = FINDINGS.corpus
    rules = FINDINGS.rules
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out floating and planar joints (values ignored), non-unit
    # axes (not normalized) and mimic chains (not followed): edge/floating_inside,
    # edge/planar_tilted, edge/axes, edge/mimic_chain.
    support = Support(misreads=(JointType.PLANAR, JointType.FLOATING), non_unit_axes=False, mimic_chains=False)
    driven = ("`load_meshes=False`; its own `_forward_kinematics_joint` per joint, as `update_cfg` computes, "
              "composed once per pose")
    adapts = "scene graph bypassed, floating base composed"

    def notes(self, robot: Robot) -> list[str]:
        mimics = sorted(robot.mimics)
        long_prismatic = [
            f"{j.name} (|axis| = {math.sqrt(sum(v * v for v in j.axis_written)):.3g})"
            for j in robot.joints
            if j.type is JointType.PRISMATIC and j.axis_written is not None
            and abs(math.sqrt(sum(v * v for v in j.axis_written)) - 1) > 1e-9
        ]
        multi = [j.name for j in robot.joints if j.type in (JointType.PLANAR, JointType.FLOATING)]
        order = [j.name for j in robot.joints]  # document order, as yourdfpy keeps them
        first_multi = min((order.index(n) for n in multi), default=None)
        misread = [n for n in mimics if first_multi is not None and order.index(robot.mimics[n].master) > first_multi]
        chains = mimic_chains(robot)
        notes = []
        if long_prismatic:
            notes.append(f"moves prismatic joints by q * |axis|, not q: {names(long_prismatic)}")
        if multi:
            notes.append(f"ignores the values of planar and floating joints ({names(multi)})")
        if chains:
            notes.append(f"does not follow mimics of mimics ({names(chains)}): they take 0 + offset")
        if misread:
            notes.append(f"reads the masters of {names(misread)} from the wrong configuration entry "
                         "(a floating or planar joint comes before them)")
        notes.append("through get_transform, drops a joint motion under 1e-8 from the previous pose (its scene "
                     "graph); the adapter bypasses the scene graph")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> YourdfpyModel:
        import yourdfpy

        try:
            model = yourdfpy.URDF.load(
                io.BytesIO(source.text.encode("utf-8")),
                load_meshes=False,
                build_scene_graph=True,
                build_collision_scene_graph=False,
                load_collision_meshes=False,
            )
        except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        types = {j.name: j.type for j in robot.joints}
        unknown = [n for n in model.actuated_joint_names if n not in types]
        if unknown:
            raise LoadFailed(f"yourdfpy has actuated joints fkref does not know: {unknown[:5]}")
        actuated = list(model.actuated_joint_names)
        by_name = {j.name: j for j in model.robot.joints}
        moving = [by_name[n] for n in actuated] + [j for j in model.robot.joints if j.mimic is not None]
        moving_children = {j.child for j in moving}
        fixed = {j.child: model._forward_kinematics_joint(j)[0] for j in model.robot.joints if j.child not in moving_children}
        by_child = {j.child: j.parent for j in robot.joints}
        adaptations = [
            Adaptation(
                "joint_kinematics_direct",
                "yourdfpy's own joint transforms (as update_cfg computes them) composed once per pose, "
                "bypassing its scene graph",
            ),
        ]
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_COMPOSED)
        return YourdfpyModel(
            robot=robot,
            adaptations=adaptations,
            missing_links={},
            urdf=model,
            actuated=actuated,
            scalar={n for n in actuated if types[n] not in (JointType.FLOATING, JointType.PLANAR)},
            dof_indices=list(model.actuated_dof_indices),
            moving=moving,
            fixed=fixed,
            edges=[(link, by_child[link]) for link in robot.link_names if link in by_child],
            root=robot.root_link,
        )
