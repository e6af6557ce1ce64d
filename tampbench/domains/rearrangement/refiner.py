"""The rearrangement's refiner: the shared pick-and-place refiner with the goal places as fixed
put-down locations that put-downs elsewhere keep clear of, the base in the aisle in front of the
table, and put-down failures that also teach what stands at a goal (`loc-obstructs`)."""

from __future__ import annotations

import math

from tampbench.domains.rearrangement.spec import AISLE, RearrangementInstance
from tampbench.manipulation.failure_facts import goal_place_obstructions, putdown_obstructions
from tampbench.manipulation.pose_references import goal_ref
from tampbench.manipulation.refinement_data import RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import Scene
from tampbench.motion.query import MotionPlanner, Vector
from tampbench.taskplan.pddl import Atom
from tampbench.world.transforms import Pose

__all__ = ["RefinerSettings", "make_refiner"]

# base-pose draws per proposal until one lies in the aisle: about one draw in fifteen around an
# object of the back row does (the rest face the wall)
AISLE_REDRAWS = 40


def make_refiner(
    scene: Scene, motion_planner: MotionPlanner, settings: RefinerSettings, deadline: float
) -> PickPlaceRefiner:
    instance: RearrangementInstance = scene.instance
    goals = {goal_ref(g.name): (g.x, g.y) for g in instance.goals}

    refs = {g.name: goal_ref(g.name) for g in instance.goals}

    def at_goal(obj: str, pose: Pose) -> bool:
        return instance.at_goal(obj, pose[0][0], pose[0][1])

    def putdown_facts(state: ManipulationState, blockers: set[str], loc: str) -> list[Atom]:
        standing = goal_place_obstructions(refs, at_goal, state, blockers, loc)
        return putdown_obstructions(state, blockers, loc) + standing

    return PickPlaceRefiner(
        scene,
        motion_planner,
        settings,
        deadline,
        goal_objects=frozenset(),
        fixed_locations=goals,
        reserved=tuple(goals.values()),
        base_bounds=aisle(instance),
        base_redraws=AISLE_REDRAWS,
        putdown_facts=putdown_facts,
    )


def aisle(instance: RearrangementInstance) -> tuple[Vector, Vector]:
    """Where the base may go: up to AISLE in front of the table's near edge, along its length."""
    t = instance.table
    near = t.center[0] - t.size[0] / 2
    lower = (near - AISLE, t.center[1] - t.size[1] / 2, -math.pi)
    upper = (near, t.center[1] + t.size[1] / 2, math.pi)
    return lower, upper
