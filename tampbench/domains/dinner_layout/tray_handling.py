"""The dinner layout's tray: lifting it with both hands, carrying it with the pieces on it, and
setting it down (the pose generators and motions of `lift-tray` and `set-tray-down`)."""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence

import numpy as np

from tampbench.domains.dinner_layout.refiner_data import RELEASE_LIFT, TRAY_LIFT, TrayData, TrayDownData
from tampbench.domains.dinner_layout.scene import (
    TRAY,
    DinnerScene,
    tray_handles,
)
from tampbench.domains.dinner_layout.spec import DinnerInstance
from tampbench.domains.dinner_layout.validation import GRIP_SLIP
from tampbench.interface.refinement import Candidate, StepFailure, StepSuccess
from tampbench.interface.trajectory import BOTH, Segment
from tampbench.manipulation import grasps
from tampbench.manipulation.refinement_data import TOP_SEEDS, RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.motion.query import SpaceKind, first_invalid
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import invert, multiply, planar_pose

TWO_HAND_SPLITS = (1, 2, 4, 8)  # waypoints tried for a lift or a lowering, fewest first
GRIP_SAMPLES = 20  # states checked on each piece of it for the grip


class TrayHandling:
    """The tray's pose generators and motions: where it can be lifted from and set down, and both
    arms lifting, carrying and lowering it with what stands on it."""

    # set by `DinnerRefiner.__init__`
    instance: DinnerInstance
    settings: RefinerSettings
    scene: DinnerScene
    deadline: float
    shared: PickPlaceRefiner

    def _tray_lands(self, state: ManipulationState, base: tuple[float, float, float]) -> bool:
        """With the tray held: set down from `base`, it lies on that table, clear of the pieces there."""
        tray = state.held_object(TRAY)
        if tray is None:
            return True
        robot = self.scene.robot
        robot.set_conf(state.conf)
        relative = multiply(invert(planar_pose(*state.conf.base)), robot.tool_pose(tray.arm))
        tray_pose = multiply(multiply(planar_pose(*base), relative), tray.tool_to_object)
        table = self.instance.dining if base[1] > self.instance.room_distance / 2 else self.instance.kitchen
        local = multiply(invert(((table.center[0], table.center[1], 0.0), (0.0, 0.0, 0.0, 1.0))), tray_pose)
        fx, fy = self.instance.tray.size[0] / 2, self.instance.tray.size[1] / 2
        if (
            abs(local[0][0]) + fx > table.size[0] / 2 - 0.01
            or abs(local[0][1]) + fy > table.size[1] / 2 - 0.01
        ):
            return False
        to_tray = invert(tray_pose)
        for name, pose in state.object_poses.items():
            if name == TRAY or any(h.obj == name for h in state.held):
                continue
            (x, y, _), _ = multiply(to_tray, pose)
            r = self.instance.piece(name).radius + 0.01
            if abs(x) < fx + r and abs(y) < fy + r:
                return False
        return True

    def _tray_lifts(self, state: ManipulationState, rng: np.random.Generator) -> Iterator[Candidate]:
        """Both hands on the front rim; the tray and what stands on it then rise with the left hand."""
        tray = state.object_poses[TRAY]
        tools = tray_handles(self.instance.tray, tray)
        found = 0
        for _ in range(self.settings.samples_per_reference * 2):
            if found >= self.settings.samples_per_reference or time.perf_counter() > self.deadline:
                return
            confs = []
            for arm, tool in zip(("left", "right"), tools, strict=True):
                arm_base = self.shared.arm_base(state.conf.base, arm)
                q = self.shared.ik(arm_base, tool, TOP_SEEDS, rng)
                if q is None:
                    break
                pre = self.shared.ik(arm_base, grasps.raised(tool, grasps.APPROACH_DISTANCE), [q], rng)
                if pre is None:
                    break
                confs.append((pre, q))
            if len(confs) < 2:
                continue
            (pre_l, q_l), (pre_r, q_r) = confs
            grasping = state.conf.with_arm("left", q_l).with_arm("right", q_r)
            lift_path = self._two_hand_path(grasping, TRAY_LIFT, rng)
            if lift_path is None:
                continue
            up_l, up_r = lift_path[-1][:7], lift_path[-1][7:]
            self.shared.load(state)
            if not (
                self.shared.free(state.conf.with_arm("left", pre_l))
                and self.shared.free(grasping.with_arm("right", pre_r))
                and self.shared.free(grasping)
            ):
                continue
            robot = self.scene.robot
            robot.set_conf(grasping)
            left_tool = robot.tool_pose("left")
            carried = tuple(
                Attachment(
                    "left",
                    name,
                    multiply(invert(left_tool), state.object_poses[name]),
                    hands=("left", "right") if name == TRAY else (),
                )
                for name in (TRAY, *self._on_tray(state))
            )
            self.shared.load(state, (*state.held, *carried))
            if not self.shared.free(state.conf.with_arm("left", up_l).with_arm("right", up_r)):
                continue
            found += 1
            yield Candidate(
                {"tray_lift": found},
                TrayData((up_l, up_r), (pre_l, pre_r), (q_l, q_r), carried, lift_path),
                f"tray taken at its front rim ({len(carried) - 1} pieces on it)",
            )

    def _tray_set_downs(self, state: ManipulationState) -> Iterator[Candidate]:
        """Lowered straight down by the lift's height onto the table, then each hand rises off the rim."""
        carried = [h for h in state.held if h.arm == "left"]
        if not any(h.obj == TRAY for h in carried):
            return
        rng = np.random.default_rng(0)
        robot = self.scene.robot
        robot.set_conf(state.conf)
        down_path = self._two_hand_path(state.conf, -TRAY_LIFT, rng)
        if down_path is None:
            return
        downs = [down_path[-1][:7], down_path[-1][7:]]
        down_conf = state.conf.with_arm("left", downs[0]).with_arm("right", downs[1])
        robot.set_conf(down_conf)
        releases = []
        for arm, q_down in zip(("left", "right"), downs, strict=True):
            arm_base = self.shared.arm_base(state.conf.base, arm)
            lifted = grasps.raised(robot.tool_pose(arm), RELEASE_LIFT)
            q_release = self.shared.ik(arm_base, lifted, [q_down], rng)
            if q_release is None:
                return
            releases.append(q_release)
        robot.set_conf(down_conf)
        left_tool = robot.tool_pose("left")
        poses = {h.obj: multiply(left_tool, h.tool_to_object) for h in carried}
        yield Candidate(
            {"tray_down": state.conf.base},
            TrayDownData((downs[0], downs[1]), (releases[0], releases[1]), poses, down_path),
            "tray lowered onto the table",
        )

    def _refine_lift(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        data: TrayData = candidate.data
        label = str(action)
        conf = state.conf
        segments: list[Segment] = []
        self.shared.load(state)
        for k, arm in enumerate(("left", "right")):
            lower, upper = self.shared.arm_bounds(arm)
            planned = self.shared.plan_motion(
                SpaceKind.JOINTS, lower, upper, conf.arm(arm), data.pre[k], self.shared.arm_valid(conf, arm)
            )
            reach = planned.path
            if reach is None:
                return StepFailure(
                    f"lift-tray: no {arm} arm path to the tray ({planned.failure})",
                    segments=tuple(segments),
                )
            if not self._straight(conf, arm, data.pre[k], data.grasp[k]):
                return StepFailure(
                    f"lift-tray: the {arm} hand's approach is blocked", segments=tuple(segments)
                )
            segments += [
                Segment(index, label, "reach", arm, reach),
                Segment(
                    index,
                    label,
                    "approach",
                    arm,
                    (data.pre[k], data.grasp[k]),
                    attach=TRAY if arm == "right" else None,
                ),
            ]
            conf = conf.with_arm(arm, data.grasp[k])
        self.shared.load(state, (*state.held, *data.carried))
        both = (conf.part(BOTH), *(data.lift_path or ((*data.lift[0], *data.lift[1]),)))
        if not self._straight(conf, BOTH, *both):
            return StepFailure("lift-tray: the lift is blocked", segments=tuple(segments))
        segments.append(Segment(index, label, "lift", BOTH, both))
        end = ManipulationState(
            conf.with_part(BOTH, both[-1]),
            state.object_poses,
            (*state.held, *data.carried),
            {**state.bindings, **candidate.bindings},
        )
        return StepSuccess(tuple(segments), end)

    def _refine_set_down(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        data: TrayDownData = candidate.data
        label = str(action)
        conf = state.conf
        self.shared.load(state)
        lowered = (*data.down[0], *data.down[1])
        path = (conf.part(BOTH), *(data.down_path or (lowered,)))
        if not self._straight(conf, BOTH, *path):
            return StepFailure("set-tray-down: the lowering is blocked")
        segments = [Segment(index, label, "lower", BOTH, path, detach=TRAY)]
        conf = conf.with_part(BOTH, lowered)
        carried = {h.obj for h in state.held if h.arm == "left"}
        after = ManipulationState(
            conf,
            {**state.object_poses, **data.poses},
            tuple(h for h in state.held if h.obj not in carried),
            {**state.bindings, **candidate.bindings},
        )
        self.shared.load(after)
        for k, arm in enumerate(("left", "right")):
            if not self._straight(conf, arm, data.down[k], data.release[k]):
                return StepFailure(
                    f"set-tray-down: the {arm} hand cannot rise off the rim", segments=tuple(segments)
                )
            conf = conf.with_arm(arm, data.release[k])
            lower, upper = self.shared.arm_bounds(arm)
            planned = self.shared.plan_motion(
                SpaceKind.JOINTS,
                lower,
                upper,
                data.release[k],
                RobotConf.tucked(conf.base).arm(arm),
                self.shared.arm_valid(conf, arm),
            )
            tuck = planned.path
            if tuck is None:
                return StepFailure(
                    f"set-tray-down: no {arm} arm path back to the tucked pose ({planned.failure})",
                    segments=tuple(segments),
                )
            segments += [
                Segment(index, label, "release", arm, (data.down[k], data.release[k])),
                Segment(index, label, "tuck", arm, tuck),
            ]
            conf = conf.with_arm(arm, tuck[-1])
        return StepSuccess(
            tuple(segments), ManipulationState(conf, after.object_poses, after.held, after.bindings)
        )

    def _two_hand_path(
        self, conf: RobotConf, rise: float, rng: np.random.Generator
    ) -> tuple[tuple[float, ...], ...] | None:
        """Both hands (at `conf`) moved `rise` metres straight up (down when negative) together:
        the 14-joint waypoints, as few as keep the right hand within half the validator's
        GRIP_SLIP of where it holds the rim relative to the left all along the way (joint-space
        lines between IK answers curve the hands apart); None when no split does."""
        robot = self.scene.robot
        robot.set_conf(conf)
        tools = {arm: robot.tool_pose(arm) for arm in ("left", "right")}
        grip = multiply(invert(tools["left"]), tools["right"])[0]
        for pieces in TWO_HAND_SPLITS:
            path, previous = [], {arm: conf.arm(arm) for arm in ("left", "right")}
            for i in range(1, pieces + 1):
                for arm in ("left", "right"):
                    arm_base = self.shared.arm_base(conf.base, arm)
                    target = grasps.raised(tools[arm], rise * i / pieces)
                    q = self.shared.ik(arm_base, target, [previous[arm]], rng)
                    if q is None:
                        return None
                    previous[arm] = q
                path.append((*previous["left"], *previous["right"]))
            if self._keeps_grip(conf, (conf.part(BOTH), *path), grip):
                return tuple(path)
        return None

    def _keeps_grip(self, conf: RobotConf, path: Sequence[tuple[float, ...]], grip: Sequence[float]) -> bool:
        """Whether the right tool stays within GRIP_SLIP / 2 of `grip` (its position in the left
        tool's frame) along the joint-space lines of `path`."""
        robot = self.scene.robot
        for start, goal in zip(path, path[1:], strict=False):
            a, b = np.array(start), np.array(goal)
            for k in range(1, GRIP_SAMPLES + 1):
                robot.set_conf(conf.with_part(BOTH, tuple(a + (b - a) * k / GRIP_SAMPLES)))
                now = multiply(invert(robot.tool_pose("left")), robot.tool_pose("right"))[0]
                if math.dist(now, grip) > GRIP_SLIP / 2:
                    return False
        return True

    def _straight(self, conf: RobotConf, part: str, *path: tuple[float, ...]) -> bool:
        """Whether the joint-space lines through `path` are free for `part` at `conf`."""
        checker = self.scene.checker
        return (
            first_invalid(
                SpaceKind.JOINTS,
                path,
                lambda q: checker.is_free(conf.with_part(part, q)),
                self.settings.check_resolution,
            )
            is None
        )
