"""Collision checks read bullet's persistent contact manifolds; a point left from an earlier check must
not make a free configuration collide (world/collision.py confirms each contact with a fresh query)."""

from __future__ import annotations

import pybullet as p

from tampbench.world.robot import RobotConf
from tests.domains.published_refiners import published_scene

# Two base poses of a real run (rearrangement_8, planner seed 0, checks 12583-12584): the first pushes the
# base into the table, the second is on the table's other side, clear of everything.
INTO_THE_TABLE = RobotConf.tucked((-0.124, -0.454, -0.661))
ACROSS_THE_TABLE = RobotConf.tucked((-0.52, 0.6, -2.25))


def test_a_free_configuration_stays_free_after_a_colliding_one() -> None:
    with published_scene("rearrangement_8") as scene:
        checker = scene.checker
        assert checker.colliding(ACROSS_THE_TABLE, stop_at_first=False) == set()
        assert checker.colliding(INTO_THE_TABLE, stop_at_first=False) == {"table", "block0-2"}
        # without the confirmation, a manifold point of the check before answers "table" at -0.9 m
        table = scene.world.bodies["table"].body_id
        assert checker.colliding(ACROSS_THE_TABLE, stop_at_first=False) == set()
        assert p.getClosestPoints(scene.robot.body, table, 0.01, physicsClientId=scene.world.client) == ()
        assert checker.colliding(INTO_THE_TABLE, stop_at_first=False) == {"table", "block0-2"}
