"""The pick-and-place pose generators and transits: put-downs away from what the plan still picks,
arm detours tried before a planner call."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tampbench.domains.cluttered_table.domain import DOMAIN
from tampbench.manipulation.motions import fold_first
from tampbench.manipulation.pose_samplers import PENDING_CLEARANCE
from tampbench.manipulation.refinement_data import RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.motion.query import SpaceKind
from tampbench.motion.registry import MOTION_PLANNERS
from tampbench.taskplan.pddl import GroundAction

INSTANCE = {
    "problem": "putdown",
    "seed": 0,
    "table": {"center": [1.05, 0.0], "size": [0.8, 1.2], "height": 0.64, "thickness": 0.04},
    "target": "b1",
    "robot_start": [0.15, 0.0, 0.0],
    "arms": ["left", "right"],
    "objects": [
        {"name": "b1", "x": 1.05, "y": 0.0, "radius": 0.025, "height": 0.13},  # the goal's
        {"name": "b2", "x": 0.80, "y": 0.0, "radius": 0.025, "height": 0.13},  # in its way
        {"name": "b3", "x": 1.05, "y": 0.35, "radius": 0.025, "height": 0.13},  # picked later
        {"name": "b4", "x": 1.30, "y": -0.45, "radius": 0.025, "height": 0.13},  # left alone
    ],
}


@pytest.fixture
def refiner():  # type: ignore[no-untyped-def]
    domain = DOMAIN
    scene = domain.build_scene(domain.instance_from_dict(INSTANCE))
    try:
        yield PickPlaceRefiner(scene, MOTION_PLANNERS.make("ompl-rrtconnect"), RefinerSettings(), math.inf)
    finally:
        scene.close()


def test_the_objects_still_to_be_picked_and_the_goals_are_pending(refiner: PickPlaceRefiner) -> None:
    state = refiner.initial_state()
    rest = [GroundAction("pick", ("b3", "left", "bp_b3", "gp_b3")), GroundAction("move", ("bp_b3", "bp_b1"))]
    assert set(refiner._pending_objects(rest, state)) == {(1.05, 0.0), (1.05, 0.35)}


def test_put_downs_keep_away_from_pending_objects_where_the_table_has_room(refiner: PickPlaceRefiner) -> None:
    state = refiner.initial_state()
    pending = ((1.05, 0.0), (1.05, 0.35))
    near_without, near_with = 0, 0
    for seed in range(40):
        for avoid, counter in (((), "without"), (pending, "with")):
            spot = refiner._sample_location(state, "b2", np.random.default_rng(seed), (), avoid)
            assert spot is not None
            near = min(math.hypot(spot[0] - x, spot[1] - y) for x, y in pending) < PENDING_CLEARANCE
            if counter == "without":
                near_without += near
            else:
                near_with += near
    # a sixth of this table lies far enough from both: nearly always one of the twenty draws does,
    # while the widest gap alone lies next to them far more often
    assert near_with <= 4 < 8 <= near_without, (near_with, near_without)  # 2 and 11 here


def test_an_arm_transit_takes_the_fold_first_detour_before_calling_the_planner(
    refiner: PickPlaceRefiner,
) -> None:
    tucked = (0.0, -1.25, 0.0, -2.9, 0.0, 1.75, 0.785)
    reach = (0.6, 0.4, -0.3, -1.9, 0.2, 2.3, 0.4)
    turn_first, fold_last = fold_first(tucked, reach)
    assert turn_first == (0.6, -1.25, -0.3, -2.9, 0.2, 1.75, 0.4)  # the turn joints move, folded
    assert fold_last == (0.0, 0.4, 0.0, -1.9, 0.0, 2.3, 0.785)
    middle = tuple((a + b) / 2 for a, b in zip(tucked, reach, strict=True))

    def valid(q: tuple[float, ...]) -> bool:  # blocked only around the straight line's middle
        return max(abs(a - b) for a, b in zip(q, middle, strict=True)) > 0.05

    lower, upper = refiner.arm_bounds("left")
    planned = refiner.plan_motion(SpaceKind.JOINTS, lower, upper, tucked, reach, valid)
    assert planned.path == (tucked, turn_first, reach) and planned.failure == ""
    assert refiner.counters.motion_planner_calls == 0
