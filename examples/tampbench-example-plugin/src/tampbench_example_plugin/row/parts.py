"""The row's model, scene and validation, all from tampbench's shared manipulation layer."""

from __future__ import annotations

from tampbench.manipulation.pick_place_model import DOMAIN, robot_and_object_references
from tampbench.manipulation.replay import target_validator
from tampbench.manipulation.table import Scene, cylinders_on_table
from tampbench.taskplan.pddl import Problem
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


validate = target_validator(initial_problem, build_scene)
