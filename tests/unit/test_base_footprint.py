"""The base footprint refuses a base pose only where pybullet finds the robot in collision: its
base or torso inside a fixed upright box or cylinder, never a pose with a gap."""

from __future__ import annotations

import math

import numpy as np

from tampbench.world.base_footprint import BaseFootprint
from tampbench.world.robot import RobotConf
from tampbench.world.robot_model import BaseGeometry
from tampbench.world.transforms import quat_from_euler, yaw_quat
from tampbench.world.world import World
from tests.domains.published_refiners import published_scene

G = BaseGeometry()


def test_refused_bases_collide_in_pybullet_and_most_collisions_are_refused() -> None:
    """blocked.yaml: rotated table tops, walls, cylinder legs; 400 random bases in the room."""
    with published_scene("blocked") as scene:
        instance = scene.instance
        movables = frozenset(o.name for o in instance.objects)
        footprint = BaseFootprint(scene.world, scene.robot.geometry, skip=movables)
        scene.checker.set_scene(scene.initial_object_poses())
        x0, x1, y0, y1 = instance.room
        rng = np.random.default_rng(3)
        refused = colliding = 0
        for _ in range(400):
            x, y, yaw = rng.uniform((x0, y0, -math.pi), (x1, y1, math.pi))
            base = (float(x), float(y), float(yaw))
            hit = bool(scene.checker.colliding(RobotConf.tucked(base), movables))
            if footprint.blocks(base):
                refused += 1
                assert hit, f"refused a free base {base}"
            colliding += hit
        assert refused > 100 and refused >= 0.9 * colliding  # the tucked arms add few collisions of their own


def test_boxes_at_a_yaw_and_cylinders_block_by_overlap_only() -> None:
    with World() as world:
        world.add_box("counter", (0.5, 0.2, 0.45), ((2.0, 0.0, 0.45), yaw_quat(math.pi / 4)), movable=False)
        world.add_cylinder("post", 0.1, 1.0, ((0.0, 2.0, 0.5), yaw_quat(0.0)), movable=False)
        world.add_box("crate", (0.3, 0.3, 0.3), ((-2.0, 0.0, 0.3), yaw_quat(0.0)), movable=True)
        tilted = ((0.0, -2.0, 0.3), quat_from_euler(0.3, 0.0, 0.0))
        world.add_box("lying", (0.3, 0.3, 0.3), tilted, movable=False)
        world.add_box("shelf", (0.3, 0.3, 0.02), ((0.0, 4.0, 1.5), yaw_quat(0.0)), movable=False)
        footprint = BaseFootprint(world, G)
        assert footprint.blocks((2.0, 0.0, 0.0))
        # the counter's corner points along x: the base's front face (x + 0.25) stops 1 cm short of it
        corner = 2.0 - 0.5 * math.cos(math.pi / 4) - 0.2 * math.sin(math.pi / 4)
        assert not footprint.blocks((corner - G.length / 2 - 0.01, 0.0, 0.0))
        assert footprint.blocks((corner - G.length / 2 + 0.01, 0.0, 0.0))
        # the post: a circle of 10 cm beside the base's side face (y + 0.28)
        assert footprint.blocks((0.0, 2.0 - G.width / 2 - 0.05, 0.0))
        assert not footprint.blocks((0.0, 2.0 - G.width / 2 - 0.11, 0.0))
        assert not footprint.blocks((-2.0, 0.0, 0.0))  # movable: left to the full check
        assert not footprint.blocks((0.0, -2.0, 0.0))  # tilted: left to the full check
        assert not footprint.blocks((0.0, 4.0, 0.0))  # above the torso
        assert footprint.refused == 3
        assert not BaseFootprint(world, G, skip=["counter"]).blocks((2.0, 0.0, 0.0))
