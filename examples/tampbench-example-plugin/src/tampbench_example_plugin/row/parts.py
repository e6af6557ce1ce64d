"""The row's model, scene and validation, all from tampbench's shared manipulation layer."""

from __future__ import annotations

from collections.abc import Sequence

from tampbench.interface.trajectory import Segment
from tampbench.manipulation.pick_place_model import DOMAIN, robot_and_object_references
from tampbench.manipulation.replay import ValidationReport
from tampbench.manipulation.replay import validate as validate_replay
from tampbench.manipulation.table import (
    OBJECT_RGBA,
    TARGET_RGBA,
    Scene,
    add_table,
    build_table_scene,
    resting_pose,
)
from tampbench.motion.query import CHECK_RESOLUTION
from tampbench.taskplan.pddl import GroundAction, Problem
from tampbench.world.world import World
from tampbench_example_plugin.row.spec import RowInstance

MODEL = DOMAIN  # the paper's Fig. 2 pick-and-place model, unchanged


def initial_problem(instance: RowInstance) -> Problem:
    objects, init = robot_and_object_references(instance.arms, instance.object_names)
    init |= {("on-table", name) for name in instance.object_names}
    return Problem(
        f"{instance.problem}-seed{instance.seed}",
        MODEL,
        objects,
        frozenset(init),
        (("holding", instance.target),),
    )


def build_scene(instance: RowInstance, margin: float = 0.004) -> Scene:
    def add_bodies(world: World) -> None:
        add_table(world, instance.table)
        for obj in instance.objects:
            rgba = TARGET_RGBA if obj.name == instance.target else OBJECT_RGBA
            pose = resting_pose(instance.table, obj, obj.x, obj.y)
            world.add_cylinder(obj.name, obj.radius, obj.height, pose, movable=True, rgba=rgba)

    return build_table_scene(instance, margin, add_bodies)


def validate(
    instance: RowInstance,
    plan: Sequence[GroundAction],
    segments: Sequence[Segment],
    resolution: float = CHECK_RESOLUTION,
) -> ValidationReport:
    def target_held(poses: object, held: dict[str, object]) -> str | None:
        return None if instance.target in held else f"`{instance.target}` is not held at the end"

    return validate_replay(
        instance,
        plan,
        segments,
        resolution,
        problem_of=initial_problem,
        scene_of=build_scene,
        goal_check=target_held,
    )
