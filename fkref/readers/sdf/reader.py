"""fkref's own SDFormat reader (SDFormat 1.4 to 1.11), independent of every SDFormat library.

It follows the specification (sdformat.org: the element descriptions of each version,
and "Pose frame semantics"), and builds the same `Robot` as the URDF reader.

What is read:
- ``<sdf version>`` holding one ``<model>``, or one ``<world>`` holding exactly one
  model (a ``<model>`` or an ``<include>``); anything else is an error.
- ``<link>`` with ``<pose>`` and ``<inertial>`` (``<pose>``, ``<mass>``); ``<joint>``
  with ``<parent>``, ``<child>``, ``<pose>``, ``<axis>`` (``<xyz>``, ``<limit>`` with
  ``<lower>``, ``<upper>``, ``<effort>``, ``<velocity>``; 1.11's ``<mimic>``), and the
  version's axis frame rules; ``<frame>``; nested ``<model>`` and ``<include>``.
- A ``<pose>`` is ``x y z roll pitch yaw`` (fixed-axis, ``Rz(yaw) Ry(pitch) Rx(roll)``,
  as URDF's rpy), or from 1.9 ``@rotation_format="quat_xyzw"`` ``x y z qx qy qz qw``
  (normalized; zero is an error) and ``@degrees="true"``. An empty ``<pose>`` is the
  identity, as in libsdformat.
- ``<include>``: ``<uri>`` ``model://rest`` (and ``package://rest``) is ``rest`` under
  each search path in turn; a plain or ``file://`` path is relative to the including
  file's directory, then to each search path; a directory stands for its model (the
  file its ``model.config`` names for the newest version fkref reads, else
  ``model.sdf``). The included file's one ``<model>`` is a nested model, named by
  ``<include><name>`` and placed by ``<include><pose>`` when they are given (its own
  name and ``<pose>`` otherwise), read by its own file's version. ``merge="true"``
  (1.9) is an error; an include cycle too.
- Ignored: visuals, collisions, sensors, plugins, ``<gripper>``, ``<static>`` (a static
  model is fixed in its world; the link poses relative to one another are the same),
  ``<self_collide>`` and every other element kinematics does not need. A ``<world>``'s
  own ``<joint>`` is an error, and the top model's ``<pose>`` is relative to the world.

Frames (`fkref.readers.sdf.frames`), resolved at the initial configuration (every joint at 0):
- 1.7 and later: ``<pose @relative_to>`` names a frame of the same model (a link,
  joint, ``<frame>``, nested model, or ``__model__``; from 1.8 also frames of nested
  models, ``child::frame``). Defaults: a link's pose is in its model's frame, a joint's
  in its child's frame, a ``<frame>``'s in its ``@attached_to`` (default: the model
  frame), a nested model's in its parent model's frame. ``<joint><parent>`` may be
  ``world``; from 1.8 parent and child may be any frame, standing for the link it is
  attached to. ``@placement_frame`` (1.8, also ``<include><placement_frame>``) is read.
- 1.4 to 1.6: link poses are in the model frame, joint poses in the child link's
  frame; 1.5 and 1.6's ``<pose @frame>`` is read as 1.7's ``@relative_to``
  (libsdformat's conversion).
- Axes: 1.7 and later, ``<xyz>`` is in the joint frame, or in ``@expressed_in`` (any
  frame of the model, ``__model__`` too). 1.5 and 1.6: in the joint frame, or in the
  model frame when ``<use_parent_model_frame>`` is true. 1.4: always in the model frame
  (its specification: "the joint axis specified in the parent model frame"; libsdformat
  converts 1.4 by adding ``<use_parent_model_frame>true``, so an explicit
  ``<use_parent_model_frame>`` in a 1.4 file is read as 1.5's). ``<use_parent_model_frame>``
  in a 1.7+ file is an error (1.7 replaced it by ``@expressed_in="__model__"``): ignoring
  it would silently turn the axis.
- The model frame of nested and included models is where their ``<pose>`` (or the
  ``<include><pose>``) puts it; it is attached to its canonical link
  (``@canonical_link``, else the first link, else the first nested model's).

What fkref builds:
- Links: every ``<link>``, named by scope: ``link`` in the top model, ``arm::link`` in
  a nested (or included) model ``arm``, ``arm::hand::link`` deeper; joints likewise.
  Auxiliary links and joints are named after the joint (below).
- The root: the one link that is no joint's child, and FK poses are in its frame (the
  model's pose and the model frame do not enter FK). When a joint's parent is
  ``world``, a link ``world`` is added and is the root: poses are then in the world
  frame, where the top model's ``<pose>`` places the model. More than one root is an
  error (fkref needs one tree).
- Values: revolute and continuous joints an angle [rad], prismatic a displacement [m]
  along the unit axis, ball a quaternion ``(qw, qx, qy, qz)`` (the axis is ignored),
  fixed none. revolute2, universal, screw, gearbox and piston joints are an
  "unsupported" error, other types "unknown".
- Limits: ``<lower>`` and ``<upper>`` as written; a missing one (SDFormat's default,
  -1e16 and 1e16 up to 1.9, -inf and inf from 1.10) or ``inf`` is no bound (None).
  Written values beyond ``fkref.model.joints.HUGE_LIMIT`` (1e4), such as 1e16, count as no
  bound when sampling. A revolute joint stays revolute whatever its limits; continuous
  and ball joints have none.
- A joint frame J placed in the child C, not the parent P: SDFormat's motion is
  ``T_P_C(q) = X_P_J @ M(q) @ X_J_C``, where fkref's joint is ``origin @ M(q)``. When
  ``X_J_C`` is the identity (a joint without ``<pose>``, the common case), the joint is
  P -> C with origin ``X_P_J``. Otherwise P -> [the joint, origin ``X_P_J``] ->
  auxiliary link ``<joint>#frame`` (`Link.auxiliary`) -> [fixed joint ``<joint>#to_child``,
  origin ``X_J_C``] -> C. A ``#`` is appended to either name until it is unused.
- Masses: ``<inertial><mass>`` at ``<inertial><pose>`` in the link frame (1.7: or in
  its ``@relative_to``); SDFormat's defaults otherwise: a link without ``<inertial>``
  or without ``<mass>`` weighs 1 kg, at its origin without ``<pose>`` (libsdformat and
  Drake do the same). ``<inertial auto>`` (1.11, computed from collisions) is an error.
- Closed loops: SDFormat lets a link be the child of several joints (Cassie's four-bar
  linkages). FK follows a spanning tree: joints are taken in document order (included
  and nested models' joints where their element stands), and a joint whose child
  already has a parent joint, or whose links are already joined, is left out (it is in
  no configuration). One ``closed_loop`` lint warning names them: FK is that of the
  tree, and the loop's closure is not enforced.

Errors are `SDFError`, one line ``"<file>: <element>: <problem>"``: not XML, a root
that is not ``<sdf>``, an unknown version, bad numbers (ASCII decimals only, as the URDF
reader), a zero axis, a missing ``<axis>`` on a moving joint (the specification gives
it no default direction; Drake rejects it too), unknown frames (the message lists the
existing ones), frame cycles, duplicate or reserved names, missing or cyclic includes,
two roots. What violates the specification yet leaves FK defined is a lint warning
(`fkref.readers.lint`): a repeated element (the first is used), lower above upper, the
``closed_loop`` joints.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np

from fkref.errors import FkrefError, SDFError, URDFError, format_choices
from fkref.model.elements import Joint, JointType, Link
from fkref.readers.lint import LintWarning
from fkref.readers.sdf.elements import (
    TYPES,
    UNSUPPORTED,
    Pending,
    Scope,
    SDFJoint,
    SDFLink,
    inertial_link,
    joint_model,
    origin,
)
from fkref.readers.sdf.frames import MODEL_FRAME, WORLD, FrameGraph, FrameNode
from fkref.readers.sdf.xml import SDFFile, open_file, read_included, resolve_uri
from fkref.spatial import invert_transform

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["parse_sdf", "CLOSED_LOOP", "AUXILIARY_SUFFIXES"]

CLOSED_LOOP = "closed_loop"  # the lint code of a joint left out of the spanning tree
AUXILIARY_SUFFIXES = ("#frame", "#to_child")  # <joint>#frame (a link), <joint>#to_child (a fixed joint)

_MAX_DEPTH = 64  # nested models and includes
_IDENTITY = np.eye(4)


class _Reader:
    def __init__(self, source: str, search_paths: tuple[str, ...]) -> None:
        self.source = source
        self.search_paths = search_paths
        self.graph = FrameGraph()
        self.files: list[SDFFile] = []
        self.pending: list[Pending] = []
        self.links: list[SDFLink] = []
        self.joints: list[SDFJoint] = []
        self.scopes: list[Scope] = []
        self.including: list[str] = []  # real paths of the files being read, for include cycles
        self.including_names: list[str] = []  # and their names
        self.model_name = ""

    # -- pass 1: every element, and a frame node for each ---------------------------------
    def read(self, data: str | bytes, base_dir: str | None, path: str | None = None) -> Robot:
        file, root = open_file(data, self.source, base_dir)
        if path is not None:  # the top file, when it is one: it may not include itself
            self.including.append(os.path.realpath(path))
            self.including_names.append(self.source)
        self.files.append(file)
        models = root.findall("model")
        worlds = root.findall("world")
        if len(models) + len(worlds) != 1:
            raise file.error("<sdf>", f"holds {len(models)} <model> and {len(worlds)} <world> elements: "
                                      "fkref reads one model (or one world holding one model)")
        world_node = FrameNode(WORLD, "world", _IDENTITY, "<world>", file.error, relative_to=MODEL_FRAME)
        self.graph.add(world_node)
        include: ET.Element | None = None
        if worlds:
            world = worlds[0]
            where = f"<world name={world.get('name', '')!r}>"
            if world.findall("joint"):
                raise file.error(where, "<joint> elements of a world are not supported (fkref reads the model's)")
            inner = [e for e in world if e.tag in ("model", "include")]
            if len(inner) != 1:
                raise file.error(where, f"holds {len(inner)} models (<model> or <include>): fkref reads a world "
                                        "holding exactly one model")
            if inner[0].tag == "include":
                include = inner[0]
                model_file, model, name, pose_parent, where = self._open_include(file, include, where, 0)
            else:
                model_file, model, name, pose_parent = file, inner[0], None, inner[0]
        else:
            model_file, model, name, pose_parent = file, models[0], None, models[0]
        top = self._model(model_file, model, None, name, 0)
        # The model's pose in the world: only the world is in its parent scope.
        pose_file = file if pose_parent is include else model_file
        X_world_P, relative_to, _ = pose_file.pose(pose_parent, top.where if include is None else "<include>")
        if relative_to not in ("", WORLD):
            raise pose_file.error(f"{top.where} <pose>", f"@relative_to={relative_to!r}: a top-level model's pose is "
                                                         "relative to the world (fkref reads no world frames)")
        placement = self._placement_text(file, include) if include is not None else self._placement_text(model_file, model)
        # -- pass 2 --
        self._resolve_frames()
        X_world_M = X_world_P
        if placement:
            P = self._lookup(top, placement, f"{top.where} placement_frame={placement!r}", "placement frame")
            X_world_M = X_world_P @ invert_transform(self.graph.relative(P, MODEL_FRAME))
        world_node.pose = invert_transform(X_world_M)
        for node_name, node in self.graph.nodes.items():  # every frame resolves, used or not: cycles are errors
            self.graph.in_model(node_name)
            if node.kind != "world":
                self.graph.attached_link(node_name)
        # -- pass 3 --
        return self._build(top)

    def _model(self, file: SDFFile, element: ET.Element, parent: Scope | None, name: str | None,
               depth: int, pose_source: tuple[SDFFile, ET.Element] | None = None,
               include: ET.Element | None = None) -> Scope:
        if depth > _MAX_DEPTH:
            raise file.error("<model>", f"models nested more than {_MAX_DEPTH} deep")
        local = name if name is not None else file.name(element, "<model>")
        if parent is None:
            scope = Scope("", MODEL_FRAME, file, f"<model name={local!r}>", element.get("canonical_link"))
            self.model_name = local
        else:
            scoped = parent.prefix + local
            key = self._register(parent, local, "model", f"<model name={scoped!r}>")
            scope = Scope(scoped + "::", key, file, f"<model name={scoped!r}>", element.get("canonical_link"))
            parent.models.append(scope)
            # Its pose: the include's when it has one, else the model's own, both looked up in the parent.
            pose_file, pose_parent = pose_source if pose_source is not None else (file, element)
            X, relative_to, _ = pose_file.pose(pose_parent, scope.where)
            node = FrameNode(key, "model", X, scope.where, file.error, chain_where=f"{scope.where} <pose>")
            self.graph.add(node)
            # The include's <placement_frame> (read by the including file's rules), else the model's own.
            placement = self._placement_text(parent.file, include) if include is not None else \
                self._placement_text(file, element)
            self.pending.append(Pending(node, parent, relative_to, element, placement=placement,
                                         placement_scope=scope))
        if scope.canonical is not None and scope.canonical:
            file.require(7, scope.where, "@canonical_link")
        self.scopes.append(scope)
        for child in element:
            tag = child.tag
            if tag == "link":
                self._link(file, child, scope)
            elif tag == "joint":
                self._joint(file, child, scope)
            elif tag == "frame":
                self._frame(file, child, scope)
            elif tag == "model":
                file.require(5, f"{scope.where} <model>", "a nested <model>")
                self._model(file, child, scope, None, depth + 1)
            elif tag == "include":
                self._include(file, child, scope, depth + 1)
        return scope

    @staticmethod
    def _placement_text(file: SDFFile, element: ET.Element) -> str:
        """The placement frame as written (``@placement_frame`` of a model, or an include's
        ``<placement_frame>``), or ""; looked up in the model once all of it is read."""
        if element.tag == "include":
            sub = file.first(element, "placement_frame", "<include>")
            text = (sub.text or "").strip(" \t\r\n") if sub is not None else ""
        else:
            text = element.get("placement_frame", "")
        if text:
            file.require(8, f"<{element.tag}>", "a placement frame")
        return text

    def _register(self, scope: Scope, local: str, kind: str, where: str) -> str:
        before = scope.kinds.get(local)
        if before is not None and (before == kind or scope.file.version >= (1, 7)):
            also = "another" if before == kind else f"a <{before}> and a"
            raise scope.file.error(where, f"{also} <{kind}> in {scope.where} has the same name (names of links, "
                                          "joints, frames and models must be unique within a model)")
        scope.kinds.setdefault(local, kind)
        return scope.node_key(local, kind)

    def _link(self, file: SDFFile, element: ET.Element, scope: Scope) -> None:
        local = file.name(element, f"{scope.where} <link>")
        name = scope.prefix + local
        where = f"<link name={name!r}>"
        key = self._register(scope, local, "link", where)
        X, relative_to, _ = file.pose(element, where)
        node = FrameNode(key, "link", X, where, file.error, chain_where=f"{where} <pose>")
        self.graph.add(node)
        self.pending.append(Pending(node, scope, relative_to, element))
        scope.links.append(key)
        self.links.append(SDFLink(name, where, element, scope))

    def _frame(self, file: SDFFile, element: ET.Element, scope: Scope) -> None:
        local = file.name(element, f"{scope.where} <frame>")
        name = scope.prefix + local
        where = f"<frame name={name!r}>"
        key = self._register(scope, local, "frame", where)
        X, relative_to, _ = file.pose(element, where)
        attached_to = element.get("attached_to", "")
        if attached_to:
            file.require(7, where, "@attached_to")
        node = FrameNode(key, "frame", X, where, file.error, chain_where=f"{where} <pose>")
        self.graph.add(node)
        self.pending.append(Pending(node, scope, relative_to, element, attached_to=attached_to))

    def _joint(self, file: SDFFile, element: ET.Element, scope: Scope) -> None:
        local = file.name(element, f"{scope.where} <joint>")
        name = scope.prefix + local
        where = f"<joint name={name!r}>"
        type_name = element.get("type")
        if type_name is None or not type_name.strip():
            raise file.error(where, "missing attribute 'type'")
        joint_type = TYPES.get(type_name)
        if joint_type is None:
            if type_name in UNSUPPORTED:
                raise file.error(where, f"joint type {type_name!r} is not supported (fkref reads "
                                        f"{', '.join(TYPES)})")
            raise file.error(where, f"unknown joint type {type_name!r} ({format_choices(type_name, TYPES)})")
        key = self._register(scope, local, "joint", where)
        X, relative_to, _ = file.pose(element, where)
        node = FrameNode(key, "joint", X, where, file.error, chain_where=f"{where} <pose>")
        self.graph.add(node)
        self.pending.append(Pending(node, scope, relative_to, element))
        self.joints.append(SDFJoint(name, where, joint_type, element, scope, node))

    def _open_include(self, file: SDFFile, element: ET.Element, where: str,
                      depth: int) -> tuple[SDFFile, ET.Element, str | None, ET.Element, str]:
        """The included file's model, its overriding name, and the element holding its pose."""
        where = f"{where} <include>"
        if depth > _MAX_DEPTH:
            raise file.error(where, f"includes nested more than {_MAX_DEPTH} deep")
        merge = element.get("merge")
        if merge is not None and merge.strip(" \t\r\n").lower() in ("true", "1"):
            raise file.error(where, "merge='true' is not supported (fkref reads includes as nested models)")
        uri_element = file.first(element, "uri", where)
        if uri_element is None:
            raise file.error(where, "missing <uri> element")
        uri = file.text(uri_element, f"{where} <uri>")
        where = f"{where[: -len('<include>')]}<include uri={uri!r}>"
        resolved = resolve_uri(file, uri, where, self.search_paths)
        real = os.path.realpath(resolved.path)
        if real in self.including:
            cycle = self.including_names[self.including.index(real):] + [resolved.name]
            raise file.error(where, f"include cycle: {' -> '.join(repr(n) for n in cycle)}")
        included, root = read_included(file, resolved, where)
        models = root.findall("model")
        if len(models) != 1:
            raise included.error("<sdf>", f"holds {len(models)} <model> elements: an included file holds one model")
        name_element = file.first(element, "name", where)
        name = None
        if name_element is not None and (name_element.text or "").strip(" \t\r\n"):
            name = file.name(_named(name_element), f"{where} <name>")
        pose_parent = element if file.first(element, "pose", where) is not None else models[0]
        self.files.append(included)
        self.including.append(real)
        self.including_names.append(resolved.name)
        return included, models[0], name, pose_parent, where

    def _include(self, file: SDFFile, element: ET.Element, scope: Scope, depth: int) -> None:
        included, model, name, pose_parent, _ = self._open_include(file, element, scope.where, depth)
        pose_file = file if pose_parent is element else included
        self._model(included, model, scope, name, depth, (pose_file, pose_parent), include=element)
        self.including.pop()
        self.including_names.pop()

    # -- pass 2: names looked up -----------------------------------------------------------
    def _lookup(self, scope: Scope, name: str, where: str, what: str) -> str:
        """The node a frame name stands for in ``scope``: ``__model__``, a local name, or
        (1.8) a nested one, ``child::frame`` or ``child::__model__``."""
        if name == MODEL_FRAME:
            return scope.frame
        nodes = self.graph.nodes
        target = name[: -len("::" + MODEL_FRAME)] if name.endswith("::" + MODEL_FRAME) else name
        candidates = [scope.prefix + target]
        if scope.file.version < (1, 7):  # names may repeat across kinds: links first
            candidates += [f"{scope.prefix}{target}\x00{k}" for k in ("frame", "model", "joint")]
        for key in candidates:
            node = nodes.get(key)
            if node is not None and node.kind != "world" and (target == name or node.kind == "model"):
                return key
        choices = list(dict.fromkeys([MODEL_FRAME] + [
            key[len(scope.prefix):].split("\x00")[0]
            for key, node in nodes.items()
            if key.startswith(scope.prefix) and node.kind != "world" and key != MODEL_FRAME
        ]))
        raise scope.file.error(where, f"{what} {name!r} is no frame of {scope.where} ({format_choices(name, choices)})")

    def _resolve_frames(self) -> None:
        graph = self.graph
        canonical = {scope.frame: self._canonical(scope) for scope in self.scopes}
        for scope in self.scopes:
            if scope.frame != MODEL_FRAME:
                graph.nodes[scope.frame].attached_to = canonical[scope.frame]
        graph.add(FrameNode(MODEL_FRAME, "model", _IDENTITY, self.scopes[0].where, self.scopes[0].file.error,
                            attached_to=canonical[MODEL_FRAME]))
        joints = {j.node.name: j for j in self.joints}
        for p in self.pending:
            node, scope, where = p.node, p.scope, p.node.where
            default = scope.frame
            if node.kind == "frame":
                if p.attached_to:
                    node.attached_to = self._lookup(scope, p.attached_to, f"{where} attached_to={p.attached_to!r}",
                                                    "@attached_to")
                    if node.attached_to == node.name:
                        raise scope.file.error(where, "is attached to itself")
                else:
                    node.attached_to = scope.frame
                default = node.attached_to
            elif node.kind == "joint":
                joint = joints[node.name]
                self._joint_links(joint)
                node.attached_to = joint.child
                default = joint.child
            if p.relative_to:
                node.relative_to = self._lookup(scope, p.relative_to, f"{where} <pose relative_to={p.relative_to!r}>",
                                                "@relative_to")
                if node.relative_to == node.name:
                    raise scope.file.error(f"{where} <pose>", "is relative to itself")
            else:
                node.relative_to = default
            if p.placement:
                assert p.placement_scope is not None
                node.placement = self._lookup(p.placement_scope, p.placement,
                                              f"{where} placement_frame={p.placement!r}", "placement frame")

    def _canonical(self, scope: Scope) -> str:
        if scope.canonical:
            key = self._lookup(scope, scope.canonical, f"{scope.where} canonical_link={scope.canonical!r}",
                               "@canonical_link")
            if self.graph.nodes[key].kind != "link":
                raise scope.file.error(scope.where, f"@canonical_link={scope.canonical!r} is a "
                                                    f"<{self.graph.nodes[key].kind}>, not a <link>")
            return key
        if scope.links:
            return scope.links[0]
        if scope.models:
            return self._canonical(scope.models[0])
        raise scope.file.error(scope.where, "has no <link> (a model needs at least one link)")

    def _joint_links(self, joint: SDFJoint) -> None:
        file, scope, where = joint.scope.file, joint.scope, joint.where
        for role in ("parent", "child"):
            element = file.first(joint.element, role, where)
            if element is None:
                raise file.error(where, f"missing <{role}> element")
            text = file.text(element, f"{where} <{role}>")
            if text == WORLD:
                if role == "child":
                    raise file.error(f"{where} <child>", "'world' cannot be a joint's child")
                key = WORLD
            else:
                key = self._lookup(scope, text, f"{where} <{role}>", f"{role}")
                kind = self.graph.nodes[key].kind
                if kind != "link" and file.version < (1, 8):
                    raise file.error(f"{where} <{role}>", f"{text!r} is a <{kind}>: before SDFormat 1.8 a joint "
                                                          f"joins links (this file is {file.version_text})")
            setattr(joint, role, key)

    # -- pass 3: the robot -----------------------------------------------------------------
    def _build(self, top: Scope) -> Robot:
        from fkref.robot import Robot  # the robot module builds on the readers

        graph = self.graph
        links: list[Link] = [inertial_link(self.graph, self._lookup, link) for link in self.links]
        names = {link.name for link in links} | {j.name for j in self.joints}
        joints: list[Joint] = []
        auxiliary: list[Link] = []
        parents: dict[str, str] = {}  # link -> its kept joint
        group = {link.name: link.name for link in links} | {WORLD: WORLD}  # union-find over links
        cut: list[SDFJoint] = []
        loop_joints: list[Joint] = []  # the cut joints, as the model: a diff compares them
        uses_world = False

        def find(x: str) -> str:
            while group[x] != x:
                group[x] = group[group[x]]
                x = group[x]
            return x

        for sdf_joint in self.joints:
            parent = graph.attached_link(sdf_joint.parent)
            child = graph.attached_link(sdf_joint.child)
            parent_name, child_name = parent, child  # links and the world have their plain scoped names
            file, where = sdf_joint.scope.file, sdf_joint.where
            if child == WORLD:
                raise file.error(f"{where} <child>", "is attached to the world, which cannot be a joint's child")
            if parent_name == child_name:
                raise file.error(where, f"joins link {child_name!r} to itself (its parent and child are attached "
                                        "to the same link)")
            joint = joint_model(graph, self._lookup, sdf_joint, parent, child)
            if child_name in parents or find(parent_name) == find(child_name):
                cut.append(sdf_joint)
                loop_joints.append(joint)
                continue
            parents[child_name] = sdf_joint.name
            group[find(child_name)] = find(parent_name)
            uses_world |= parent == WORLD
            X_C_J = graph.relative(sdf_joint.node.name, child)
            if np.array_equal(X_C_J, _IDENTITY):
                joints.append(joint)
                continue
            frame = _unused(f"{sdf_joint.name}{AUXILIARY_SUFFIXES[0]}", names)
            fixed = _unused(f"{sdf_joint.name}{AUXILIARY_SUFFIXES[1]}", names)
            auxiliary.append(Link(frame, auxiliary=True))
            joints.append(_replace_child(joint, frame))
            joints.append(Joint(fixed, JointType.FIXED, frame, child_name,
                                origin=origin(invert_transform(X_C_J), file, where)))
        if uses_world:
            links.insert(0, Link(WORLD))
        roots = [link.name for link in links if link.name not in parents]
        if len(roots) != 1:
            shown = ", ".join(repr(r) for r in roots[:6]) + (f" (and {len(roots) - 6} more)" if len(roots) > 6 else "")
            raise top.file.error(top.where, f"{len(roots)} links are no joint's child ({shown}): fkref needs one "
                                            "kinematic tree (join them by joints, or to 'world')")
        warnings = [w for f in self.files for w in f.lint.warnings()]
        if cut:
            warnings.append(_closed_loop_warning(self.source, cut))
        try:
            return Robot(self.model_name, tuple(links + auxiliary), tuple(joints), source=self.source,
                         warnings=tuple(warnings), format="sdf", loop_joints=tuple(loop_joints),
                         world_root=uses_world)
        except URDFError as exc:  # the tree module speaks URDF's error class; the message names the file
            raise SDFError(str(exc)) from None


