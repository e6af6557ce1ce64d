"""Builds the pybullet scene of a rearrangement instance: the table against its wall, the
cylinders (green ones to move, red ones at their goals), flat marks at the green goals, the robot."""

from __future__ import annotations

from tampbench.domains.rearrangement.spec import RearrangementInstance
from tampbench.manipulation.table import Scene, add_table, build_table_scene, resting_pose
from tampbench.world.transforms import IDENTITY_QUAT
from tampbench.world.world import World

GREEN = (0.2, 0.65, 0.3, 1.0)
RED = (0.85, 0.15, 0.15, 1.0)
WALL_THICKNESS = 0.05
WALL_HEIGHT = 1.2
FROM_THE_AISLE = -130.0  # degrees: pictures look at the table from the robot's side, past the wall's front


def build_scene(instance: RearrangementInstance, margin: float = 0.004) -> Scene:
    table = instance.table
    staying = set(instance.staying)

    def add_bodies(world: World) -> None:
        add_table(world, table)
        far = table.center[0] + table.size[0] / 2
        half = (WALL_THICKNESS / 2, table.size[1] / 2 + 0.4, WALL_HEIGHT / 2)
        world.add_box("wall", half, ((far + half[0], table.center[1], half[2]), IDENTITY_QUAT), movable=False)
        for obj in instance.objects:
            rgba = RED if obj.name in staying else GREEN
            pose = resting_pose(table, obj, obj.x, obj.y)
            world.add_cylinder(obj.name, obj.radius, obj.height, pose, movable=True, rgba=rgba)
            if obj.name not in staying:
                goal = instance.goal(obj.name)
                mark = ((goal.x, goal.y, table.height + 0.0005), IDENTITY_QUAT)
                world.add_visual_box((obj.radius, obj.radius, 0.0005), mark, GREEN[:3] + (0.5,))

    return build_table_scene(instance, margin, add_bodies, camera_yaw=FROM_THE_AISLE)
