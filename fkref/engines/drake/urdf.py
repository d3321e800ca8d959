"""URDF through Drake's URDF parser (``AddModelsFromString(text, "urdf")``): joints and
links by name, the root welded to the world or given the floating base."""

from __future__ import annotations

from fkref.engines.base import LoadFailed, Unsupported, names, one_line
from fkref.engines.drake.common import WORLD, DrakeModel, Plan, attach_root, drake_messages, finalize, finish
from fkref.model.elements import JointType
from fkref.readers.source import ModelSource
from fkref.robot import Robot

__all__ = ["load_urdf"]


def load_urdf(robot: Robot, source: ModelSource) -> DrakeModel:
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    plan = Plan()
    plant = MultibodyPlant(time_step=0.0)
    with drake_messages() as messages:
        try:
            instances = Parser(plant).AddModelsFromString(source.text, "urdf")
        except Exception as exc:  # noqa: BLE001 - pydrake raises RuntimeError with the parser's text
            raise LoadFailed(one_line(exc)) from None
        floating = [j.name for j in robot.joints if j.type is JointType.FLOATING]
        if floating:
            said = next((m for m in messages if "floating" in m), "")
            raise Unsupported(f"floating joints ({names(floating)}): {said or 'not supported by Drake'}")
        if len(instances) != 1:
            raise LoadFailed(f"Drake's parser made {len(instances)} model instances, expected 1")
        instance = instances[0]
        if robot.root_link != WORLD:
            if not plant.HasBodyNamed(robot.root_link, instance):
                raise LoadFailed(f"Drake model has no body {robot.root_link!r}")
            attach_root(plant, robot, plant.GetBodyByName(robot.root_link, instance), plan.adaptations)
        finalize(plant, messages)
    for name in list(robot.joint_names) + list(robot.mimics):
        if plant.HasJointNamed(name, instance):
            plan.joint_of[name] = plant.GetJointByName(name, instance)
        else:
            raise LoadFailed(f"Drake model has no joint {name!r}")
    for link in robot.named_links:
        if link == WORLD:
            plan.instance_of[link] = plant.world_body()
        elif plant.HasBodyNamed(link, instance):
            plan.instance_of[link] = plant.GetBodyByName(link, instance)
        else:
            plan.missing_links[link] = "no Drake body of that name"
    return finish(robot, plant, plan, messages)
