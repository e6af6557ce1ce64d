"""Room for the hand between fixed bodies (`manipulation/hand_room.py`), on invert.yaml of the
published corpus: a 31 cm bay between two walls on a table, two blocks in it, the Panda hand 20 cm
across its fingers."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterator

import numpy as np
import pytest

from tampbench.manipulation.approaches import approach_of
from tampbench.manipulation.pose_references import goal_ref
from tampbench.manipulation.pose_samplers import REACH_SEEDS
from tampbench.manipulation.refiner import PickPlaceRefiner
from tests.domains.published_refiners import published_refiner

TOP = 0.802  # a block's middle on table1 (0.75 m), the blocks 10 cm tall


@pytest.fixture(scope="module")
def refiner() -> Iterator[PickPlaceRefiner]:
    with published_refiner("invert") as made:
        yield made


def degrees(directions: tuple[float, ...]) -> list[int]:
    return sorted(round(math.degrees(d)) for d in directions)


def test_a_bay_between_walls_lets_the_hand_in_along_its_axis_only(refiner: PickPlaceRefiner) -> None:
    room = refiner.hand_room
    # the bay runs along x between walls at y = +-0.156 (inside faces), open at both ends
    assert degrees(room.approaches((1.0625, 0.0, TOP), 0.05)) == [0, 180]
    # 10 cm off its axis a 20 cm hand meets a wall whichever way it comes
    assert room.approaches((1.0625, 0.1, TOP), 0.05) == ()
    # beside the bay the table is open but for the wall on one side
    beside = room.approaches((1.0, -0.5, TOP), 0.05)
    assert 8 <= len(beside) < len(room.directions) and all(not -2.5 < d < -1.0 for d in beside)
    # the other table has nothing standing on it
    assert len(room.approaches((-0.3, -1.45, 0.652), 0.05)) == len(room.directions)


def test_an_approach_refused_for_want_of_room_meets_a_fixed_body_in_pybullet(
    refiner: PickPlaceRefiner,
) -> None:
    """Random places on table1 and random approaches: the nominal side grasp there, its inverse
    kinematics solved, checked by pybullet against the fixed bodies only."""
    state = refiner.initial_state()
    refiner.load(state)
    rng = np.random.default_rng(0)
    counts: Counter[tuple[bool, bool]] = Counter()
    for i in range(300):
        focus = (float(rng.uniform(0.875, 1.25)), float(rng.uniform(-0.6875, 0.6875)), TOP)
        arm = ("left", "right")[i % 2]
        proposal = refiner._propose_base(focus, arm, state, rng, None, facing=float(rng.uniform(-3.14, 3.14)))
        if proposal is None:
            continue
        base, tool = proposal
        q = refiner.ik(refiner.arm_base(base, arm), tool, REACH_SEEDS, rng, random_seeds=1)
        if q is None:
            continue
        free = refiner.free(state.conf.with_base(base).with_arm(arm, q), refiner.movables)
        counts[refiner.hand_room.blocked(focus, 0.05, approach_of(tool)), free] += 1
    refused = counts[True, True] + counts[True, False]
    # measured: 4 of 73 refused approaches were free, 17 to 28 degrees off the bay's axis or
    # clipping a fixed box's corner by a centimetre
    assert refused >= 30 and counts[True, True] <= 0.1 * refused, counts
    assert counts[False, True] >= 50, counts  # it refuses only where fixed bodies stand


def test_a_goal_place_in_the_bay_is_drawn_where_the_hand_fits_though_a_block_stands_there(
    refiner: PickPlaceRefiner,
) -> None:
    """objb's goal region `back` spans the bay and 3 cm of each wall; obja stands in its middle.
    Beside obja (10 cm off the axis and more) the hand has no room; the place drawn is near the
    bay's axis, among what stands there (the put-down then fails on obja and says so,
    `pdobstructs`). Before, it was drawn against a wall, where no arm reached it."""
    state = refiner.initial_state()
    rng = np.random.default_rng(0)
    radius = refiner.scene.instance.obj("objb").radius
    for _ in range(20):
        spot = refiner._sample_location(state, "objb", rng, loc=goal_ref("objb"))
        assert spot is not None and 1.0 <= spot[0] <= 1.125 and abs(spot[1]) < 0.09, spot
        assert refiner.hand_room.approaches(refiner.resting_point("objb", spot), radius)
