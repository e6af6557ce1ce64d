"""The pick-and-place pose generators and transits: put-downs out of the ways the hand may come at
what the plan still picks, arm detours tried before a planner call."""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
import pytest

from tampbench.domains.cluttered_table.domain import DOMAIN
from tampbench.manipulation.approaches import (
    APPROACH_HALF_WIDTH,
    expected_approaches,
    in_the_way,
    segment_distance,
)
from tampbench.manipulation.motions import fold_first
from tampbench.manipulation.pose_references import goal_ref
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


@contextmanager
def refiner_with(**hooks: Any) -> Iterator[PickPlaceRefiner]:
    """A refiner of INSTANCE's scene with the domain hooks `hooks`; the scene closed after."""
    scene = DOMAIN.build_scene(DOMAIN.instance_from_dict(INSTANCE))
    try:
        yield PickPlaceRefiner(
            scene, MOTION_PLANNERS.make("ompl-rrtconnect"), RefinerSettings(), math.inf, **hooks
        )
    finally:
        scene.close()


@pytest.fixture
def refiner() -> Iterator[PickPlaceRefiner]:
    with refiner_with() as made:
        yield made


def test_the_objects_still_to_be_picked_and_the_goals_are_pending(refiner: PickPlaceRefiner) -> None:
    state = refiner.initial_state()
    rest = [GroundAction("pick", ("b3", "left", "bp_b3", "gp_b3")), GroundAction("move", ("bp_b3", "bp_b1"))]
    assert set(refiner._pending_objects(rest, state)) == {(1.05, 0.0), (1.05, 0.35)}


def test_a_fixed_place_the_plan_puts_an_object_down_at_later_is_pending_too() -> None:
    """b3 goes back to a goal pose later (a fixed location, as an object's start in the published
    non-monotonic files): the hand will come at that place, so put-downs before keep out of its
    ways, as they do of the objects still to be picked."""
    with refiner_with(fixed_locations={goal_ref("b3"): (1.30, 0.40)}) as refiner:
        state = refiner.initial_state()
        back = GroundAction("putdown", ("b3", "left", "bgl_b3", goal_ref("b3")))
        drawn = GroundAction("putdown", ("b2", "left", "bpd_b2", "pdp_b2"))  # a drawn place: not pending
        assert set(refiner._pending_objects([drawn, back, back], state)) == {(1.05, 0.0), (1.30, 0.40)}


def test_the_ways_to_an_object_run_to_the_table_edges_within_reach() -> None:
    table = DOMAIN.instance_from_dict(INSTANCE).table  # x 0.65..1.45, y -0.6..0.6
    ways = expected_approaches((1.05, 0.35), table, 0.7)
    ends = {(round(x, 6), round(y, 6)) for _, (x, y) in ways}
    assert ends == {(0.65, 0.35), (1.45, 0.35), (1.05, 0.6)}  # the far edge (0.95 m) is out of reach
    nearest = {(round(x, 6), round(y, 6)) for _, (x, y) in expected_approaches((1.2, 0.0), table, 0.1)}
    assert nearest == {(1.45, 0.0)}  # no edge within reach: the nearest one


def test_put_downs_keep_out_of_the_ways_to_pending_objects_where_the_table_has_room(
    refiner: PickPlaceRefiner,
) -> None:
    state = refiner.initial_state()
    pending = ((1.05, 0.0), (1.05, 0.35))
    table = refiner.scene.instance.table
    ways = [
        w for point in pending for w in expected_approaches(point, table, refiner.settings.base_radius[1])
    ]
    in_way_without, in_way_with = 0, 0
    for seed in range(40):
        for avoid, counter in (((), "without"), (pending, "with")):
            spot = refiner._sample_location(state, "b2", np.random.default_rng(seed), (), avoid)
            assert spot is not None
            in_way = any(segment_distance(spot, a, b) < 0.025 + APPROACH_HALF_WIDTH for a, b in ways)
            if counter == "without":
                in_way_without += in_way
            else:
                in_way_with += in_way
    # the corners of this table lie out of every way: nearly always one of the twenty draws does,
    # while the widest gap alone lies in a way now and then (0 and 4 of 40 here)
    assert in_way_with <= 1 < 3 <= in_way_without, (in_way_with, in_way_without)


