"""The reachable floor refuses a place only where no collision-free base path from the start can
end: pockets behind gaps narrower than the base, never a place a planned path reaches."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tampbench.domains.tabletop.refiner import room_bounds
from tampbench.motion.ompl_planner import OmplPlanner, configure_ompl
from tampbench.motion.query import MotionQuery, MotionStatus, SpaceKind
from tampbench.world.base_footprint import BaseFootprint
from tampbench.world.reachable_floor import ReachableFloor
from tampbench.world.robot import RobotConf
from tampbench.world.robot_model import BaseGeometry
from tampbench.world.transforms import yaw_quat
from tampbench.world.world import World
from tests.domains.published_refiners import published_scene

G = BaseGeometry()  # 0.50 x 0.56 m: no gap narrower than 0.50 m lets it through


def _doorway(gap: float) -> ReachableFloor:
    """A 4 x 4 m floor cut by a wall along y = -1.05 with a doorway `gap` wide at x = 0: the room
    beyond it (y < -1.1) joins the start's only through the doorway."""
    with World() as world:
        half = (2.0 - gap / 2) / 2
        for name, x in (("west", -2.0 + half), ("east", 2.0 - half)):
            world.add_box(name, (half, 0.05, 0.4), ((x, -1.05, 0.4), yaw_quat(0.0)), movable=False)
        world.add_box("crate", (0.3, 0.3, 0.3), ((1.0, 1.0, 0.3), yaw_quat(0.0)), movable=True)
        footprint = BaseFootprint(world, G)
        return ReachableFloor(footprint.prisms, G, (0.0, 0.5, 0.0), (-2.0, -2.0), (2.0, 2.0))


def test_a_room_behind_a_doorway_narrower_than_the_base_is_refused() -> None:
    narrow, wide = _doorway(0.44), _doorway(0.52)
    beyond = (0.0, -1.6, 0.0)
    assert narrow.reaches((0.0, 0.0, 0.0)) and wide.reaches((0.0, 0.0, 0.0))
    assert not narrow.reaches(beyond) and narrow.refused == 1
    assert not narrow.reaches((-1.7, -1.9, 2.0))
    assert wide.reaches(beyond)  # 0.52 m: the 0.50 m base passes turned across it
    assert narrow.reaches((1.0, 1.0, 0.0))  # a movable crate is no wall


def test_a_room_behind_a_doorway_barely_wider_than_the_base_is_behind_a_narrow() -> None:
    tight, open_ = _doorway(0.56), _doorway(0.70)
    beyond, here, by_the_wall = (0.0, -1.6, 0.0), (0.0, 0.0, 0.0), (1.5, -0.75, 0.0)
    assert tight.reaches(beyond) and tight.behind_a_narrow(beyond)
    assert not tight.behind_a_narrow(here) and not tight.behind_a_narrow(by_the_wall)
    assert open_.reaches(beyond) and not open_.behind_a_narrow(beyond)
    assert not _doorway(0.44).behind_a_narrow(beyond)  # not reachable at all: refused, not ranked


@pytest.mark.slow  # planned base paths: about 10 s
def test_every_place_a_planned_base_path_reaches_in_organize_is_kept() -> None:
    """organize.yaml: four tables along the walls of a room; the corners behind the shorter
    table's ends are entered through gaps of 0.56 m, those behind the longer table's are closed
    (0.44 m). Bases drawn in the four corners, free in pybullet, planned to from the start."""
    with published_scene("organize") as scene:
        instance = scene.instance
        movables = frozenset(o.name for o in instance.objects)
        footprint = BaseFootprint(scene.world, scene.robot.geometry, skip=movables)
        lower, upper = room_bounds(instance)
        start = tuple(instance.robot_start)
        floor = ReachableFloor(footprint.prisms, scene.robot.geometry, start, lower, upper)
        scene.checker.set_scene(scene.initial_object_poses())

        def free(base: tuple[float, ...]) -> bool:
            return bool(scene.checker.is_free(RobotConf.tucked(tuple(base)), movables))  # type: ignore[arg-type]

        configure_ompl(0)
        planner = OmplPlanner("rrt", max_iterations=4000)

        def path_to(goal: tuple[float, float, float]) -> bool:
            query = MotionQuery(SpaceKind.SE2, lower, upper, start, goal, free, 0.02)
            return planner.plan(query, 10.0).status is MotionStatus.SOLVED

        rng = np.random.default_rng(0)
        reached, refused = 0, 0
        for corner_x, corner_y in ((-1.4, -1.4), (1.4, -1.4), (-1.4, 1.4), (1.4, 1.4)) * 3:
            x, y = rng.uniform((corner_x - 0.1, corner_y - 0.1), (corner_x + 0.1, corner_y + 0.1))
            goal = (float(x), float(y), float(rng.uniform(-math.pi, math.pi)))
            if not free(goal):
                continue
            if path_to(goal):
                assert floor.reaches(goal), f"refused {goal}, which a planned path reaches"
                reached += 1
            elif not floor.reaches(goal):
                refused += 1
            if reached >= 2 and refused >= 2:
                break
        assert reached >= 2  # bases in the open corners, through their narrow gaps
        assert refused >= 2  # in the closed corners, where no path was found either
