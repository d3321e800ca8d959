"""Robotics Toolbox for Python: ``URDF_file`` into a ``Robot`` (ETS links), ``fkine_all`` per pose.

How it is driven, and why:
- the URDF text (geometry stripped, below) is written to a temporary ``model.urdf`` and read with
  ``roboticstoolbox.models.URDF.URDFRobot.URDF_file`` (what ``URDFRobot`` and the
  deprecated ``Robot.URDF`` call), then ``Robot(elinks, name=...)``; that runs xacro
  (xacrodoc) on the file first, as it does for every user;
- visual and collision geometry is stripped: its loader rejects a URDF whose
  mesh files it cannot find (``package://`` of a package xacro does not know, absolute
  paths of another machine), and FK needs no geometry;
- ``robot.fkine_all(q)`` per pose (it takes one configuration), in float64; it keeps
  every URDF link, fixed-joint children included, and ``T[link.number]`` is that
  link's pose in the base frame (the root link's: its ``base`` is the identity);
- ``q`` is ordered by each link's ``jindex`` (``link._joint_name`` is the URDF joint);
- mimic joints are parsed but not followed (ordinary joints there): the adapter drives
  them with their values;
- it has no floating base: the adapter composes the base pose onto its link poses;
- Jacobians: each link's ETS from the base once (what ``robot.ets(end=link)`` and so
  ``robot.jacob0(q, end=link)`` build on every call: the base link's own ETS times each
  link's down the path, fixed-joint children included; built from its parent's, as
  ``robot.ets`` is too slow on long chains), then per pose
  ``ets.jacob0(q)`` (world_aligned: base-frame axes) and ``ets.jacobe(q)`` (local: the
  link's axes), both the velocity of the link origin and the angular velocity, float64.
  Their columns are the ETS's joints, in path order (``ets.jindices``); mimic joints
  are independent there, their columns are folded into their masters'. With a floating
  base none: its Jacobians have no base columns (the adapter composes the base into
  poses only). It computes no centre of mass of the whole robot (links carry ``m``
  and ``r``, nothing sums them).
Not adapted, so measured: an axis with two or more non-zero components is mishandled
(the child is turned by 1 rad and moves about another axis; its Jacobians are those of
that wrong kinematics); a <transmission> naming
a missing joint fails the load. Unsupported: planar and floating joints (its ETS has
only Rx/Ry/Rz/tx/ty/tz: its loader turns them silently into fixed joints).
The engine is imported by `RoboticstoolboxEngine.load` only.
"""

from __future__ import annotations

import contextlib
import io
import os
import tempfile
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    FLOATING_BASE_COMPOSED,
    GEOMETRY_STRIPPED,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    column_map,
    compose_floating_base,
    ignored_mimics,
    names,
    one_line,
    strip_geometry,
)
from fkref.engines.findings import load_findings
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["RoboticstoolboxEngine"]




def prepare_urdf(urdf: str) -> str:
    """The URDF without visual and collision geometry (see the module docstring)."""
    return ET.tostring(strip_geometry(urdf), encoding="unicode")


# fkref's Jacobian frames and the ETS method computing each (jacob0: base frame axes,
# jacobe: the end link's; both the velocity of the link origin and the angular velocity).
_JACOBIANS = {"world_aligned": "jacob0", "local": "jacobe"}


FINDINGS = load_findings(Path(__file__).with_suffix(".findings.toml"), "roboticstoolbox")


@dataclass
class RoboticstoolboxModel(EngineModel):
    rtb_robot: Any = None  # roboticstoolbox.Robot
    n: int = 0
    columns: list[tuple[int, str]] = field(default_factory=list)  # (jindex, fkref joint)
    numbers: dict[str, int] = field(default_factory=dict)  # link -> index into fkine_all
    # link -> (its ETS from the base, the jindex of each of that ETS's Jacobian columns), by `_chains`
    chains: dict[str, tuple[Any, np.ndarray]] = field(default_factory=dict)
    velocity_map: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # (n, nv): J_fkref = J_rtb @ it

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        q = np.zeros((batch_size, self.n))
        for j, name in self.columns:
            q[:, j] = values[name][:, 0]
        out = {link: np.empty((batch_size, 4, 4)) for link in self.numbers}
        for b in range(batch_size):
            T = self.rtb_robot.fkine_all(q[b]).A  # list of (4, 4) arrays, base first
            for link, k in self.numbers.items():
                out[link][b] = T[k]
        return compose_floating_base(self.robot, values, out)

    def _chains(self) -> dict[str, tuple[Any, np.ndarray]]:
        """Each link's ETS from the base, built once on first use, as ``robot.ets(end=link)``
        builds it (the base link's own ETS times each link's down the path) but from its
        parent's: one product per link (``robot.ets`` walks the path again for each link:
        110 s on the 241-link chain, this 1 s)."""
        if not self.chains:
            cache: dict[str, Any] = {}
            by_name = {link.name: link for link in self.rtb_robot.links}
            for name in self.numbers:
                path, link = [], by_name[name]
                while link is not None and link.name not in cache:  # up to a link already done
                    path.append(link)
                    link = link.parent
                for link in reversed(path):
                    parent = link.parent
                    cache[link.name] = link.ets if parent is None else cache[parent.name] * link.ets
                ets = cache[name]
                self.chains[name] = (ets, np.asarray(ets.jindices, dtype=int).reshape(-1))
        return self.chains

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        """``ets.jacob0(q)`` (world_aligned) or ``ets.jacobe(q)`` (local) per link and pose,
        ``ets`` the link's ETS from the base (`_chains`: what ``robot.jacob0(q, end=link)`` evaluates)."""
        if frame not in _JACOBIANS:
            raise ValueError(f"roboticstoolbox computes no Jacobian in {frame!r}")
        method = _JACOBIANS[frame]
        q = np.zeros((batch_size, self.n))
        for j, name in self.columns:
            q[:, j] = values[name][:, 0]
        out = {}
        for link, (ets, jindices) in self._chains().items():
            J = np.zeros((batch_size, 6, self.n))  # one column per jindex
            evaluate = getattr(ets, method)
            for b in range(batch_size):
                J[b][:, jindices] = evaluate(q[b])
            out[link] = J @ self.velocity_map
        return out


