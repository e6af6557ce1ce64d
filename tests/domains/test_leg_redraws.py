"""A grasp whose first IK solution cannot be lifted straight up is drawn from another solution
(manipulation/straight_legs.py, LEG_REDRAWS): dinner's pink1, in front of green1 on the shelf, keeps
its free front grasp from a base close to the shelf."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tampbench.manipulation import grasps
from tampbench.manipulation.refinement_data import REACH_SEEDS
from tests.domains.published_refiners import published_refiner

# a base of a real run (dinner, planner seed 0, iteration 3) from which pink1's pick failed on green1
CLOSE_TO_THE_SHELF = (-1.6, 1.06, 0.03)
FRONT = 1.570796  # the approach from the room's side, between no neighbours


def test_a_grasp_is_lifted_from_another_ik_solution_where_the_first_cannot_be() -> None:
    with published_refiner("dinner") as refiner:
        start = refiner.initial_state()
        state = replace(start, conf=start.conf.with_base(CLOSE_TO_THE_SHELF))
        refiner.load(state)
        rng = np.random.default_rng(0)
        arm_base = refiner.arm_base(CLOSE_TO_THE_SHELF, "left")
        tool = refiner.side_tool(state, "pink1", refiner.grasp_point(state, "pink1"), FRONT, 0.0)
        first = refiner.ik(arm_base, tool, REACH_SEEDS, rng)
        assert first is not None
        far = (grasps.backed_off(tool, FRONT), grasps.raised(tool))
        _, lift = refiner.legs_from(arm_base, [first] * 2, [tool] * 2, far, rng)
        assert lift is None  # from the first solution the arm cannot raise the block 10 cm
        found = 0
        for seed in range(10):  # without the redraws: 9 of 20 seeds (measured)
            refiner.load(state)
            rng = np.random.default_rng(seed)
            samples = list(refiner._grasp_samples(state, "pink1", "left", "gp_pink1", rng))
            free = [c for rank, c in samples if not any(rank)]
            assert all(f"approach {FRONT:.2f}" in c.description for c in free)
            found += bool(free)
        assert found == 10
