"""The tabletop's task model: the pick-and-place model with goal places
(`manipulation/goal_places_model.py`), where an object's goal place `gl_<o>` is any location in
its goal region (drawn there by the pose generator) or its goal pose (fixed; an object standing at
its goal place of either kind and in the way of putting another at its own teaches `loc-obstructs`,
so that it stays away until that place is filled: the non-monotonic case), and goals of
holding: an object, or any object of a class (`(class-held c)`, added by picking a member, gone
with any put-down: true at the end only if a member was picked after the last put-down, so it is
still held); any object of a class
in a region (`(class-in c)`: each member has a goal place there, `(fills gl_<o> c)`; putting a member
down at its goal place adds it, picking a member up deletes it), and the base at a
pose (`base_goal`, bound from the start) or back at `base_init`; and, in a kitchen, objects
cleaned (put down on a sink) and cooked (put down on a stove, once cleaned), as in PDDLStream's
kitchen problems.
"""

from __future__ import annotations

from dataclasses import replace

from tampbench.domains.tabletop.spec import TabletopInstance
from tampbench.manipulation import pick_place_model as shared
from tampbench.manipulation.action_names import MOVE, PICK, PUTDOWN
from tampbench.manipulation.goal_places_model import goal_place_facts, goal_places_domain
from tampbench.manipulation.pose_references import (
    INIT_BASE,
    clean_base_ref,
    clean_ref,
    cook_base_ref,
    cook_ref,
    goal_ref,
    putdown_base_ref,
    putdown_ref,
)
from tampbench.taskplan.pddl import Atom, Domain, Problem, Quantified, WhenAdd, WhenDelete

BASE_GOAL = "base_goal"
CLASS_TYPE = "cls"


def tabletop_domain(
    classes: bool, kitchen: bool, class_places: bool = False, regrasps: bool = False
) -> Domain:
    """The model with what a problem's goals need: `classes` (holding any object of a class),
    `class_places` (any object of a class in a region), `regrasps` (goal poses, where an object
    held one way may not fit: `grasp-unfit`, see `goal_places_model`),
    `kitchen` (cleaned at a sink place `cl_<o>`; that makes o's stove place `ck_<o>` one to put it
    down at; cooked there): each a predicate or two and conditional effects, left out when not
    needed (planners refuse a type without objects; every conditional effect is grounded)."""
    places = goal_places_domain("tabletop", grasp_places=True, regrasps=regrasps)
    types = places.types + ((CLASS_TYPE,) if classes or class_places else ())
    predicates = list(places.predicates)
    pick, putdown = places.action(PICK), places.action(PUTDOWN)
    if classes or class_places:
        predicates.append(("member", (("?o", "obj"), ("?c", CLASS_TYPE))))
    if class_places:
        predicates += [("fills", (("?l", "loc"), ("?c", CLASS_TYPE))), ("class-in", (("?c", CLASS_TYPE),))]
        gone = WhenDelete((("?c", CLASS_TYPE),), ("member", "?o", "?c"), ("class-in", "?c"))
        pick = replace(pick, delete_forall_when=(*pick.delete_forall_when, gone))
        filled = WhenAdd((("?c", CLASS_TYPE),), ("fills", "?l", "?c"), ("class-in", "?c"))
        putdown = replace(putdown, add_forall_when=(*putdown.add_forall_when, filled))
    if classes:
        predicates.append(("class-held", (("?c", CLASS_TYPE),)))
        member = WhenAdd((("?c", CLASS_TYPE),), ("member", "?o", "?c"), ("class-held", "?c"))
        pick = replace(pick, add_forall_when=(*pick.add_forall_when, member))
        held = Quantified((("?c", CLASS_TYPE),), ("class-held", "?c"))
        putdown = replace(putdown, delete_forall=(*putdown.delete_forall, held))
    if kitchen:
        predicates += [
            ("cleans", (("?l", "loc"), ("?o", "obj"))),
            ("cooks", (("?l", "loc"), ("?o", "obj"))),
            ("opens", (("?l", "loc"), ("?o", "obj"), ("?m", "loc"))),
            ("cleaned", (("?o", "obj"),)),
            ("cooked", (("?o", "obj"),)),
        ]
        # over the object put down only (a place cleans, cooks or opens for its own object alone):
        # the translators ground one effect per put-down, not one per object and location
        effects = (
            WhenAdd((), ("cleans", "?l", "?o"), ("cleaned", "?o")),
            WhenAdd((("?m", "loc"),), ("opens", "?l", "?o", "?m"), ("is-pdp", "?m", "?o")),
            WhenAdd((), ("cooks", "?l", "?o"), ("cooked", "?o")),
        )
        putdown = replace(putdown, add_forall_when=(*putdown.add_forall_when, *effects))
    actions = tuple(pick if a.name == PICK else putdown if a.name == PUTDOWN else a for a in places.actions)
    return Domain(name="tabletop", types=types, predicates=tuple(predicates), actions=actions)


