"""The refiner's motions: a planned segment (the straight line, a two-leg detour, else OMPL,
re-checked at the validation resolution), the base's move, and the arm's way out and back of a
pick and of a put-down (one manoeuvre: tucked -> first key pose planned, two straight legs with
the hand taking or letting go between them, planned back to tucked)."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from tampbench.interface.refinement import Candidate, StepFailure, StepSuccess
from tampbench.interface.trajectory import BASE, Segment
from tampbench.manipulation.base_way_out import is_tight, way_out
from tampbench.manipulation.refinement_data import PickData, PutdownData
from tampbench.manipulation.scene_toolkit import SceneToolkit
from tampbench.manipulation.state import ManipulationState
from tampbench.motion.query import (
    MotionQuery,
    MotionStatus,
    SpaceKind,
    Vector,
    first_invalid,
)
from tampbench.taskplan.pddl import Atom, GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.planar_clearance import PlanarClearance
from tampbench.world.robot import ArmConf, RobotConf


@dataclass(frozen=True)
class PlannedMotion:
    """A planned segment's path, or None and why there is none (out of time, the planner's
    status, or a path that failed the fine re-check)."""

    path: tuple[Vector, ...] | None
    failure: str = ""


@dataclass(frozen=True)
class Manoeuvre:
    """The words of one kind of arm manoeuvre (a pick, a put-down): its key poses, its straight
    legs, where its planned legs go, its segments' names, and whether the hand takes the object."""

    key_poses: tuple[str, str]
    straight: tuple[str, str]
    out_to: str
    back_to: str
    segments: tuple[str, str, str, str]
    takes: bool


PICK = Manoeuvre(
    ("pregrasp", "grasp"),
    ("approach", "lift"),
    "the pregrasp pose",
    "the tucked pose with the object",
    ("reach", "approach", "lift", "retract"),
    takes=True,
)
PUTDOWN = Manoeuvre(
    ("above", "place"),
    ("descent", "retreat"),
    "above the location",
    "the tucked pose",
    ("carry", "descend", "retreat", "tuck"),
    takes=False,
)

# the failures of a planned segment after which a base path is tried by straight ways out of its ends
RETRIED_BY_WAYS_OUT = (MotionStatus.FAILED.value, "path failed the fine re-check")

# which of a Panda arm's seven joints fold it (shoulder, elbow, wrist pitch) rather than turn it
FOLD_JOINTS_OF = (False, True, False, True, False, True, False)


