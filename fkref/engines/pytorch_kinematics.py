"""pytorch-kinematics: ``build_chain_from_urdf``, ``build_chain_from_mjcf``'s steps, ``build_chain_from_sdf``;
batched ``forward_kinematics`` in float64.

How it is driven, and why:
- URDF: ``build_chain_from_urdf(text)``; SDFormat: ``build_chain_from_sdf(text)``, the
  urdf_parser_py SDF parser it vendors (the top ``<model>``'s links and joints only);
  MJCF: ``build_chain_from_mjcf``'s own steps (mjcf.py: the world body's frame, then
  ``_build_chain_recurse(MjModel, ...)``, then ``Chain``) on MuJoCo's model compiled from
  the file's path, where its ``from_xml_string`` of the text cannot find includes and
  assets relative to the file; MuJoCo's compiler does defaults, frames, angles in
  degrees, eulerseq and every orientation form for it. Its MJCF map from MjModel's
  joint types to its own is keyed by mujoco.mjtJoint, which MuJoCo 4's np.int32
  jnt_type no longer equals (KeyError on every joint): the adapter keys it by int while
  it builds (`MJCF_JOINT_TYPES_BY_INT`, the raw failure a finding a test reproduces);
- the chain is moved to float64 with ``.to(dtype=torch.float64)``; its joint origins
  were built in float32 at parse time, so it is off by about 1e-8 m on real robots:
  that is the engine's precision, and its tolerance says so;
- names: URDF and SDFormat links are its frames' names; MJCF bodies and joints are
  named as MjModel names them, "" when unnamed (fkref's ``body#ID``, ``joint#ID``): a
  frame name several frames share (unnamed bodies, a site named like a body) is a
  missing link, since its forward_kinematics returns one of them; a joint parameter
  several joints share takes the first one's value (its Chain reads that column);
- MJCF poses are in the world body's frame, as fkref's; SDFormat poses are in the model
  frame (its root frame carries the root link's ``<pose>``): the adapter re-expresses
  them in the root link's frame (`SDF_ROOT_FRAME`);
- mimic joints (URDF, SDFormat 1.11) are parsed but not followed: they are ordinary
  joint parameters, and the adapter drives them;
- it has no floating base: the adapter composes the base pose onto its link poses.
Jacobians ("world_aligned" only, the one frame it has): per link a
``SerialChain(Chain(path), link, dtype=torch.float64)``, ``path`` the chain's frames
from the root to that link, the first's offsets reset (what ``SerialChain(chain,
link)`` keeps of them, without its deep copy of the whole tree per link; its default
float32 fails on the float64 chain), built once, then batched
``SerialChain.jacobian(th)``: ``(B, 6, n)`` rows [linear; angular] in the root frame's
axes (the root link's for SDFormat too: SerialChain resets the root's offset) at the
link's origin, for the path's joints, which the adapter maps to fkref's columns
(`column_map`: mimic joints folded into their masters'). With a floating base the
adapter turns the columns into the world and adds the base's, the lever arm from the
pose ``ret_eef_pose=True`` returns (the engine's own FK). No Jacobian for a path over
150 frames deep (`_SERIAL_DEPTH_LIMIT`). No centre of mass.
Not adapted, so measured (each a finding, with its model): URDF: a missing ``<axis>``
is (0, 0, 1), not the specification's (1, 0, 0). MJCF: a joint's ref is ignored
(qpos, not qpos - ref); a joint's pos moves its body and the bodies after it (no
Trans(-pos) after the motion); unnamed bodies and joints share the name "". SDFormat:
roll and yaw swapped in every ``<pose>``; ``@relative_to``, joint poses,
``@expressed_in``, ``<use_parent_model_frame>`` and 1.4's model-frame axes ignored; its
parser requires ``<inertial>`` and ``<axis>`` everywhere and fails on continuous
joints, nested models, joints to the world and ``<world>``. Unsupported: planar, free
and ball joints (`Support.check`, before loading), several joints in one MJCF
body (its reader raises; the adapter says so).
The engine (and torch) is imported by `PytorchKinematicsEngine.load` and the model it returns only.
"""

