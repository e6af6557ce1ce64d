"""The two-armed mobile robot inside a `World`: joint bookkeeping, configurations, forward kinematics."""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, replace

import pybullet as p

from tampbench.world.robot_model import ARMS, BaseGeometry, robot_urdf
from tampbench.world.transforms import Pose
from tampbench.world.world import World

ARM_DOF = 7
FINGER_OPEN = 0.04  # each finger's travel; the gripper opens to 8 cm
# An arm configuration that folds the arm up above the torso, clear of tables and objects.
TUCKED: tuple[float, ...] = (0.0, -1.25, 0.0, -2.9, 0.0, 1.75, 0.785)

Base = tuple[float, float, float]
ArmConf = tuple[float, ...]


@dataclass(frozen=True)
class RobotConf:
    """A full configuration: base (x, y, yaw) and one joint vector per arm."""

    base: Base
    left: ArmConf
    right: ArmConf

    def arm(self, arm: str) -> ArmConf:
        return self.left if arm == "left" else self.right

    def with_arm(self, arm: str, q: ArmConf) -> RobotConf:
        return replace(self, left=tuple(q)) if arm == "left" else replace(self, right=tuple(q))

    def with_base(self, base: Base) -> RobotConf:
        return replace(self, base=tuple(base))  # type: ignore[arg-type]

    def part(self, part: str) -> tuple[float, ...]:
        """The coordinates of one moving part: "base", "left", "right" or "both" (left then right)."""
        if part == "base":
            return self.base
        if part == "both":
            return (*self.left, *self.right)
        return self.arm(part)

    def with_part(self, part: str, values: tuple[float, ...]) -> RobotConf:
        if part == "base":
            return self.with_base(values)  # type: ignore[arg-type]
        if part == "both":
            return replace(self, left=tuple(values[:ARM_DOF]), right=tuple(values[ARM_DOF:]))
        return self.with_arm(part, values)

    def as_list(self) -> list[float]:
        return [*self.base, *self.left, *self.right]

    @staticmethod
    def from_list(values: Sequence[float]) -> RobotConf:
        """The configuration `as_list` gave."""
        base, left, right = values[:3], values[3 : 3 + ARM_DOF], values[3 + ARM_DOF : 3 + 2 * ARM_DOF]
        return RobotConf(tuple(base), tuple(left), tuple(right))  # type: ignore[arg-type]

    @staticmethod
    def tucked(base: Base) -> RobotConf:
        return RobotConf(tuple(base), TUCKED, TUCKED)  # type: ignore[arg-type]


