"""Builds the pybullet scene of a cluttered-table instance: table, cylinders and the robot."""

from __future__ import annotations

from tampbench.domains.cluttered_table.spec import ClutteredTableInstance
from tampbench.manipulation.table import (
    OBJECT_RGBA,
    TARGET_RGBA,
    Scene,
    add_table,
    build_table_scene,
    resting_pose,
)
from tampbench.world.world import World


def build_scene(instance: ClutteredTableInstance, margin: float = 0.004) -> Scene:
    def add_bodies(world: World) -> None:
        add_table(world, instance.table)
        for obj in instance.objects:
            rgba = TARGET_RGBA if obj.name == instance.target else OBJECT_RGBA
            pose = resting_pose(instance.table, obj, obj.x, obj.y)
            world.add_cylinder(obj.name, obj.radius, obj.height, pose, movable=True, rgba=rgba)

    return build_table_scene(instance, margin, add_bodies)