from __future__ import annotations

import copy
import re
import sys
from collections import Counter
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
    Unsupported,
    column_map,
    compose_floating_base,
    compose_floating_base_jacobians,
    ignored_mimics,
    names,
    one_line,
)
from fkref.engines.tolerances import Tolerance
from fkref.engines.urdf_parser_py_sdf import load_findings_with_sdf, sdf_notes
from fkref.readers.mjcf.reader import mjcf_features
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["PytorchKinematicsEngine"]


# SerialChain deep-copies each ancestor frame with its whole subtree, recursively (6
# Python frames per level), once per link: past ~160 frames deep that is a RecursionError
# at Python's default limit, and the work grows as depth^3 (50 s of CPU for the 129 frames
# of edge/pybullet_128_links). The adapter raises the recursion limit while it builds
# them (8 frames per level leaves a margin), and computes no Jacobian for a deeper path
# (edge/deep_chain's 241: minutes).
_SERIAL_DEPTH_LIMIT = 150
_FRAMES_PER_LEVEL = 8


def _path(parent: Mapping[str, str], link: str) -> list[str]:
    """The links from the root to ``link``, by the URDF's parent of each link."""
    path = [link]
    while path[-1] in parent:
        path.append(parent[path[-1]])
    return path[::-1]


# Its MJCF reader maps MjModel's jnt_type (an np.int32 array entry) to its joint types by
# a dict keyed by mujoco.mjtJoint members: MuJoCo 4's enums compare unequal to np.int32,
# so every hinge or slide joint is a KeyError there (mjcf.py, _build_chain_recurse:
# JOINT_TYPE_MAP[joint.type[0]]). The adapter keys its map by int while it builds.
MJCF_JOINT_TYPES_BY_INT = Adaptation(
    "mjcf_joint_types_by_int",
    "its MJCF JOINT_TYPE_MAP keyed by int while it builds (its mjtJoint keys miss MuJoCo 4's np.int32 jnt_type)",
)
# Its SDF chain's root frame carries the root link's <pose> (sdf.py: the root frame's
# joint offset): its poses are in the model frame, fkref's in the root link's.
SDF_ROOT_FRAME = Adaptation(
    "sdf_root_link_frame", "SDFormat poses re-expressed in the root link's frame (its own are in the model frame)"
)

# The findings: pytorch_kinematics.findings.toml, then its SDFormat parser's load failures (shared).
FINDINGS = load_findings_with_sdf(Path(__file__).with_suffix(".findings.toml"), "pytorch-kinematics")
_MJCF_FINDINGS = FINDINGS.group("MJCF")
_SDF_FINDINGS = FINDINGS.group("SDF")
# Outside the corpus: tests/engines/test_pytorch_kinematics.py reproduces it.
MJCF_JOINT_TYPE_KEYERROR = FINDINGS["MJCF_JOINT_TYPE_KEYERROR"]


