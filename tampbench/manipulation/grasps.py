"""Grasps of upright cylinders: side grasps around the object (and top grasps from above, for
domains that allow them), pregrasp and raise waypoints."""

from __future__ import annotations

import math

from tampbench.world.transforms import Pose, Vec3, multiply, quat_from_euler, yaw_quat

APPROACH_DISTANCE = 0.10  # pregrasp stands this far back along the approach direction
RAISE_HEIGHT = 0.10  # the object is lifted this much straight up after the grasp
ROLLS = (0.0, math.pi)  # the gripper is symmetric about its approach axis


def side_grasp_tool_pose(center: Vec3, approach_yaw: float, roll: float, pitch: float = 0.0) -> Pose:
    """The tool pose that holds an upright object at `center`, approaching horizontally (or
    `pitch` rad downward, about the fingers' closing axis: the wrist then passes higher above a
    surface close below the grasp)."""
    horizontal = multiply(
        ((0.0, 0.0, 0.0), yaw_quat(approach_yaw)),
        ((0.0, 0.0, 0.0), quat_from_euler(0.0, math.pi / 2 + pitch, 0.0)),
    )
    rolled = multiply(horizontal, ((0.0, 0.0, 0.0), quat_from_euler(0.0, 0.0, roll)))
    return (tuple(center), rolled[1])  # type: ignore[return-value]


def top_grasp_tool_pose(center: Vec3, yaw: float) -> Pose:
    """The tool pose that holds an upright cylinder at `center` from above, fingers closing across `yaw`."""
    down = multiply(((0.0, 0.0, 0.0), yaw_quat(yaw)), ((0.0, 0.0, 0.0), quat_from_euler(math.pi, 0.0, 0.0)))
    return (tuple(center), down[1])  # type: ignore[return-value]


def approach_vector(approach_yaw: float) -> Vec3:
    return (math.cos(approach_yaw), math.sin(approach_yaw), 0.0)


def backed_off(tool: Pose, approach_yaw: float, distance: float = APPROACH_DISTANCE) -> Pose:
    d = approach_vector(approach_yaw)
    position = tool[0]
    return ((position[0] - d[0] * distance, position[1] - d[1] * distance, position[2]), tool[1])


def raised(tool: Pose, height: float = RAISE_HEIGHT) -> Pose:
    position = tool[0]
    return ((position[0], position[1], position[2] + height), tool[1])
