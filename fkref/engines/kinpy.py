"""kinpy: ``build_chain_from_urdf``, ``build_chain_from_mjcf``, ``build_chain_from_sdf``;
``Chain.forward_kinematics`` per pose.

How it is driven, and why:
- as its users do: ``kinpy.build_chain_from_urdf(text)``, ``build_chain_from_sdf(text)``
  (the urdf_parser_py SDF parser it carries: the top ``<model>``'s links and joints) or
  ``build_chain_from_mjcf(text, model_dir=the file's directory)`` (its own MJCF parser,
  a copy of dm_control's with an older schema, which keeps attributes as written: no
  MuJoCo compiler), then per pose ``chain.forward_kinematics({joint: value})``, which
  returns every link's ``Transform`` (position, quaternion w, x, y, z), made a matrix
  with ``Transform.matrix()``; float64 throughout (numpy and ``transformations``);
- MJCF: it names a body's frame ``<body>_frame``, whose link ``<body>`` is the body
  before its joints move it; each joint adds a frame ``<joint>_joint_frame`` whose link
  is ``<body>_child`` (``_child_child`` ...). The adapter reads a body from the frame
  its own ``build_serial_chain_from_mjcf`` resolves a body's name to, the last of its
  joints' frames (`MJCF_BODY_FRAME`); its poses are in the world frame, which it has no
  link for: the world body is the identity (`MJCF_WORLD_IDENTITY`). An unnamed joint
  is its "none" (fkref's ``joint#ID``);
- SDFormat: its root frame carries the root link's ``<pose>``, so its poses and its
  Jacobians' axes are the model frame's: the adapter re-expresses both in the root
  link's frame (`SDF_ROOT_FRAME`);
- mimic joints (URDF, SDFormat 1.11) are parsed but not followed: they are ordinary
  joint parameters, and the adapter drives them;
- it has no floating base: the adapter composes the base pose onto its link poses.
Jacobians ("world_aligned" only, the one frame it has): per link a
``kinpy.chain.SerialChain(chain, frame)`` (root to the link's frame: ``link + "_frame"``
for URDF and SDFormat, the resolved frame for MJCF; built once, what
``build_serial_chain_from_*`` builds without parsing the file again), then per pose
``SerialChain.jacobian(th)``: ``6 x n`` rows [linear; angular] in the root frame's axes
at the link's origin, for the path's joints, which the adapter maps to fkref's columns
(`column_map`: mimic joints folded into their masters'). It cannot build a serial chain
ending at the root frame (it searches the root's descendants only) and its
``calc_jacobian`` raises IndexError on a chain without a moving joint (``th[-0]`` of an
empty ``th``): those links have no joint column at all, so the adapter gives them the
empty ``(6, 0)`` joint Jacobian (zero columns). With a floating base the adapter turns
the columns into the world and adds the base's (the lever arm from the engine's own FK
of the link). No centre of mass.
Not adapted, so measured (each a finding, with its model): URDF: a missing ``<axis>``
defaults to (0, 0, 1), not the specification's (1, 0, 0); an ``<origin>`` under
``<link>`` (not URDF) moves that link. Prismatic (slide) motion is ``q * axis``, not
normalized. MJCF: ref ignored; a joint's pos puts its body at pos, several joints'
pos compounded; only quat of a body's orientations read (euler, axisangle, xyaxes,
zaxis ignored); ``<default>`` classes not applied; only the first body of
``<worldbody>`` read; unnamed joints share one value; its parser fails on a joint
without ``type=``, ``<frame>``, MuJoCo 3 attributes (actuatorfrcrange), unnamed bodies,
geoms without ``type=``, fromto capsules. SDFormat: as pytorch-kinematics' (the same
parser and builder, but a correct rpy): ``@relative_to``, joint poses,
``@expressed_in``, ``<use_parent_model_frame>`` and 1.4's model-frame axes ignored;
``<inertial>`` and ``<axis>`` required, continuous joints, nested models, joints to the
world and ``<world>`` fail. Its URDF parser rejects a ``<texture>`` without filename and
unknown transmissions, and a URDF without joints crashes it. Unsupported: planar, free
and ball joints (its joint map knows none of them).
The engine is imported by `KinpyEngine.load` and the model it returns only.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fkref.engines.base import (
    FLOATING_BASE_COMPOSED,
    FLOATING_BASE_JACOBIAN_COMPOSED,
    MIMIC_COLUMNS_FOLDED,
    MIMIC_DRIVEN,
    PLANAR_AND_FLOATING,
    Adaptation,
    Engine,
    EngineModel,
    LoadFailed,
    Support,
    column_map,
    compose_floating_base,
    compose_floating_base_jacobians,
    ignored_mimics,
    names,
    one_line,
)
from fkref.engines.urdf_parser_py_sdf import load_findings_with_sdf, sdf_notes
from fkref.model.elements import JointType
from fkref.readers.mjcf.reader import mjcf_features
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["KinpyEngine"]


# MJCF: kinpy names a body's frame ``<body>_frame``, whose link ``<body>`` is the body's
# pose before its joints move it; each joint adds a frame whose link is ``<body>_child``
# (``_child_child`` ...): the body as its joints move it, which its own
# build_serial_chain_from_mjcf resolves a body's name to (mjcf.py).
MJCF_BODY_FRAME = Adaptation(
    "mjcf_body_after_its_joints",
    "each MJCF body read from the frame of its last joint (its <body>_child link), as kinpy's serial chains resolve "
    "a body; its link named after the body is the body before its joints move it",
)
MJCF_WORLD_IDENTITY = Adaptation(
    "mjcf_world_identity", "MJCF world body: the identity (its poses are in the world frame; it has no world link)"
)
# SDFormat: its chain's root frame carries the root link's <pose> (sdf.py: the root
# frame's joint offset), so its poses (and its Jacobians' axes) are the model frame's;
# fkref's are the root link's.
SDF_ROOT_FRAME = Adaptation(
    "sdf_root_link_frame", "SDFormat poses and Jacobian rows re-expressed in the root link's frame (its own are in "
    "the model frame)"
)

# The findings: kinpy.findings.toml, then its SDFormat parser's load failures (shared).
FINDINGS = load_findings_with_sdf(Path(__file__).with_suffix(".findings.toml"), "kinpy")
_MJCF_FINDINGS = FINDINGS.group("MJCF")
_SDF_FINDINGS = FINDINGS.group("SDF")


@dataclass
class KinpyModel(EngineModel):
    chain: Any = None  # kinpy.chain.Chain
    joint_order: list[str] = field(default_factory=list)  # its joint names
    # Per joint of joint_order, the fkref joint (or mimic joint) whose value it takes.
    joint_sources: list[str] = field(default_factory=list)
    # fkref link -> (its link in forward_kinematics' result, the frame a SerialChain to it
    # ends at); None for a link it has no frame for whose pose is the identity (MJCF's
    # world body: the frame its poses are in).
    links: dict[str, tuple[str, str] | None] = field(default_factory=dict)
    # (4, 4) left-multiplied onto its poses: SDFormat's model frame -> the root link's frame.
    root_inverse: np.ndarray | None = None
    # Per link: its SerialChain (None when no joint moves it), the chain's joints as
    # indices into joint_order, and M with J_fkref = J_kinpy @ M; built on first use.
    serial: dict[str, tuple[Any, np.ndarray, np.ndarray]] = field(default_factory=dict)

    @property
    def link_order(self) -> list[str]:
        """The fkref links it provides, in fkref's order."""
        return list(self.links)

    def _link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        """Every link's pose in the root link's (MJCF: the world's) frame, per pose."""
        out = {name: np.empty((batch_size, 4, 4)) for name in self.links}
        columns = [(name, values[source][:, 0]) for name, source in zip(self.joint_order, self.joint_sources)]
        keys = [(link, None if key is None else key[0]) for link, key in self.links.items()]
        chain = self.chain
        for b in range(batch_size):
            th = {name: float(column[b]) for name, column in columns}
            poses = chain.forward_kinematics(th)
            for link, key in keys:
                out[link][b] = np.eye(4) if key is None else poses[key].matrix()
        if self.root_inverse is not None:
            out = {link: self.root_inverse @ T for link, T in out.items()}
        return out

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        return compose_floating_base(self.robot, values, self._link_poses(values, batch_size))

    def _serial_chains(self) -> dict[str, tuple[Any, np.ndarray, np.ndarray]]:
        if not self.serial:
            from kinpy.chain import SerialChain

            index: dict[str, int] = {}
            for i, name in enumerate(self.joint_order):
                index.setdefault(name, i)
            fkref_name = dict(zip(self.joint_order, self.joint_sources))
            root = self.chain._root.name
            for link, key in self.links.items():
                serial, joints = None, []
                if key is not None and key[1] != root:
                    serial = SerialChain(self.chain, key[1])
                    joints = serial.get_joint_parameter_names()
                M = column_map(self.robot, {fkref_name.get(n, n): i for i, n in enumerate(joints)}, len(joints))
                self.serial[link] = (serial if joints else None, np.array([index[n] for n in joints], dtype=int), M)
        return self.serial

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        if frame != "world_aligned":
            raise ValueError(f"kinpy computes Jacobians in the root frame's axes only, not {frame!r}")
        th = np.zeros((batch_size, len(self.joint_order)))
        for i, source in enumerate(self.joint_sources):
            th[:, i] = values[source][:, 0]
        out = {}
        for link, (serial, idx, M) in self._serial_chains().items():
            J = np.zeros((batch_size, 6, len(idx)))
            if serial is not None:
                for b in range(batch_size):
                    J[b] = serial.jacobian(list(th[b, idx]))
            out[link] = J @ M
        if self.root_inverse is not None:  # rows from the model frame's axes into the root link's
            R = self.root_inverse[:3, :3]
            out = {link: np.concatenate([R @ J[:, :3], R @ J[:, 3:]], axis=1) for link, J in out.items()}
        if not self.robot.floating_base:
            return out
        positions = {link: T[:, :3, 3] for link, T in self._link_poses(values, batch_size).items()}
        return compose_floating_base_jacobians(self.robot, values, out, positions)


