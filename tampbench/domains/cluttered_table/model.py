"""The cluttered table's task-planning problems: the shared pick-and-place model (the paper's
Fig. 2, `tampbench.manipulation.pick_place_model`) with every object on the table and the target
held as the goal."""

from __future__ import annotations

from tampbench.domains.cluttered_table.spec import ClutteredTableInstance
from tampbench.manipulation.pick_place_model import DOMAIN, robot_and_object_references
from tampbench.taskplan.pddl import Problem

__all__ = ["DOMAIN", "initial_problem"]


def initial_problem(instance: ClutteredTableInstance) -> Problem:
    """The task-planning problem of an instance, with no obstruction learned yet."""
    objects, init = robot_and_object_references(instance.arms, instance.object_names)
    init |= {("on-table", name) for name in instance.object_names}
    return Problem(
        name=f"{instance.problem}-seed{instance.seed}",
        domain=DOMAIN,
        objects=objects,
        init=frozenset(init),
        goal=(("holding", instance.target),),
    )
