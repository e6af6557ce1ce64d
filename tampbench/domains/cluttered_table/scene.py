"""Builds the pybullet scene of a cluttered-table instance: table, cylinders and the robot."""

from __future__ import annotations

from tampbench.domains.cluttered_table.spec import ClutteredTableInstance
from tampbench.manipulation.table import OBJECT_RGBA, TARGET_RGBA, Scene, add_table, resting_pose
from tampbench.world.collision import CollisionChecker
from tampbench.world.ik import ArmIK
from tampbench.world.robot import Robot
from tampbench.world.world import World


def build_scene(instance: ClutteredTableInstance, margin: float = 0.004) -> Scene:
    world = World()
    try:
        add_table(world, instance.table)
        for obj in instance.objects:
            rgba = TARGET_RGBA if obj.name == instance.target else OBJECT_RGBA
            world.add_cylinder(
                obj.name,
                obj.radius,
                obj.height,
                resting_pose(instance.table, obj, obj.x, obj.y),
                movable=True,
                rgba=rgba,
            )
        robot = Robot(world)
        ik = ArmIK(world)
        checker = CollisionChecker(world, robot, margin=margin)
    except Exception:
        world.close()
        raise
    return Scene(world, robot, ik, checker, instance)