def _mjcf_frame(chain: Any, body: str) -> Any:
    """The frame kinpy's ``build_serial_chain_from_mjcf`` resolves a body to (mjcf.py,
    ``_resolve_body_serial_frame_name``): the body's own frame ``<body>_frame``, holding
    its pose before its joints move it, then down its joints' frames to the last (whose
    link is ``<body>_child``, ``<body>_child_child`` ... : the body as its joints move it)."""
    frame = chain.find_frame(body + "_frame")
    if frame is None:
        return None
    while len(frame.children) == 1 and frame.children[0].joint.joint_type != "fixed":
        frame = frame.children[0]
    return frame


# Deeper paths get no Jacobian: every link's serial-chain Jacobian costs O(depth^2) in
# Python per pose (1.4 s per pose on the 241-link edge/deep_chain, 6 minutes a case).
_JACOBIAN_DEPTH_LIMIT = 150


def _depth(robot: Robot) -> int:
    parent = {j.child: j.parent for j in robot.joints}
    deepest = 0
    for link in robot.link_names:
        n = 0
        while link in parent:
            link, n = parent[link], n + 1
        deepest = max(deepest, n)
    return deepest


# MJCF: fkref names an unnamed joint ``joint#ID`` (`fkref.readers.mjcf.reader`); kinpy's Joint names
# it "none". Its world body is no frame there: its poses are in that body's frame.
_UNNAMED_JOINT = re.compile(r"joint#[0-9]+")
_WORLD = "world"  # fkref.readers.mjcf.reader.WORLD


