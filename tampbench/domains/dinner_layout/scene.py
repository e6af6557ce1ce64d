"""The pybullet scene of a dinner-layout instance: two tables, the tray, cups, bowls and the robot.

Cups are solid cylinders (their outer hull) taken from above across the whole cup; bowls are hollow
(a floor and a ring of wall boxes) and are taken by the rim. The tray is a floor with four walls. A
piece's pose is the centre of its bounding cylinder; the tray's is the centre of its floor's underside.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping
from dataclasses import dataclass

from tampbench.domains.dinner_layout.spec import BOWL, DinnerInstance, Piece, TraySpec
from tampbench.domains.dinner_layout.stack_height import BOWL_FLOOR, BOWL_WALL
from tampbench.manipulation.grasps import top_grasp_tool_pose
from tampbench.manipulation.table import REST_GAP, Scene, add_table
from tampbench.world.collision import CollisionChecker
from tampbench.world.ik import ArmIK
from tampbench.world.robot import Robot
from tampbench.world.transforms import IDENTITY_QUAT, Pose, invert, multiply, yaw_quat
from tampbench.world.world import World

TRAY = "tray"
BOWL_SEGMENTS = 16
HANDLE_DEPTH = 0.015  # the tool point this far below the tray's rim
HANDLE_INSET = 0.035  # the hands take the front rim this far in from the tray's sides
CUP_RGBA, BOWL_RGBA, TRAY_RGBA = (0.9, 0.9, 0.95, 1.0), (0.95, 0.8, 0.3, 1.0), (0.45, 0.3, 0.2, 1.0)


def piece_pose(piece: Piece, x: float, y: float, support_z: float, yaw: float = 0.0) -> Pose:
    return ((x, y, support_z + piece.height / 2 + REST_GAP), yaw_quat(yaw))


def tray_spots(tray: TraySpec, tray_pose: Pose) -> list[tuple[float, float]]:
    """World (x, y) of the stack positions, side by side across the tray."""
    inner = tray.size[1] - 2 * tray.wall
    spots = []
    for k in range(tray.slots):
        lateral = -inner / 2 + inner * (k + 0.5) / tray.slots
        spot = multiply(tray_pose, ((0.0, lateral, 0.0), IDENTITY_QUAT))
        spots.append((spot[0][0], spot[0][1]))
    return spots


def within_tray(tray: TraySpec, tray_pose: Pose, point: tuple[float, float, float]) -> bool:
    """Whether `point` lies inside the tray's walls and above its underside."""
    (x, y, z), _ = multiply(invert(tray_pose), (point, IDENTITY_QUAT))
    return abs(x) <= tray.size[0] / 2 - tray.wall and abs(y) <= tray.size[1] / 2 - tray.wall and z > 0.0


def pieces_on_tray(instance: DinnerInstance, poses: Mapping[str, Pose], held: Collection[str]) -> list[str]:
    """The pieces standing on the tray (on its floor or on one another), by where they are."""
    return [
        p.name
        for p in instance.pieces
        if p.name not in held and within_tray(instance.tray, poses[TRAY], poses[p.name][0])
    ]


def tray_handles(tray: TraySpec, tray_pose: Pose) -> tuple[Pose, Pose]:
    """Tool poses on the tray's front rim for the left and the right hand (fingers across the rim)."""
    x = -tray.size[0] / 2 + tray.wall / 2
    z = tray.rim - HANDLE_DEPTH
    qx, qy, qz, qw = tray_pose[1]
    yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    tools = []
    for side in (1.0, -1.0):
        point = multiply(tray_pose, ((x, side * (tray.size[1] / 2 - HANDLE_INSET), z), IDENTITY_QUAT))[0]
        tools.append(top_grasp_tool_pose(point, yaw + math.pi / 2))  # fingers close across the rim
    return tools[0], tools[1]


def _bowl_boxes(piece: Piece) -> list[tuple[tuple[float, float, float], Pose]]:
    r, h = piece.radius, piece.height
    floor_half = r / math.sqrt(2)  # a square floor inside the wall ring
    boxes = [((floor_half, floor_half, BOWL_FLOOR / 2), ((0.0, 0.0, -h / 2 + BOWL_FLOOR / 2), IDENTITY_QUAT))]
    mid = r - BOWL_WALL / 2
    half_length = mid * math.tan(math.pi / BOWL_SEGMENTS) + BOWL_WALL / 2
    for k in range(BOWL_SEGMENTS):
        angle = 2 * math.pi * k / BOWL_SEGMENTS
        boxes.append(
            (
                (BOWL_WALL / 2, half_length, h / 2),
                ((mid * math.cos(angle), mid * math.sin(angle), 0.0), yaw_quat(angle)),
            )
        )
    return boxes


def _tray_boxes(tray: TraySpec) -> list[tuple[tuple[float, float, float], Pose]]:
    fx, fy = tray.size[0] / 2, tray.size[1] / 2
    w = tray.wall / 2
    z = tray.rim / 2
    return [
        ((fx, fy, tray.floor / 2), ((0.0, 0.0, tray.floor / 2), IDENTITY_QUAT)),
        ((w, fy, z), ((fx - w, 0.0, z), IDENTITY_QUAT)),
        ((w, fy, z), ((-fx + w, 0.0, z), IDENTITY_QUAT)),
        ((fx, w, z), ((0.0, fy - w, z), IDENTITY_QUAT)),
        ((fx, w, z), ((0.0, -fy + w, z), IDENTITY_QUAT)),
    ]


@dataclass
class DinnerScene(Scene):
    def camera(self, distance: float | None = None) -> tuple[tuple[float, float, float], float]:
        """Both tables in view, from behind the robot."""
        d = self.instance.room_distance  # type: ignore[attr-defined]
        return (0.3, d / 2, 0.3), distance or d + 1.6

    def initial_object_poses(self) -> dict[str, Pose]:
        instance: DinnerInstance = self.instance  # type: ignore[assignment]
        table = instance.kitchen.height
        poses = {q.name: piece_pose(q, q.x, q.y, table) for q in instance.pieces}
        poses[TRAY] = ((*instance.tray_xy, table + REST_GAP), IDENTITY_QUAT)
        return poses


def build_scene(instance: DinnerInstance, margin: float = 0.004) -> DinnerScene:
    world = World()
    try:
        for name, table in (("kitchen-table", instance.kitchen), ("dining-table", instance.dining)):
            add_table(world, table, name)
        placeholder = ((0.0, 0.0, -5.0), IDENTITY_QUAT)
        world.add_boxes(TRAY, _tray_boxes(instance.tray), placeholder, movable=True, rgba=TRAY_RGBA)
        for piece in instance.pieces:
            if piece.kind == BOWL:
                world.add_boxes(piece.name, _bowl_boxes(piece), placeholder, movable=True, rgba=BOWL_RGBA)
            else:
                world.add_cylinder(
                    piece.name, piece.radius, piece.height, placeholder, movable=True, rgba=CUP_RGBA
                )
        robot = Robot(world)
        ik = ArmIK(world)
        checker = CollisionChecker(world, robot, margin=margin)
        scene = DinnerScene(world, robot, ik, checker, instance)  # type: ignore[arg-type]
        checker.set_scene(scene.initial_object_poses())
    except Exception:
        world.close()
        raise
    return scene
