"""yourdfpy: its own URDF parser, FK through ``update_cfg`` and its scene graph.

How it is driven, and why:
- loaded with ``load_meshes=False`` and no collision scene graph (FK needs no geometry);
- ``update_cfg`` takes the actuated joints (yourdfpy follows mimic joints itself);
- querying ``get_transform`` per link walks the scene graph each time (about 1.5 ms per
  pose for Panda): instead the adapter reads, once per pose, the per-joint transforms
  that ``update_cfg`` wrote into the scene graph's edges and composes them down the
  tree: the same products yourdfpy's graph would form, done once;
- the scene graph (trimesh's ``EnforcedForest.add_edge``) silently keeps an edge's old
  transform when the new one is within 1e-8 of it, so results would depend on the
  previous pose: before each pose the adapter marks the edges ``update_cfg`` writes as
  stale (NaN), so every update lands. The dropped updates are a finding of their own
  (``YOURDFPY_STALE_UPDATE`` in adapters/findings.py, with a reproducer test);
- it has no floating base: the adapter composes the base pose onto its link poses.
Not adapted, so measured: it ignores the values of floating and planar joints, scales
prismatic motion by |axis| (no normalization), and does not follow chains of mimics.
"""

from __future__ import annotations

import importlib.metadata
import io
import logging
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import yourdfpy

import fkref
from fkref.model import JointType
from fkref.spatial import make_transform, quat_wxyz_to_matrix

from .base import Adaptation, Engine, EngineModel, LoadFailed, one_line

__all__ = ["YourdfpyEngine"]

# yourdfpy logs a warning per pose for mimics of mimics; the harness measures the effect.
logging.getLogger("yourdfpy").setLevel(logging.ERROR)


@dataclass
class YourdfpyModel(EngineModel):
    urdf: yourdfpy.URDF = None
    actuated: list[str] = field(default_factory=list)
    scalar: set[str] = field(default_factory=set)
    # (child link, parent link) in an order where every parent comes first.
    edges: list[tuple[str, str]] = field(default_factory=list)
    # (parent, child) scene-graph edges that update_cfg writes: actuated and mimic joints.
    moving_edges: list[tuple[str, str]] = field(default_factory=list)
    root: str = ""

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        out = {self.root: np.broadcast_to(np.eye(4), (batch_size, 4, 4)).copy()}
        out.update({child: np.empty((batch_size, 4, 4)) for child, _ in self.edges})
        edge_data = self.urdf.scene.graph.transforms.edge_data
        stale = np.full((4, 4), np.nan)
        # yourdfpy keeps one scalar per actuated joint and ignores it for floating and
        # planar joints; they get 0 (their values are lost either way: measured).
        columns = [values[n][:, 0] if n in self.scalar else np.zeros(batch_size) for n in self.actuated]
        for b in range(batch_size):
            for key in self.moving_edges:
                edge_data[key]["matrix"] = stale
            self.urdf.update_cfg(np.array([c[b] for c in columns]))
            for child, parent in self.edges:
                out[child][b] = out[parent][b] @ edge_data[(parent, child)]["matrix"]
        base = self.robot.floating_base
        if base:
            v = values[base]
            T_world_root = make_transform(quat_wxyz_to_matrix(v[:, 3:7]), v[:, :3])
            out = {name: T_world_root @ T for name, T in out.items()}
        return out


class YourdfpyEngine(Engine):
    name = "yourdfpy"

    def version(self) -> str:
        return importlib.metadata.version("yourdfpy")

    def load(self, robot: fkref.Robot, urdf: str) -> YourdfpyModel:
        try:
            model = yourdfpy.URDF.load(
                io.BytesIO(urdf.encode("utf-8")),
                load_meshes=False,
                build_scene_graph=True,
                build_collision_scene_graph=False,
                load_collision_meshes=False,
            )
        except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        types = {j.name: j.type for j in robot.joints}
        for name in model.actuated_joint_names:
            if name not in types:
                raise LoadFailed(f"yourdfpy has an actuated joint fkref does not know: {name!r}")
        actuated = list(model.actuated_joint_names)
        scalar = {n for n in actuated if types[n] not in (JointType.FLOATING, JointType.PLANAR)}
        adaptations = [
            Adaptation("poses_composed_once", "link poses composed once per pose from yourdfpy's joint transforms"),
            Adaptation("scene_graph_updates_forced", "scene-graph edges marked stale before each pose, so no update is dropped"),
        ]
        if robot.floating_base:
            adaptations.append(Adaptation("floating_base_composed", "floating base pose composed by the adapter"))
        by_child = {j.child: j.parent for j in robot.joints}
        edges = [(link, by_child[link]) for link in robot.link_names if link in by_child]
        moving_edges = [(j.parent, j.child) for j in model.robot.joints if j.name in scalar or j.mimic is not None]
        return YourdfpyModel(
            robot=robot,
            adaptations=adaptations,
            missing_links={},
            urdf=model,
            actuated=actuated,
            scalar=scalar,
            edges=edges,
            moving_edges=moving_edges,
            root=robot.root_link,
        )