def _mjcf_links(robot: Robot, chain: Any,
                adaptations: list[Adaptation]) -> tuple[dict[str, tuple[str, str] | None], dict[str, str]]:
    """fkref's links of an MJCF model that kinpy has (each body's link as its joints move
    it and that frame, `_mjcf_frame`; the world body the identity, None), and kinpy's name
    of each joint."""
    links: dict[str, tuple[str, str] | None] = {}
    for link in robot.named_links:
        frame = None if link == _WORLD else _mjcf_frame(chain, link)
        if link == _WORLD or frame is not None:
            links[link] = None if frame is None else (frame.link.name, frame.name)
    adaptations += [MJCF_BODY_FRAME, MJCF_WORLD_IDENTITY]
    joints = {name: "none" if _UNNAMED_JOINT.fullmatch(name) else name for name in (*robot.joint_names, *robot.mimics)}
    return links, joints


class KinpyEngine(Engine):
    name = "kinpy"
    formats = ("urdf", "mjcf", "sdf")
    distribution = "kinpy"
    module = "kinpy"
    imports = ("kinpy", "kinpy.chain")
    extra = "kinpy"
    findings = FINDINGS.corpus
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its random models leave out planar and floating joints (unsupported), missing axes
    # (+z there) and non-unit axes (prismatic not normalized): edge/axes.
    support = Support(lacks=PLANAR_AND_FLOATING, missing_axes=False, non_unit_axes=False)
    driven = (
        "`build_chain_from_urdf`, `build_chain_from_mjcf(model_dir=...)`, `build_chain_from_sdf`, "
        "`Chain.forward_kinematics` per pose; Jacobians: a `SerialChain` per link, `SerialChain.jacobian` per pose"
    )
    adapts = (
        "mimic joints driven by the adapter (Jacobian columns folded), floating base composed (Jacobians too); MJCF: "
        "each body read after its joints (its `<body>_child` link), the world body the identity; SDFormat: poses and "
        "Jacobian rows re-expressed in the root link's frame"
    )
    jacobians = (
        "world_aligned: a `SerialChain` per link, `SerialChain.jacobian` (root axes, at the link origin); columns "
        "mapped from its joint names, mimic columns folded, floating base composed"
    )

    def notes(self, robot: Robot) -> list[str]:
        long_prismatic = [
            j.name for j in robot.joints
            if j.type is JointType.PRISMATIC and j.axis_written is not None
            and abs(math.sqrt(sum(v * v for v in j.axis_written)) - 1) > 1e-9
        ]
        notes = []
        if robot.format == "urdf":
            missing_axis = [j.name for j in robot.joints if j.type.has_axis and j.axis_written is None]
            if missing_axis:
                notes.append(f"reads the missing <axis> of {names(missing_axis)} as +z, not the specification's +x")
        if long_prismatic:
            notes.append(f"moves prismatic joints by q * axis, not normalized: {names(long_prismatic)}")
        if robot.format == "urdf":
            notes += ignored_mimics(robot)
            if not robot.joints:
                notes.append("crashes on a URDF with no joint at all")
        elif robot.format == "mjcf":
            facts = mjcf_features(robot)
            if facts["ref"]:
                notes.append(f"ignores the ref of {names(facts['ref'])}: moves by qpos, not qpos - ref")
            if facts["pos"]:
                notes.append(f"puts the bodies of {names(facts['pos'])} at their joint's pos")
            if facts["several"]:
                notes.append(f"compounds the pos of several joints in one body ({names(facts['several'])})")
            if facts["unnamed_bodies"]:
                notes.append(f"fails on unnamed bodies ({names(facts['unnamed_bodies'])})")
            if len(facts["unnamed_joints"]) > 1:
                notes.append(f"gives the unnamed joints {names(facts['unnamed_joints'])} one value ('none')")
            if len(facts["trees"]) > 1:
                notes.append(f"reads only the first body of <worldbody>, not {names(facts['trees'][1:])}")
            notes.append("reads no <default> classes, no orientation but quat, no <frame>, no joint without type=")
        elif robot.format == "sdf":
            notes += sdf_notes(robot)
        notes += self.support.notes(robot, self.formats)
        return notes

    def load(self, robot: Robot, source: ModelSource) -> KinpyModel:
        self.support.check(robot, self.name)
        import kinpy

        try:
            if source.format == "mjcf":  # includes and assets relative to the file's directory
                model_dir = os.path.dirname(source.path) if source.path else ""
                chain = kinpy.build_chain_from_mjcf(source.text, model_dir=model_dir)
            elif source.format == "sdf":
                chain = kinpy.build_chain_from_sdf(source.text)
            else:
                chain = kinpy.build_chain_from_urdf(source.text)
            frames = list(chain)
            joint_order = list(chain.get_joint_parameter_names())
            root_pose = chain.forward_kinematics(dict.fromkeys(joint_order, 0.0))[chain._root.link.name].matrix()
        except Exception as exc:  # noqa: BLE001 - its parsers raise many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        adaptations: list[Adaptation] = []
        root_inverse = None
        if source.format == "mjcf":
            links, joint_names = _mjcf_links(robot, chain, adaptations)
        else:
            in_chain = {frame.link.name for frame in frames}
            links = {link: (link, link + "_frame") for link in robot.named_links if link in in_chain}
            joint_names = {name: name for name in (*robot.joint_names, *robot.mimics)}
            if source.format == "sdf":
                root_inverse = np.linalg.inv(root_pose)
                adaptations.append(SDF_ROOT_FRAME)
        by_kinpy_name: dict[str, list[str]] = {}
        for name in (*robot.joint_names, *robot.mimics):
            by_kinpy_name.setdefault(joint_names[name], []).append(name)
        unknown = [n for n in joint_order if n not in by_kinpy_name]
        if unknown:
            raise LoadFailed(f"kinpy chain has joints fkref does not know: {names(unknown)}")
        sources = [by_kinpy_name[n][0] for n in joint_order]
        if robot.mimics:
            adaptations.append(MIMIC_DRIVEN)
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_COMPOSED)
        if any(name in robot.mimics for name in sources):
            adaptations.append(MIMIC_COLUMNS_FOLDED)
        if robot.floating_base:
            adaptations.append(FLOATING_BASE_JACOBIAN_COMPOSED)
        depth = _depth(robot)
        missing = {link: "no link of that name in the chain" for link in robot.named_links if link not in links}
        return KinpyModel(
            robot=robot,
            adaptations=adaptations,
            missing_links=missing,
            chain=chain,
            joint_order=joint_order,
            joint_sources=sources,
            links=links,
            root_inverse=root_inverse,
            jacobian_frames=("world_aligned",) if depth <= _JACOBIAN_DEPTH_LIMIT else (),
            not_computed={} if depth <= _JACOBIAN_DEPTH_LIMIT else {
                "jacobian": f"kinpy: not computed on a path of {depth} links (its Jacobian is O(depth^2) Python "
                            f"per link: 1.4 s per pose on edge/deep_chain; the adapter stops at "
                            f"{_JACOBIAN_DEPTH_LIMIT})"},
        )