def test_put_downs_keep_out_of_another_objects_goal_region_where_the_table_has_room() -> None:
    scene = DOMAIN.build_scene(DOMAIN.instance_from_dict(INSTANCE))
    region = (0.65, 1.45, 0.0, 0.6)  # b1's goal: the half of the table at y > 0
    try:
        planner = MOTION_PLANNERS.make("ompl-rrtconnect")
        plain = PickPlaceRefiner(scene, planner, RefinerSettings(), math.inf)
        with_goal = PickPlaceRefiner(
            scene, planner, RefinerSettings(), math.inf, location_boxes={goal_ref("b1"): region}
        )
        state = plain.initial_state()
        inside = {"plain": 0, "with_goal": 0}
        for seed in range(40):
            for name, refiner in (("plain", plain), ("with_goal", with_goal)):
                spot = refiner._sample_location(state, "b2", np.random.default_rng(seed))
                assert spot is not None
                inside[name] += spot[1] > -0.05  # b2's footprint (2.5 cm) meets b1's there
        # half the table is out of the region: of twenty draws one nearly always is (0 of 40 here;
        # 7 of 40 without the region, where the widest gap lies in it)
        assert inside["with_goal"] <= 1 < 5 <= inside["plain"], inside
    finally:
        scene.close()


def test_a_goal_region_with_no_room_left_gives_a_place_among_what_stands_there() -> None:
    region = (0.78, 0.82, -0.02, 0.02)  # b1's goal: where b2 stands (its centre's box)
    with refiner_with(location_boxes={goal_ref("b1"): region}) as refiner:
        state = refiner.initial_state()
        spot = refiner._sample_location(state, "b1", np.random.default_rng(0), loc=goal_ref("b1"))
        # not an empty generator: a place the put-down fails at, naming b2 (`pdobstructs`)
        assert spot is not None and 0.78 <= spot[0] <= 0.82 and -0.02 <= spot[1] <= 0.02


def test_a_failed_grasp_whose_side_has_no_room_for_the_base_still_gets_bases() -> None:
    """b1's remembered failed grasp came from +x, where no base may stand here (the bounds end at
    x = 0.65): every second draw faces it, the others draw around, so the generator is not empty
    (it alternated by proposals made: with none made, every draw faced the blocked side)."""
    bounds = ((-1.0, -1.5, -math.pi), (0.65, 1.5, math.pi))
    with refiner_with(base_bounds=bounds, base_redraws=40) as refiner:
        start = refiner.initial_state()
        context = ("left", start.conf.base, start.object_poses["b1"])
        failed = start.remember_failed({"gp_b1": (math.pi, 0.0), "_for_gp_b1": context})
        plan = (
            GroundAction("move", ("base_init", "bp_b1")),
            GroundAction("pick", ("b1", "left", "bp_b1", "gp_b1")),
        )
        bases = [c.data for c in refiner.candidates(plan, 0, failed, seed=0)]
        assert bases and all(x <= 0.65 for x, _, _ in bases)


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


