"""The base's way out of a tight place (`manipulation/base_way_out.py`) in a real scene: panel.yaml
of the published corpus, whose base poses behind table1 stand in a corridor 56 cm wide between the
table and a wall, where the 50 cm deep base cannot turn."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pytest

from tampbench.interface.refinement import Candidate, StepSuccess
from tampbench.manipulation.base_way_out import is_tight
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.motion.ompl_planner import configure_ompl
from tampbench.motion.query import SpaceKind, first_invalid
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.planar_clearance import PlanarClearance
from tests.domains.published_refiners import published_refiner

BEHIND = [(1.54, y, math.pi) for y in (-0.35, 0.0, 0.3)]  # facing the table across the corridor


@pytest.fixture(scope="module")
def refiner() -> Iterator[PickPlaceRefiner]:
    configure_ompl(seed=0)
    with published_refiner("panel") as made:
        yield made


def test_the_corridor_behind_the_table_admits_no_turn(refiner: PickPlaceRefiner) -> None:
    """At most about 5 degrees either way (0.085 rad measured at x = 1.54)."""
    start = refiner.initial_state()
    refiner.load(start)
    clearance = PlanarClearance(refiner.scene.checker, start.conf)
    for pose in BEHIND:
        assert clearance.is_free(pose) and is_tight(pose, clearance.is_free), pose
        x, y, yaw = pose
        assert not clearance.is_free((x, y, yaw + 0.1)) and not clearance.is_free((x, y, yaw - 0.1))


def test_a_move_into_the_corridor_drives_along_it_with_the_yaw_held(refiner: PickPlaceRefiner) -> None:
    """From the robot's start (in front of table1) to each base behind it: a base path, free at the
    validation's resolution, whose last leg keeps the goal's yaw."""
    start = refiner.initial_state()
    for index, pose in enumerate(BEHIND):
        action = GroundAction("move", ("base_init", "bp_test"))
        step = refiner.refine_move(action, Candidate({}, pose, "a base behind table1"), start, index)
        assert isinstance(step, StepSuccess), getattr(step, "message", step)
        (segment,) = step.segments
        path = segment.path
        assert path[0] == start.conf.base and path[-1] == pose
        refiner.load(start)
        clearance = PlanarClearance(refiner.scene.checker, start.conf)
        check = refiner.settings.check_resolution
        assert first_invalid(SpaceKind.SE2, path, clearance.is_free, check) is None
        assert path[-2][2] == pose[2]  # the drive into the corridor holds the yaw