class Motions(SceneToolkit):
    """Planned segments and the motions of move, pick and put-down."""

    def plan_motion(
        self,
        kind: SpaceKind,
        lower: Vector,
        upper: Vector,
        start: Vector,
        goal: Vector,
        valid: Callable[[Vector], bool],
    ) -> PlannedMotion:
        """A path from `start` to `goal` whose every state `valid` accepts at the validation's
        resolution, or why there is none."""
        check = self.settings.check_resolution
        if first_invalid(kind, (start, goal), valid, check) is None:
            return PlannedMotion((start, goal))  # the straight line is free: no planner call needed
        if kind is SpaceKind.JOINTS:
            for via in fold_first(start, goal):
                if first_invalid(kind, (start, via, goal), valid, check) is None:
                    return PlannedMotion(
                        (start, via, goal)
                    )  # turn folded, then reach out (or fold, then turn)
        # a path that fails the re-check at the validation resolution is no path: plan once more,
        # checking edges as finely as the re-check does
        for resolution in (self.settings.resolution, check / 2):
            remaining = self.deadline - time.perf_counter()
            if remaining <= 0:
                return PlannedMotion(None, "out of time")
            query = MotionQuery(kind, lower, upper, start, goal, valid, resolution)
            self.counters.motion_planner_calls += 1
            result = self.planner.plan(query, min(self.settings.motion_time_s, remaining))
            self.counters.motion_time_s += result.time_s
            if result.status is not MotionStatus.SOLVED or result.path is None:
                return PlannedMotion(None, result.status.value)
            if first_invalid(kind, result.path, valid, check) is None:
                return PlannedMotion(result.path)
        return PlannedMotion(None, "path failed the fine re-check")

    def refine_move(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        self.load(state)
        goal = tuple(candidate.data)
        conf = state.conf
        clearance = PlanarClearance(self.scene.checker, conf)
        planned = self.plan_motion(
            SpaceKind.SE2, self.base_lower, self.base_upper, conf.base, goal, clearance.is_free
        )
        if planned.path is None and planned.failure in RETRIED_BY_WAYS_OUT:
            planned = self.drive_by_ways_out(conf.base, goal, clearance.is_free) or planned
        if planned.path is None:
            return StepFailure(f"no base path to {candidate.description} ({planned.failure})")
        segment = Segment(index, str(action), "drive", BASE, planned.path)
        end = ManipulationState(
            conf=conf.with_base(goal),
            object_poses=state.object_poses,  # type: ignore[arg-type]
            held=state.held,
            bindings={**state.bindings, **candidate.bindings},
        )
        return StepSuccess((segment,), end)

    def drive_by_ways_out(
        self, start: Vector, goal: Vector, valid: Callable[[Vector], bool]
    ) -> PlannedMotion | None:
        """A base path that drives straight out of a tight start and into a tight goal
        (`base_way_out`), planned between the legs' ends; None where neither end is tight with a
        way out, or the planner finds no path between them either."""
        check = self.settings.check_resolution
        out_of_start, out_of_goal = (
            (way_out(pose, valid, check, self.base_lower, self.base_upper) or (pose,))
            if is_tight(pose, valid)
            else (pose,)
            for pose in (start, goal)
        )
        if len(out_of_start) == len(out_of_goal) == 1:
            return None
        middle = self.plan_motion(
            SpaceKind.SE2, self.base_lower, self.base_upper, out_of_start[-1], out_of_goal[-1], valid
        )
        if middle.path is None:
            return None
        return PlannedMotion((*out_of_start[:-1], *middle.path, *reversed(out_of_goal[:-1])))

    def pick_motion(
        self,
        label: str,
        index: int,
        obj: str,
        data: PickData,
        state: ManipulationState,
        bindings: Mapping[str, object],
        explain: Callable[[], list[Atom]],
    ) -> StepSuccess | StepFailure:
        """tucked -> pregrasp (planned), -> grasp (straight), take `obj`, -> raise (straight), -> tucked."""
        held = Attachment(data.arm, obj, data.tool_to_object)
        end = ManipulationState(
            conf=state.conf,
            object_poses=state.object_poses,
            held=(*state.held, held),
            bindings={**state.bindings, **bindings},
        )
        return self.manoeuvre(
            PICK,
            label,
            index,
            data.arm,
            data.leg_paths(),
            state,
            lambda: self.load(state, (*state.held, held)),
            end,
            obj,
            lambda message: StepFailure(f"pick {obj}: {message}", explain),
        )

    def putdown_motion(
        self,
        label: str,
        index: int,
        what: str,
        obj: str,
        data: PutdownData,
        state: ManipulationState,
        after: ManipulationState,
        explain: Callable[[], list[Atom]],
    ) -> StepSuccess | StepFailure:
        """tucked -> above (planned), -> place (straight), let go, -> retreat (straight), -> tucked."""
        return self.manoeuvre(
            PUTDOWN,
            label,
            index,
            data.arm,
            data.leg_paths(),
            state,
            lambda: self.load(after),
            after,
            obj,
            lambda message: StepFailure(f"{what}: {message}", explain),
        )

    def manoeuvre(
        self,
        kind: Manoeuvre,
        label: str,
        index: int,
        arm: str,
        legs: tuple[Sequence[ArmConf], Sequence[ArmConf]],
        state: ManipulationState,
        load_after: Callable[[], None],
        end: ManipulationState,
        obj: str,
        fail: Callable[[str], StepFailure],
    ) -> StepSuccess | StepFailure:
        """The arm's way out and back: tucked -> the first leg's start (planned) -> along the first
        leg (straight) -> the hand takes or lets go of `obj` (the scene as `load_after` sets it) ->
        along the second leg (straight) -> tucked (planned). The cheap checks come first (both key
        poses, both straight legs), the planner calls last."""
        lower, upper = self.arm_bounds(arm)
        conf = state.conf
        res = self.settings.check_resolution
        tucked = conf.arm(arm)
        into, out_of = tuple(legs[0]), tuple(legs[1])
        first, second, third = into[0], into[-1], out_of[-1]
        poses = (first, second, third)
        names = (*kind.key_poses, kind.key_poses[1])

        def failed(message: str, at: int, after: ManipulationState = state) -> StepFailure:
            return at_pose(fail(message), conf.with_arm(arm, poses[at]), names[at], after)

        self.load(state)
        free_before = self.arm_valid(conf, arm)
        for at, (name, q) in enumerate(zip(kind.key_poses, (first, second), strict=True)):
            if not free_before(q):
                failure = failed(f"{name} pose in collision", at)
                failure.depends_on = self.decided_by(conf.with_arm(arm, q), state, obj)
                return failure
        if first_invalid(SpaceKind.JOINTS, into, free_before, res) is not None:
            return failed(f"{kind.straight[0]} blocked", 1)
        load_after()
        free_after = self.arm_valid(conf, arm)
        if first_invalid(SpaceKind.JOINTS, out_of, free_after, res) is not None:
            return failed(f"{kind.straight[1]} blocked", 2, end)
        self.load(state)
        out = self.plan_motion(SpaceKind.JOINTS, lower, upper, tucked, first, free_before)
        if out.path is None:
            return failed(f"no arm path to {kind.out_to} ({out.failure})", 0)
        load_after()
        back = self.plan_motion(SpaceKind.JOINTS, lower, upper, third, tucked, free_after)
        if back.path is None:
            return failed(f"no arm path back to {kind.back_to} ({back.failure})", 2, end)
        takes = {"attach": obj} if kind.takes else {"detach": obj}
        segments = (
            Segment(index, label, kind.segments[0], arm, out.path),
            Segment(index, label, kind.segments[1], arm, into, **takes),
            Segment(index, label, kind.segments[2], arm, out_of),
            Segment(index, label, kind.segments[3], arm, back.path),
        )
        return StepSuccess(segments, end)

    def decided_by(self, conf: RobotConf, state: ManipulationState, obj: str) -> frozenset[str] | None:
        """The objects a pose in collision at `conf` (scene as in `state`) depends on: `obj` and the
        movables resting in the way; None when a held object is in the way (it depends on what the
        hands hold)."""
        hits = self.scene.checker.colliding(conf, stop_at_first=False)
        if hits & {h.obj for h in state.held} - {obj}:
            return None
        return frozenset(hits & self.movables) | {obj}

    @staticmethod
    def after_putdown(
        state: ManipulationState, obj: str, data: PutdownData, bindings: Mapping[str, object]
    ) -> ManipulationState:
        return ManipulationState(
            conf=state.conf,
            object_poses={**state.object_poses, obj: data.object_pose},
            held=tuple(h for h in state.held if h.arm != data.arm),
            bindings={**state.bindings, **bindings},
        )


def at_pose(failure: StepFailure, conf: RobotConf, pose: str, state: ManipulationState) -> StepFailure:
    """`failure` with where it happened (`geometry` in the trace): the robot at its `pose` (a key pose's
    name: the pose that collided, or the end of the leg or the goal of the path that failed) and the
    objects that stood on the table then."""
    held = {h.obj for h in state.held}
    failure.geometry = {
        "pose": pose,
        "robot": [round(v, 5) for v in conf.as_list()],
        "objects": {
            name: [round(v, 5) for v in (*position, *quaternion)]
            for name, (position, quaternion) in sorted(state.object_poses.items())
            if name not in held
        },
        "held": [
            {
                "arm": h.arm,
                "object": h.obj,
                "in_tool": [round(v, 5) for v in (*h.tool_to_object[0], *h.tool_to_object[1])],
            }
            for h in state.held
        ],
    }
    return failure


def fold_first(start: Vector, goal: Vector) -> tuple[Vector, ...]:
    """Two-leg detours between arm configurations, tried before a planner call: via the
    configuration with one end's fold (shoulder, elbow and wrist pitch: how far and how low the
    arm reaches) and the other end's turn (the other joints). From the tucked arm that is "turn
    while folded, then unfold", towards it "fold, then turn": the hand stays high while it turns."""
    if len(start) != len(FOLD_JOINTS_OF) or start == goal:
        return ()

    def mix(fold: Vector, turn: Vector) -> Vector:
        return tuple(f if folding else t for f, t, folding in zip(fold, turn, FOLD_JOINTS_OF, strict=True))

    return (mix(start, goal), mix(goal, start))