@dataclass
class PytorchKinematicsModel(EngineModel):
    chain: Any = None  # pytorch_kinematics.Chain
    joint_order: list[str] = field(default_factory=list)  # its joint parameters (th's columns), its names
    # Per th column, the fkref joint (or mimic joint) whose value it takes.
    joint_sources: list[str] = field(default_factory=list)
    frames: dict[str, str] = field(default_factory=dict)  # fkref link -> its frame's name in the chain
    # (4, 4) left-multiplied onto its poses: SDFormat's model frame -> the root link's frame.
    root_inverse: np.ndarray | None = None
    # Per link: its SerialChain, the chain's joints as indices into joint_order, and M
    # with J_fkref = J_engine @ M; built on first use.
    serial: dict[str, tuple[Any, np.ndarray, np.ndarray]] = field(default_factory=dict)
    # Each frame name's first pytorch_kinematics.Frame, depth-first (what its find_frame returns).
    frames_by_name: dict[str, Any] = field(default_factory=dict)

    @property
    def frame_names(self) -> list[str]:
        """The fkref links it provides, in fkref's order."""
        return list(self.frames)

    def _th(self, values: Mapping[str, np.ndarray], batch_size: int) -> np.ndarray:
        th = np.zeros((batch_size, len(self.joint_order)))
        for i, source in enumerate(self.joint_sources):
            th[:, i] = values[source][:, 0]
        return th

    def link_poses(self, values: Mapping[str, np.ndarray], batch_size: int) -> dict[str, np.ndarray]:
        import torch

        th = self._th(values, batch_size)
        with torch.no_grad():
            out = self.chain.forward_kinematics(torch.from_numpy(th), frame_indices=None)
        poses = {link: out[name].get_matrix().numpy().astype(np.float64) for link, name in self.frames.items()}
        if self.root_inverse is not None:
            poses = {link: self.root_inverse @ T for link, T in poses.items()}
        return compose_floating_base(self.robot, values, poses)

    def _serial_chain(self, link: str) -> Any:
        """``SerialChain(chain, frame)`` for ``link``'s frame, built as that constructor
        builds it without its cost on a tree (it initializes a Chain of the whole tree and
        deep-copies every ancestor's whole subtree): ``Chain(path)``, ``path`` shallow
        copies of the frames from the root to it, each with the next as its only child,
        the first's joint and link offset reset (as it resets them: the root is the
        origin of its Jacobians)."""
        import pytorch_kinematics as pk
        import torch

        chain = self.chain
        ancestors = chain.parents_indices[chain.frame_to_idx[self.frames[link]]]
        path = [copy.copy(self.frames_by_name[chain.idx_to_frame[int(i)]]) for i in ancestors]
        for parent, child in zip(path, path[1:]):
            parent.children = [child]
        path[-1].children = []
        path[0].joint = pk.frame.Joint()
        path[0].link = copy.copy(path[0].link)
        path[0].link.offset = None
        return pk.SerialChain(pk.Chain(path[0], dtype=torch.float64), self.frames[link], dtype=torch.float64)

    def _serial_chains(self) -> dict[str, tuple[Any, np.ndarray, np.ndarray]]:
        if not self.serial:
            index: dict[str, int] = {}
            fkref_name: dict[str, str] = {}
            for i, (name, source) in enumerate(zip(self.joint_order, self.joint_sources)):
                index.setdefault(name, i)  # as its Chain: a repeated name's first column
                fkref_name.setdefault(name, source)
            limit = sys.getrecursionlimit()
            sys.setrecursionlimit(max(limit, _FRAMES_PER_LEVEL * _SERIAL_DEPTH_LIMIT + 1000))
            try:
                for link in self.frames:
                    serial = self._serial_chain(link)
                    joints = serial.get_joint_parameter_names()
                    engine_columns = {fkref_name.get(n, n): i for i, n in enumerate(joints)}
                    M = column_map(self.robot, engine_columns, len(joints))
                    self.serial[link] = (serial, np.array([index[n] for n in joints], dtype=int), M)
            finally:
                sys.setrecursionlimit(limit)
        return self.serial

    def link_jacobians(self, values: Mapping[str, np.ndarray], batch_size: int, frame: str) -> dict[str, np.ndarray]:
        if frame != "world_aligned":
            raise ValueError(f"pytorch-kinematics computes Jacobians in the root frame's axes only, not {frame!r}")
        import torch

        th = self._th(values, batch_size)
        floating = self.robot.floating_base is not None
        out, positions = {}, {}
        with torch.no_grad():
            for link, (serial, idx, M) in self._serial_chains().items():
                if floating:
                    J, T = serial.jacobian(torch.from_numpy(th[:, idx]), ret_eef_pose=True)
                    positions[link] = T[:, :3, 3].numpy().astype(np.float64)
                else:
                    J = serial.jacobian(torch.from_numpy(th[:, idx]))
                out[link] = J.numpy().astype(np.float64) @ M
        return compose_floating_base_jacobians(self.robot, values, out, positions)


