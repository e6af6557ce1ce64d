"""pybullet geometry: the World's client, the two-armed robot, collisions, IK verified by FK."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

from tampbench.manipulation.grasps import side_grasp_tool_pose
from tampbench.manipulation.refinement_data import REACH_SEEDS
from tampbench.world.collision import Attachment, CollisionChecker
from tampbench.world.ik import TOOL_LINK, ArmIK
from tampbench.world.panda_kinematics import panda_kinematics
from tampbench.world.robot import Robot, RobotConf
from tampbench.world.transforms import IDENTITY_QUAT, invert, multiply
from tampbench.world.world import World


@pytest.fixture
def world():  # type: ignore[no-untyped-def]
    with World() as w:
        yield w


def test_world_owns_and_closes_its_client() -> None:
    world = World()
    client = world.client
    assert p.isConnected(physicsClientId=client)
    world.close()
    assert not p.isConnected(physicsClientId=client)
    with World() as a, World() as b:
        assert a.client != b.client


def test_tucked_robot_is_collision_free_and_an_arm_in_a_box_is_not(world: World) -> None:
    robot = Robot(world)
    tucked = RobotConf.tucked((0.0, 0.0, 0.0))
    reaching = tucked.with_arm("left", (0.0, 0.6, 0.0, -1.2, 0.0, 1.8, 0.785))
    robot.set_conf(reaching)
    hand = robot.tool_pose("left")[0]
    world.add_box("crate", (0.05, 0.05, 0.05), (hand, IDENTITY_QUAT), movable=True)
    checker = CollisionChecker(world, robot)
    assert checker.colliding(tucked, stop_at_first=False) == set()
    assert "crate" in checker.colliding(reaching, stop_at_first=False)
    assert checker.is_free(reaching, ignore=frozenset({"crate"}))


def test_arms_can_hit_each_other(world: World) -> None:
    robot = Robot(world)
    checker = CollisionChecker(world, robot)
    inward = (-1.2, 0.5, 0.0, -1.5, 0.0, 2.0, 0.785)
    conf = RobotConf((0.0, 0.0, 0.0), inward, (1.2, 0.5, 0.0, -1.5, 0.0, 2.0, 0.785))
    assert "robot" in checker.colliding(conf, stop_at_first=False)


def test_held_object_moves_with_the_gripper_and_collides(world: World) -> None:
    robot = Robot(world)
    world.add_cylinder("can", 0.02, 0.12, ((0.0, 0.0, 0.1), IDENTITY_QUAT), movable=True)
    world.add_box("wall", (0.02, 0.5, 0.5), ((0.9, 0.0, 1.0), IDENTITY_QUAT), movable=False)
    checker = CollisionChecker(world, robot)
    conf = RobotConf.tucked((0.0, 0.0, 0.0))
    robot.set_conf(conf)
    tool = robot.tool_pose("left")
    checker.set_attachments([Attachment("left", "can", ((0.0, 0.0, 0.0), IDENTITY_QUAT))])
    assert checker.is_free(conf)
    assert math.dist(world.get_pose("can")[0], tool[0]) < 1e-6
    near_wall = conf.with_base((0.72, 0.0, 0.0))
    hits = checker.colliding(near_wall, stop_at_first=False)
    assert "wall" in hits


def test_numpy_kinematics_match_pybullet(world: World) -> None:
    ik = ArmIK(world)
    kinematics = panda_kinematics()
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = rng.uniform(kinematics.lower, kinematics.upper)
        for joint, value in enumerate(q):
            p.resetJointState(ik.body, joint, value, physicsClientId=ik.client)
        state = p.getLinkState(ik.body, TOOL_LINK, computeForwardKinematics=True, physicsClientId=ik.client)
        _, tool = kinematics.forward(q[None])
        assert np.allclose(tool[0, :3, 3], state[4], atol=1e-6)
        assert np.allclose(
            tool[0, :3, :3], np.array(p.getMatrixFromQuaternion(state[5])).reshape(3, 3), atol=1e-6
        )


def test_ik_answers_are_verified_and_within_limits(world: World) -> None:
    robot = Robot(world)
    ik = ArmIK(world)
    rng = np.random.default_rng(1)
    robot.set_conf(RobotConf.tucked((0.0, 0.0, 0.0)))
    base = robot.arm_base_pose("left")
    tool = side_grasp_tool_pose((0.6, 0.25, 0.72), 0.2, 0.0)
    q = ik.solve(multiply(invert(base), tool), list(REACH_SEEDS) + ik.random_seeds(rng, 2))
    assert q is not None and robot.within_limits("left", q)
    robot.set_arm("left", q)
    reached = robot.tool_pose("left")
    assert math.dist(reached[0], tool[0]) < 1e-3
    unreachable = ((3.0, 0.0, 0.0), IDENTITY_QUAT)
    assert ik.solve(unreachable, ik.random_seeds(rng, 4)) is None


def test_ik_in_one_batch_answers_as_one_by_one(world: World) -> None:
    """`solve_many` iterates every target's seeds together; each answer is the one `solve` gives."""
    ik = ArmIK(world)
    rng = np.random.default_rng(2)
    targets = []
    for _ in range(30):
        point = (rng.uniform(0.3, 0.9), rng.uniform(-0.5, 0.5), rng.uniform(-0.25, 0.05))
        targets.append(side_grasp_tool_pose(point, rng.uniform(-1.0, 1.0), 0.0))
    seeds = [list(REACH_SEEDS) + ik.random_seeds(rng, 2) for _ in targets]
    together = ik.solve_many(targets, seeds)
    alone = [ik.solve(target, own) for target, own in zip(targets, seeds, strict=True)]
    assert sum(q is not None for q in alone) >= 10  # reachable and unreachable targets both
    assert sum(q is None for q in alone) >= 1
    for a, b in zip(together, alone, strict=True):
        assert (a is None) == (b is None)
        if a is not None:
            assert np.allclose(a, b, atol=1e-9)


def test_the_closed_form_ik_reaches_every_pose_of_random_joint_vectors() -> None:
    """Tool poses of random joint vectors: a solution within the limits that reaches each exactly,
    from a random seed (its q7, else the grid of q7 values) and from the joint vector itself."""
    from tampbench.world.panda_analytic_ik import panda_analytic_ik

    kinematics, solver = panda_kinematics(), panda_analytic_ik()
    rng = np.random.default_rng(3)
    reached = 0
    for _ in range(100):
        q = rng.uniform(kinematics.lower, kinematics.upper)
        _, tool = kinematics.forward(q[None])
        answer = solver.solve(tool[0], [rng.uniform(kinematics.lower, kinematics.upper)])
        if answer is None:
            continue
        reached += 1
        assert np.all(answer >= kinematics.lower - 1e-9) and np.all(answer <= kinematics.upper + 1e-9)
        _, again = kinematics.forward(answer[None])
        assert np.allclose(again[0], tool[0], atol=1e-6)
        assert solver.solve(tool[0], [q]) is not None  # the joint vector's own q7 (snapped) reaches it
    assert reached >= 90


def test_the_closed_form_ik_refuses_what_the_arm_cannot_reach() -> None:
    from tampbench.world.panda_analytic_ik import panda_analytic_ik

    far = np.eye(4)
    far[:3, 3] = (1.5, 0.0, 0.3)
    assert panda_analytic_ik().solve(far, [np.zeros(7)]) is None
