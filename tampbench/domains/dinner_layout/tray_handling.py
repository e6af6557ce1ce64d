"""The dinner layout's tray: lifting it with both hands, carrying it with the pieces on it, and
setting it down (the pose generators and motions of `lift-tray` and `set-tray-down`)."""

from __future__ import annotations

import time
from collections.abc import Iterator

import numpy as np

from tampbench.domains.dinner_layout.refiner_data import RELEASE_LIFT, TRAY_LIFT, TrayData, TrayDownData
from tampbench.domains.dinner_layout.scene import (
    TRAY,
    DinnerScene,
    tray_handles,
)
from tampbench.domains.dinner_layout.spec import DinnerInstance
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
        tray = next((h for h in state.held if h.obj == TRAY), None)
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
                up = self.shared.ik(arm_base, grasps.raised(tool, TRAY_LIFT), [q], rng)
                if pre is None or up is None:
                    break
                confs.append((pre, q, up))
            if len(confs) < 2:
                continue
            (pre_l, q_l, up_l), (pre_r, q_r, up_r) = confs
            self.shared.load(state)
            grasping = state.conf.with_arm("left", q_l).with_arm("right", q_r)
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
                TrayData((up_l, up_r), (pre_l, pre_r), (q_l, q_r), carried),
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
        downs, releases = [], []
        for arm in ("left", "right"):
            arm_base = self.shared.arm_base(state.conf.base, arm)
            tool = robot.tool_pose(arm)
            lowered = grasps.raised(tool, -TRAY_LIFT)
            q_down = self.shared.ik(arm_base, lowered, [state.conf.arm(arm)], rng)
            if q_down is None:
                return
            q_release = self.shared.ik(arm_base, grasps.raised(lowered, RELEASE_LIFT), [q_down], rng)
            if q_release is None:
                return
            downs.append(q_down)
            releases.append(q_release)
        down_conf = state.conf.with_arm("left", downs[0]).with_arm("right", downs[1])
        robot.set_conf(down_conf)
        left_tool = robot.tool_pose("left")
        poses = {h.obj: multiply(left_tool, h.tool_to_object) for h in carried}
        yield Candidate(
            {"tray_down": state.conf.base},
            TrayDownData((downs[0], downs[1]), (releases[0], releases[1]), poses),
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
        both = (conf.part(BOTH), (*data.lift[0], *data.lift[1]))
        if not self._straight(conf, BOTH, *both):
            return StepFailure("lift-tray: the lift is blocked", segments=tuple(segments))
        segments.append(Segment(index, label, "lift", BOTH, both))
        end = ManipulationState(
            conf.with_part(BOTH, both[1]),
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
        if not self._straight(conf, BOTH, conf.part(BOTH), lowered):
            return StepFailure("set-tray-down: the lowering is blocked")
        segments = [Segment(index, label, "lower", BOTH, (conf.part(BOTH), lowered), detach=TRAY)]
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

    def _straight(
        self, conf: RobotConf, part: str, start: tuple[float, ...], goal: tuple[float, ...]
    ) -> bool:
        checker = self.scene.checker
        return (
            first_invalid(
                SpaceKind.JOINTS,
                (start, goal),
                lambda q: checker.is_free(conf.with_part(part, q)),
                self.settings.check_resolution,
            )
            is None
        )
