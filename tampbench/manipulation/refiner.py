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
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tampbench.interface.refinement import Candidate, StepFailure, StepSuccess
from tampbench.interface.trajectory import BASE, Segment
from tampbench.manipulation import grasps
from tampbench.manipulation.failure_facts import grasp_obstructions, putdown_obstructions
from tampbench.manipulation.pose_references import (
    INIT_BASE,
    grasp_ref,
    placement_location,
    reference_subject,
)
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import BASE_HALF_LENGTH, BASE_MARGIN, Scene, resting_pose
from tampbench.motion.query import (
    CHECK_RESOLUTION,
    MotionPlanner,
    MotionQuery,
    MotionStatus,
    SpaceKind,
    Vector,
    first_invalid,
    interpolate,
)
from tampbench.taskplan.pddl import Atom, GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.planar_clearance import PlanarClearance
from tampbench.world.robot import ArmConf, RobotConf
from tampbench.world.transforms import Pose, invert, multiply, planar_pose, yaw_quat

APPROACH_HALF_WIDTH = 0.09  # metres either side of a pending approach that put-downs keep clear
BASE_CHUNK = 30  # raw base-pose draws whose nominal grasps are solved in one IK batch
FAILED_CORRIDOR = 0.35  # metres behind an object, along its failed grasp's approach, kept clear
BEHIND = (0.12, 0.32)  # metres behind a side grasp where wrist and forearm pass low over the table
# which of a Panda arm's seven joints fold it (shoulder, elbow, wrist pitch) rather than turn it
FOLD_JOINTS_OF = (False, True, False, True, False, True, False)
# metres between a put-down location and an object still to be picked (or the goal's) that a put-down
# keeps when it can: the hand (20 cm wide) comes at those from a side not yet known
PENDING_CLEARANCE = 0.40

# IK seeds that reach forward at table height (the arm's own frame); random seeds follow them.
# IK seeds for grasps from above (the arm's own frame): Panda's "ready" pose and a longer reach
TOP_SEEDS: tuple[ArmConf, ...] = (
    (0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785),
    (0.0, 0.3, 0.0, -1.8, 0.0, 2.1, 0.785),
)
REACH_SEEDS: tuple[ArmConf, ...] = (
    (0.0, 0.4, 0.0, -1.9, 0.0, 2.3, 0.785),
    (0.0, -0.2, 0.0, -2.4, 0.0, 2.2, 0.785),
    (0.5, 0.4, 0.0, -1.9, 0.0, 2.3, 0.785),
    (-0.5, 0.4, 0.0, -1.9, 0.0, 2.3, 0.785),
    (0.0, 0.6, 0.0, -1.2, 0.0, 1.8, 0.785),
)


@dataclass(frozen=True)
class RefinerSettings:
    samples_per_reference: int = 4  # candidates a pose generator yields before it is exhausted
    raw_samples: int = 40  # raw samples it may draw to find them
    base_samples: int = 150  # raw base poses a base-pose generator may draw (most collide: cheap)
    motion_time_s: float = 1.0  # time limit of one motion-planner call
    resolution: float = 0.01  # step (rad or m) between states the motion planner checks
    check_resolution: float = CHECK_RESOLUTION  # step at which every accepted path is re-checked
    base_radius: tuple[float, float] = (0.30, 0.70)  # arm-base distance from the object
    putdown_radius: float = 0.9  # put-down locations lie within this distance of the robot
    putdown_clearance: float = 0.05  # free gap between a put-down location and other objects
    approach_spread: float = 0.8  # radians either side of the arm-to-object direction
    # "fewest-collisions": draw `pool_factor` x samples_per_reference candidates and yield them in
    # order of how many movables their key poses touch; "random": yield them as drawn.
    candidate_order: str = "fewest-collisions"
    pool_factor: int = 3

    @staticmethod
    def from_interface(interface: Any, motion_time_s: float) -> RefinerSettings:
        """The pose generators' settings of a run config's `interface:` section (`InterfaceSettings`)."""
        return RefinerSettings(
            samples_per_reference=interface.samples_per_reference,
            candidate_order=interface.candidate_order,
            motion_time_s=motion_time_s,
        )


def refiner_settings(interface: Any, motion_time_s: float) -> RefinerSettings:
    """The pick-and-place domains' `DomainSpec.refiner_settings`."""
    return RefinerSettings.from_interface(interface, motion_time_s)


@dataclass(frozen=True)
class PickData:
    arm: str
    q_pre: ArmConf
    q_grasp: ArmConf
    q_raise: ArmConf
    tool_to_object: Pose


@dataclass(frozen=True)
class PutdownData:
    arm: str
    q_above: ArmConf
    q_place: ArmConf
    q_retreat: ArmConf
    object_pose: Pose


@dataclass
class RefinerCounters:
    motion_planner_calls: int = 0
    motion_time_s: float = 0.0


PutdownFacts = Callable[[ManipulationState, set[str], str], list[Atom]]
PickFacts = Callable[[GroundAction, set[str], ManipulationState, "PickData"], list[Atom]]
Point = tuple[float, float, float]
Box = tuple[float, float, float, float]


