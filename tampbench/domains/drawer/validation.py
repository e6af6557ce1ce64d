"""Independent validation of a drawer solution: the shared replay (`manipulation.replay`), with the drawer
following the hand that holds its handle and the object in the drawer following the drawer."""

from __future__ import annotations

import math
from collections.abc import Sequence

from tampbench.domains.drawer.model import initial_problem
from tampbench.domains.drawer.scene import DRAWER, DrawerScene, build_scene
from tampbench.domains.drawer.spec import INNER, DrawerInstance
from tampbench.interface.trajectory import Segment
from tampbench.manipulation.replay import GRASP_TOLERANCE, ValidationReport
from tampbench.manipulation.replay import validate as replay_validate
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import Pose


class DrawerArticulation:
    """The drawer, as the validator sees it: taken by its handle, slid along its joint by the hand."""

    names = frozenset({DRAWER})

    def __init__(self, scene: DrawerScene) -> None:
        self.scene = scene
        self.holder: str | None = None
        self.pull = 0.0

    def grip(self, name: str, arm: str, conf: RobotConf, taking: bool) -> str | None:
        if not taking:
            if self.holder != arm:
                return f"the {arm} gripper does not hold the drawer"
            self.holder = None
            return None
        self.scene.robot.set_conf(conf)
        offset = math.dist(self.scene.robot.tool_pose(arm)[0], self.scene.cabinet.handle())
        if offset > GRASP_TOLERANCE:
            return f"the {arm} gripper is {offset * 100:.1f} cm from the drawer's handle"
        self.holder = arm
        return None

    def follow(self, conf: RobotConf, poses: dict[str, Pose]) -> None:
        if self.holder is None:
            return
        self.scene.robot.set_conf(conf)
        tool_x = self.scene.robot.tool_pose(self.holder)[0][0]
        closed_x = self.scene.instance.cabinet.handle_position[0]
        pull = min(max(closed_x - tool_x, 0.0), self.scene.instance.cabinet.travel)
        delta, self.pull = pull - self.pull, pull
        self.scene.cabinet.set_pull(pull)
        inner = poses.get(INNER)
        floor = self.scene.instance.cabinet.drawer_floor_z
        if inner is not None and abs(inner[0][2] - floor - self.scene.instance.obj(INNER).height / 2) < 0.01:
            (x, y, z), q = inner
            poses[INNER] = ((x - delta, y, z), q)


def validate(
    instance: DrawerInstance, plan: Sequence[GroundAction], segments: Sequence[Segment]
) -> ValidationReport:
    return replay_validate(
        instance,
        plan,
        segments,
        problem_of=initial_problem,  # type: ignore[arg-type]
        scene_of=build_scene,
        articulation_of=DrawerArticulation,
        goal_check=lambda poses, held: goal_problem(instance, poses, held),
    )


def goal_problem(instance: DrawerInstance, poses: dict[str, Pose], held: dict[str, object]) -> str | None:
    """What is wrong with the end state: the target not held, or not resting in the goal region."""
    target = instance.target
    if instance.goal_region is None:
        return None if target in held else f"the target `{target}` is not held at the end"
    if target in held:
        return f"the target `{target}` is still held at the end, not put down in the goal region"
    (x, y, _), _ = poses[target]
    x_min, x_max, y_min, y_max = instance.goal_region
    if not (x_min <= x <= x_max and y_min <= y <= y_max):
        return f"the target `{target}` rests at ({x:.3f}, {y:.3f}), outside the goal region"
    return None


def replay_hooks(scene: DrawerScene) -> dict[str, DrawerArticulation]:
    """The drawer's moving part for `replay`: it follows the hand that holds its handle."""
    return {"articulation": DrawerArticulation(scene)}
