"""Rigid transforms as (position, quaternion xyzw) pairs; thin helpers over pybullet's math."""

from __future__ import annotations

import math

import pybullet as p

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
Pose = tuple[Vec3, Quat]

IDENTITY_QUAT: Quat = (0.0, 0.0, 0.0, 1.0)


def pose(position: Vec3, quaternion: Quat = IDENTITY_QUAT) -> Pose:
    return (tuple(position), tuple(quaternion))  # type: ignore[return-value]


def multiply(a: Pose, b: Pose) -> Pose:
    position, quaternion = p.multiplyTransforms(a[0], a[1], b[0], b[1])
    return (tuple(position), tuple(quaternion))  # type: ignore[return-value]


def invert(a: Pose) -> Pose:
    position, quaternion = p.invertTransform(a[0], a[1])
    return (tuple(position), tuple(quaternion))  # type: ignore[return-value]


def quat_from_euler(roll: float, pitch: float, yaw: float) -> Quat:
    return tuple(p.getQuaternionFromEuler((roll, pitch, yaw)))  # type: ignore[return-value]


def yaw_quat(yaw: float) -> Quat:
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def upright_yaw(quaternion: Quat) -> float:
    """The turn about z of an upright orientation (one that turns about z only): the inverse of
    `yaw_quat`, up to whole turns."""
    return 2.0 * math.atan2(quaternion[2], quaternion[3])


def planar_pose(x: float, y: float, yaw: float, z: float = 0.0) -> Pose:
    return ((x, y, z), yaw_quat(yaw))


def distance(a: Vec3, b: Vec3) -> float:
    return math.dist(a, b)
