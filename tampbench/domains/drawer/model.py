"""The symbolic model of the drawer domain: the shared pick-and-place pick and put-down on the counter,
plus open-drawer and pick-from-drawer over a pull-distance reference.

`pull_closed` is the closed drawer; `pull_open` is a reference to how far the drawer is pulled, a
value the open-drawer pose generator samples. Learned facts: `(drawer-blocked b pull_open)` (b is in
the way of the drawer opened that far), `(unreachable-at o pull_open)` (o cannot be grasped in the
drawer opened that far), `(base-blocked p d)` (base pose p collides with the drawer at d).
"""

from __future__ import annotations

from dataclasses import replace

from tampbench.domains.drawer.actions import OPEN_DRAWER, PICK_FROM_DRAWER
from tampbench.domains.drawer.spec import INNER, DrawerInstance
from tampbench.manipulation import pick_place_model as table_model
from tampbench.manipulation.action_names import MOVE, PICK, PUTDOWN
from tampbench.taskplan.pddl import ActionSchema, Domain, Problem, Quantified

PULL_CLOSED, PULL_OPEN = "pull_closed", "pull_open"
OPEN_BASE = "bp_drawer"

_table_pick = table_model.DOMAIN.action(PICK)
_table_putdown = table_model.DOMAIN.action(PUTDOWN)
_clear_drawer_blocked = Quantified((("?d", "pull"),), ("drawer-blocked", "?o", "?d"))

DOMAIN = Domain(
    name="drawer",
    types=(*table_model.DOMAIN.types, "pull"),
    predicates=(
        *table_model.DOMAIN.predicates,
        ("drawer-at", (("?d", "pull"),)),
        ("is-open-pull", (("?d", "pull"),)),
        ("is-closed-pull", (("?c", "pull"),)),
        ("is-bpfo", (("?p", "bpose"),)),
        ("in-drawer", (("?o", "obj"),)),
        ("drawer-blocked", (("?b", "obj"), ("?d", "pull"))),
        ("unreachable-at", (("?o", "obj"), ("?d", "pull"))),
        ("base-blocked", (("?p", "bpose"), ("?d", "pull"))),
    ),
    actions=(
        ActionSchema(
            name=MOVE,
            parameters=(("?from", "bpose"), ("?to", "bpose"), ("?d", "pull")),
            pre=(("robot-at", "?from"), ("drawer-at", "?d")),
            pre_not=(("base-blocked", "?to", "?d"),),
            add=(("robot-at", "?to"),),
            delete=(("robot-at", "?from"),),
        ),
        replace(_table_pick, delete_forall=(*_table_pick.delete_forall, _clear_drawer_blocked)),
        _table_putdown,
        ActionSchema(
            name=OPEN_DRAWER,
            parameters=(("?g", "gripper"), ("?p", "bpose"), ("?c", "pull"), ("?d", "pull")),
            pre=(
                ("empty", "?g"),
                ("robot-at", "?p"),
                ("is-bpfo", "?p"),
                ("drawer-at", "?c"),
                ("is-closed-pull", "?c"),
                ("is-open-pull", "?d"),
            ),
            pre_forall_not=(Quantified((("?b", "obj"),), ("drawer-blocked", "?b", "?d")),),
            add=(("drawer-at", "?d"),),
            delete=(("drawer-at", "?c"),),
        ),
        ActionSchema(
            name=PICK_FROM_DRAWER,
            parameters=(("?o", "obj"), ("?g", "gripper"), ("?p", "bpose"), ("?q", "gpose"), ("?d", "pull")),
            pre=(
                ("empty", "?g"),
                ("robot-at", "?p"),
                ("in-drawer", "?o"),
                ("is-bpfg", "?p", "?o"),
                ("is-gpfg", "?q", "?o"),
                ("drawer-at", "?d"),
                ("is-open-pull", "?d"),
            ),
            pre_not=(("unreachable-at", "?o", "?d"),),
            pre_forall_not=(Quantified((("?b", "obj"),), ("obstructs", "?b", "?q")),),
            add=(("in", "?o", "?g"), ("holding", "?o")),
            delete=(("empty", "?g"), ("in-drawer", "?o")),
        ),
    ),
)


def initial_problem(instance: DrawerInstance) -> Problem:
    objects, init = table_model.robot_and_object_references(instance.arms, instance.object_names)
    objects |= {OPEN_BASE: "bpose", PULL_CLOSED: "pull", PULL_OPEN: "pull"}
    init |= {
        ("is-bpfo", OPEN_BASE),
        ("drawer-at", PULL_CLOSED),
        ("is-closed-pull", PULL_CLOSED),
        ("is-open-pull", PULL_OPEN),
    }
    init |= {("in-drawer", name) if name == INNER else ("on-table", name) for name in instance.object_names}
    # with a goal region, the target's put-down location reference `pdp_inner` is drawn from it
    goal = ("holding", instance.target) if instance.goal_region is None else ("on-table", instance.target)
    return Problem(
        name=f"{instance.problem}-seed{instance.seed}",
        domain=DOMAIN,
        objects=objects,
        init=frozenset(init),
        goal=(goal,),
    )