class Robot:
    """Handles of the robot body: which pybullet joints are the base, which each arm."""

    def __init__(self, world: World, geometry: BaseGeometry | None = None, name: str = "robot") -> None:
        self.world = world
        self.geometry = geometry = geometry or BaseGeometry()
        urdf = world.write_file("robot.urdf", robot_urdf(geometry))
        flags = p.URDF_USE_SELF_COLLISION | p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT
        self.body = world.load_urdf(name, urdf, flags=flags)
        self.client = world.client
        joints: dict[str, int] = {}
        links: dict[str, int] = {}
        for index in range(p.getNumJoints(self.body, physicsClientId=self.client)):
            info = p.getJointInfo(self.body, index, physicsClientId=self.client)
            joints[info[1].decode()] = index
            links[info[12].decode()] = index
        self.links = links
        self.base_joints = [
            joints["base_x_joint"],
            joints["base_y_joint"],
            joints["base_yaw_joint"],
        ]
        self.arm_joints = {arm: [joints[f"{arm}_panda_joint{i}"] for i in range(1, 8)] for arm in ARMS}
        self.finger_joints = {
            arm: [joints[f"{arm}_panda_finger_joint1"], joints[f"{arm}_panda_finger_joint2"]] for arm in ARMS
        }
        self.tool_link = {arm: links[f"{arm}_panda_grasptarget"] for arm in ARMS}
        self.arm_links = {arm: {links[n] for n in links if n.startswith(f"{arm}_")} for arm in ARMS}
        self.hand_links = {
            arm: {
                links[f"{arm}_panda_hand"],
                links[f"{arm}_panda_leftfinger"],
                links[f"{arm}_panda_rightfinger"],
            }
            for arm in ARMS
        }
        self.arm_limits = {arm: [self._limits(j) for j in self.arm_joints[arm]] for arm in ARMS}
        self._all_joints = self.base_joints + self.arm_joints["left"] + self.arm_joints["right"]
        for arm in ARMS:
            for joint in self.finger_joints[arm]:
                p.resetJointState(self.body, joint, FINGER_OPEN, physicsClientId=self.client)
        self._filter_always_touching_pairs()
        self._current: RobotConf | None = None

    def _limits(self, joint: int) -> tuple[float, float]:
        info = p.getJointInfo(self.body, joint, physicsClientId=self.client)
        return (float(info[8]), float(info[9]))

    def _filter_always_touching_pairs(self) -> None:
        """Panda links that touch in every configuration (link7-hand, the two fingers) never count."""
        for arm in ARMS:
            names = [
                f"{arm}_panda_link7",
                f"{arm}_panda_hand",
                f"{arm}_panda_leftfinger",
                f"{arm}_panda_rightfinger",
                f"{arm}_panda_link6",
            ]
            hand_group = [self.links[n] for n in names]
            for a, b in itertools.combinations(hand_group, 2):
                p.setCollisionFilterPair(self.body, self.body, a, b, 0, physicsClientId=self.client)
            # the arm's first link sits on the torso
            p.setCollisionFilterPair(
                self.body,
                self.body,
                self.links[f"{arm}_panda_link0"],
                self.links["torso"],
                0,
                physicsClientId=self.client,
            )
            p.setCollisionFilterPair(
                self.body,
                self.body,
                self.links[f"{arm}_panda_link1"],
                self.links["torso"],
                0,
                physicsClientId=self.client,
            )
        p.setCollisionFilterPair(
            self.body,
            self.body,
            self.links["base"],
            self.links["torso"],
            0,
            physicsClientId=self.client,
        )

    # configuration -------------------------------------------------------------------------
    def set_conf(self, conf: RobotConf) -> None:
        """Put the robot in `conf`, resetting only the joints of the parts that changed."""
        current = self._current
        if current is None:
            joints, values = self._all_joints, conf.as_list()
        else:
            joints, values = [], []
            if conf.base != current.base:
                joints += self.base_joints
                values += conf.base
            if conf.left != current.left:
                joints += self.arm_joints["left"]
                values += conf.left
            if conf.right != current.right:
                joints += self.arm_joints["right"]
                values += conf.right
        if joints:
            p.resetJointStatesMultiDof(self.body, joints, [[v] for v in values], physicsClientId=self.client)
        self._current = conf

    def set_arm(self, arm: str, q: ArmConf) -> None:
        base = self._current or RobotConf.tucked((0.0, 0.0, 0.0))
        self.set_conf(base.with_arm(arm, q))

    def set_base(self, base: Base) -> None:
        current = self._current or RobotConf.tucked((0.0, 0.0, 0.0))
        self.set_conf(current.with_base(base))

    def link_pose(self, link: int) -> Pose:
        state = p.getLinkState(self.body, link, computeForwardKinematics=True, physicsClientId=self.client)
        return (tuple(state[4]), tuple(state[5]))  # type: ignore[return-value]

    def tool_pose(self, arm: str) -> Pose:
        return self.link_pose(self.tool_link[arm])

    def arm_base_pose(self, arm: str) -> Pose:
        return self.link_pose(self.links[f"{arm}_panda_link0"])

    def within_limits(self, arm: str, q: ArmConf, tolerance: float = 1e-6) -> bool:
        return all(
            lo - tolerance <= v <= hi + tolerance
            for v, (lo, hi) in zip(q, self.arm_limits[arm], strict=False)
        )
