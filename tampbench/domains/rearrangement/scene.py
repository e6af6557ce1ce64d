"""Builds the pybullet scene of a rearrangement instance: the table against its wall, the
cylinders (green ones to move, red ones at their goals), flat marks at the green goals, the robot."""

from __future__ import annotations

from tampbench.domains.rearrangement.spec import RearrangementInstance
from tampbench.manipulation.table import Scene, add_table, resting_pose
from tampbench.world.collision import CollisionChecker
from tampbench.world.ik import ArmIK
from tampbench.world.robot import Robot
from tampbench.world.transforms import IDENTITY_QUAT
from tampbench.world.world import World

GREEN = (0.2, 0.65, 0.3, 1.0)
RED = (0.85, 0.15, 0.15, 1.0)
WALL_THICKNESS = 0.05
WALL_HEIGHT = 1.2


def build_scene(instance: RearrangementInstance, margin: float = 0.004) -> Scene:
    world = World()
    try:
        table = instance.table
        add_table(world, table)
        far = table.center[0] + table.size[0] / 2
        half = (WALL_THICKNESS / 2, table.size[1] / 2 + 0.4, WALL_HEIGHT / 2)
        world.add_box("wall", half, ((far + half[0], table.center[1], half[2]), IDENTITY_QUAT), movable=False)
        staying = set(instance.staying)
        for obj in instance.objects:
            rgba = RED if obj.name in staying else GREEN
            world.add_cylinder(
                obj.name,
                obj.radius,
                obj.height,
                resting_pose(table, obj, obj.x, obj.y),
                movable=True,
                rgba=rgba,
            )
            if obj.name not in staying:
                goal = instance.goal(obj.name)
                mark = ((goal.x, goal.y, table.height + 0.0005), IDENTITY_QUAT)
                world.add_visual_box((obj.radius, obj.radius, 0.0005), mark, GREEN[:3] + (0.5,))
        robot = Robot(world)
        ik = ArmIK(world)
        checker = CollisionChecker(world, robot, margin=margin)
    except Exception:
        world.close()
        raise
    return Scene(world, robot, ik, checker, instance)