class RoboticstoolboxEngine(Engine):
    name = "roboticstoolbox"
    distribution = "roboticstoolbox-python"
    module = "roboticstoolbox"
    imports = ("roboticstoolbox", "roboticstoolbox.models.URDF.URDFRobot")
    extra = "roboticstoolbox"
    findings = FINDINGS.corpus
    rules = FINDINGS.rules
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out planar and floating joints (unsupported) and axes off
    # x, y, z (edge/roboticstoolbox_oblique_axis; the option also drops scaled axes along
    # x, y, z, which it normalizes correctly: edge/axes's long_axis_revolute agrees).
    support = Support(lacks=PLANAR_AND_FLOATING, why="its loader makes them fixed", then=": it loads them as fixed",
                      non_unit_axes=False)
    driven = "`URDF_file` (xacro first) into `Robot`, `fkine_all(q)` per pose; each link's ETS `jacob0(q)` / `jacobe(q)`"
    adapts = ("geometry stripped, mimic joints driven by the adapter, floating base composed; Jacobian columns "
              "mapped from `jindices`, mimic columns folded (no Jacobian with a floating base)")
    jacobians = ("world_aligned, local: each link's ETS `jacob0` / `jacobe`; columns from `jindices`, mimic columns "
                 "folded; none with a floating base (it has none)")

    def notes(self, robot: Robot) -> list[str]:
        oblique = [j.name for j in robot.joints if j.axis_written is not None
                   and sum(1 for v in j.axis_written if v != 0) >= 2]
        notes = []
        if oblique:
            notes.append(f"turns the child of {names(oblique)} by 1 rad and moves it about the wrong axis "
                         "(an axis off x, y and z)")
        notes += ignored_mimics(robot)
        notes += self.support.notes(robot, self.formats)
        return notes

    def load(self, robot: Robot, source: ModelSource) -> RoboticstoolboxModel:
        self.support.check(robot, self.name)
        with warnings.catch_warnings(), contextlib.redirect_stdout(io.StringIO()):
            warnings.simplefilter("ignore")
            import roboticstoolbox as rtb
            from roboticstoolbox.models.URDF.URDFRobot import URDF_file

            with tempfile.TemporaryDirectory(prefix="fkref_rtb_") as tmp:
                # On a parse error it saves the expanded URDF to the temporary directory
                # "for inspection": in ours, so that it is cleaned up.
                path = os.path.join(tmp, "model.urdf")
                with open(path, "w", encoding="utf-8") as f:
                    f.write(prepare_urdf(source.text))
                saved_tempdir, tempfile.tempdir = tempfile.tempdir, tmp
                try:
                    elinks, name, _ = URDF_file(path)
                    model = rtb.Robot(elinks, name=name)
                except Exception as exc:  # noqa: BLE001 - its parser (and xacro) raise many kinds
                    # (less where it saved the expanded URDF: that directory is removed)
                    message = str(exc).split(" expanded URDF written to ")[0]
                    raise LoadFailed(one_line(f"{type(exc).__name__}: {message}")) from None
                finally:
                    tempfile.tempdir = saved_tempdir
        joint_names = set(robot.joint_names) | set(robot.mimics)
        columns: list[tuple[int, str]] = []
        unknown: list[str] = []
        for link in model.links:
            if link.isjoint:
                joint = getattr(link, "_joint_name", None)
                if joint in joint_names and link.jindex is not None:  # a joint's link has its column
                    columns.append((link.jindex, joint))
                else:
                    unknown.append(joint or link.name)
        if unknown:
            raise LoadFailed(f"roboticstoolbox has joints fkref does not know: {unknown[:5]}")
        numbers = {link.name: link.number for link in model.links}
        wanted = {link: numbers[link] for link in robot.link_names if link in numbers}
        missing = {link: "no link of that name in the roboticstoolbox robot" for link in robot.link_names
                   if link not in numbers}
        adaptations = [GEOMETRY_STRIPPED]
        if robot.mimics:
            adaptations.append(MIMIC_DRIVEN)
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_COMPOSED)
        jacobian_frames: tuple[str, ...] = ()
        if not robot.floating_base:
            # No floating base in roboticstoolbox: its Jacobians have no base columns (the
            # adapter composes the base into poses only), so floating-base models get none.
            jacobian_frames = tuple(_JACOBIANS)
            if robot.mimics:
                adaptations.append(MIMIC_COLUMNS_FOLDED)
        return RoboticstoolboxModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            rtb_robot=model,
            n=model.n,
            columns=columns,
            numbers=wanted,
            velocity_map=column_map(robot, {joint: j for j, joint in columns}, model.n),
            jacobian_frames=jacobian_frames,
            not_computed={} if jacobian_frames else {
                "jacobian": "roboticstoolbox: no Jacobian with a floating base (it has none; the adapter composes "
                            "the base into poses only)"},
        )