def _walk(chain: Any) -> list[Any]:
    """Every frame of ``chain``, depth-first from its root."""
    frames, stack = [], [chain._root]
    while stack:
        frame = stack.pop()
        frames.append(frame)
        stack.extend(reversed(frame.children))
    return frames


def _model(robot: Robot, chain: Any, link_names: Mapping[str, str], joint_names: Mapping[str, str],
           adaptations: list[Adaptation], root_inverse: np.ndarray | None = None) -> PytorchKinematicsModel:
    """The model of a float64 ``chain``: ``link_names`` maps fkref's links to its frame
    names, ``joint_names`` fkref's joints (and mimic joints) to its joint names; a frame
    name several frames share (its forward_kinematics returns one of them) is missing."""
    try:
        frames = _walk(chain)
        joint_order = list(chain.get_joint_parameter_names())
        depth = max(len(ancestors) for ancestors in chain.parents_indices)
    except Exception as exc:  # noqa: BLE001 - a chain it built but cannot walk
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    count = Counter(frame.name for frame in frames)
    by_name: dict[str, Any] = {}
    for frame in frames:  # a repeated name's first, depth-first: the frame its find_frame returns
        by_name.setdefault(frame.name, frame)
    by_engine_name: dict[str, list[str]] = {}
    for name in (*robot.joint_names, *robot.mimics):
        if name in joint_names:
            by_engine_name.setdefault(joint_names[name], []).append(name)
    sources: list[str] = []
    taken = Counter[str]()
    for name in joint_order:
        candidates = by_engine_name.get(name, [])
        if not candidates:
            raise LoadFailed(f"pytorch-kinematics chain has joints fkref does not know: {name!r}")
        sources.append(candidates[min(taken[name], len(candidates) - 1)])
        taken[name] += 1
    if robot.mimics:
        adaptations.append(MIMIC_DRIVEN)
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_COMPOSED)
    if any(source in robot.mimics for source in sources):
        adaptations.append(MIMIC_COLUMNS_FOLDED)
    if robot.floating_base:
        adaptations.append(FLOATING_BASE_JACOBIAN_COMPOSED)
    present, missing = {}, {}
    for link in robot.named_links:
        frame_name = link_names.get(link)
        if frame_name is None or count[frame_name] == 0:
            missing[link] = "no frame of that name in the chain"
        elif count[frame_name] > 1:
            missing[link] = (f"its chain has {count[frame_name]} frames named {frame_name!r} (forward_kinematics "
                             "returns one)")
        else:
            present[link] = frame_name
    return PytorchKinematicsModel(
        robot=robot,
        adaptations=adaptations,
        missing_links=missing,
        chain=chain,
        joint_order=joint_order,
        joint_sources=sources,
        frames=present,
        root_inverse=root_inverse,
        jacobian_frames=("world_aligned",) if depth <= _SERIAL_DEPTH_LIMIT else (),
        not_computed={} if depth <= _SERIAL_DEPTH_LIMIT else {
            "jacobian": f"pytorch-kinematics: no Jacobian on a path of {depth} frames (its SerialChain copies "
                        f"frames recursively: RecursionError beyond about 160; the adapter stops at "
                        f"{_SERIAL_DEPTH_LIMIT})"},
        frames_by_name=by_name,
    )


# MJCF: fkref names an unnamed body ``body#ID`` and an unnamed joint ``joint#ID``
# (`fkref.readers.mjcf.reader`); MuJoCo's MjModel, which pytorch-kinematics reads, names them "".
_UNNAMED = re.compile(r"(?:body|joint)#[0-9]+")


