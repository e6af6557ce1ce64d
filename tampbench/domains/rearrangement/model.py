"""The rearrangement's task model: the pick-and-place model with goal places
(`manipulation/goal_places_model.py`: `gl_<o>`, `bgl_<o>`, `(at o l)`, and `(loc-obstructs gl_b l)`
that brings `(pdobstructs b l)` back when b returns to its goal: the problem is non-monotonic);
every object's goal is to stand at its own goal place."""

from __future__ import annotations

from tampbench.domains.rearrangement.spec import RearrangementInstance
from tampbench.manipulation import pick_place_model as shared
from tampbench.manipulation.goal_places_model import goal_place_facts, goal_places_domain
from tampbench.manipulation.pose_references import goal_ref
from tampbench.taskplan.pddl import Problem

DOMAIN = goal_places_domain("rearrangement")


def initial_problem(instance: RearrangementInstance) -> Problem:
    """The task-planning problem of an instance: every object on the table, those at their goals
    `at` them, and the goal that every object stands at its own."""
    objects, init = shared.robot_and_object_references(instance.arms, instance.object_names)
    init = {atom for atom in init if atom[0] != "is-bpfpd"}
    for o in instance.objects:
        place_objects, place_init = goal_place_facts(o.name)
        objects.update(place_objects)
        init |= place_init
        if instance.at_goal(o.name, o.x, o.y):
            init.add(("at", o.name, goal_ref(o.name)))
    return Problem(
        name=f"{instance.problem}-seed{instance.seed}",
        domain=DOMAIN,
        objects=objects,
        init=frozenset(init),
        goal=tuple(("at", o.name, goal_ref(o.name)) for o in instance.objects),
    )
