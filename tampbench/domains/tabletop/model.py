"""The tabletop's task model: the pick-and-place model with goal places
(`manipulation/goal_places_model.py`), where an object's goal place `gl_<o>` is any location in
its goal region (drawn there by the pose generator) or its goal pose (fixed; an object standing at
another's goal pose and in the way of putting it there teaches `loc-obstructs`, so that it stays
away until that place is filled: the non-monotonic case), and goals of holding: an object, or any
object of a class (`(class-held c)`, added by picking a member, gone with any put-down: true at the
end only if a member was picked after the last put-down, so it is still held), and the base at a
pose (`base_goal`, bound from the start) or back at `base_init`.
"""

from __future__ import annotations

from dataclasses import replace

from tampbench.domains.tabletop.spec import TabletopInstance
from tampbench.manipulation import pick_place_model as shared
from tampbench.manipulation.action_names import PICK, PUTDOWN
from tampbench.manipulation.goal_places_model import goal_place_facts, goal_places_domain
from tampbench.manipulation.pose_references import INIT_BASE, goal_ref, putdown_base_ref, putdown_ref
from tampbench.taskplan.pddl import Atom, Domain, Problem, Quantified, WhenAdd

BASE_GOAL = "base_goal"
CLASS_TYPE = "cls"

_PLACES = goal_places_domain("tabletop")
_PICK = _PLACES.action(PICK)
_PUTDOWN = _PLACES.action(PUTDOWN)
DOMAIN = Domain(
    name="tabletop",
    types=(*_PLACES.types, CLASS_TYPE),
    predicates=(
        *_PLACES.predicates,
        ("member", (("?o", "obj"), ("?c", CLASS_TYPE))),
        ("class-held", (("?c", CLASS_TYPE),)),
    ),
    actions=tuple(
        replace(
            _PICK,
            add_forall_when=(
                *_PICK.add_forall_when,
                WhenAdd((("?c", CLASS_TYPE),), ("member", "?o", "?c"), ("class-held", "?c")),
            ),
        )
        if a.name == PICK
        else replace(
            _PUTDOWN,
            delete_forall=(*_PUTDOWN.delete_forall, Quantified((("?c", CLASS_TYPE),), ("class-held", "?c"))),
        )
        if a.name == PUTDOWN
        else a
        for a in _PLACES.actions
    ),
)


PLAIN = replace(_PLACES, name="tabletop")  # without classes (planners refuse a type with no objects)


def initial_problem(instance: TabletopInstance) -> Problem:
    """Every object on its surface; the region goals as goal places, `at` them when the object
    starts inside; the holding and base goals."""
    objects, init = shared.robot_and_object_references(instance.arms, instance.object_names)
    init = {atom for atom in init if atom[0] != "is-bpfpd"}
    goal: list[Atom] = []
    placed = [name for name, _ in instance.goal.regions] + [p[0] for p in instance.goal.poses]
    for name in placed:
        place_objects, place_init = goal_place_facts(name)
        objects.update(place_objects)
        init |= place_init
        if instance.starts_in_goal(name):
            init.add(("at", name, goal_ref(name)))
        goal.append(("at", name, goal_ref(name)))
    for o in instance.objects:
        init.add(("on-table", o.name))
        if o.name not in placed:
            init.add(("is-bpfl", putdown_base_ref(o.name), putdown_ref(o.name)))
    if instance.goal.holding_class is not None:
        objects[instance.goal.holding_class] = CLASS_TYPE
        init |= {("member", o, instance.goal.holding_class) for o in instance.goal.holding}
        goal.append(("class-held", instance.goal.holding_class))
    elif instance.goal.holding:
        goal.append(("holding", instance.goal.holding[0]))
    if instance.goal.config is not None:
        if tuple(instance.goal.config) == tuple(instance.robot_start):
            goal.append(("robot-at", INIT_BASE))
        else:
            objects[BASE_GOAL] = "bpose"
            goal.append(("robot-at", BASE_GOAL))
    return Problem(
        name=f"{instance.problem}-seed{instance.seed}",
        domain=DOMAIN if instance.goal.holding_class is not None else PLAIN,
        objects=objects,
        init=frozenset(init),
        goal=tuple(goal),
    )
