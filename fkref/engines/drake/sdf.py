"""SDFormat through Drake's SDFormat parser (libsdformat): model instances named by
their scope, joints looked up in their child link's instance, closed loops cut from the
text Drake is given."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Any

from fkref.engines.base import Adaptation, LoadFailed, Unsupported, names
from fkref.engines.drake.common import WORLD, DrakeModel, Plan, attach_root, drake_messages, finalize, finish, parse
from fkref.readers.sdf.reader import AUXILIARY_SUFFIXES, CLOSED_LOOP
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["CLOSED_LOOPS_CUT", "SDF_JOINT_INSTANCES", "load_sdf"]

CLOSED_LOOPS_CUT = Adaptation(
    "closed_loops_cut",
    "the joints fkref leaves out to cut closed loops (lint closed_loop) removed from Drake's plant, which refuses "
    "loops: both compute the same spanning tree",
)
SDF_JOINT_INSTANCES = Adaptation(
    "sdf_joints_in_child_instance",
    "SDFormat joints looked up in their child link's model instance, where Drake puts them (not their own model's)",
)


@dataclass
class _SdfPlant:
    """Drake's plant of an SDFormat model (not finalized), and its names in fkref's terms."""

    plant: Any
    top: str  # the top model's instance name
    scopes: dict[str, Any]  # fkref's scope ("", "arm", "arm::hand") -> model instance
    joints: dict[str, Any]  # fkref's joint name -> Drake's joint
    unmatched: list[tuple[str, str]]  # Drake's joints fkref has none of: (fkref's scope of its instance, name)

    def body(self, name: str) -> Any | None:
        """fkref's link "arm::hand::link" is Drake's body "link" of instance "top::arm::hand"."""
        scope, _, local = name.rpartition("::")
        instance = self.scopes.get(scope)
        return self.plant.GetBodyByName(local, instance) if instance is not None and self.plant.HasBodyNamed(
            local, instance) else None


def _sdf_plant(robot: Robot, source: ModelSource) -> _SdfPlant:
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(time_step=0.0)
    instances = parse(plant, source, "sdf")
    scoped = {plant.GetModelInstanceName(i): i for i in instances}
    tops = [n for n in scoped if not any(n.startswith(other + "::") for other in scoped)]
    if len(tops) != 1:
        raise LoadFailed(f"Drake's parser made {len(tops)} top-level model instances ({names(tops)}), expected 1")
    top = tops[0]
    scopes = {("" if n == top else n[len(top) + 2 :]): i for n, i in scoped.items()}
    # Drake puts a joint in its child body's model instance (MultibodyTree::AddJoint), not
    # in the model that defines it: a joint "shoulder" of the top model moving the nested
    # model's "arm::upper" is Drake's "top::arm::shoulder". fkref's name of a Drake joint is
    # its local name scoped by that instance's model or by one around it.
    sdf_joints = {j.name for j in robot.joints if not j.name.endswith(AUXILIARY_SUFFIXES[1])}
    joints: dict[str, Any] = {}
    unmatched = []
    for scope, instance in scopes.items():
        parts = scope.split("::") if scope else []
        for index in plant.GetJointIndices(instance):
            joint = plant.get_joint(index)
            candidates = ["::".join(parts[:k] + [joint.name()]) for k in range(len(parts), -1, -1)]
            name = next((c for c in candidates if c in sdf_joints and c not in joints), None)
            if name is None:
                unmatched.append((scope, joint.name()))
            else:
                joints[name] = joint
    return _SdfPlant(plant, top, scopes, joints, unmatched)


def _without_joints(text: str, cut: list[tuple[str, str]]) -> str | None:
    """The SDFormat text without the ``<joint>`` elements ``cut`` names (the scope of the
    Drake instance they are in, and the name), each looked up in that model or a model
    around it; None when one is not in this file (in an included one)."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError:
        return None
    top = root.find("model")
    if top is None and root.find("world") is not None:
        top = root.find("world/model")
    if top is None:
        return None
    for scope, name in cut:
        parts = scope.split("::") if scope else []
        for k in range(len(parts), -1, -1):
            model: ET.Element | None = top
            for part in parts[:k]:
                model = next((m for m in model.findall("model") if m.get("name") == part), None) if model else None
            element = next((j for j in model.findall("joint") if j.get("name") == name), None) if model else None
            if model is not None and element is not None:
                model.remove(element)
                break
        else:
            return None
    return ET.tostring(root, encoding="unicode")


def load_sdf(robot: Robot, source: ModelSource) -> DrakeModel:
    """SDFormat through Drake's parser (libsdformat's frame semantics): every model a
    model instance, nested ones named ``top::arm``, their links by local name, their
    joints in their child link's instance."""
    plan = Plan()
    with drake_messages() as messages:
        parsed = _sdf_plant(robot, source)
        loops = [w for w in robot.warnings if w.code == CLOSED_LOOP]
        if parsed.unmatched and loops:
            # fkref's spanning tree leaves out the joints that close loops (lint
            # closed_loop), and Drake's Finalize refuses loops: Drake is given the file
            # without them (Drake's RemoveJoint refuses plants with joint springs).
            text = _without_joints(source.text, parsed.unmatched)
            if text is None:
                raise Unsupported(f"closed kinematic loops ({loops[0].message}), in an included file: the adapter "
                                  "cannot cut them for Drake, which refuses loops")
            parsed = _sdf_plant(robot, ModelSource(text.encode(), source.name, "sdf", None))
            plan.adaptations.append(CLOSED_LOOPS_CUT)
        if parsed.unmatched:
            raise LoadFailed(f"Drake's joints {names([n for _, n in parsed.unmatched])} are none of fkref's")
        plant, found = parsed.plant, parsed.joints
        if any(parsed.scopes.get(n.rpartition("::")[0]) != j.model_instance() for n, j in found.items()):
            plan.adaptations.append(SDF_JOINT_INSTANCES)
        if robot.root_link != WORLD:
            root = parsed.body(robot.root_link)
            if root is None:
                raise LoadFailed(f"Drake model has no body {robot.root_link!r}")
            floating = attach_root(plant, robot, root, plan.adaptations)
            if floating is not None:
                found[robot.floating_base] = floating  # type: ignore[index]
        finalize(plant, messages)
    for name in list(robot.joint_names) + list(robot.mimics):
        if name not in found:
            raise LoadFailed(f"Drake model has no joint {name!r}")
        plan.joint_of[name] = found[name]
    for link in robot.named_links:
        body = plant.world_body() if link == WORLD else parsed.body(link)
        if body is None:
            plan.missing_links[link] = "no Drake body of that name"
        else:
            plan.instance_of[link] = body
    return finish(robot, plant, plan, messages)
