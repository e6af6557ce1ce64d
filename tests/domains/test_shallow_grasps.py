"""A side grasp whose palm would meet a fixed body at the full grasp depth is taken shallower
(domains/tabletop/refiner.py, SHALLOW_DEPTHS): blocks_row's two blocks stand in a 31 cm bay whose
walls reach the table's edge 2.75 cm in front of them, where the 20 cm Panda hand, centred 6.25 cm
off the bay's middle, meets a wall unless its palm stays outside the bay."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tampbench.domains.tabletop.refiner import GRASP_DEPTH, SHALLOW_DEPTHS
from tests.domains.published_refiners import published_refiner

FROM_THE_ROOM = 0.0  # the approach heading +x, into the bay's open side
# a base in front of the bay: 3 of 3 rng seeds give its right arm grasps of objblock2 (in a probe
# of 40 such bases and arms, 28 gave some)
IN_FRONT = (0.9, -0.1, 0.0)


def test_a_block_beside_a_bay_wall_is_held_shallower_and_the_one_in_its_middle_is_not() -> None:
    with published_refiner("blocks_row") as refiner:
        state = refiner.initial_state()
        half = 0.035  # the blocks' half side along the approach
        beside = half - refiner.grasp_setback(state, "objblock2", FROM_THE_ROOM)
        middle = half - refiner.grasp_setback(state, "objtarget", FROM_THE_ROOM)
        assert any(abs(beside - depth) < 1e-9 for depth in SHALLOW_DEPTHS)
        assert abs(middle - GRASP_DEPTH) < 1e-9  # centred: the hand fits between the walls


def test_the_block_beside_a_bay_wall_has_grasps() -> None:
    with published_refiner("blocks_row") as refiner:
        start = refiner.initial_state()
        state = replace(start, conf=start.conf.with_base(IN_FRONT))
        found = 0
        for seed in range(3):  # at GRASP_DEPTH: none (the palm meets obst2)
            refiner.load(state)
            rng = np.random.default_rng(seed)
            samples = list(refiner._grasp_samples(state, "objblock2", "right", "gp_objblock2", rng))
            found += bool(samples)
        assert found == 3