class PickPlaceRefiner:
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
    `generator_ignore` what a grasp's pose generator may ignore (default: every other movable);
    `pick_facts` what a failed pick teaches (default: `(obstructs b gp_o)` for each movable b in
    its way); `goal_objects` the objects the goal names (default: the instance's `target`), whose own
    removal no other pick can serve; `fixed_locations` location references bound from the start
    and never drawn again (goal places); `reserved` points of the table that put-downs elsewhere keep
    clear of (goal places still to be filled); `base_bounds` where the base may go (default: the
    table with BASE_MARGIN around it); `base_redraws` how many draws a base-pose proposal makes
    until one lies within those bounds (a narrow region such as an aisle wants many; they cost
    arithmetic only); `putdown_facts` what a failed put-down teaches, from its state, the movables
    in its way and its location (default: `(pdobstructs b loc)` for each).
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
    ) -> None:
        self.scene = scene
        self.planner = motion_planner
        self.settings = settings
        self.deadline = deadline
        self.counters = RefinerCounters()
        self.last_motion_failure = ""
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

    # state of the pybullet scene -----------------------------------------------------------
    def initial_state(self) -> ManipulationState:
        start = tuple(self.scene.instance.robot_start)
        return ManipulationState(
            conf=RobotConf.tucked(start),  # type: ignore[arg-type]
            object_poses={**self.scene.initial_object_poses(), **self.initial_poses},
            bindings={**self.initial_bindings, **self.fixed_locations},
        )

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

    # pose generators ---------------------------------------------------------------------
    def candidates(
        self, plan: Sequence[GroundAction], index: int, state: ManipulationState, seed: int
    ) -> Iterator[Candidate]:
        action = plan[index]
        rng = np.random.default_rng(seed)
        self.load(state)
        later = self._free_later(plan[index + 1 :], state)
        if action.name == "move":
            return self._move_candidates(plan, index, state, rng, later)
        if action.name == "pick":
            return self._pick_candidates(action, state, rng, later)
        if action.name == "putdown":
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
            (a for a in plan[index + 1 :] if a.name in ("pick", "putdown") and a.args[2] == target_ref),
            None,
        )
        bound = state.bindings.get(target_ref)
        fresh = obj is None or state.bindings.get(f"_for_{target_ref}") == state.object_poses.get(obj)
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
            if a.name == "pick"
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
            if action.name != "pick":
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
            arm_xy = self.arm_base(tuple(base), arm)[0]  # type: ignore[arg-type]
            corridors.append(((pose[0][0], pose[0][1]), (arm_xy[0], arm_xy[1])))
        return tuple(corridors)

    def _pending_objects(
        self, rest: Sequence[GroundAction], state: ManipulationState
    ) -> tuple[tuple[float, float], ...]:
        """Where the objects that the rest of the plan picks, and the goal's object, stand now."""
        names = {a.args[0] for a in rest if a.name == "pick"} | self.goal_objects
        held = {h.obj for h in state.held}
        return tuple(
            (pose[0][0], pose[0][1])
            for name, pose in sorted(state.object_poses.items())
            if name in names and name not in held
        )

    def _base_samples(
        self,
        state: ManipulationState,
        obj: str | None,
        placing: str | None,
        target_ref: str,
        user: GroundAction | None,
        rng: np.random.Generator,
        keep_clear: Sequence[tuple[tuple[float, float], tuple[float, float]]] = (),
        later: frozenset[str] = frozenset(),
        avoid: Sequence[tuple[float, float]] = (),
    ) -> Iterator[tuple[tuple[int, int], Candidate]]:
        """Base poses, each with its rank: the movables its nominal grasp (and, for a grasp, the
        stretch behind it) runs into, those the plan does not pick later first. Raw samples are
        drawn in chunks, and the IK of a chunk's nominal grasps solved in one batch."""
        arms = self.scene.instance.arms
        reach_ignore = self._reach_ignore(obj or placing)
        failed = None if obj is None else self._failed_approach(state, obj)
        for _ in range(0, self.settings.base_samples, BASE_CHUNK):
            proposals = []
            self.load(state)  # generators are lazy: refinement may have loaded another state
            for _ in range(BASE_CHUNK):
                if time.perf_counter() > self.deadline:
                    return
                arm = user.args[1] if user is not None else arms[int(rng.integers(len(arms)))]
                bindings: dict[str, object] = {}
                if obj is not None:
                    focus = self.grasp_point(state, obj)
                    bindings[f"_for_{target_ref}"] = state.object_poses[obj]
                    bindings[f"_arm_{target_ref}"] = arm
                else:
                    loc = placement_location(target_ref)
                    assert placing is not None and loc is not None
                    focus_xy = self._bound_location(state, placing, loc)
                    focus_xy = focus_xy or self._sample_location(state, placing, rng, keep_clear, avoid)
                    if focus_xy is None:
                        continue
                    bindings[loc] = focus_xy
                    instance = self.scene.instance
                    focus = resting_pose(instance.table, instance.obj(placing), *focus_xy)[0]
                facing = None
                if failed is not None and len(proposals) % 2 == 0:
                    facing = failed[0]  # the arm behind the failed grasp, so that it reaches it again
                proposal = self._propose_base(focus, arm, state, rng, obj, facing)
                if proposal is not None:
                    proposals.append((arm, focus, bindings, *proposal))
            answers = self.ik_many(
                [self.arm_base(base, arm) for arm, _, _, base, _ in proposals],
                [tool for *_, tool in proposals],
                [REACH_SEEDS] * len(proposals),
                rng,
                random_seeds=1,
            )
            for (arm, focus, bindings, base, _), q in zip(proposals, answers, strict=True):
                touched = self._settled_base(state, base, arm, q, reach_ignore, grasping=obj is not None)
                if touched is None:
                    continue
                bindings[target_ref] = base
                if obj is not None:
                    arm_xy = self.arm_base(base, arm)[0]
                    direction = math.atan2(focus[1] - arm_xy[1], focus[0] - arm_xy[0])
                    touched |= self._behind_grasp(state, obj, direction)
                yield (
                    in_the_way(touched, later, self.goal_objects),
                    Candidate(bindings, base, f"{target_ref}=({base[0]:.2f}, {base[1]:.2f}, {base[2]:.2f})"),
                )

    def _bound_location(self, state: ManipulationState, obj: str, loc: str) -> tuple[float, float] | None:
        """The put-down location `loc` already stands for (a fixed one always), unless `obj` was
        put down there before and picked up again: the plan moves it once more because that spot
        did not serve (it stood in the way of a later pick), so the generator draws another."""
        if loc in self.fixed_locations:
            return self.fixed_locations[loc]
        bound = state.bindings.get(loc)
        last = state.object_poses.get(obj)
        if bound is None or last is None:
            return bound
        if math.hypot(last[0][0] - bound[0], last[0][1] - bound[1]) < 1e-3:
            return None
        return bound

    def ranked(self, samples: Iterator[tuple[Any, Candidate]]) -> Iterator[Candidate]:
        """The pose generator's finite sample, in the configured order (by rank: a count of
        movables in the way, or a tuple of such counts, smallest first)."""
        wanted = self.settings.samples_per_reference
        if self.settings.candidate_order == "random":
            for count, (_, candidate) in enumerate(samples, start=1):
                yield candidate
                if count >= wanted:
                    return
            return
        pool: list[tuple[Any, int, Candidate]] = []
        for number, (touched, candidate) in enumerate(samples):
            pool.append((touched, number, candidate))
            if len(pool) >= wanted * self.settings.pool_factor:
                break
        for _, _, candidate in sorted(pool, key=lambda item: item[:2])[:wanted]:
            yield candidate

    def _behind_grasp(self, state: ManipulationState, obj: str, approach: float) -> set[str]:
        """Movables resting where the wrist and forearm pass behind a side grasp of `obj` along
        `approach`: within reach of the hand's half-width of the segment from 12 to 32 cm back."""
        x, y = state.object_poses[obj][0][:2]
        dx, dy = -math.cos(approach), -math.sin(approach)
        a = (x + BEHIND[0] * dx, y + BEHIND[0] * dy)
        b = (x + BEHIND[1] * dx, y + BEHIND[1] * dy)
        return {
            other
            for other, ox, oy, radius in self._resting(state, obj)
            if _segment_distance((ox, oy), a, b) < APPROACH_HALF_WIDTH + radius
        }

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

    def sample_base_near(
        self,
        focus: tuple[float, float, float],
        arm: str,
        state: ManipulationState,
        rng: np.random.Generator,
        reach_ignore: frozenset[str] | None = None,
        obj: str | None = None,
    ) -> tuple[tuple[float, float, float], set[str]] | None:
        """A base pose facing `focus` and the movables its nominal grasp (of `obj`) touches."""
        proposal = self._propose_base(focus, arm, state, rng, obj)
        if proposal is None:
            return None
        base, tool = proposal
        q = self.ik(self.arm_base(base, arm), tool, REACH_SEEDS, rng, random_seeds=1)
        touched = self._settled_base(state, base, arm, q, reach_ignore)
        return None if touched is None else (base, touched)

    def _propose_base(
        self,
        focus: tuple[float, float, float],
        arm: str,
        state: ManipulationState,
        rng: np.random.Generator,
        obj: str | None,
        facing: float | None = None,
    ) -> tuple[tuple[float, float, float], Pose] | None:
        """A base pose facing `focus` within bounds and free of the scene, with the nominal grasp
        its arm must reach (a side grasp facing the arm); None when the draw fails. `facing`: an
        approach direction the arm should lie behind (within 0.2 rad). A draw outside the bounds
        costs nothing but arithmetic: up to `base_redraws` are drawn until one lies inside."""
        lo, hi = self.settings.base_radius
        g = self.scene.robot.geometry
        side = 1.0 if arm == "left" else -1.0
        ox, oy = g.arm_forward_offset, side * g.arm_lateral_offset
        for _ in range(self.base_redraws):
            distance = float(rng.uniform(lo, hi))
            angle = float(rng.uniform(-math.pi, math.pi))
            if facing is not None:
                angle = facing + math.pi + float(rng.uniform(-0.2, 0.2))
            arm_xy = (focus[0] + distance * math.cos(angle), focus[1] + distance * math.sin(angle))
            yaw = math.atan2(focus[1] - arm_xy[1], focus[0] - arm_xy[0]) + float(rng.uniform(-0.3, 0.3))
            base = (
                arm_xy[0] - (ox * math.cos(yaw) - oy * math.sin(yaw)),
                arm_xy[1] - (ox * math.sin(yaw) + oy * math.cos(yaw)),
                yaw,
            )
            if all(
                lo_ <= v <= hi_ for v, lo_, hi_ in zip(base, self.base_lower, self.base_upper, strict=False)
            ):
                break
        else:
            return None
        if not self.free(state.conf.with_base(base)):
            return None
        approach = math.atan2(focus[1] - arm_xy[1], focus[0] - arm_xy[0])
        return base, self.reach_tool(focus, approach, obj, state)

    def _settled_base(
        self,
        state: ManipulationState,
        base: tuple[float, float, float],
        arm: str,
        q: ArmConf | None,
        reach_ignore: frozenset[str] | None,
        grasping: bool = False,
    ) -> set[str] | None:
        """Reachable: the nominal grasp's IK answer `q` is free with movables ignored (scene as in
        `state`); then the movables it touches. None when it is not. A base for grasping is
        checked with `arm`'s hand empty, as it will be when it picks (the plan puts down what it
        holds now before that)."""
        if q is None:
            return None
        held = state.holding(arm)
        if grasping and held is not None:
            self.load(state, [h for h in state.held if h.arm != arm])
            held = None
        else:
            self.load(state)
        conf = state.conf.with_base(base)
        ignore = self.movables if reach_ignore is None else reach_ignore
        if held is not None:
            ignore = ignore - {held.obj}
        if not self.free(conf.with_arm(arm, q), ignore):
            return None
        return self._touched(conf.with_arm(arm, q))

    def _sample_location(
        self,
        state: ManipulationState,
        obj: str,
        rng: np.random.Generator,
        keep_clear: Sequence[tuple[tuple[float, float], tuple[float, float]]] = (),
        avoid: Sequence[tuple[float, float]] = (),
    ) -> tuple[float, float] | None:
        """A put-down location for `obj` on the table, clear of the objects resting there now and
        of the approaches `keep_clear` (segments the hand will sweep later): of 20 draws, one at
        least PENDING_CLEARANCE from the points `avoid` (objects still to be picked) if any is,
        and of those the one with the widest gap to its nearest neighbour (the 20 cm hand needs
        room around it)."""
        me = self.scene.instance.obj(obj)
        base = state.conf.base
        resting = self._resting(state, obj)
        x_min, x_max, y_min, y_max = self.location_box(obj)
        best: tuple[bool, float, tuple[float, float]] | None = None
        for _ in range(20):
            x = float(rng.uniform(x_min, x_max))
            y = float(rng.uniform(y_min, y_max))
            if math.hypot(x - base[0], y - base[1]) > self.settings.putdown_radius + 0.6:
                continue
            gap = min((math.hypot(x - ox, y - oy) - me.radius - r for _, ox, oy, r in resting), default=1.0)
            if gap < self.settings.putdown_clearance:
                continue
            if any(_segment_distance((x, y), a, b) < me.radius + APPROACH_HALF_WIDTH for a, b in keep_clear):
                continue
            if any(math.hypot(x - rx, y - ry) < me.radius + APPROACH_HALF_WIDTH for rx, ry in self.reserved):
                continue
            apart = all(math.hypot(x - px, y - py) >= PENDING_CLEARANCE for px, py in avoid)
            if best is None or (apart, gap) > best[:2]:
                best = (apart, gap, (round(x, 4), round(y, 4)))
        return None if best is None else best[2]

    def _approach_yaws(
        self, arm_base: Pose, focus: tuple[float, float, float], rng: np.random.Generator
    ) -> Iterator[tuple[float, float]]:
        direction = math.atan2(focus[1] - arm_base[0][1], focus[0] - arm_base[0][0])
        spread = self.settings.approach_spread
        for _ in range(self.settings.raw_samples):
            yield (
                direction + float(rng.uniform(-spread, spread)),
                float(grasps.ROLLS[int(rng.integers(len(grasps.ROLLS)))]),
            )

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

    def _failed_grasp(
        self, state: ManipulationState, obj: str, arm: str, grasp_ref: str, rng: np.random.Generator
    ) -> Candidate | None:
        """The grasp whose failure taught the facts the plan now deals with, when it still applies
        (the object has not moved since) and this arm reaches it from here: after its obstructions
        are removed it is the one grasp known to be clear of everything else, so it is offered
        first, whichever arm the plan now picks with (the hand's pose decides what it touches)."""
        value = self._failed_approach(state, obj)
        if value is None:
            return None
        context = (arm, state.conf.base, state.object_poses[obj])
        approach, roll = value
        point = self.grasp_point(state, obj)
        tool = grasps.side_grasp_tool_pose(point, approach, roll)
        pregrasp = grasps.backed_off(tool, approach)
        checked = self.checked_grasp(state, obj, arm, tool, pregrasp, REACH_SEEDS, rng)
        if checked is None:
            return None
        return Candidate(
            {grasp_ref: value, f"_for_{grasp_ref}": context},
            checked[1],
            f"{grasp_ref}: approach {approach:.2f} rad (the failed grasp, again)",
        )

    def _failed_approach(self, state: ManipulationState, obj: str) -> tuple[float, float] | None:
        """(approach, roll) of the remembered failed grasp of `obj`, if `obj` is where it was then."""
        grasp = grasp_ref(obj)
        value, context = state.failed(grasp), state.failed(f"_for_{grasp}")
        if value is None or context is None or context[2] != state.object_poses.get(obj):
            return None
        return value  # type: ignore[no-any-return]

    def _grasp_samples(
        self,
        state: ManipulationState,
        obj: str,
        arm: str,
        grasp_ref: str,
        rng: np.random.Generator,
        later: frozenset[str] = frozenset(),
    ) -> Iterator[tuple[tuple[int, int], Candidate]]:
        """Side grasps around the arm-to-object direction; IK of all raw samples in two batches
        (grasps, then the pregrasps and raises of those that have one), then checked in order."""
        arm_base = self.arm_base(state.conf.base, arm)
        point = self.grasp_point(state, obj)
        approaches = list(self._approach_yaws(arm_base, point, rng))
        tools = [grasps.side_grasp_tool_pose(point, approach, roll) for approach, roll in approaches]
        q_grasps = self.ik_many([arm_base], tools, [REACH_SEEDS] * len(tools), rng)
        reached = [i for i, q in enumerate(q_grasps) if q is not None]
        waypoints = [
            pose
            for i in reached
            for pose in (grasps.backed_off(tools[i], approaches[i][0]), grasps.raised(tools[i]))
        ]
        q_ways = self.ik_many([arm_base], waypoints, [[q_grasps[i]] for i in reached for _ in (0, 1)], rng)
        context = (arm, state.conf.base, state.object_poses[obj])
        for k, i in enumerate(reached):
            if time.perf_counter() > self.deadline:
                return
            q_pre, q_raise = q_ways[2 * k], q_ways[2 * k + 1]
            if q_pre is None or q_raise is None:
                continue
            checked = self._grasp_checks(state, obj, arm, q_pre, q_grasps[i], q_raise)  # type: ignore[arg-type]
            if checked is None:
                continue
            touched, data = checked
            approach, roll = approaches[i]
            yield (
                in_the_way(touched | self._behind_grasp(state, obj, approach), later, self.goal_objects),
                Candidate(
                    {grasp_ref: (round(approach, 4), roll), f"_for_{grasp_ref}": context},
                    data,
                    f"{grasp_ref}: approach {approach:.2f} rad",
                ),
            )

    def checked_grasp(
        self,
        state: ManipulationState,
        obj: str,
        arm: str,
        tool: Pose,
        pregrasp: Pose,
        seeds: Sequence[ArmConf],
        rng: np.random.Generator,
    ) -> tuple[int, PickData] | None:
        """IK for a grasp at `tool`, its pregrasp and its raise, checked against everything but the
        other movables; with how many movables its poses touch. None when any check fails."""
        arm_base = self.arm_base(state.conf.base, arm)
        q_grasp = self.ik(arm_base, tool, seeds, rng)
        if q_grasp is None:
            return None
        q_pre, q_raise = self.ik_many([arm_base], [pregrasp, grasps.raised(tool)], [[q_grasp]] * 2, rng)
        if q_pre is None or q_raise is None:
            return None
        checked = self._grasp_checks(state, obj, arm, q_pre, q_grasp, q_raise)
        return None if checked is None else (len(checked[0]), checked[1])

    def _grasp_checks(
        self, state: ManipulationState, obj: str, arm: str, q_pre: ArmConf, q_grasp: ArmConf, q_raise: ArmConf
    ) -> tuple[set[str], PickData] | None:
        """A grasp's poses checked against everything but the other movables, with the movables
        they touch; None when a check fails."""
        robot = self.scene.robot
        others = self.generator_ignore(obj)
        self.load(state)
        if not (
            self.free(state.conf.with_arm(arm, q_pre), others)
            and self.free(state.conf.with_arm(arm, q_grasp), others)
        ):
            return None
        robot.set_conf(state.conf.with_arm(arm, q_grasp))
        tool_to_object = multiply(invert(robot.tool_pose(arm)), state.object_poses[obj])
        self.load(state, (*state.held, Attachment(arm, obj, tool_to_object)))
        if not self.free(state.conf.with_arm(arm, q_raise), others):
            return None
        touched = self._touched(state.conf.with_arm(arm, q_raise), obj)
        self.load(state)
        touched |= self._touched(state.conf.with_arm(arm, q_pre), obj)
        touched |= self._touched(state.conf.with_arm(arm, q_grasp), obj)
        return touched, PickData(arm, q_pre, q_grasp, q_raise, tool_to_object)

    def _putdown_candidates(
        self, action: GroundAction, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        obj, arm, _, loc = action.args
        held = state.holding(arm)
        location = state.bindings.get(loc)
        if held is None or held.obj != obj or location is None:
            return
        yield from self.ranked(self._placement_samples(state, obj, arm, held, loc, location, rng))

    def _placement_samples(
        self,
        state: ManipulationState,
        obj: str,
        arm: str,
        held: Attachment,
        loc: str,
        location: tuple[float, float],
        rng: np.random.Generator,
    ) -> Iterator[tuple[int, Candidate]]:
        """Put-downs of the held `obj` at `location` from approaches around the arm-to-location
        direction; IK of all raw samples in two batches (places, then the raises and retreats of
        those that have one), then checked in order, as `_grasp_samples` does."""
        robot = self.scene.robot
        instance = self.scene.instance
        arm_base = self.arm_base(state.conf.base, arm)
        center = resting_pose(instance.table, instance.obj(obj), *location)[0]
        others = self.movables - {obj}
        # rotate the held object about its axis so that the gripper approaches along each approach
        held_approach = _approach_of(invert(held.tool_to_object))
        approaches = [approach for approach, _roll in self._approach_yaws(arm_base, center, rng)]
        tools = [
            multiply((center, yaw_quat(approach - held_approach)), invert(held.tool_to_object))
            for approach in approaches
        ]
        q_places = self.ik_many([arm_base], tools, [REACH_SEEDS] * len(tools), rng)
        reached = [i for i, q in enumerate(q_places) if q is not None]
        waypoints = [
            pose
            for i in reached
            for pose in (grasps.raised(tools[i]), grasps.backed_off(tools[i], _approach_of(tools[i])))
        ]
        q_ways = self.ik_many([arm_base], waypoints, [[q_places[i]] for i in reached for _ in (0, 1)], rng)
        for k, i in enumerate(reached):
            if time.perf_counter() > self.deadline:
                return
            q_place, q_above, q_retreat = q_places[i], q_ways[2 * k], q_ways[2 * k + 1]
            if q_place is None or q_above is None or q_retreat is None:
                continue
            approach = approaches[i]
            self.load(state)
            if not (
                self.free(state.conf.with_arm(arm, q_above), others)
                and self.free(state.conf.with_arm(arm, q_place), others)
            ):
                continue
            robot.set_conf(state.conf.with_arm(arm, q_place))
            placed = multiply(robot.tool_pose(arm), held.tool_to_object)
            rest = [h for h in state.held if h.arm != arm]
            self.load(state, rest)
            self.scene.world.set_pose(obj, placed)
            if not self.free(state.conf.with_arm(arm, q_retreat), others):
                continue
            touched = self._touched(state.conf.with_arm(arm, q_retreat), obj)
            self.load(state)
            touched |= self._touched(state.conf.with_arm(arm, q_above), obj)
            touched |= self._touched(state.conf.with_arm(arm, q_place), obj)
            yield (
                len(touched),
                Candidate(
                    {f"gpd_{obj}_{loc}": round(approach, 4)},
                    PutdownData(arm, q_above, q_place, q_retreat, placed),
                    f"put {obj} at {loc}: approach {approach:.2f} rad",
                ),
            )

    # refinement --------------------------------------------------------------------------
    def refine(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        if action.name == "move":
            return self.refine_move(action, candidate, state, index)
        if action.name == "pick":
            return self.refine_pick(action, candidate, state, index)
        return self._refine_putdown(action, candidate, state, index)

    def plan_motion(
        self,
        kind: SpaceKind,
        lower: Vector,
        upper: Vector,
        start: Vector,
        goal: Vector,
        valid: Callable[[Vector], bool],
    ) -> tuple[Vector, ...] | None:
        check = self.settings.check_resolution
        if first_invalid(kind, (start, goal), valid, check) is None:
            return (start, goal)  # the straight line is free: no planner call needed
        if kind is SpaceKind.JOINTS:
            for via in fold_first(start, goal):
                if first_invalid(kind, (start, via, goal), valid, check) is None:
                    return (start, via, goal)  # turn folded, then reach out (or fold, then turn)
        # a path that fails the re-check at the validation resolution is no path: plan once more,
        # checking edges as finely as the re-check does
        for resolution in (self.settings.resolution, check / 2):
            remaining = self.deadline - time.perf_counter()
            if remaining <= 0:
                self.last_motion_failure = "out of time"
                return None
            query = MotionQuery(kind, lower, upper, start, goal, valid, resolution)
            self.counters.motion_planner_calls += 1
            result = self.planner.plan(query, min(self.settings.motion_time_s, remaining))
            self.counters.motion_time_s += result.time_s
            if result.status is not MotionStatus.SOLVED or result.path is None:
                self.last_motion_failure = result.status.value
                return None
            if first_invalid(kind, result.path, valid, check) is None:
                return result.path
            self.last_motion_failure = "path failed the fine re-check"
        return None

    def arm_valid(
        self, conf: RobotConf, arm: str, ignore: frozenset[str] = frozenset()
    ) -> Callable[[Vector], bool]:
        checker = self.scene.checker
        return lambda q: checker.is_free(conf.with_arm(arm, q), ignore)

    def arm_bounds(self, arm: str) -> tuple[Vector, Vector]:
        limits = self.scene.robot.arm_limits[arm]
        return tuple(lo for lo, _ in limits), tuple(hi for _, hi in limits)

    def refine_move(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        self.load(state)
        goal = tuple(candidate.data)
        conf = state.conf
        clearance = PlanarClearance(self.scene.checker, conf)
        path = self.plan_motion(
            SpaceKind.SE2, self.base_lower, self.base_upper, conf.base, goal, clearance.is_free
        )
        if path is None:
            return StepFailure(f"no base path to {candidate.description} ({self.last_motion_failure})")
        segment = Segment(index, str(action), "drive", BASE, path)
        end = ManipulationState(
            conf=conf.with_base(goal),
            object_poses=state.object_poses,  # type: ignore[arg-type]
            held=state.held,
            bindings={**state.bindings, **candidate.bindings},
        )
        return StepSuccess((segment,), end)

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
        arm = data.arm
        lower, upper = self.arm_bounds(arm)
        conf = state.conf
        held = Attachment(arm, obj, data.tool_to_object)
        res = self.settings.check_resolution
        tucked = conf.arm(arm)

        def fail(message: str) -> StepFailure:
            return StepFailure(f"pick {obj}: {message}", explain)

        self.load(state)
        free_empty = self.arm_valid(conf, arm)
        for name, q in (("pregrasp", data.q_pre), ("grasp", data.q_grasp)):
            if not free_empty(q):
                return fail(f"{name} pose in collision")
        if first_invalid(SpaceKind.JOINTS, (data.q_pre, data.q_grasp), free_empty, res) is not None:
            return fail("approach blocked")
        self.load(state, (*state.held, held))
        free_held = self.arm_valid(conf, arm)
        if first_invalid(SpaceKind.JOINTS, (data.q_grasp, data.q_raise), free_held, res) is not None:
            return fail("lift blocked")
        self.load(state)
        reach = self.plan_motion(SpaceKind.JOINTS, lower, upper, tucked, data.q_pre, free_empty)
        if reach is None:
            return fail(f"no arm path to the pregrasp pose ({self.last_motion_failure})")
        self.load(state, (*state.held, held))
        retract = self.plan_motion(SpaceKind.JOINTS, lower, upper, data.q_raise, tucked, free_held)
        if retract is None:
            return fail(f"no arm path back to the tucked pose with the object ({self.last_motion_failure})")
        segments = (
            Segment(index, label, "reach", arm, reach),
            Segment(index, label, "approach", arm, (data.q_pre, data.q_grasp), attach=obj),
            Segment(index, label, "lift", arm, (data.q_grasp, data.q_raise)),
            Segment(index, label, "retract", arm, retract),
        )
        end = ManipulationState(
            conf=conf,
            object_poses=state.object_poses,
            held=(*state.held, held),
            bindings={**state.bindings, **bindings},
        )
        return StepSuccess(segments, end)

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
        arm = data.arm
        lower, upper = self.arm_bounds(arm)
        conf = state.conf
        res = self.settings.check_resolution
        tucked = conf.arm(arm)

        def fail(message: str) -> StepFailure:
            return StepFailure(f"{what}: {message}", explain)

        self.load(state)
        free_held = self.arm_valid(conf, arm)
        for name, q in (("above", data.q_above), ("place", data.q_place)):
            if not free_held(q):
                return fail(f"{name} pose in collision")
        if first_invalid(SpaceKind.JOINTS, (data.q_above, data.q_place), free_held, res) is not None:
            return fail("descent blocked")
        self.load(after)
        free_empty = self.arm_valid(conf, arm)
        if first_invalid(SpaceKind.JOINTS, (data.q_place, data.q_retreat), free_empty, res) is not None:
            return fail("retreat blocked")
        self.load(state)
        carry = self.plan_motion(SpaceKind.JOINTS, lower, upper, tucked, data.q_above, free_held)
        if carry is None:
            return fail(f"no arm path to above the location ({self.last_motion_failure})")
        self.load(after)
        back = self.plan_motion(SpaceKind.JOINTS, lower, upper, data.q_retreat, tucked, free_empty)
        if back is None:
            return fail(f"no arm path back to the tucked pose ({self.last_motion_failure})")
        segments = (
            Segment(index, label, "carry", arm, carry),
            Segment(index, label, "descend", arm, (data.q_above, data.q_place), detach=obj),
            Segment(index, label, "retreat", arm, (data.q_place, data.q_retreat)),
            Segment(index, label, "tuck", arm, back),
        )
        return StepSuccess(segments, after)

    # failure explanation (GetMPErrors) ---------------------------------------------------
    def blockers_along(
        self,
        state: ManipulationState,
        held: Sequence[Attachment],
        conf: RobotConf,
        arm: str,
        start: ArmConf,
        goal: ArmConf,
        plan_around: bool,
    ) -> set[str]:
        """Movables that a motion collides with when it is planned with every movable ignored."""
        self.load(state, held)
        carried = {h.obj for h in held}
        ignore = self.movables - carried
        path: tuple[Vector, ...] | None = (start, goal)
        if plan_around:
            lower, upper = self.arm_bounds(arm)
            path = self.plan_motion(
                SpaceKind.JOINTS, lower, upper, start, goal, self.arm_valid(conf, arm, ignore)
            )
        if path is None:
            return set()
        blockers = self.path_hits(conf, arm, path, resolution=self.settings.resolution)
        return (blockers & self.movables) - carried

    def path_hits(
        self,
        conf: RobotConf,
        arm: str,
        path: Sequence[Vector],
        ignore: frozenset[str] = frozenset(),
        resolution: float | None = None,
    ) -> set[str]:
        """Everything an arm path runs into (scene as loaded), checked at `resolution`
        (default: the re-check resolution)."""
        step = self.settings.check_resolution if resolution is None else resolution
        hits: set[str] = set()
        for a, b in zip(path, path[1:], strict=False):
            for q in interpolate(SpaceKind.JOINTS, a, b, step):
                hits |= self.scene.checker.colliding(conf.with_arm(arm, q), ignore, stop_at_first=False)
        return hits

    def _transit_blockers(
        self,
        state: ManipulationState,
        held: Sequence[Attachment],
        conf: RobotConf,
        arm: str,
        start: ArmConf,
        goal: ArmConf,
        known: set[str],
    ) -> set[str]:
        """What else a planned (transit) motion must have removed, given that `known` goes anyway:
        nothing if a path exists around every other movable, else the movables along a path that
        ignores them all. So a failure teaches only obstructions no path could avoid, where it can."""
        self.load(state, held)
        carried = {h.obj for h in held}
        lower, upper = self.arm_bounds(arm)
        around = self.arm_valid(conf, arm, frozenset(known - carried))
        if self.plan_motion(SpaceKind.JOINTS, lower, upper, start, goal, around) is not None:
            return set()
        return self.blockers_along(state, held, conf, arm, start, goal, True)

    def _pick_blockers(
        self, state: ManipulationState, data: PickData, held: Attachment, tucked: ArmConf
    ) -> set[str]:
        """Movables in the way of a pick: those the fixed approach and lift run into, then those
        no path between the tucked arm and the approach can avoid."""
        conf, arm = state.conf, data.arm
        with_object = (*state.held, held)
        blockers = self.blockers_along(state, state.held, conf, arm, data.q_pre, data.q_grasp, False)
        blockers |= self.blockers_along(state, with_object, conf, arm, data.q_grasp, data.q_raise, False)
        blockers |= self._transit_blockers(state, state.held, conf, arm, tucked, data.q_pre, blockers)
        blockers |= self._transit_blockers(state, with_object, conf, arm, data.q_raise, tucked, blockers)
        return blockers

    def _putdown_blockers(
        self, state: ManipulationState, after: ManipulationState, data: PutdownData, tucked: ArmConf
    ) -> set[str]:
        """Movables in the way of a put-down, in the same order as for a pick."""
        conf, arm = state.conf, data.arm
        blockers = self.blockers_along(state, state.held, conf, arm, data.q_above, data.q_place, False)
        blockers |= self.blockers_along(after, after.held, conf, arm, data.q_place, data.q_retreat, False)
        blockers |= self._transit_blockers(state, state.held, conf, arm, tucked, data.q_above, blockers)
        blockers |= self._transit_blockers(after, after.held, conf, arm, data.q_retreat, tucked, blockers)
        return blockers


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


def in_the_way(touched: set[str], later: frozenset[str], goals: frozenset[str]) -> tuple[int, int, int]:
    """A candidate's rank: whether a goal's object is in its way (every other pick is there to
    clear the goal's way, so that is a cycle), then the movables in its way that the plan does not
    pick up later anyway, then those it does (a pose in the way of removals the plan makes
    already costs no new one)."""
    return int(bool(touched & goals)), len(touched - later - goals), len(touched & later)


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


def _segment_distance(point: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    """Distance from `point` to the segment a-b in the plane."""
    ax, ay = b[0] - a[0], b[1] - a[1]
    length2 = ax * ax + ay * ay
    along = ((point[0] - a[0]) * ax + (point[1] - a[1]) * ay) / length2 if length2 else 0.0
    t = max(0.0, min(1.0, along))
    return math.hypot(point[0] - (a[0] + t * ax), point[1] - (a[1] + t * ay))


def _approach_of(tool: Pose) -> float:
    """The yaw of a tool frame's z axis (its approach direction) projected on the floor."""
    x, y, z, w = tool[1]
    zx = 2 * (x * z + w * y)
    zy = 2 * (y * z - w * x)
    return math.atan2(zy, zx)
