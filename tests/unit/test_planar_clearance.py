"""The planar clearance certificate of base motions: never says free where pybullet finds a contact."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest

from tampbench.manipulation.table import TableSpec, add_table
from tampbench.world.collision import Attachment, CollisionChecker
from tampbench.world.planar_clearance import PlanarClearance
from tampbench.world.robot import Robot, RobotConf
from tampbench.world.transforms import IDENTITY_QUAT, invert, multiply
from tampbench.world.world import World

REACHING = (0.0, 0.6, 0.0, -1.2, 0.0, 1.8, 0.785)


@pytest.fixture
def scene():  # type: ignore[no-untyped-def]
    with World() as world:
        add_table(world, TableSpec(center=(0.0, 0.0), size=(0.8, 1.0), height=0.7))
        rng = np.random.default_rng(3)
        for i in range(12):
            x, y = rng.uniform(-0.35, 0.35), rng.uniform(-0.45, 0.45)
            world.add_cylinder(f"b{i}", 0.03, 0.15, ((x, y, 0.777), IDENTITY_QUAT), movable=True)
        robot = Robot(world)
        yield world, robot, CollisionChecker(world, robot)


def _bases(rng: np.random.Generator, n: int) -> list[tuple[float, float, float]]:
    return [(rng.uniform(-2.0, 2.0), rng.uniform(-2.2, 2.2), rng.uniform(-np.pi, np.pi)) for _ in range(n)]


def _certified_and_free(checker: CollisionChecker, conf: RobotConf, seed: int, poses: int) -> int:
    """How many of `poses` random base poses the test certifies, each checked free by pybullet."""
    clearance = PlanarClearance(checker, conf)
    certified = 0
    for base in _bases(np.random.default_rng(seed), poses):
        if clearance.clear(base):
            certified += 1
            assert checker.is_free(conf.with_base(base)), base
    return certified


@pytest.mark.parametrize("holding", [False, True])
def test_a_certified_base_pose_is_free(scene, holding: bool) -> None:  # type: ignore[no-untyped-def]
    world, robot, checker = scene
    conf = RobotConf.tucked((0.0, 0.0, 0.0)).with_arm("left", REACHING)
    if holding:  # a can in the left hand, sticking out ahead of the robot
        world.add_cylinder("can", 0.03, 0.2, ((0.0, 0.0, 0.0), IDENTITY_QUAT), movable=True)
        checker = CollisionChecker(world, robot)
        robot.set_conf(conf)
        tool = robot.tool_pose("left")
        checker.set_attachments([Attachment("left", "can", multiply(invert(tool), (tool[0], IDENTITY_QUAT)))])
    certified = _certified_and_free(checker, conf, 5, 600)
    assert 100 < certified < 600  # far poses are certified, those near the table are not


def test_nothing_is_certified_before_a_full_check_found_the_configuration_free(scene) -> None:  # type: ignore[no-untyped-def]
    _, _, checker = scene
    inward = (-1.2, 0.5, 0.0, -1.5, 0.0, 2.0, 0.785)  # the arms hit each other wherever the base is
    conf = RobotConf((0.0, 0.0, 0.0), inward, (1.2, 0.5, 0.0, -1.5, 0.0, 2.0, 0.785))
    clearance = PlanarClearance(checker, conf)
    far = (3.0, 3.0, 0.0)
    assert clearance.clear(far)
    assert not clearance.is_free(far)
    assert clearance.certified == 0
    tucked = PlanarClearance(checker, RobotConf.tucked((0.0, 0.0, 0.0)))
    assert tucked.is_free(far) and tucked.certified == 0  # the first answer is pybullet's
    assert tucked.is_free((3.0, -3.0, 1.0)) and tucked.certified == 1


def test_a_body_of_several_boxes_is_bounded_box_by_box(scene) -> None:  # type: ignore[no-untyped-def]
    world, robot, _ = scene
    # the walls of a 6 x 6 m room as one body (as the published problems' `floorwalls`), and a
    # post turned 45 degrees: the body's one AABB is the whole room
    turned = (0.0, 0.0, 0.3826834, 0.9238795)
    walls = [
        ((3.0, 0.01, 0.2), ((0.0, -3.0, 0.2), IDENTITY_QUAT)),
        ((3.0, 0.01, 0.2), ((0.0, 3.0, 0.2), IDENTITY_QUAT)),
        ((0.01, 3.0, 0.2), ((-3.0, 0.0, 0.2), IDENTITY_QUAT)),
        ((0.01, 3.0, 0.2), ((3.0, 0.0, 0.2), IDENTITY_QUAT)),
        ((0.1, 0.1, 0.5), ((1.5, 1.5, 0.5), turned)),
    ]
    body = world.add_boxes("walls", walls, ((0.0, 0.0, 0.0), IDENTITY_QUAT), movable=False)
    post = world.add_box("post", (0.1, 0.1, 0.5), ((-1.5, -1.5, 0.5), turned), movable=False)
    bounds = world.part_boxes(body)
    assert bounds is not None and len(bounds) == 5 and world.part_boxes(post) is None
    lo, hi = p.getAABB(post, -1, physicsClientId=world.client)  # the same box alone, by pybullet
    assert np.allclose(np.subtract(hi, lo), np.subtract(bounds[4][1], bounds[4][0]), atol=0.05)
    assert np.allclose(bounds[0], ((-3.0, -3.01, 0.0), (3.0, -2.99, 0.4)))
    checker = CollisionChecker(world, robot)
    conf = RobotConf.tucked((0.0, 0.0, 0.0))
    certified = _certified_and_free(checker, conf, 7, 400)
    assert certified > 100  # the room's AABB alone would certify none
