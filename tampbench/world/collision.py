"""Collision checking of robot configurations, with held objects rigidly attached to their grippers.

One check = `resetJointStatesMultiDof` + `performCollisionDetection` + `getContactPoints(bodyA=...)`,
the fastest combination measured with pybullet. Collision filter groups keep the scene's resting
objects from being tested against each other: only the robot and held objects are tested.

`getContactPoints` reads bullet's persistent contact manifolds, which can keep a point from an earlier
check: its depth is recomputed from where the two bodies are now (-0.75 m between the base and a table
no part of it is within a centimetre of), so a free configuration would be refused, depending on the
checks before it. Every contact that would count is therefore confirmed with `getClosestPoints` on its
own pair of links, a fresh query that keeps no state (only on hits, so free checks cost the same).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import pybullet as p

from tampbench.world.robot import Robot, RobotConf
from tampbench.world.transforms import Pose, multiply
from tampbench.world.world import World

SCENE_GROUP, ROBOT_GROUP, HELD_GROUP, ARTICULATED_GROUP = 1, 2, 4, 8
SCENE_MASK = ROBOT_GROUP | HELD_GROUP | ARTICULATED_GROUP  # resting bodies never test each other


@dataclass(frozen=True)
class Attachment:
    """An object held by a gripper: the object's pose in the gripper's tool frame."""

    arm: str
    obj: str
    tool_to_object: Pose
    # the arms whose hands may touch it: None for the holding arm's; a tray carried in both hands has
    # both, the pieces standing on it none
    hands: tuple[str, ...] | None = None


class CollisionChecker:
    """Answers "is this configuration collision-free?" and "which bodies does it touch?"."""

    def __init__(self, world: World, robot: Robot, margin: float = 0.004,
                 articulated: frozenset[str] = frozenset()) -> None:
        """`articulated`: static bodies with moving parts (a drawer) that can also hit the scene."""
        self.world = world
        self.robot = robot
        self.margin = margin
        self.checks = 0
        self.articulated = articulated
        self._held: dict[str, Attachment] = {}
        self._touching: dict[str, frozenset[int]] = {}  # per held object: the hand links it may touch
        self._names = {info.body_id: name for name, info in world.bodies.items()}
        everything = SCENE_GROUP | ROBOT_GROUP | HELD_GROUP | ARTICULATED_GROUP
        for name, info in world.bodies.items():
            if info.body_id == robot.body:
                continue
            if name in articulated:
                self._set_group(info.body_id, ARTICULATED_GROUP, everything)
            else:
                self._set_group(info.body_id, SCENE_GROUP, SCENE_MASK)
        robot_links = range(-1, p.getNumJoints(robot.body, physicsClientId=world.client))
        for link in robot_links:
            p.setCollisionFilterGroupMask(
                robot.body,
                link,
                ROBOT_GROUP,
                SCENE_GROUP | ROBOT_GROUP | HELD_GROUP,
                physicsClientId=world.client,
            )

    def _set_group(self, body: int, group: int, mask: int) -> None:
        client = self.world.client
        for link in range(-1, p.getNumJoints(body, physicsClientId=client)):
            p.setCollisionFilterGroupMask(body, link, group, mask, physicsClientId=client)

    # attachments -------------------------------------------------------------------------
    def set_attachments(self, attachments: Iterable[Attachment]) -> None:
        """Declare which objects are held now (others rest in the scene)."""
        wanted = {a.obj: a for a in attachments}
        for name in list(self._held):
            if name not in wanted:
                self._set_group(self.world.bodies[name].body_id, SCENE_GROUP, SCENE_MASK)
                del self._held[name], self._touching[name]
        for name, attachment in wanted.items():
            if name not in self._held:
                self._set_group(
                    self.world.bodies[name].body_id,
                    HELD_GROUP,
                    SCENE_GROUP | ROBOT_GROUP | HELD_GROUP | ARTICULATED_GROUP,
                )
            if self._held.get(name) != attachment:
                hands = (attachment.arm,) if attachment.hands is None else attachment.hands
                self._touching[name] = frozenset().union(*(self.robot.hand_links[arm] for arm in hands))
            self._held[name] = attachment

    def held_names(self) -> tuple[str, ...]:
        return tuple(self._held)

    def place_held_objects(self) -> None:
        for attachment in self._held.values():
            tool = self.robot.tool_pose(attachment.arm)
            self.world.set_pose(attachment.obj, multiply(tool, attachment.tool_to_object))

    # checks ------------------------------------------------------------------------------
    def set_scene(self, object_poses: Mapping[str, Pose]) -> None:
        for name, object_pose in object_poses.items():
            if name not in self._held:
                self.world.set_pose(name, object_pose)

    def colliding(
        self, conf: RobotConf, ignore: frozenset[str] = frozenset(), stop_at_first: bool = True
    ) -> set[str]:
        """Names of the bodies in collision at `conf` ("robot" for self collision)."""
        client = self.world.client
        self.checks += 1
        self.robot.set_conf(conf)
        if self._held:
            self.place_held_objects()
        p.performCollisionDetection(physicsClientId=client)
        hits: set[str] = set()
        confirmed = _Confirmations(client)
        robot_body = self.robot.body
        for contact in p.getContactPoints(bodyA=robot_body, physicsClientId=client):
            other, distance = contact[2], contact[8]
            if other == robot_body:
                if distance < 0.0 and "robot" not in hits and confirmed.within(contact, 0.0):
                    hits.add("robot")
                continue
            name = self._names.get(other, "?")
            if name in ignore or name in hits:
                continue
            held = self._held.get(name)
            if held is not None:
                if distance >= 0.0 or contact[3] in self._touching[name]:
                    continue
                if not confirmed.within(contact, 0.0):
                    continue
            elif distance >= self.margin or not confirmed.within(contact, self.margin):
                continue
            hits.add(name)
            if stop_at_first:
                return hits
        # a moving part pushing into the scene, or a held object touching anything but the robot
        for name in (*self.articulated, *self._held):
            body = self.world.bodies[name].body_id
            for contact in p.getContactPoints(bodyA=body, physicsClientId=client):
                other_name = self._names.get(contact[2], "?")
                if contact[2] == robot_body or other_name in ignore or other_name in hits:
                    continue
                if contact[8] >= 0.0 or not confirmed.within(contact, 0.0):
                    continue
                hits.add(other_name)
                if stop_at_first:
                    return hits
        return hits

    def is_free(self, conf: RobotConf, ignore: frozenset[str] = frozenset()) -> bool:
        return not self.colliding(conf, ignore)


class _Confirmations:
    """Fresh distances of the link pairs one check's contacts name, each pair queried once."""

    def __init__(self, client: int) -> None:
        self._client = client
        self._least: dict[tuple[int, int, int, int], float] = {}

    def within(self, contact: tuple, bound: float) -> bool:
        """Whether the contact's two links are really nearer than `bound` (a manifold point may be stale)."""
        key = (contact[1], contact[3], contact[2], contact[4])
        least = self._least.get(key)
        if least is None:
            points = p.getClosestPoints(
                key[0], key[2], max(bound, 0.0), linkIndexA=key[1], linkIndexB=key[3],
                physicsClientId=self._client,
            )
            least = min((point[8] for point in points), default=float("inf"))
            self._least[key] = least
        return least < bound
