"""The rearrangement's task model: the shared pick-and-place model (the paper's Fig. 2) with goal
places.

Each object o has, besides the shared references, its goal location `gl_<o>` (fixed) and a base
pose `bgl_<o>` for putting it down there; `(is-bpfl p l)` ties a put-down base pose to the location
it serves, `(at o l)` says o stands at location l. A put-down obstructed by an object standing at
its goal teaches, besides `(pdobstructs b l)` (which goes when b is picked up, as in the paper),
`(loc-obstructs gl_b l)`: whatever stands at b's goal is in the way of putting down at l, a fact of
the fixed geometry. Putting b back at its goal then brings `(pdobstructs b l)` back, so the task
planner knows that b must stay away until l is filled (without it, a plan that returns b first
would be refused over and over: the problem is non-monotonic).
"""

from __future__ import annotations

from dataclasses import replace

from tampbench.domains.rearrangement.spec import RearrangementInstance
from tampbench.manipulation import pick_place_model as shared
from tampbench.manipulation.action_names import MOVE, PICK, PUTDOWN
from tampbench.manipulation.pose_references import goal_base_ref, goal_ref, putdown_base_ref, putdown_ref
from tampbench.taskplan.pddl import Domain, Problem, Quantified, WhenAdd

_PICK = shared.DOMAIN.action(PICK)
_PUTDOWN = shared.DOMAIN.action(PUTDOWN)

DOMAIN = Domain(
    name="rearrangement",
    types=shared.DOMAIN.types,
    predicates=(
        *(p for p in shared.DOMAIN.predicates if p[0] != "is-bpfpd"),
        ("at", (("?o", "obj"), ("?l", "loc"))),
        ("is-bpfl", (("?p", "bpose"), ("?l", "loc"))),
        ("loc-obstructs", (("?m", "loc"), ("?l", "loc"))),
    ),
    actions=(
        shared.DOMAIN.action(MOVE),
        replace(
            _PICK, delete_forall=(*_PICK.delete_forall, Quantified((("?l", "loc"),), ("at", "?o", "?l")))
        ),
        replace(
            _PUTDOWN,
            pre=(("in", "?o", "?g"), ("robot-at", "?p"), ("is-bpfl", "?p", "?l"), ("is-pdp", "?l", "?o")),
            add=(*_PUTDOWN.add, ("at", "?o", "?l")),
            add_forall_when=(
                WhenAdd((("?m", "loc"),), ("loc-obstructs", "?l", "?m"), ("pdobstructs", "?o", "?m")),
            ),
        ),
    ),
)


def initial_problem(instance: RearrangementInstance) -> Problem:
    """The task-planning problem of an instance: every object on the table, those at their goals
    `at` them, and the goal that every object stands at its own."""
    objects, init = shared.robot_and_object_references(instance.arms, instance.object_names)
    init = {atom for atom in init if atom[0] != "is-bpfpd"}
    for o in instance.objects:
        objects[goal_ref(o.name)] = "loc"
        objects[goal_base_ref(o.name)] = "bpose"
        init |= {
            ("on-table", o.name),
            ("is-pdp", goal_ref(o.name), o.name),
            ("is-bpfl", goal_base_ref(o.name), goal_ref(o.name)),
            ("is-bpfl", putdown_base_ref(o.name), putdown_ref(o.name)),
        }
        if instance.at_goal(o.name, o.x, o.y):
            init.add(("at", o.name, goal_ref(o.name)))
    return Problem(
        name=f"{instance.problem}-seed{instance.seed}",
        domain=DOMAIN,
        objects=objects,
        init=frozenset(init),
        goal=tuple(("at", o.name, goal_ref(o.name)) for o in instance.objects),
    )
