"""Waiting places where other objects' goal poses fill the table (`manipulation/putdown_locations.py`),
on rearrangement_6.yaml of the published corpus: a table 48 cm square, six blocks 12 cm long to be
set out in two rows of three. The hand keeps 10 cm clear of each goal pose the rest of the plan
puts a block down at, which leaves no point of the table clear."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest

from tampbench.manipulation.approaches import APPROACH_HALF_WIDTH
from tampbench.manipulation.refiner import PickPlaceRefiner
from tests.domains.published_refiners import least_gap, places_drawn, published_refiner


@pytest.fixture(scope="module")
def refiner() -> Iterator[PickPlaceRefiner]:
    with published_refiner("rearrangement_6") as made:
        yield made


def test_no_point_of_the_table_is_clear_of_the_goal_poses(refiner: PickPlaceRefiner) -> None:
    radius = refiner.scene.instance.obj("block1-0").radius
    reach = radius + APPROACH_HALF_WIDTH
    for x in np.linspace(-0.24, 0.24, 25):
        for y in np.linspace(-0.24, 0.24, 25):
            assert any(math.hypot(x - rx, y - ry) < reach for rx, ry in refiner.reserved), (x, y)


def test_a_waiting_place_stands_on_the_fewest_goal_poses_clear_of_the_blocks(
    refiner: PickPlaceRefiner,
) -> None:
    """block1-0 in the hand, the robot beside the table: a place is drawn (before, none, and
    the put-down's generator came back empty every time, which teaches the task planner
    nothing), clear of the five blocks resting there, on as few goal poses as the draws allow."""
    poses, spots = places_drawn(refiner, "block1-0")
    me = refiner.scene.instance.obj("block1-0")
    for spot in spots:
        assert spot is not None
        assert least_gap(refiner, "block1-0", spot, poses) >= refiner.settings.putdown_clearance, spot
        reach = me.radius + APPROACH_HALF_WIDTH
        met = sum(math.hypot(spot[0] - rx, spot[1] - ry) < reach for rx, ry in refiner.reserved)
        assert met <= 2, spot