def _named(element: ET.Element) -> ET.Element:
    """``<include><name>text</name>`` as an element with a ``name`` attribute, to check it as one."""
    named = ET.Element("model", {"name": (element.text or "").strip(" \t\r\n")})
    return named


def _unused(name: str, used: set[str]) -> str:
    while name in used:
        name += "#"
    used.add(name)
    return name


def _replace_child(joint: Joint, child: str) -> Joint:
    return Joint(name=joint.name, type=joint.type, parent=joint.parent, child=child, origin=joint.origin,
                 axis=joint.axis, limits=joint.limits, mimic=joint.mimic, axis_written=joint.axis_written)


def _closed_loop_warning(source: str, cut: Iterable[SDFJoint]) -> LintWarning:
    """One `closed_loop` warning naming the joints left out, as `fkref.readers.lint.LintCollector` groups them."""
    wheres = [j.where for j in cut]
    shown = ", ".join(wheres[:3]) + (f" (and {len(wheres) - 3} more)" if len(wheres) > 3 else "")
    return LintWarning(CLOSED_LOOP, f"{source}: {shown}: closes a kinematic loop: its links are already joined by "
                                    "the joints before it (fkref leaves it out: FK follows the other joints, and the "
                                    "loop's closure is not enforced)")


def parse_sdf(
    text: str | bytes,
    source: str = "<string>",
    base_dir: str | os.PathLike[str] | None = None,
    search_paths: Iterable[str | os.PathLike[str]] = (),
    *,
    path: str | None = None,
) -> Robot:
    """Parse SDFormat text into a `Robot`; ``source`` names the text in messages.

    ``base_dir``: the directory relative ``<include><uri>`` paths start from (None: only
    the search paths); ``search_paths``: where ``model://`` (and relative) URIs are
    looked up, in order; ``path``: the file's own absolute path, when it is a file.
    Raises `SDFError` (a `FkrefError`) for anything fkref cannot read; what violates
    the specification yet leaves FK defined is in ``robot.warnings``.
    """
    return _parse(text, source, base_dir, search_paths, path)


def _parse(text: str | bytes, source: str, base_dir: str | os.PathLike[str] | None,
           search_paths: Iterable[str | os.PathLike[str]], path: str | None = None) -> Robot:
    if not isinstance(text, (str, bytes)):
        raise SDFError(f"{source}: expected SDFormat text (str or bytes), got {type(text).__name__}")
    try:
        paths = tuple(os.fsdecode(os.fspath(p)) for p in search_paths)
        base = os.fsdecode(os.fspath(base_dir)) if base_dir is not None else None
    except TypeError as exc:
        raise SDFError(f"{source}: search paths and base_dir must be paths: {exc}") from None
    try:
        # Poses of finite numbers can still overflow when composed: `origin` says where,
        # instead of NumPy's warnings naming a line of fkref.
        with np.errstate(over="ignore", invalid="ignore"):
            return _Reader(source, paths).read(text, base, path)
    except SDFError:
        raise
    except FkrefError as exc:  # e.g. a model error from fkref.model: same message, SDFormat's class
        raise SDFError(str(exc)) from None
