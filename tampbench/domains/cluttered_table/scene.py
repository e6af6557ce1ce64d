"""Builds the pybullet scene of a cluttered-table instance: table, cylinders and the robot."""

from __future__ import annotations

from dataclasses import dataclass

from tampbench.domains.cluttered_table.spec import ClutteredTableInstance, Cylinder, TableSpec
from tampbench.world.collision import CollisionChecker
from tampbench.world.ik import ArmIK
from tampbench.world.robot import Robot
from tampbench.world.transforms import IDENTITY_QUAT, Pose
from tampbench.world.world import World

REST_GAP = 0.002  # objects rest this far above the table top, so resting is not touching
TARGET_RGBA = (0.85, 0.15, 0.15, 1.0)
OBJECT_RGBA = (0.2, 0.45, 0.85, 1.0)


def resting_pose(table: TableSpec, obj: Cylinder, x: float, y: float) -> Pose:
    return ((x, y, table.height + obj.height / 2 + REST_GAP), IDENTITY_QUAT)


def add_table(world: World, table: TableSpec, name: str = "table") -> None:
    half = (table.size[0] / 2, table.size[1] / 2, table.thickness / 2)
    top = ((table.center[0], table.center[1], table.height - table.thickness / 2), IDENTITY_QUAT)
    world.add_box(name, half, top, movable=False, rgba=(0.72, 0.58, 0.42, 1.0))
    leg_height = table.height - table.thickness
    for sx in (-1, 1):
        for sy in (-1, 1):
            leg = (
                (
                    table.center[0] + sx * (half[0] - 0.04),
                    table.center[1] + sy * (half[1] - 0.04),
                    leg_height / 2,
                ),
                IDENTITY_QUAT,
            )
            world.add_visual_box((0.025, 0.025, leg_height / 2), leg, (0.5, 0.4, 0.3, 1.0))


@dataclass
class Scene:
    """The world of one instance with the robot, its IK solver and a collision checker."""

    world: World
    robot: Robot
    ik: ArmIK
    checker: CollisionChecker
    instance: ClutteredTableInstance

    def close(self) -> None:
        self.world.close()

    def camera(self, distance: float | None = None) -> tuple[tuple[float, float, float], float]:
        """Where pictures look (a point) and from how far (default 2.4 m)."""
        table = self.instance.table
        return (table.center[0] - 0.25, table.center[1], table.height * 0.6), distance or 2.4

    def initial_object_poses(self) -> dict[str, Pose]:
        return {o.name: resting_pose(self.instance.table, o, o.x, o.y) for o in self.instance.objects}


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