def test_an_object_moved_again_from_where_it_was_put_down_gets_a_new_place_and_base(
    refiner: PickPlaceRefiner,
) -> None:
    """The plan picks b2 up again from the place pdp_b2 it was put down at (it stood in a later
    pick's way): the put-down base bpd_b2 bound then is not offered again, nor that place. Held
    another way, the place stands and its base is drawn again."""
    from dataclasses import replace

    from tampbench.world.collision import Attachment

    start = refiner.initial_state()
    spot, base = (1.30, 0.40), (0.55, 0.40, 0.0)
    (_, quaternion) = start.object_poses["b2"]
    z = start.object_poses["b2"][0][2]
    plan = (
        GroundAction("move", ("bp_b1", "bpd_b2")),
        GroundAction("putdown", ("b2", "left", "bpd_b2", "pdp_b2")),
    )
    held = (Attachment("left", "b2", ((0.0, 0.0, 0.1), (0.0, 0.0, 0.0, 1.0))),)
    bound = {"pdp_b2": spot, "bpd_b2": base, "_for_bpd_b2": held[0]}  # drawn for b2 held so
    again = replace(
        start,
        object_poses={**start.object_poses, "b2": ((*spot, z), quaternion)},
        held=held,
        bindings={**start.bindings, **bound},
    )
    first = next(refiner.candidates(plan, 0, again, seed=0), None)
    assert first is not None and first.bindings["bpd_b2"] != base and first.bindings["pdp_b2"] != spot
    elsewhere = replace(again, object_poses=start.object_poses)  # picked from where it started
    (kept,) = list(refiner.candidates(plan, 0, elsewhere, seed=0))
    assert kept.bindings == {"bpd_b2": base}
    # held another way (picked again with another grasp), the base drawn for the first is not offered
    other_grasp = replace(held[0], tool_to_object=((0.0, 0.02, 0.1), (0.0, 0.0, 0.0, 1.0)))
    regrasped = replace(elsewhere, held=(other_grasp,))
    fresh = next(refiner.candidates(plan, 0, regrasped, seed=0), None)
    assert fresh is not None and fresh.bindings["bpd_b2"] != base and fresh.bindings["pdp_b2"] == spot


def _tool_points(refiner: PickPlaceRefiner, conf, arm: str, leg) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The tool's positions along a leg: at its waypoints and at every re-checked state between them."""
    from tampbench.motion.query import interpolate

    robot, points = refiner.scene.robot, []
    for a, b in zip(leg, leg[1:], strict=False):
        for q in interpolate(SpaceKind.JOINTS, a, b, refiner.settings.check_resolution):
            robot.set_conf(conf.with_arm(arm, q))
            points.append(robot.tool_pose(arm)[0])
    return np.array(points)


def _off_line_mm(points: np.ndarray) -> float:
    """How far (mm) points stray from the straight line through the first and the last."""
    a, b = points[0], points[-1]
    d = (b - a) / np.linalg.norm(b - a)
    return float(max(np.linalg.norm((p - a) - np.dot(p - a, d) * d) for p in points) * 1000)


def test_a_grasp_approaches_and_lifts_along_straight_lines_of_the_tool(refiner: PickPlaceRefiner) -> None:
    """The approach (10 cm back, level) and the lift (10 cm up) are waypoints of the tool's straight
    line, so the fingers do not swing into the object they close on; the ends are the key poses."""
    from dataclasses import replace

    from tampbench.manipulation.grasps import APPROACH_DISTANCE, RAISE_HEIGHT

    start = refiner.initial_state()
    state = replace(start, conf=start.conf.with_base((0.55, 0.2, 0.0)))
    samples = list(refiner._grasp_samples(state, "b1", "left", "gp_b1", np.random.default_rng(0)))
    assert samples
    for _, candidate in samples:
        data = candidate.data
        approach, lift = data.leg_paths()
        ends = (approach[0], approach[-1], lift[0], lift[-1])
        assert ends == (data.q_pre, data.q_grasp, data.q_grasp, data.q_raise)
        assert len(approach) > 2 and len(lift) > 2  # waypoints between the ends
        along = _tool_points(refiner, state.conf, "left", approach)
        up = _tool_points(refiner, state.conf, "left", lift)
        assert _off_line_mm(along) < 1.0 and _off_line_mm(up) < 3.0  # a joint-space line: 4-8 mm
        assert np.linalg.norm(along[-1] - along[0]) == pytest.approx(APPROACH_DISTANCE, abs=2e-3)
        assert up[-1][2] - up[0][2] == pytest.approx(RAISE_HEIGHT, abs=2e-3)


