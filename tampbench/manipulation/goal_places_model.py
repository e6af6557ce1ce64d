"""The pick-and-place model with goal places: the shared model (the paper's Fig. 2) where an object
may be put down at several locations, each with its own base pose.

Each object o has, besides the shared references, its goal location `gl_<o>` and a base pose
`bgl_<o>` for putting it down there; `(is-bpfl p l)` ties a put-down base pose to the location it
serves, `(at o l)` says o stands at location l. A put-down obstructed by an object standing at its
goal may teach, besides `(pdobstructs b l)` (which goes when b is picked up, as in the paper),
`(loc-obstructs gl_b l)`: whatever stands at b's goal is in the way of putting down at l, a fact of
the fixed geometry. Putting b back at its goal then brings `(pdobstructs b l)` back (a conditional
addition), so the task planner knows that b must stay away until l is filled: the non-monotonic
case. With `grasp_places`, the same for grasps: `(loc-obstructs-grasp gl_b gp_o)` (whatever stands
at b's goal place is in the way of grasping o, until o moves) brings `(obstructs b gp_o)` back when b
returns to its place. With `regrasps`, `(grasp-unfit o l)`: o, as it is held now, cannot be put
down at l (the hand would meet fixed bodies there: learned when a put-down's base-pose generator at
a fixed place gives nothing); picking o again (a new grasp) deletes it, so the task planner puts o
down elsewhere and takes it again: a regrasp. Shared by the rearrangement and the tabletop domains.
"""

from __future__ import annotations

from dataclasses import replace

from tampbench.manipulation import pick_place_model as shared
from tampbench.manipulation.action_names import MOVE, PICK, PUTDOWN
from tampbench.manipulation.pose_references import goal_base_ref, goal_ref, putdown_base_ref, putdown_ref
from tampbench.taskplan.pddl import Atom, Domain, Quantified, WhenAdd

_PICK = shared.DOMAIN.action(PICK)
_PUTDOWN = shared.DOMAIN.action(PUTDOWN)


def goal_places_domain(name: str, grasp_places: bool = False, regrasps: bool = False) -> Domain:
    """The model, named `name` (the name its PDDL files carry); `grasp_places`: with the goal
    places' grasp obstructions too; `regrasps`: with `grasp-unfit`."""
    predicates = [
        *(p for p in shared.DOMAIN.predicates if p[0] != "is-bpfpd"),
        ("at", (("?o", "obj"), ("?l", "loc"))),
        ("is-bpfl", (("?p", "bpose"), ("?l", "loc"))),
        ("loc-obstructs", (("?m", "loc"), ("?l", "loc"))),
    ]
    pick_deletes = [*_PICK.delete_forall, Quantified((("?l", "loc"),), ("at", "?o", "?l"))]
    putdown_adds = [WhenAdd((("?m", "loc"),), ("loc-obstructs", "?l", "?m"), ("pdobstructs", "?o", "?m"))]
    if grasp_places:
        predicates.append(("loc-obstructs-grasp", (("?m", "loc"), ("?q", "gpose"))))
        pick_deletes.append(Quantified((("?m", "loc"),), ("loc-obstructs-grasp", "?m", "?q")))
        putdown_adds.append(
            WhenAdd((("?r", "gpose"),), ("loc-obstructs-grasp", "?l", "?r"), ("obstructs", "?o", "?r"))
        )
    putdown_not: tuple[Atom, ...] = ()
    if regrasps:
        predicates.append(("grasp-unfit", (("?o", "obj"), ("?l", "loc"))))
        pick_deletes.append(Quantified((("?m", "loc"),), ("grasp-unfit", "?o", "?m")))
        putdown_not = (("grasp-unfit", "?o", "?l"),)
    return Domain(
        name=name,
        types=shared.DOMAIN.types,
        predicates=tuple(predicates),
        actions=(
            shared.DOMAIN.action(MOVE),
            replace(_PICK, delete_forall=tuple(pick_deletes)),
            replace(
                _PUTDOWN,
                pre=(("in", "?o", "?g"), ("robot-at", "?p"), ("is-bpfl", "?p", "?l"), ("is-pdp", "?l", "?o")),
                pre_not=putdown_not,
                add=(*_PUTDOWN.add, ("at", "?o", "?l")),
                add_forall_when=tuple(putdown_adds),
            ),
        ),
    )


def goal_place_facts(obj: str) -> tuple[dict[str, str], set[Atom]]:
    """The PDDL objects and static facts of object `obj`'s goal place: `gl_<o>` and `bgl_<o>`, and
    which base pose serves which location (for its goal and its ordinary put-down)."""
    objects = {goal_ref(obj): "loc", goal_base_ref(obj): "bpose"}
    init: set[Atom] = {
        ("on-table", obj),
        ("is-pdp", goal_ref(obj), obj),
        ("is-bpfl", goal_base_ref(obj), goal_ref(obj)),
        ("is-bpfl", putdown_base_ref(obj), putdown_ref(obj)),
    }
    return objects, init
