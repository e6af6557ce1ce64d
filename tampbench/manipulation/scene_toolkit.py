"""The refiner's scene toolkit: the pybullet scene set to a state, collision checks, inverse
kinematics from a base pose, and the defaults of the domains' hooks (base region, put-down box,
grasp point, nominal reach)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from tampbench.manipulation import grasps
from tampbench.manipulation.hand_room import HandRoom
from tampbench.manipulation.refinement_data import Box, Point, RefinerCounters, RefinerSettings
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import BASE_HALF_LENGTH, BASE_MARGIN, Scene
from tampbench.motion.query import (
    MotionPlanner,
    Vector,
)
from tampbench.world.base_footprint import BaseFootprint
from tampbench.world.collision import Attachment
from tampbench.world.reachable_floor import ReachableFloor
from tampbench.world.robot import ArmConf, RobotConf
from tampbench.world.transforms import Pose, invert, multiply, planar_pose


class SceneToolkit:
    """The scene, its checks and its inverse kinematics, as the refiner's parts use them."""

    # set by the refiner's constructor (`refiner.PickPlaceRefiner`)
    scene: Scene
    planner: MotionPlanner
    settings: RefinerSettings
    deadline: float
    counters: RefinerCounters
    movables: frozenset[str]
    base_lower: Vector
    base_upper: Vector
    scene_parts: Callable[[ManipulationState], Mapping[str, Pose]]
    grasp_point: Callable[[ManipulationState, str], Point]
    reach_tool: Callable[[Point, float, str | None, ManipulationState], Pose]
    location_box: Callable[[str], Box]
    location_boxes: dict[str, Box]
    grasp_yaws: Callable[[ManipulationState, str], Sequence[float]] | None
    placement_yaws: Callable[[str, str], Sequence[float]] | None
    resting_point: Callable[[str, tuple[float, float]], Point]
    grasp_setback: Callable[[ManipulationState, str, float], float] | None
    grasp_pitch: Callable[[ManipulationState, str], float] | None
    place_reach: Callable[[Point, float, str, ManipulationState], Pose] | None
    spare_boxes: Callable[[str], Sequence[Box]] | None
    sideways_bases: bool
    placement_check: Callable[[str, str, float, float, float], bool] | None
    approach_surface: Callable[[tuple[float, float]], Any]
    generator_ignore: Callable[[str], frozenset[str]]
    goal_objects: frozenset[str]
    fixed_locations: dict[str, tuple[float, float]]
    reserved: tuple[tuple[float, float], ...]
    base_redraws: int
    base_footprint: BaseFootprint
    hand_room: HandRoom
    reachable_floor: ReachableFloor

    def load(self, state: ManipulationState, held: Sequence[Attachment] | None = None) -> None:
        """Put the scene in `state` (its moving parts, its objects), with `held` (default: the
        state's) in the hands."""
        poses = self.scene_parts(state)
        checker = self.scene.checker
        checker.set_attachments(state.held if held is None else held)
        checker.set_scene(poses)

    def free(self, conf: RobotConf, ignore: frozenset[str] = frozenset()) -> bool:
        return self.scene.checker.is_free(conf, ignore)

    def _reach_ignore(self, obj: str | None) -> frozenset[str]:
        """What a base-pose generator's reachability check may ignore (about `obj`, if any)."""
        return self.movables

    def arm_base(self, base: tuple[float, float, float], arm: str) -> Pose:
        g = self.scene.robot.geometry
        side = 1.0 if arm == "left" else -1.0
        mount = (
            (g.arm_forward_offset, side * g.arm_lateral_offset, g.torso_height),
            (0.0, 0.0, 0.0, 1.0),
        )
        return multiply(planar_pose(*base), mount)

    def ik(
        self,
        arm_base: Pose,
        tool: Pose,
        seeds: Sequence[ArmConf],
        rng: np.random.Generator,
        random_seeds: int = 2,
    ) -> ArmConf | None:
        return self.ik_many([arm_base], [tool], [seeds], rng, random_seeds)[0]

    def ik_many(
        self,
        arm_bases: Sequence[Pose],
        tools: Sequence[Pose],
        seeds: Sequence[Sequence[ArmConf]],
        rng: np.random.Generator,
        random_seeds: int = 2,
    ) -> list[ArmConf | None]:
        """`ik` for many tool poses at once, each with its seeds and `random_seeds` more; one arm
        base for all of them, or one per tool."""
        bases = list(arm_bases) * len(tools) if len(arm_bases) == 1 else list(arm_bases)
        ik = self.scene.ik
        own = [list(s) + ik.random_seeds(rng, random_seeds) for s in seeds]
        targets = [multiply(invert(base), tool) for base, tool in zip(bases, tools, strict=True)]
        return ik.solve_many(targets, own)

    def _resting(self, state: ManipulationState, obj: str) -> list[tuple[str, float, float, float]]:
        """The movables other than `obj` resting in the scene (none held): name, x, y, radius."""
        instance = self.scene.instance
        held = {h.obj for h in state.held}
        return [
            (other, pose[0][0], pose[0][1], instance.obj(other).radius)
            for other, pose in state.object_poses.items()
            if other != obj and other in self.movables and other not in held
        ]

    def _touched(self, conf: RobotConf, obj: str | None = None) -> set[str]:
        """Movables other than `obj` in collision at `conf` (scene as loaded)."""
        hits = self.scene.checker.colliding(conf, stop_at_first=False)
        return (hits & self.movables) - {obj}

    def arm_valid(
        self, conf: RobotConf, arm: str, ignore: frozenset[str] = frozenset()
    ) -> Callable[[Vector], bool]:
        checker = self.scene.checker
        return lambda q: checker.is_free(conf.with_arm(arm, q), ignore)

    def arm_bounds(self, arm: str) -> tuple[Vector, Vector]:
        limits = self.scene.robot.arm_limits[arm]
        return tuple(lo for lo, _ in limits), tuple(hi for _, hi in limits)


