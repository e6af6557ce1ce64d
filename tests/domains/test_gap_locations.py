"""Put-down locations in the gaps between crowded objects (`manipulation/putdown_locations.py`,
`_gap_points`), on dantam.yaml of the published corpus: eight 7 cm cubes on a 3 x 3 grid of 14 cm
on a table 42 cm square. A cube's circle keeps 4.1 cm from its neighbours' in a hole of the grid,
less than the put-down clearance (5 cm), so no draw keeps the clearance anywhere."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from tampbench.manipulation.approaches import APPROACH_HALF_WIDTH, segment_distance
from tampbench.manipulation.refiner import PickPlaceRefiner
from tests.domains.published_refiners import least_gap, places_drawn, published_refiner


@pytest.fixture(scope="module")
def refiner() -> Iterator[PickPlaceRefiner]:
    with published_refiner("dantam") as made:
        yield made


def test_a_cube_in_the_hand_is_put_down_in_a_hole_of_the_grid(refiner: PickPlaceRefiner) -> None:
    """block2-1 (the centre cube) in the hand: the holes at (0, 0) and (0.14, 0) are the only room.
    Every draw gives a place (before, 8 of 10 came back empty), meeting no cube resting there."""
    poses, spots = places_drawn(refiner, "block2-1")
    for spot in spots:
        assert spot is not None
        assert least_gap(refiner, "block2-1", spot, poses) >= -1e-9, spot
        assert -0.01 <= spot[0] <= 0.16 and abs(spot[1]) <= 0.04, spot


def test_a_hole_out_of_the_approaches_to_come_comes_first(refiner: PickPlaceRefiner) -> None:
    """An approach still to come that ends in the centre hole: the other hole, (0.14, 0), clear of
    it (farther than the cube's radius and the hand's half-width), is chosen every time."""
    reach = refiner.scene.instance.obj("block2-1").radius + APPROACH_HALF_WIDTH
    approach = ((-0.4, 0.0), (0.0, 0.0))
    _, spots = places_drawn(refiner, "block2-1", 5, [approach])
    for spot in spots:
        assert spot is not None
        assert segment_distance(spot, *approach) >= reach, spot


def test_a_full_grid_whose_approaches_cross_every_hole_still_gives_a_hole(refiner: PickPlaceRefiner) -> None:
    """An approach across both holes: a hole all the same (before, no location at all, and the
    put-down's empty base generator taught nothing); the later pick then fails on the cube put
    there and names it."""
    poses, spots = places_drawn(refiner, "block2-1", 5, [((-0.4, 0.0), (0.4, 0.0))])
    for spot in spots:
        assert spot is not None
        assert least_gap(refiner, "block2-1", spot, poses) >= -1e-9, spot
        assert -0.01 <= spot[0] <= 0.16 and abs(spot[1]) <= 0.04, spot
