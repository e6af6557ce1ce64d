"""Pose generators and motion refinement of the pick-and-place actions (move, pick, putdown).

The cluttered table refines with it as it is; the drawer and the dinner layout extend it.

Each action is refined into segments that start and end with both arms tucked:
  move     base path in SE(2)                                  (OMPL)
  pick     tucked -> pregrasp (OMPL), pregrasp -> grasp (straight), attach,
           grasp -> raise (straight), raise -> tucked (OMPL)
  putdown  tucked -> above (OMPL), above -> place (straight), detach,
           place -> retreat (straight), retreat -> tucked (OMPL)
A planned segment is the straight line when it is free, for an arm then one of two two-leg
detours (`fold_first`), else OMPL's path; base poses far from everything are certified free
without pybullet (`world.planar_clearance`). Pose generators check only plan-independent
conditions (IK, no collision with the static scene and the object itself); collisions with other
movables are found by refinement and explained as `obstructs` / `pdobstructs` facts by planning
the same motion with the movables ignored.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import numpy as np

from tampbench.interface.refinement import Candidate, StepFailure, StepSuccess
from tampbench.manipulation.action_names import MOVE, PICK, PUTDOWN
from tampbench.manipulation.approaches import FAILED_CORRIDOR
from tampbench.manipulation.blocker_search import BlockerSearch
from tampbench.manipulation.failure_facts import grasp_obstructions, putdown_obstructions
from tampbench.manipulation.hand_room import HandRoom
from tampbench.manipulation.pose_references import (
    INIT_BASE,
    grasp_ref,
    placement_location,
    reference_subject,
)
from tampbench.manipulation.pose_samplers import PoseSamplers
from tampbench.manipulation.refinement_data import (
    Box,
    PickData,
    PickFacts,
    Point,
    PutdownData,
    PutdownFacts,
    RefinerCounters,
    RefinerSettings,
)
from tampbench.manipulation.scene_toolkit import centre_point, side_reach, table_bounds, table_top_box
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import Scene, resting_pose
from tampbench.motion.query import (
    MotionPlanner,
    Vector,
)
from tampbench.taskplan.pddl import Atom, GroundAction
from tampbench.world.base_footprint import BaseFootprint
from tampbench.world.collision import Attachment
from tampbench.world.reachable_floor import ReachableFloor
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import Pose


class PickPlaceRefiner(PoseSamplers, BlockerSearch):
    """The domain's `Refiner`: pose generators and motion refinement over one `Scene`.

    What differs between domains comes in as arguments (domains with actions of their own hold
    one and build on its public methods):
    `movables` the names of the scene's movable bodies (default: the instance's objects);
    `scene_parts` sets the scene's moving parts (a drawer) from a state and returns the poses of
    the bodies to place (default: the state's object poses); `initial_poses` and
    `initial_bindings` what the first state adds to the instance's objects and to `base_init`;
    `grasp_point` where the fingers close on an object (default: its centre); `reach_tool` the
    nominal grasp a base-pose generator checks (default: a side grasp facing the arm);
    `location_box` where an object's axis may be put down (default: the whole table top);
    `location_boxes` where a location reference of its own is drawn (goal regions), far from the
    base or not; `grasp_yaws` the approach directions (world frame) a side grasp of an object in a
    state may take (a box's faces; default: any, around the direction from the arm);
    `placement_yaws` the yaws (world frame) an object must stand at when put down at a location
    (a goal pose's, with the object's symmetries; empty or default: any); `resting_point` where an
    object's centre stands when put down at a location (default: on the one table);
    `grasp_setback` how far short of the grasp point the tool closes on an object from an approach
    (default: none: at the point); `grasp_pitch` how far down a side grasp of an object is tilted
    (default: none: horizontal); `place_reach` the nominal put-down a base-pose generator checks
    for an object (default: `reach_tool`'s); `spare_boxes` where else an object may be put down
    out of the way when `location_box` has no room (other surfaces; default: nowhere);
    `sideways_bases` whether half the base poses drawn turn the arm's side toward what it reaches
    (the arm then reaches about 0.2 m deeper over a table; default: every base faces it);
    `placement_check` whether an object put down at a location at (x, y, yaw) is where it may stand
    (a footprint within its place; default: any); `approach_surface` the surface (a centre and a
    size) over whose edges the hand comes at a point (default: the instance's table);
    `generator_ignore` what a grasp's pose generator may ignore (default: every other movable);
    `pick_facts` what a failed pick teaches (default: `(obstructs b gp_o)` for each movable b in
    its way); `goal_objects` the objects the goal names (default: the instance's `target`), whose own
    removal no other pick can serve; `fixed_locations` location references bound from the start
    and never drawn again (goal places); `reserved` points of the table that put-downs elsewhere keep
    clear of (goal places still to be filled); `base_bounds` where the base may go (default: the
    table with BASE_MARGIN around it); `base_redraws` how many draws a base-pose proposal makes
    until one lies within those bounds (a narrow region such as an aisle wants many; they cost
    arithmetic only); `putdown_facts` what a failed put-down teaches, from its state, the movables
    in its way and its location (default: `(pdobstructs b loc)` for each); `grasp_unfit` whether an
    object, as held, would meet fixed bodies when put down at a fixed location (the model then
    has `grasp-unfit`; default: never said).
    """

    def __init__(
        self,
        scene: Scene,
        motion_planner: MotionPlanner,
        settings: RefinerSettings,
        deadline: float,
        *,
        goal_objects: frozenset[str] | None = None,
        fixed_locations: Mapping[str, tuple[float, float]] | None = None,
        reserved: Sequence[tuple[float, float]] = (),
        base_bounds: tuple[Vector, Vector] | None = None,
        base_redraws: int = 1,
        putdown_facts: PutdownFacts | None = None,
        movables: frozenset[str] | None = None,
        scene_parts: Callable[[ManipulationState], Mapping[str, Pose]] | None = None,
        initial_poses: Mapping[str, Pose] | None = None,
        initial_bindings: Mapping[str, Any] | None = None,
        grasp_point: Callable[[ManipulationState, str], Point] | None = None,
        reach_tool: Callable[[Point, float, str | None, ManipulationState], Pose] | None = None,
        location_box: Callable[[str], Box] | None = None,
        generator_ignore: Callable[[str], frozenset[str]] | None = None,
        pick_facts: PickFacts | None = None,
        location_boxes: Mapping[str, Box] | None = None,
        grasp_yaws: Callable[[ManipulationState, str], Sequence[float]] | None = None,
        placement_yaws: Callable[[str, str], Sequence[float]] | None = None,
        resting_point: Callable[[str, tuple[float, float]], Point] | None = None,
        grasp_setback: Callable[[ManipulationState, str, float], float] | None = None,
        grasp_pitch: Callable[[ManipulationState, str], float] | None = None,
        place_reach: Callable[[Point, float, str, ManipulationState], Pose] | None = None,
        spare_boxes: Callable[[str], Sequence[Box]] | None = None,
        sideways_bases: bool = False,
        placement_check: Callable[[str, str, float, float, float], bool] | None = None,
        approach_surface: Callable[[tuple[float, float]], Any] | None = None,
        grasp_unfit: Callable[[ManipulationState, Attachment, str], bool] | None = None,
    ) -> None:
        self.scene = scene
        self.planner = motion_planner
        self.settings = settings
        self.deadline = deadline
        self.counters = RefinerCounters()
        instance = scene.instance
        self.movables = frozenset(o.name for o in instance.objects) if movables is None else movables
        self.base_lower, self.base_upper = (
            table_bounds(instance.table, instance.robot_start) if base_bounds is None else base_bounds
        )
        self.scene_parts = scene_parts or (lambda state: state.object_poses)
        self.initial_poses = dict(initial_poses or {})
        self.initial_bindings = {INIT_BASE: tuple(instance.robot_start), **(initial_bindings or {})}
        self.grasp_point = grasp_point or centre_point
        self.reach_tool = reach_tool or side_reach
        self.location_box = location_box or (lambda obj: table_top_box(instance.table, instance.obj(obj)))
        self.location_boxes = dict(location_boxes or {})
        self.grasp_yaws = grasp_yaws
        self.placement_yaws = placement_yaws
        self.grasp_setback = grasp_setback
        self.grasp_pitch = grasp_pitch
        self.place_reach = place_reach
        self.spare_boxes = spare_boxes
        self.sideways_bases = sideways_bases
        self.placement_check = placement_check
        self.approach_surface = approach_surface or (lambda point: getattr(instance, "table", None))
        self.resting_point = resting_point or (
            lambda obj, xy: resting_pose(instance.table, instance.obj(obj), *xy)[0]
        )
        self.generator_ignore = generator_ignore or (lambda obj: self.movables - {obj})
        self.pick_facts = pick_facts or grasp_obstructions
        target = getattr(scene.instance, "target", None)
        self.goal_objects = (
            frozenset(() if target is None else (target,)) if goal_objects is None else goal_objects
        )
        self.fixed_locations = dict(fixed_locations or {})
        self.reserved = tuple(reserved)
        self.base_redraws = base_redraws
        self.putdown_facts = putdown_facts or putdown_obstructions
        self.grasp_unfit = grasp_unfit
        moving = set(self.scene_parts(self.initial_state())) | set(scene.checker.articulated)
        self.base_footprint = BaseFootprint(scene.world, scene.robot.geometry, skip=moving)
        self.hand_room = HandRoom(self.base_footprint.prisms)
        self.reachable_floor = ReachableFloor(
            self.base_footprint.prisms,
            scene.robot.geometry,
            instance.robot_start,
            self.base_lower,
            self.base_upper,
        )

    def initial_state(self) -> ManipulationState:
        start = tuple(self.scene.instance.robot_start)
        return ManipulationState(
            conf=RobotConf.tucked(start),  # type: ignore[arg-type]
            object_poses={**self.scene.initial_object_poses(), **self.initial_poses},
            bindings={**self.initial_bindings, **self.fixed_locations},
        )

    def candidates(
        self, plan: Sequence[GroundAction], index: int, state: ManipulationState, seed: int
    ) -> Iterator[Candidate]:
        action = plan[index]
        rng = np.random.default_rng(seed)
        self.load(state)
        later = self._free_later(plan[index + 1 :], state)
        if action.name == MOVE:
            return self._move_candidates(plan, index, state, rng, later)
        if action.name == PICK:
            return self._pick_candidates(action, state, rng, later)
        if action.name == PUTDOWN:
            return self._putdown_candidates(action, state, rng)
        raise ValueError(f"no pose generator for action `{action.name}`")

    def _move_candidates(
        self,
        plan: Sequence[GroundAction],
        index: int,
        state: ManipulationState,
        rng: np.random.Generator,
        later: frozenset[str] = frozenset(),
    ) -> Iterator[Candidate]:
        """Base poses for the move's target reference, sampled by what the reference means;
        `later`: the objects the rest of the plan removes anyway (see `_free_later`)."""
        target_ref = plan[index].args[1]
        obj, placing = reference_subject(target_ref)
        user = next(
            (a for a in plan[index + 1 :] if a.name in (PICK, PUTDOWN) and a.args[2] == target_ref),
            None,
        )
        bound = state.bindings.get(target_ref)
        # a grasp base serves the object where it stood when drawn, a put-down base the hand and
        # grasp that held it then (the same place may be reached again with another arm or grasp)
        fresh = state.bindings.get(f"_for_{target_ref}") == (
            state.object_poses.get(obj) if obj is not None else state.held_object(placing)
        )
        loc = placement_location(target_ref)
        if (
            placing is not None
            and loc in state.bindings
            and self._bound_location(state, placing, loc) is None
        ):
            fresh = False  # put down at `loc` before and moved again: that spot did not serve, nor its base
        # a grasp base was sampled for one arm's reach: another arm's pick samples its own
        same_arm = user is None or state.bindings.get(f"_arm_{target_ref}", user.args[1]) == user.args[1]
        if bound is not None and fresh and same_arm:
            yield Candidate({target_ref: bound}, tuple(bound), f"{target_ref} (bound)")
            return
        if obj is None and placing is None:
            return  # base_init is always bound
        if obj is not None and (obj not in state.object_poses or any(h.obj == obj for h in state.held)):
            return  # a base pose for grasping an object that is in a hand means nothing
        keep_clear = self._pending_approaches(plan[index + 1 :], state)
        avoid = self._pending_objects(plan[index + 1 :], state) if placing is not None else ()
        samples = self._base_samples(state, obj, placing, target_ref, user, rng, keep_clear, later, avoid)
        yield from self.ranked(samples)

    def _free_later(self, rest: Sequence[GroundAction], state: ManipulationState) -> frozenset[str]:
        """Objects the rest of the plan picks up that may stand in a pose's way at no new cost: not
        the goal's object, and none whose own pick has failed already (the plan may pick those
        late because they wait for this one: in their way, this pose would make a cycle)."""
        return frozenset(
            a.args[0]
            for a in rest
            if a.name == PICK
            and a.args[0] not in self.goal_objects
            and state.failed(grasp_ref(a.args[0])) is None
        )

    def _pending_approaches(
        self, rest: Sequence[GroundAction], state: ManipulationState
    ) -> tuple[tuple[tuple[float, float], tuple[float, float]], ...]:
        """The approaches of the picks still to come whose base pose is already chosen (segments
        from the object's axis to the picking arm's base) or whose failed grasp the plan is
        clearing the way for (35 cm back along its approach): a put-down should not land there."""
        corridors = []
        for action in rest:
            if action.name == PUTDOWN:
                corridors.extend(self._pending_putdown(action, state))
            if action.name != PICK:
                continue
            obj, arm, base_ref = action.args[:3]
            base = state.bindings.get(base_ref)
            pose = state.object_poses.get(obj)
            failed = self._failed_approach(state, obj)
            if failed is not None and pose is not None:  # the grasp the plan is clearing the way for
                x, y = pose[0][0], pose[0][1]
                back = (x - FAILED_CORRIDOR * math.cos(failed[0]), y - FAILED_CORRIDOR * math.sin(failed[0]))
                corridors.append(((x, y), back))
            if base is None or pose is None or state.bindings.get(f"_for_{base_ref}") != pose:
                continue
            corridors.append(self._corridor((pose[0][0], pose[0][1]), base, arm))
        return tuple(corridors)

    def _corridor(
        self, point: tuple[float, float], base: Any, arm: str
    ) -> tuple[tuple[float, float], tuple[float, float]]:
        """The segment from `point` to the base of `arm` with the robot at `base`."""
        arm_xy = self.arm_base(tuple(base), arm)[0]
        return (point, (arm_xy[0], arm_xy[1]))

    def _pending_putdown(
        self, action: GroundAction, state: ManipulationState
    ) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        """The approach of a put-down still to come whose place and base pose are already chosen
        (the segment from the place to the arm's base), as its generators will offer them again."""
        obj, arm, base_ref = action.args[:3]
        loc = placement_location(base_ref)
        base = state.bindings.get(base_ref)
        xy = None if loc is None else self._bound_location(state, obj, loc)
        if base is None or xy is None:
            return []
        return [self._corridor((float(xy[0]), float(xy[1])), base, arm)]

    def _pending_objects(
        self, rest: Sequence[GroundAction], state: ManipulationState
    ) -> tuple[tuple[float, float], ...]:
        """Where the objects that the rest of the plan picks, and the goal's object, stand now, and
        the fixed places (goal poses) the rest of the plan puts objects down at."""
        names = {a.args[0] for a in rest if a.name == PICK} | self.goal_objects
        held = {h.obj for h in state.held}
        standing = [
            (pose[0][0], pose[0][1])
            for name, pose in sorted(state.object_poses.items())
            if name in names and name not in held
        ]
        places = [a.args[3] for a in rest if a.name == PUTDOWN and a.args[3] in self.fixed_locations]
        return tuple(standing) + tuple(dict.fromkeys(self.fixed_locations[loc] for loc in places))

    def _pick_candidates(
        self,
        action: GroundAction,
        state: ManipulationState,
        rng: np.random.Generator,
        later: frozenset[str] = frozenset(),
    ) -> Iterator[Candidate]:
        """Grasps of the pick's object; `later`: the objects the plan picks after this step."""
        obj, arm, _, grasp_ref = action.args[:4]
        if state.holding(arm) is not None or obj not in state.object_poses:
            return
        again = self._failed_grasp(state, obj, arm, grasp_ref, rng)
        if again is not None:
            yield again
        yield from self.ranked(self._grasp_samples(state, obj, arm, grasp_ref, rng, later))

    def _putdown_candidates(
        self, action: GroundAction, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        obj, arm, _, loc = action.args
        held = state.holding(arm)
        location = state.bindings.get(loc)
        if held is None or held.obj != obj or location is None:
            return
        yield from self.ranked(self._placement_samples(state, obj, arm, held, loc, location, rng))

    def explain_empty(
        self, plan: Sequence[GroundAction], index: int, state: ManipulationState
    ) -> tuple[list[Atom], str] | None:
        """Why the base-pose generator of a put-down at a fixed location gave nothing, where
        `grasp_unfit` says the object as held does not fit there: `(grasp-unfit o l)`."""
        action = plan[index]
        if action.name != MOVE or self.grasp_unfit is None:
            return None
        _, placing = reference_subject(action.args[1])
        loc = placement_location(action.args[1])
        held = state.held_object(placing)
        if held is None or loc not in self.fixed_locations or not self.grasp_unfit(state, held, loc):
            return None
        why = f"no base to put {held.obj} down at {loc}: held so, the hand meets fixed bodies there"
        return [("grasp-unfit", held.obj, loc)], why

    def refine(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        if action.name == MOVE:
            return self.refine_move(action, candidate, state, index)
        if action.name == PICK:
            return self.refine_pick(action, candidate, state, index)
        return self._refine_putdown(action, candidate, state, index)

    def refine_pick(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        obj = action.args[0]
        data: PickData = candidate.data
        held = Attachment(data.arm, obj, data.tool_to_object)
        tucked = state.conf.arm(data.arm)

        def explain() -> list[Atom]:
            blockers = self._pick_blockers(state, data, held, tucked)
            return self.pick_facts(action, blockers - {obj}, state, data)

        return self.pick_motion(str(action), index, obj, data, state, candidate.bindings, explain)

    def _refine_putdown(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        obj, arm, _, loc = action.args
        data: PutdownData = candidate.data
        after = self.after_putdown(state, obj, data, candidate.bindings)
        tucked = state.conf.arm(arm)

        def explain() -> list[Atom]:
            blockers = self._putdown_blockers(state, after, data, tucked)
            return self.putdown_facts(state, blockers - {obj}, loc)

        what = f"putdown {obj} at {loc}"
        return self.putdown_motion(str(action), index, what, obj, data, state, after, explain)