def table_bounds(table: Any, start: Sequence[float] | None = None) -> tuple[Vector, Vector]:
    """Where the base may go by default: the table with BASE_MARGIN around it and, when the robot
    starts farther out, its start with a base length around it; any heading."""
    t, margin = table, BASE_MARGIN
    lower = [t.center[0] - t.size[0] / 2 - margin, t.center[1] - t.size[1] / 2 - margin]
    upper = [t.center[0] + t.size[0] / 2 + margin, t.center[1] + t.size[1] / 2 + margin]
    if start is not None:
        for i in (0, 1):
            lower[i] = min(lower[i], start[i] - 2 * BASE_HALF_LENGTH)
            upper[i] = max(upper[i], start[i] + 2 * BASE_HALF_LENGTH)
    return (lower[0], lower[1], -math.pi), (upper[0], upper[1], math.pi)


def table_top_box(table: Any, obj: Any) -> Box:
    """Where `obj`'s axis may be put down by default: (x_min, x_max, y_min, y_max), the whole table
    top less the object's radius and 2 cm."""
    t, margin = table, obj.radius + 0.02
    return (
        t.center[0] - t.size[0] / 2 + margin,
        t.center[0] + t.size[0] / 2 - margin,
        t.center[1] - t.size[1] / 2 + margin,
        t.center[1] + t.size[1] / 2 - margin,
    )


def centre_point(state: ManipulationState, obj: str) -> Point:
    """Where the fingers close on `obj` by default: its centre."""
    return state.object_poses[obj][0]  # type: ignore[return-value]


def side_reach(focus: Point, approach: float, obj: str | None, state: ManipulationState) -> Pose:
    """The nominal grasp a base-pose generator checks by default: a side grasp facing the arm."""
    return grasps.side_grasp_tool_pose(focus, approach, 0.0)
