"""Builds the pybullet scene of a tabletop instance: the obstacles (table tops, legs, walls,
shelves) as fixed bodies, the movable boxes and cylinders at their yaws, the robot."""

from __future__ import annotations

from dataclasses import dataclass

from tampbench.domains.tabletop.spec import Movable, TabletopInstance
from tampbench.manipulation.table import REST_GAP, Scene, build_table_scene
from tampbench.world.transforms import Pose, yaw_quat
from tampbench.world.world import World

TABLE_RGBA = (0.72, 0.58, 0.42, 1.0)
OBSTACLE_RGBA = (0.6, 0.6, 0.62, 1.0)
GOAL_RGBA = (0.2, 0.65, 0.3, 1.0)
OBJECT_RGBA = (0.2, 0.45, 0.85, 1.0)
HELD_GOAL_RGBA = (0.85, 0.15, 0.15, 1.0)
REGION_RGBA = (0.2, 0.65, 0.3, 0.35)


def shape_pose(row: tuple[float, ...], sizes: int) -> Pose:
    """The world pose of an obstacle row: sizes, then x, y, z and a yaw or a quaternion (x, y, z, w)."""
    x, y, z = row[sizes : sizes + 3]
    tail = row[sizes + 3 :]
    quat = yaw_quat(tail[0]) if len(tail) == 1 else tuple(tail)
    return ((x, y, z), quat)  # type: ignore[return-value]


def resting(instance: TabletopInstance, obj: Movable, x: float, y: float, yaw: float) -> Pose:
    """`obj` standing upright at (x, y, yaw) on its surface."""
    height = instance.surface(obj.surface).height
    return ((x, y, height + obj.height / 2 + REST_GAP), yaw_quat(yaw))


@dataclass
class TabletopScene(Scene):
    """A `Scene` whose objects stand at their own yaws, pictured from far enough for the room."""

    def initial_object_poses(self) -> dict[str, Pose]:
        instance: TabletopInstance = self.instance
        return {o.name: resting(instance, o, o.x, o.y, o.yaw) for o in instance.objects}

    def camera(self, distance: float | None = None) -> tuple[tuple[float, float, float], float]:
        instance: TabletopInstance = self.instance
        x_min, x_max, y_min, y_max = instance.room
        size = max(x_max - x_min, y_max - y_min)
        return ((x_min + x_max) / 2, (y_min + y_max) / 2, 0.4), distance or max(2.4, 1.1 * size)


def build_scene(instance: TabletopInstance, margin: float = 0.004) -> TabletopScene:
    surfaces = {s.name for s in instance.surfaces}
    goal_objects = {name for name, _ in instance.goal.placed_in_regions}
    held_goal = set(instance.goal.holding)

    def add_bodies(world: World) -> None:
        for obstacle in instance.obstacles:
            rgba = TABLE_RGBA if obstacle.name in surfaces else OBSTACLE_RGBA
            if obstacle.boxes:
                parts = [(tuple(row[:3]), shape_pose(row, 3)) for row in obstacle.boxes]
                origin = parts[0][1]
                if len(parts) == 1:
                    world.add_box(obstacle.name, parts[0][0], origin, movable=False, rgba=rgba)  # type: ignore[arg-type]
                else:
                    world.add_boxes(
                        obstacle.name,
                        parts,
                        ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
                        movable=False,
                        rgba=rgba,
                    )  # type: ignore[arg-type]
            for number, row in enumerate(obstacle.cylinders):
                name = f"{obstacle.name}.{number}"
                world.add_cylinder(name, row[0], row[1], shape_pose(row, 2), movable=False, rgba=rgba)
        for region in instance.regions:
            x_min, x_max, y_min, y_max = region.box
            top = instance.surface(region.surface).height
            mark = (((x_min + x_max) / 2, (y_min + y_max) / 2, top + 0.0005), (0.0, 0.0, 0.0, 1.0))
            world.add_visual_box(((x_max - x_min) / 2, (y_max - y_min) / 2, 0.0005), mark, REGION_RGBA)
        for o in instance.objects:
            rgba = (
                GOAL_RGBA
                if o.name in goal_objects
                else HELD_GOAL_RGBA
                if o.name in held_goal
                else OBJECT_RGBA
            )
            pose = resting(instance, o, o.x, o.y, o.yaw)
            if o.shape == "box":
                world.add_box(o.name, o.dims, pose, movable=True, rgba=rgba)  # type: ignore[arg-type]
            else:
                world.add_cylinder(o.name, o.dims[0], o.dims[1], pose, movable=True, rgba=rgba)

    scene = build_table_scene(instance, margin, add_bodies)
    return TabletopScene(scene.world, scene.robot, scene.ik, scene.checker, scene.instance, scene.camera_yaw)
