"""Inverse kinematics of one Panda arm, on a private pybullet client, verified by forward kinematics."""

from __future__ import annotations

import math
import os
import time
from collections.abc import Sequence

import numpy as np
import pybullet as p
import pybullet_data

from tampbench.world.panda_analytic_ik import panda_analytic_ik
from tampbench.world.robot import ARM_DOF
from tampbench.world.transforms import Pose
from tampbench.world.world import World

TOOL_LINK = 11  # panda_grasptarget in panda.urdf
SHOULDER = np.array([0.0, 0.0, 0.333])  # joint 2's axis passes through here (arm base frame)
FLANGE_TO_TOOL = 0.212  # along the tool's z axis
MAX_FLANGE_REACH = 0.81  # largest shoulder-to-flange distance over 200k random configurations
POSITION_TOLERANCE = 1e-3  # metres
ANGLE_TOLERANCE = 2e-2  # radians


class ArmIK:
    """IK for a Panda whose base frame is the origin: give targets in the arm's base frame.

    Answers come from the closed-form `PandaAnalyticIK` (the seed's q7, the solution nearest the
    seed) and are verified by forward kinematics on a Panda loaded alone on a private pybullet
    client (closed with the world).
    """

    def __init__(self, world: World) -> None:
        self.client = p.connect(p.DIRECT)
        path = os.path.join(pybullet_data.getDataPath(), "franka_panda", "panda.urdf")
        self.body = p.loadURDF(path, useFixedBase=True, physicsClientId=self.client)
        self.joints = list(range(ARM_DOF))
        infos = [p.getJointInfo(self.body, j, physicsClientId=self.client) for j in self.joints]
        self.lower = [float(i[8]) for i in infos]
        self.upper = [float(i[9]) for i in infos]
        self.solver = panda_analytic_ik()
        self.calls = 0
        self.time_s = 0.0  # spent in `solve_many` (the run's `ik_time_s`)
        world.on_close(self.close)

    def close(self) -> None:
        if self.client >= 0:
            p.disconnect(physicsClientId=self.client)
            self.client = -1

    def solve(self, target: Pose, seeds: list[tuple[float, ...]]) -> tuple[float, ...] | None:
        """A joint vector reaching `target` (tool frame, arm base frame); seeds are tried together.

        The closed-form solver tries the seeds in order and answers with the solution nearest the
        first seed that has one within the joint limits; the answer is then checked by pybullet's
        own FK.
        """
        return self.solve_many([target], [seeds])[0]

    def solve_many(
        self, targets: Sequence[Pose], seeds: Sequence[Sequence[tuple[float, ...]]]
    ) -> list[tuple[float, ...] | None]:
        """`solve` for many targets, each with its own seeds (targets out of the arm's reach are
        refused before any solving)."""
        started = time.perf_counter()
        try:
            return self._solve_many(targets, seeds)
        finally:
            self.time_s += time.perf_counter() - started

    def _solve_many(
        self, targets: Sequence[Pose], seeds: Sequence[Sequence[tuple[float, ...]]]
    ) -> list[tuple[float, ...] | None]:
        answers: list[tuple[float, ...] | None] = [None] * len(targets)
        matrices, batch_seeds, which = [], [], []
        for index, (target, own) in enumerate(zip(targets, seeds, strict=True)):
            if not own:
                continue
            self.calls += 1
            matrix = np.eye(4)
            matrix[:3, :3] = np.array(p.getMatrixFromQuaternion(target[1])).reshape(3, 3)
            matrix[:3, 3] = target[0]
            flange = matrix[:3, 3] - FLANGE_TO_TOOL * matrix[:3, 2]
            if np.linalg.norm(flange - SHOULDER) > MAX_FLANGE_REACH:
                continue  # out of reach: no need to iterate
            matrices.append(matrix)
            batch_seeds.append(np.array(own, dtype=float))
            which.append(index)
        if not matrices:
            return answers
        solved = [self.solver.solve(matrix, own) for matrix, own in zip(matrices, batch_seeds, strict=True)]
        for index, answer in zip(which, solved, strict=True):
            if answer is not None:
                q = tuple(float(v) for v in answer)
                answers[index] = q if self._verified(q, targets[index]) else None
        return answers

    def _verified(self, q: tuple[float, ...], target: Pose) -> bool:
        if any(v < lo - 1e-6 or v > hi + 1e-6 for v, lo, hi in zip(q, self.lower, self.upper, strict=False)):
            return False
        for joint, value in zip(self.joints, q, strict=False):
            p.resetJointState(self.body, joint, value, physicsClientId=self.client)
        state = p.getLinkState(
            self.body, TOOL_LINK, computeForwardKinematics=True, physicsClientId=self.client
        )
        position_error = math.dist(state[4], target[0])
        dot = abs(float(np.dot(state[5], target[1])))
        angle_error = 2.0 * math.acos(min(1.0, dot))
        return position_error <= POSITION_TOLERANCE and angle_error <= ANGLE_TOLERANCE

    def random_seeds(
        self, rng: np.random.Generator, count: int, first: tuple[float, ...] | None = None
    ) -> list[tuple[float, ...]]:
        seeds = [first] if first is not None else []
        for _ in range(count):
            seeds.append(
                tuple(float(rng.uniform(lo, hi)) for lo, hi in zip(self.lower, self.upper, strict=False))
            )
        return seeds