def _mjcf_name(name: str) -> str:
    return "" if _UNNAMED.fullmatch(name) else name


def _load_mjcf(robot: Robot, source: ModelSource) -> PytorchKinematicsModel:
    """``build_chain_from_mjcf``'s own steps on MuJoCo's model of the file."""
    import mujoco
    import pytorch_kinematics as pk
    import pytorch_kinematics.mjcf as pk_mjcf
    import pytorch_kinematics.transforms as pk_tf
    import torch

    try:  # from its path when it has one: includes and assets are relative to it
        m = mujoco.MjModel.from_xml_path(source.path) if source.path else mujoco.MjModel.from_xml_string(source.text)
    except Exception as exc:  # noqa: BLE001 - MuJoCo raises ValueError with the compiler's text
        raise LoadFailed(one_line(f"MuJoCo (which compiles it for pytorch-kinematics): {exc}")) from None
    adaptations: list[Adaptation] = []
    own = pk_mjcf.JOINT_TYPE_MAP
    if np.int32(mujoco.mjtJoint.mjJNT_HINGE) not in own:
        pk_mjcf.JOINT_TYPE_MAP = {int(k): v for k, v in own.items()}
        adaptations.append(MJCF_JOINT_TYPES_BY_INT)
    try:
        root = m.body(0)
        root_frame = pk.frame.Frame(root.name, link=pk.frame.Link(root.name, offset=pk_tf.Transform3d(
            rot=root.quat, pos=root.pos)), joint=pk.frame.Joint())
        pk_mjcf._build_chain_recurse(m, root_frame, root)
        chain = pk.chain.Chain(root_frame).to(dtype=torch.float64)
    except ValueError as exc:
        if "composite joints" in str(exc):
            raise Unsupported(f"several joints in one body are not supported by pytorch-kinematics ({exc})") from None
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    except Exception as exc:  # noqa: BLE001 - its reader raises many kinds
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    finally:
        pk_mjcf.JOINT_TYPE_MAP = own
    links = {link: _mjcf_name(link) for link in robot.named_links}
    joints = {name: _mjcf_name(name) for name in robot.joint_names}
    return _model(robot, chain, links, joints, adaptations)


def _load_sdf(robot: Robot, source: ModelSource) -> PytorchKinematicsModel:
    """``build_chain_from_sdf(text)``; its poses re-expressed in its root link's frame."""
    import pytorch_kinematics as pk
    import torch

    try:
        chain = pk.build_chain_from_sdf(source.text).to(dtype=torch.float64)
        with torch.no_grad():
            root = chain.forward_kinematics(torch.zeros(1, chain.n_joints, dtype=torch.float64))[chain._root.name]
        T_model_root = root.get_matrix().numpy()[0].astype(np.float64)
    except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
        raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
    names = {name: name for name in (*robot.joint_names, *robot.mimics)}
    return _model(robot, chain, {link: link for link in robot.named_links}, names, [SDF_ROOT_FRAME],
                  np.linalg.inv(T_model_root))


