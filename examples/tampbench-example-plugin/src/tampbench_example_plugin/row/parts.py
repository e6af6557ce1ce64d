"""The row's model, scene and validation, all from tampbench's shared manipulation layer."""

from __future__ import annotations

from collections.abc import Sequence

from tampbench.interface.trajectory import Segment
from tampbench.manipulation.pick_place_model import DOMAIN, robot_and_object_references
from tampbench.manipulation.replay import ValidationReport, holds
from tampbench.manipulation.replay import validate as validate_replay
from tampbench.manipulation.table import Scene, cylinders_on_table
from tampbench.motion.query import CHECK_RESOLUTION
from tampbench.taskplan.pddl import GroundAction, Problem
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
    return cylinders_on_table(instance, margin)


def validate(
    instance: RowInstance,
    plan: Sequence[GroundAction],
    segments: Sequence[Segment],
    resolution: float = CHECK_RESOLUTION,
) -> ValidationReport:
    return validate_replay(
        instance,
        plan,
        segments,
        resolution,
        problem_of=initial_problem,
        scene_of=build_scene,
        goal_check=holds(instance.target),
    )
