"""The pybullet scene of a drawer instance: counter, cabinet with its drawer, the two cylinders, robot."""

from __future__ import annotations

from dataclasses import dataclass

from tampbench.domains.drawer.cabinet import Cabinet
from tampbench.domains.drawer.spec import INNER, DrawerInstance
from tampbench.manipulation.table import OBJECT_RGBA, REST_GAP, TARGET_RGBA, Scene, add_table
from tampbench.world.collision import CollisionChecker
from tampbench.world.ik import ArmIK
from tampbench.world.robot import Robot
from tampbench.world.transforms import IDENTITY_QUAT, Pose
from tampbench.world.world import World

DRAWER, CARCASS = "drawer", "cabinet"


@dataclass
class DrawerScene(Scene):
    cabinet: Cabinet | None = None

    def initial_object_poses(self) -> dict[str, Pose]:
        poses = {}
        for o in self.instance.objects:
            base = self.instance.cabinet.drawer_floor_z if o.name == INNER else self.instance.table.height
            poses[o.name] = ((o.x, o.y, base + o.height / 2 + REST_GAP), IDENTITY_QUAT)
        return poses

    def inner_pose(self, pull: float) -> Pose:
        (x, y, z), q = self.initial_object_poses()[INNER]
        return ((x - pull, y, z), q)


def build_scene(instance: DrawerInstance, margin: float = 0.004) -> DrawerScene:
    world = World()
    try:
        add_table(world, instance.table)
        cabinet = Cabinet(world, instance.cabinet)
        world.register(CARCASS, cabinet.carcass)
        world.register(DRAWER, cabinet.drawer)
        for o in instance.objects:
            rgba = TARGET_RGBA if o.name == instance.target else OBJECT_RGBA
            world.add_cylinder(
                o.name, o.radius, o.height, ((o.x, o.y, 1.0), IDENTITY_QUAT), movable=True, rgba=rgba
            )
        robot = Robot(world)
        ik = ArmIK(world)
        checker = CollisionChecker(world, robot, margin=margin, articulated=frozenset({DRAWER}))
        scene = DrawerScene(world, robot, ik, checker, instance, cabinet=cabinet)  # type: ignore[arg-type]
        checker.set_scene(scene.initial_object_poses())
    except Exception:
        world.close()
        raise
    return scene