class PytorchKinematicsEngine(Engine):
    name = "pytorch-kinematics"
    formats = ("urdf", "mjcf", "sdf")
    distribution = "pytorch-kinematics"
    module = "pytorch_kinematics"
    imports = ("torch", "pytorch_kinematics", "pytorch_kinematics.mjcf", "pytorch_kinematics.transforms")
    extra = "pytorch-kinematics"
    findings = FINDINGS.corpus
    findings_outside_corpus = FINDINGS.outside_corpus
    # Its joint origins are built in float32 at parse time (even after .to(float64)):
    # measured up to 3e-7 m and 5e-7 rad on example-robot-data; float32 epsilon is 1.2e-7.
    # A float32 rotation (e.g. sin(pi) = -8.7e-8) moves a point 115 m away by 1e-5 m, so
    # the position bound also grows with distance: 1e-6 m per m, 8 float32 epsilons.
    tolerance = Tolerance(
        1e-5, 1e-5, "joint origins built in float32 (eps 1.2e-7): measured up to 5e-7", position_relative=1e-6
    )
    # Its random models leave out planar and floating joints (unsupported) and missing
    # axes (+z there: edge/axes).
    support = Support(lacks=PLANAR_AND_FLOATING, missing_axes=False)
    driven = (
        "`build_chain_from_urdf` (URDF), `build_chain_from_sdf` (SDFormat), `build_chain_from_mjcf`'s steps on MuJoCo's "
        "`MjModel.from_xml_path` (MJCF), `.to(float64)`, batched `forward_kinematics`; Jacobians: a float64 "
        "`SerialChain` per link, batched `SerialChain.jacobian`"
    )
    adapts = (
        "mimic joints driven by the adapter (Jacobian columns folded), floating base composed (Jacobians too); MJCF: "
        "its joint-type map keyed by int (MuJoCo 4); SDFormat: poses re-expressed in the root link's frame"
    )
    jacobians = (
        "world_aligned: a `SerialChain` per link, `SerialChain.jacobian` (root axes, at the link origin); columns "
        "mapped from its joint names, mimic columns folded, floating base composed"
    )

    def notes(self, robot: Robot) -> list[str]:
        notes = []
        if robot.format == "urdf":
            missing_axis = [j.name for j in robot.joints if j.type.has_axis and j.axis_written is None]
            if missing_axis:
                notes.append(f"reads the missing <axis> of {names(missing_axis)} as +z, not the specification's +x")
            notes += ignored_mimics(robot)
            if not robot.joints:
                notes.append("crashes on a URDF with no joint at all")
        elif robot.format == "mjcf":
            facts = mjcf_features(robot)
            if facts["ref"]:
                notes.append(f"ignores the ref of {names(facts['ref'])}: moves by qpos, not qpos - ref")
            if facts["pos"]:
                notes.append(f"moves the bodies of {names(facts['pos'])} and their children by the joint's pos")
            if facts["several"]:
                notes.append(f"does not support several joints in one body ({names(facts['several'])})")
            if len(facts["unnamed_bodies"]) > 1:
                notes.append(f"names the unnamed bodies {names(facts['unnamed_bodies'])} all '': it reports none")
            if len(facts["unnamed_joints"]) > 1:
                notes.append(f"gives the unnamed joints {names(facts['unnamed_joints'])} one parameter, ''")
        elif robot.format == "sdf":
            notes += sdf_notes(robot)
            if any(j.origin.rpy[0] != j.origin.rpy[2] for j in robot.joints):
                notes.append("builds a <pose>'s rotation Rz(roll) Ry(pitch) Rx(yaw): roll and yaw swapped")
        notes += self.support.notes(robot, self.formats)
        notes.append("builds joint origins in float32: expect errors around 1e-7 m")
        parent = {j.child: j.parent for j in robot.joints}
        depth = max((len(_path(parent, link)) for link in robot.link_names), default=0)
        if depth > _SERIAL_DEPTH_LIMIT:
            notes.append(f"computes no Jacobian here: a path of {depth} links is too deep for its SerialChain")
        return notes

    def load(self, robot: Robot, source: ModelSource) -> PytorchKinematicsModel:
        self.support.check(robot, self.name)
        if source.format == "mjcf":
            return _load_mjcf(robot, source)
        if source.format == "sdf":
            return _load_sdf(robot, source)
        import pytorch_kinematics as pk
        import torch

        try:
            chain = pk.build_chain_from_urdf(source.text.encode("utf-8")).to(dtype=torch.float64)
        except Exception as exc:  # noqa: BLE001 - its parser raises many kinds
            raise LoadFailed(one_line(f"{type(exc).__name__}: {exc}")) from None
        names = {name: name for name in (*robot.joint_names, *robot.mimics)}
        return _model(robot, chain, {link: link for link in robot.link_names}, names, [])
