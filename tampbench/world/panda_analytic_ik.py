"""Closed-form IK of the Franka Panda with its last joint fixed, by IK-Geo (the `ik-geo` wheel).

With q7 fixed, joints 1-6 are a 6R chain whose first three axes meet at the shoulder and whose
axes 5 and 6 meet at the wrist: read backwards (from the tool to the base) it is IK-Geo's
`spherical_two_intersecting` family, solved in closed form (Elias and Wen, "IK-Geo: Unified Robot
Inverse Kinematics Using Subproblem Decomposition", 2022). The chain's axes and points come from
`PandaKinematics` (pybullet_data's `panda.urdf`), so it is the arm pybullet simulates.

`solve` answers like the damped-least-squares solver it replaced: for each seed in order, q7 is
the seed's own, and the answer is the solution within the joint limits nearest that seed; the
first seed with one wins. A target no seed reaches is tried at `Q7_GRID` more values of q7.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache

import numpy as np

from tampbench.world.panda_kinematics import PandaKinematics, panda_kinematics

Q7_STEPS = 512  # q7 values per 2*pi at which the reversed chain is built (and cached): 12 mrad apart
Q7_GRID = 12  # more values of q7 tried, evenly over its range, for a target no seed's q7 reaches
TURN = 2 * math.pi
STEPS_PER_RADIAN = Q7_STEPS / TURN
NONE = np.empty((0, 7))


class PandaAnalyticIK:
    """Every IK solution of the Panda for a tool pose in its base frame, at a given q7."""

    def __init__(self, kinematics: PandaKinematics) -> None:
        from ik_geo import Robot  # the wheel's Rust solver, loaded with the first solver built

        self._robot_class = Robot
        self.kinematics = kinematics
        frames, _ = kinematics.forward(np.zeros((1, 7)))
        self.axes = [frames[0, i, :3, 2].copy() for i in range(7)]
        points = [frames[0, i, :3, 3].copy() for i in range(7)]
        shoulder, wrist = points[0], points[4]  # axes 1-3 meet at the first, 5 and 6 at the second
        # a point on the axis of each of joints 6, 5, 4, 3, 2, 1 (the chain read backwards)
        self.points = [wrist, wrist, points[3], shoulder, shoulder, shoulder]
        self.lower, self.upper = kinematics.lower, kinematics.upper
        self._q7_lower, self._q7_upper = float(self.lower[6]), float(self.upper[6])
        self._grid = [float(v) for v in np.linspace(self.lower[6], self.upper[6], Q7_GRID)]

    @lru_cache(maxsize=Q7_STEPS)  # noqa: B019 - one solver per process (`panda_analytic_ik`)
    def _reversed(self, step: int) -> tuple[object, np.ndarray]:
        """The chain from the tool back to the base at q7 = step * 2 pi / Q7_STEPS: IK-Geo's
        solver for it, and the tool's zero rotation at that q7, transposed."""
        q = np.zeros((1, 7))
        q[0, 6] = step * 2 * math.pi / Q7_STEPS
        _, tool = self.kinematics.forward(q)
        rotation, position = tool[0, :3, :3], tool[0, :3, 3]
        axes = [rotation.T @ self.axes[joint] for joint in (5, 4, 3, 2, 1, 0)]
        points = [rotation.T @ (point - position) for point in self.points]
        offsets = [
            points[0],
            *(points[i] - points[i - 1] for i in range(1, 6)),
            -rotation.T @ position - points[5],
        ]
        robot = self._robot_class.spherical_two_intersecting(np.array(axes), np.array(offsets))
        return robot, np.ascontiguousarray(rotation.T)

    def solutions(self, target: np.ndarray, q7: float) -> np.ndarray:
        """Every joint vector within the limits (one per row) that puts the tool at `target`
        (4x4, base frame) with q7 (snapped to the nearest of Q7_STEPS values)."""
        rotation, position = target[:3, :3], target[:3, 3]
        return self._at(rotation, -rotation.T @ position, q7)

    def _at(self, rotation: np.ndarray, back: np.ndarray, q7: float) -> np.ndarray:
        """`solutions` of the tool rotation `rotation` whose base lies at `back` in the tool's frame."""
        step = round(q7 * STEPS_PER_RADIAN)
        q7 = step / STEPS_PER_RADIAN
        if not self._q7_lower <= q7 <= self._q7_upper:
            return NONE
        robot, zero_rotation_t = self._reversed(step)
        exact = [
            theta
            for theta, least_squares in robot.get_ik(zero_rotation_t @ rotation, back)
            if not least_squares
        ]
        if not exact:
            return NONE
        q = np.empty((len(exact), 7))
        q[:, :6] = -np.array(exact)[:, ::-1]  # the chain read backwards turns each joint the other way
        q[:, 6] = q7
        q = (q - self.lower) % TURN + self.lower  # whole turns into the limits where they fit
        return np.minimum(q[(q <= self.upper + 1e-9).all(axis=1)], self.upper)

    def solve(self, target: np.ndarray, seeds: Sequence[np.ndarray]) -> np.ndarray | None:
        """The solution nearest the first seed (in seed order) that has one at its own q7; else
        the one nearest the first seed at Q7_GRID more values of q7; None if there is none."""
        rotation, position = target[:3, :3], target[:3, 3]
        back = -rotation.T @ position
        for seed in seeds:
            found = self._at(rotation, back, float(seed[6]))
            if len(found):
                return found[int(np.abs(found - seed).sum(axis=1).argmin())]
        found = np.concatenate([self._at(rotation, back, q7) for q7 in self._grid])
        if not len(found):
            return None
        nearest = seeds[0] if len(seeds) else (self.lower + self.upper) / 2
        return found[int(np.abs(found - nearest).sum(axis=1).argmin())]


@lru_cache(maxsize=1)
def panda_analytic_ik() -> PandaAnalyticIK:
    return PandaAnalyticIK(panda_kinematics())