# every feature any tabletop problem needs
DOMAIN = tabletop_domain(classes=True, kitchen=True, class_places=True, regrasps=True)


def initial_problem(instance: TabletopInstance) -> Problem:
    """Every object on its surface; the region goals as goal places, `at` them when the object
    starts inside; the holding and base goals."""
    objects, init = shared.robot_and_object_references(instance.arms, instance.object_names)
    init = {atom for atom in init if atom[0] != "is-bpfpd"}
    goal: list[Atom] = []
    own = [name for name, _ in instance.goal.regions] + [p[0] for p in instance.goal.poses]
    placed = own + [o for _, _, members in instance.goal.class_regions for o in members]  # disjoint
    for name in placed:
        place_objects, place_init = goal_place_facts(name)
        objects.update(place_objects)
        init |= place_init
        if instance.starts_in_goal(name):
            init.add(("at", name, goal_ref(name)))
        if name in own:
            goal.append(("at", name, goal_ref(name)))
    for kind, _, members in instance.goal.class_regions:
        objects[kind] = CLASS_TYPE
        init |= {("member", o, kind) for o in members} | {("fills", goal_ref(o), kind) for o in members}
        if any(instance.starts_in_goal(o) for o in members):
            init.add(("class-in", kind))
        goal.append(("class-in", kind))
    for o in instance.objects:
        init.add(("on-table", o.name))
        if o.name not in placed:
            init.add(("is-bpfl", putdown_base_ref(o.name), putdown_ref(o.name)))
    for name in instance.to_clean:  # the objects to clean or cook (cooking needs them clean)
        objects[clean_ref(name)], objects[clean_base_ref(name)] = "loc", "bpose"
        init |= {
            ("is-pdp", clean_ref(name), name),
            ("is-bpfl", clean_base_ref(name), clean_ref(name)),
            ("cleans", clean_ref(name), name),
        }
    goal += [("cleaned", name) for name in instance.goal.cleaned]
    for name in instance.goal.cooked:
        objects[cook_ref(name)], objects[cook_base_ref(name)] = "loc", "bpose"
        init |= {("is-bpfl", cook_base_ref(name), cook_ref(name)), ("cooks", cook_ref(name), name)}
        init.add(("opens", clean_ref(name), name, cook_ref(name)))  # cooked once cleaned
        goal.append(("cooked", name))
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
    domain = tabletop_domain(
        classes=instance.goal.holding_class is not None,
        kitchen=bool(instance.goal.cleaned or instance.goal.cooked),
        class_places=bool(instance.goal.class_regions),
        regrasps=bool(instance.goal.poses),
    )
    if not instance.objects:  # the base's moves alone (planners refuse types without objects)
        domain = Domain(
            name="tabletop",
            types=("bpose", "gripper"),
            predicates=tuple(p for p in domain.predicates if p[0] in ("robot-at", "empty")),
            actions=(domain.action(MOVE),),
        )
        init = {atom for atom in init if atom[0] in ("robot-at", "empty")}
    return Problem(
        name=f"{instance.problem}-seed{instance.seed}",
        domain=domain,
        objects=objects,
        init=frozenset(init),
        goal=tuple(goal),
    )