def test_a_grasp_whose_leg_is_blocked_between_its_key_poses_is_not_offered(
    refiner: PickPlaceRefiner, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The generators check a leg at its waypoints, not only at its ends: with every waypoint
    between the ends reported in collision (the key poses free), no grasp is offered."""
    from dataclasses import replace

    start = refiner.initial_state()
    state = replace(start, conf=start.conf.with_base((0.55, 0.2, 0.0)))
    assert list(refiner._grasp_samples(state, "b1", "left", "gp_b1", np.random.default_rng(0)))
    between: set[tuple[float, ...]] = set()
    legs_out = refiner.legs_out

    def recording(*args, **kwargs):  # type: ignore[no-untyped-def]
        legs = legs_out(*args, **kwargs)
        between.update(q for leg in legs if leg is not None for q in leg[1:-1])
        return legs

    checker = refiner.scene.checker
    is_free = checker.is_free
    monkeypatch.setattr(refiner, "legs_out", recording)
    monkeypatch.setattr(
        checker, "is_free", lambda conf, *a, **k: conf.arm("left") not in between and is_free(conf, *a, **k)
    )
    assert not list(refiner._grasp_samples(state, "b1", "left", "gp_b1", np.random.default_rng(0)))
    assert between


def test_a_put_down_to_come_whose_place_and_base_are_chosen_is_kept_clear(refiner: PickPlaceRefiner) -> None:
    """The plan puts b3 down at pdp_b3 later, from the base bpd_b3, both chosen already (a
    put-down there failed on an object that the plan now moves): the hand's way from that base to
    that place is a corridor the put-downs before it keep out of."""
    from dataclasses import replace

    start = refiner.initial_state()
    spot, base = (1.30, 0.40), (0.55, 0.40, 0.0)
    rest = [
        GroundAction("move", ("bp_b1", "bpd_b3")),
        GroundAction("putdown", ("b3", "left", "bpd_b3", "pdp_b3")),
    ]
    assert refiner._pending_approaches(rest, start) == ()
    chosen = replace(start, bindings={**start.bindings, "pdp_b3": spot, "bpd_b3": base})
    ((place, arm_xy),) = refiner._pending_approaches(rest, chosen)
    assert place == spot
    assert arm_xy == pytest.approx(refiner.arm_base(base, "left")[0][:2])


def test_a_candidate_with_fewer_goal_objects_in_its_way_ranks_first() -> None:
    goals = frozenset({"a", "b", "c"})
    ranks = [in_the_way(touched, frozenset(), goals) for touched in ({"a", "b"}, {"x"}, {"c"}, set())]
    assert sorted(range(4), key=lambda i: ranks[i]) == [3, 1, 2, 0]  # none, a non-goal, one, two
    one_goal = frozenset({"a"})  # a single goal object: the order is what it was, in or not in the way
    assert in_the_way({"a", "x"}, frozenset(), one_goal) > in_the_way({"x", "y"}, frozenset(), one_goal)


def test_a_candidate_in_the_way_of_one_that_waits_for_it_ranks_last() -> None:
    none = frozenset[str]()
    cycle = in_the_way({"b"}, none, none, frozenset({"b"}))
    assert cycle > in_the_way({"c", "d"}, none, frozenset({"c"}))  # behind even a goal object in the way


def test_an_object_waits_for_the_one_its_failed_grasp_is_blocked_by() -> None:
    from tests.domains.published_refiners import published_refiner

    with published_refiner("rearrangement_10") as refiner:
        start = refiner.initial_state()
        here, there = start.object_poses["block0-3"][0], start.object_poses["block1-4"][0]
        towards = math.atan2(there[1] - here[1], there[0] - here[0])  # block1-4, 22 cm from block0-3

        def failed_from(approach: float) -> frozenset[str]:
            context = ("left", start.conf.base, start.object_poses["block0-3"])
            state = start.remember_failed({"gp_block0-3": (approach, 0.0), "_for_gp_block0-3": context})
            return refiner._waiting_for(state, "block1-4")

        assert failed_from(towards + math.pi) == {"block0-3"}  # the hand came past block1-4
        assert failed_from(towards) == frozenset()  # from the other side
        assert refiner._waiting_for(start, "block1-4") == frozenset()  # no failed grasp remembered
