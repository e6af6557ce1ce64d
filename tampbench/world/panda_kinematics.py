"""Forward kinematics of the Franka Panda, batched in numpy (IK: `panda_analytic_ik`).

The kinematic chain is read from pybullet_data's `panda.urdf` (joint origins and limits), so it is the
same arm that pybullet simulates.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from functools import lru_cache

import numpy as np
import pybullet_data

ARM_JOINTS = [f"panda_joint{i}" for i in range(1, 8)]
TOOL_CHAIN = ["panda_joint8", "panda_hand_joint", "panda_grasptarget_hand"]


def _origin_matrix(xyz: list[float], rpy: list[float]) -> np.ndarray:
    roll, pitch, yaw = rpy
    cr, sr, cp, sp, cy, sy = (
        math.cos(roll),
        math.sin(roll),
        math.cos(pitch),
        math.sin(pitch),
        math.cos(yaw),
        math.sin(yaw),
    )
    matrix = np.eye(4)
    matrix[:3, :3] = [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
    matrix[:3, 3] = xyz
    return matrix


class PandaKinematics:
    """The Panda's chain from link0 to the grasp target (the tool frame between the fingertips)."""

    def __init__(self) -> None:
        path = os.path.join(pybullet_data.getDataPath(), "franka_panda", "panda.urdf")
        joints = {j.get("name"): j for j in ET.parse(path).getroot().iter("joint")}
        self.origins = np.stack([self._origin(joints[n]) for n in ARM_JOINTS])
        tool = np.eye(4)
        for name in TOOL_CHAIN:
            tool = tool @ self._origin(joints[name])
        self.tool_offset = tool
        limits = [joints[n].find("limit") for n in ARM_JOINTS]
        self.lower = np.array([float(lim.get("lower")) for lim in limits])  # type: ignore[union-attr]
        self.upper = np.array([float(lim.get("upper")) for lim in limits])  # type: ignore[union-attr]

    @staticmethod
    def _origin(joint: ET.Element) -> np.ndarray:
        origin = joint.find("origin")
        xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
        rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
        return _origin_matrix(xyz, rpy)

    def forward(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint frames (B, 7, 4, 4) and tool frames (B, 4, 4) for joint vectors q (B, 7)."""
        batch = q.shape[0]
        cos, sin = np.cos(q), np.sin(q)
        rot = np.zeros((batch, 7, 4, 4))
        rot[:, :, 0, 0] = cos
        rot[:, :, 0, 1] = -sin
        rot[:, :, 1, 0] = sin
        rot[:, :, 1, 1] = cos
        rot[:, :, 2, 2] = 1.0
        rot[:, :, 3, 3] = 1.0
        frames = np.empty((batch, 7, 4, 4))
        current = np.broadcast_to(np.eye(4), (batch, 4, 4))
        for i in range(7):
            current = current @ self.origins[i] @ rot[:, i]
            frames[:, i] = current
        return frames, current @ self.tool_offset


@lru_cache(maxsize=1)
def panda_kinematics() -> PandaKinematics:
    return PandaKinematics()
