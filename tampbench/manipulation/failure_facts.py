"""The failure-to-fact rules of the paper's Fig. 2 model, shared by the pick-and-place domains.

When a pick or a put-down fails, the refiner plans the same motion with the movables ignored and
finds what it runs into (GetMPErrors); these rules turn that into facts of the symbolic state:
`(obstructs b gp_o)` for each movable b in the way of grasping o, `(pdobstructs b l)` for each in
the way of putting down at l. Picking b up deletes both (it moves), as in the paper. Domains add
their own rules beside these (the drawer's `drawer-blocked`, the rearrangement's `loc-obstructs`)
through the refiner's `pick_facts` and `putdown_facts` arguments.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from tampbench.manipulation.state import ManipulationState
from tampbench.taskplan.pddl import Atom, GroundAction


def grasp_obstructions(
    action: GroundAction, blockers: set[str], state: ManipulationState, data: Any
) -> list[Atom]:
    """What a failed pick (`action`: pick o g p gp_o ...) teaches: `(obstructs b gp_o)` for each blocker."""
    grasp = action.args[3]
    return [("obstructs", b, grasp) for b in sorted(blockers)]


def goal_place_obstructions(
    goals: Mapping[str, str],
    at_goal: Callable[[str, Any], bool],
    state: ManipulationState,
    blockers: set[str],
    loc: str,
) -> list[Atom]:
    """`(loc-obstructs gl_b loc)` for each blocker b standing at its goal place (`at_goal(b, pose)`;
    `goals`: each object's goal place reference), when `loc` is a goal place too: fixed, or drawn in
    a goal region, where it stays until its object is picked up from it again (an ordinary put-down
    location is drawn again later: a fact about it would not stay true). Goes with the goal-places
    model (`manipulation/goal_places_model.py`)."""
    if loc not in goals.values():
        return []
    return [("loc-obstructs", goals[b], loc) for b in at_goal_places(goals, at_goal, state, blockers)]


def goal_place_grasp_obstructions(
    goals: Mapping[str, str],
    at_goal: Callable[[str, Any], bool],
    state: ManipulationState,
    blockers: set[str],
    grasp: str,
) -> list[Atom]:
    """`(loc-obstructs-grasp gl_b gp_o)` for each blocker b of the grasp `gp_o` that stands at its
    goal place: b in the way whenever it is back there, until o moves (the goal-places model with
    `grasp_places`)."""
    return [("loc-obstructs-grasp", goals[b], grasp) for b in at_goal_places(goals, at_goal, state, blockers)]


def at_goal_places(
    goals: Mapping[str, str],
    at_goal: Callable[[str, Any], bool],
    state: ManipulationState,
    blockers: set[str],
) -> list[str]:
    """The blockers that have a goal place and stand at it now, sorted."""
    return [
        b
        for b in sorted(blockers)
        if b in goals and state.object_poses.get(b) is not None and at_goal(b, state.object_poses[b])
    ]


def putdown_obstructions(state: ManipulationState, blockers: set[str], loc: str) -> list[Atom]:
    """What a put-down at `loc` that `blockers` stand in the way of teaches: `(pdobstructs b loc)`."""
    return [("pdobstructs", b, loc) for b in sorted(blockers)]
