"""A pick's approach whose far end meets a fixed body starts at its last free waypoint
(manipulation/straight_legs.py, SHORTEST_INTO): cook's obje stands 2.75 cm from a wall of a bay
42.5 cm wide and can be taken only from inside the bay, across it, where 8 cm back along the full
10 cm approach the wrist meets the bay's other wall."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from tampbench.manipulation import grasps
from tampbench.manipulation.refinement_data import REACH_SEEDS
from tampbench.manipulation.straight_legs import LEG_STEP, SHORTEST_INTO
from tests.domains.published_refiners import published_refiner

ACROSS_THE_BAY = -math.pi / 2  # heading -y, from the bay's middle toward the wall beside obje
# a base of a probe (300 drawn around obje, 25 checked grasps, all across the bay)
BESIDE_THE_BAY = (-0.81, 0.13, -3.05)


def test_the_approach_across_a_bay_is_shortened_where_the_wrist_would_meet_its_wall() -> None:
    with published_refiner("cook") as refiner:
        start = refiner.initial_state()
        state = replace(start, conf=start.conf.with_base(BESIDE_THE_BAY))
        refiner.load(state)
        tool = refiner.side_tool(state, "obje", refiner.grasp_point(state, "obje"), ACROSS_THE_BAY, 0.0)
        pregrasp = grasps.backed_off(tool, ACROSS_THE_BAY)
        rng = np.random.default_rng(0)
        checked = refiner.checked_grasp(state, "obje", "left", tool, pregrasp, REACH_SEEDS, rng)
        assert checked is not None  # at the full approach: None (obst2 at 8 cm back)
        approach, _ = checked[1].leg_paths()
        full = round(grasps.APPROACH_DISTANCE / LEG_STEP)
        assert SHORTEST_INTO <= len(approach) - 1 < full
