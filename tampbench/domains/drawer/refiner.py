"""Pose generators and refinement of the drawer actions, on top of the shared pick-and-place
refiner (`tampbench.manipulation.refiner`).

open-drawer: tucked -> in front of the handle (OMPL), -> around the handle (straight), the drawer
follows the hand along a straight Cartesian pull of `pull_open` metres checked at every centimetre,
let go, back off (straight), tucked (OMPL). Its pose generator samples pull distances, one per
stratum of the range from the shortest useful pull (the contents just out past the cabinet's front)
to the full travel, and yields them shortest first: a partial opening is tried before a full one.
Failures become `(drawer-blocked b pull_open)` when the opening drawer (or the pulling arm) runs into
b, `(unreachable-at inner pull_open)` when picking from the drawer collides with the cabinet, and
`(base-blocked p d)` when a base pose collides with the drawer at d.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace

import numpy as np

from tampbench.domains.drawer.actions import OPEN_DRAWER, PICK_FROM_DRAWER
from tampbench.domains.drawer.model import OPEN_BASE, PULL_CLOSED
from tampbench.domains.drawer.scene import CARCASS, DRAWER, DrawerScene
from tampbench.domains.drawer.spec import INNER
from tampbench.interface.refinement import Candidate, StepFailure, StepSuccess
from tampbench.interface.trajectory import Segment
from tampbench.manipulation import grasps
from tampbench.manipulation.action_names import MOVE
from tampbench.manipulation.failure_facts import grasp_obstructions
from tampbench.manipulation.refinement_data import REACH_SEEDS, TOP_SEEDS, PickData, RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.scene_toolkit import side_reach, table_top_box
from tampbench.manipulation.state import ManipulationState
from tampbench.motion.query import MotionPlanner, SpaceKind, first_invalid
from tampbench.taskplan.pddl import Atom, GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.robot import ArmConf, RobotConf
from tampbench.world.transforms import IDENTITY_QUAT, Pose

PULL_STEP = 0.01  # metres between checked states of the pull
HANDLE_APPROACH = 0.08  # the hand comes to the handle from this far in front
RELEASE_BACKOFF = 0.06  # and backs off this far after letting go
RELEASE_LIFT = 0.075  # or lifts its fingers this far, over the handle bar
MIN_PULL = 0.04
FINGER_CLEARANCE = 0.08  # room for the hand and wrist, coming down in front of the cabinet top


@dataclass(frozen=True)
class OpenData:
    arm: str
    pull: float
    q_pre: ArmConf
    q_handle: ArmConf
    pull_path: tuple[ArmConf, ...]  # one configuration per PULL_STEP, the last at `pull`
    q_release: ArmConf


def drawer_pose(pull: float) -> Pose:
    """How a drawer's opening is kept among the object poses of a `ManipulationState`."""
    return ((pull, 0.0, 0.0), IDENTITY_QUAT)


class DrawerRefiner:
    """The drawer's `Refiner`: its own actions (open-drawer, pick-from-drawer, moves that may run
    into the drawer) on top of the shared pick-and-place refiner, which it holds with the drawer's
    hooks (the drawer's opening kept among the object poses, objects in the drawer taken from
    above and higher up, put-downs in the goal region)."""

    def __init__(
        self, scene: DrawerScene, motion_planner: MotionPlanner, settings: RefinerSettings, deadline: float
    ) -> None:
        # the counter is small and the cabinet large: most random base poses collide (cheaply)
        self.settings = replace(
            settings, base_samples=max(settings.base_samples, 400), base_radius=(0.30, 0.75)
        )
        self.scene = scene
        self.deadline = deadline
        self.shared = PickPlaceRefiner(
            scene,  # type: ignore[arg-type]
            motion_planner,
            self.settings,
            deadline,
            scene_parts=self._parts,
            initial_poses={DRAWER: drawer_pose(0.0)},
            initial_bindings={PULL_CLOSED: 0.0},
            grasp_point=self._grasp_point,
            reach_tool=self._reach_tool,
            location_box=self._location_box,
            pick_facts=self._pick_facts,
        )
        self.counters = self.shared.counters

    @property
    def cabinet(self):  # type: ignore[no-untyped-def]
        return self.scene.cabinet

    def initial_state(self) -> ManipulationState:
        return self.shared.initial_state()

    @staticmethod
    def pull_of(state: ManipulationState) -> float:
        return float(state.object_poses[DRAWER][0][0])

    def _parts(self, state: ManipulationState) -> dict[str, Pose]:
        """The drawer opened as far as `state` says; the poses of the other bodies."""
        self.cabinet.set_pull(self.pull_of(state))
        return {k: v for k, v in state.object_poses.items() if k != DRAWER}

    def _in_drawer(self, state: ManipulationState, obj: str) -> bool:
        """Whether `obj` stands on the drawer's floor (not held, not on the counter)."""
        if obj != INNER or any(h.obj == obj for h in state.held):
            return False
        bottom = state.object_poses[obj][0][2] - self.scene.instance.obj(obj).height / 2
        return abs(bottom - self.scene.instance.cabinet.drawer_floor_z) < 0.01

    def _grasp_point(self, state: ManipulationState, obj: str) -> tuple[float, float, float]:
        x, y, z = state.object_poses[obj][0]
        if self._in_drawer(state, obj):
            top = z + self.scene.instance.obj(obj).height / 2
            return (x, y, top - 0.02)  # above the drawer's low walls
        return (x, y, z)

    def _reach_tool(
        self, focus: tuple[float, float, float], approach: float, obj: str | None, state: ManipulationState
    ) -> Pose:
        if obj is not None and self._in_drawer(state, obj):
            return grasps.top_grasp_tool_pose(focus, approach)  # the hand's thin side to the drawer front
        return side_reach(focus, approach, obj, state)

    def _location_box(self, obj: str) -> tuple[float, float, float, float]:
        region = self.scene.instance.goal_region
        if obj != INNER or region is None:
            return table_top_box(self.scene.instance.table, self.scene.instance.obj(obj))
        margin = self.scene.instance.obj(obj).radius
        x_min, x_max, y_min, y_max = region
        return (
            x_min + margin,
            max(x_min + margin, x_max - margin),
            y_min + margin,
            max(y_min + margin, y_max - margin),
        )

    # pose generators ---------------------------------------------------------------------
    def candidates(
        self, plan: Sequence[GroundAction], index: int, state: ManipulationState, seed: int
    ) -> Iterator[Candidate]:
        action = plan[index]
        rng = np.random.default_rng(seed)
        self.shared.load(state)
        if action.name == MOVE and action.args[1] == OPEN_BASE:
            return self._open_base_candidates(action, state, rng)
        if action.name == OPEN_DRAWER:
            return self._open_candidates(action, state, rng)
        if action.name == PICK_FROM_DRAWER:
            return self._drawer_pick_candidates(action, state, rng)
        return self.shared.candidates(plan, index, state, seed)

    def _drawer_pick_candidates(
        self, action: GroundAction, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        obj, arm, _, grasp_ref, _ = action.args
        if state.holding(arm) is not None or not self._in_drawer(state, obj):
            return
        yield from self.shared.ranked(self._top_grasp_samples(state, obj, arm, grasp_ref, rng))

    def _top_grasp_samples(
        self, state: ManipulationState, obj: str, arm: str, grasp_ref: str, rng: np.random.Generator
    ) -> Iterator[tuple[int, Candidate]]:
        """Grasps from above (the drawer's front panel stands higher than its contents, so no side
        grasp gets past it): fingers closing across the arm's direction, give or take
        `approach_spread`; pregrasp above, lift straight up."""
        arm_base = self.shared.arm_base(state.conf.base, arm)
        point = self._grasp_point(state, obj)
        (ax, ay, _), _ = arm_base
        facing = math.atan2(point[1] - ay, point[0] - ax)  # fingers across it: the hand's thin side out
        for _ in range(self.settings.raw_samples):
            if time.perf_counter() > self.deadline:
                return
            spread = self.settings.approach_spread
            yaw = facing + float(rng.uniform(-spread, spread))
            tool = grasps.top_grasp_tool_pose(point, yaw)
            pregrasp = grasps.raised(tool, grasps.APPROACH_DISTANCE)
            checked = self.shared.checked_grasp(state, obj, arm, tool, pregrasp, TOP_SEEDS, rng)
            if checked is None:
                continue
            touched, data = checked
            yield (
                touched,
                Candidate(
                    {grasp_ref: ("top", round(yaw, 4))}, data, f"{grasp_ref}: from above, yaw {yaw:.2f} rad"
                ),
            )

    def _open_base_candidates(
        self, action: GroundAction, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        bound = state.bindings.get(OPEN_BASE)
        if bound is not None:
            yield Candidate({OPEN_BASE: bound}, tuple(bound), f"{OPEN_BASE} (bound)")
            return
        hx, hy, hz = self.cabinet.spec.handle_position
        middle = (hx - self.cabinet.spec.travel / 2, hy, hz)

        def samples() -> Iterator[tuple[int, Candidate]]:
            arms = self.scene.instance.arms
            for _ in range(self.settings.base_samples):
                if time.perf_counter() > self.deadline:
                    return
                arm = arms[int(rng.integers(len(arms)))]
                self.shared.load(state)  # generators are lazy: refinement may have loaded another state
                sample = self.shared.sample_base_near(middle, arm, state, rng)
                if sample is None or not self._can_pull_from(sample[0], arm, rng):
                    continue
                base, touched = sample
                yield (
                    len(touched),
                    Candidate(
                        {OPEN_BASE: base}, base, f"{OPEN_BASE}=({base[0]:.2f}, {base[1]:.2f}, {base[2]:.2f})"
                    ),
                )

        yield from self.shared.ranked(samples())

    def _can_pull_from(self, base: tuple[float, float, float], arm: str, rng: np.random.Generator) -> bool:
        """Whether the arm reaches the handle both closed and fully pulled out from `base`."""
        arm_base = self.shared.arm_base(base, arm)
        travel = self.cabinet.spec.travel
        return any(
            self.shared.ik(arm_base, self._handle_tool(0.0, roll), REACH_SEEDS, rng, 1) is not None
            and self.shared.ik(arm_base, self._handle_tool(travel, roll), REACH_SEEDS, rng, 1) is not None
            for roll in grasps.ROLLS
        )

    def _handle_tool(self, pull: float, roll: float) -> Pose:
        hx, hy, hz = self.cabinet.spec.handle_position
        return grasps.side_grasp_tool_pose((hx - pull, hy, hz), 0.0, roll)

    def _open_candidates(
        self, action: GroundAction, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        arm, _, _, pull_ref = action.args
        if state.holding(arm) is not None or self.pull_of(state) > 0.0:
            return
        travel = self.cabinet.spec.travel
        shortest = min(self.shortest_useful_pull(state), travel)
        wanted = self.settings.samples_per_reference + 2
        width = (travel - shortest) / wanted  # one value per stratum of the range, shortest first
        pulls = [shortest + width * (i + float(rng.uniform(0.0, 1.0))) for i in range(wanted)]
        arm_base = self.shared.arm_base(state.conf.base, arm)
        found = 0
        for pull in pulls:  # shortest first: open only as far as needed
            if found >= wanted or time.perf_counter() > self.deadline:
                return
            data = self._open_motion(state, arm, arm_base, round(pull, 3), rng)
            if data is not None:
                found += 1
                yield Candidate({pull_ref: data.pull}, data, f"pull {data.pull:.2f} m")

    def shortest_useful_pull(self, state: ManipulationState) -> float:
        """The generator's lower bound: the drawer's contents must come out past the cabinet's front
        (by their radius and room for the hand) to be taken from above."""
        if not self._in_drawer(state, INNER):
            return MIN_PULL
        x = state.object_poses[INNER][0][0]
        clear_at = self.cabinet.spec.front_x - self.scene.instance.obj(INNER).radius - FINGER_CLEARANCE
        return max(MIN_PULL, x - clear_at)

    def _open_motion(
        self, state: ManipulationState, arm: str, arm_base: Pose, pull: float, rng: np.random.Generator
    ) -> OpenData | None:
        """IK for the whole opening; plan-independent checks only (movables ignored)."""
        ignore = self.shared.movables
        for roll in grasps.ROLLS:
            self.shared.load(state)
            handle = self._handle_tool(0.0, roll)
            q_handle = self.shared.ik(arm_base, handle, REACH_SEEDS, rng)
            if q_handle is None:
                continue
            q_pre = self.shared.ik(
                arm_base, grasps.backed_off(handle, 0.0, HANDLE_APPROACH), [q_handle], rng, 0
            )
            if q_pre is None:
                continue
            path, last = [], q_handle
            steps = max(1, math.ceil(pull / PULL_STEP))
            for step in range(1, steps + 1):
                q = self.shared.ik(arm_base, self._handle_tool(pull * step / steps, roll), [last], rng, 0)
                if q is None or max(abs(a - b) for a, b in zip(q, last, strict=True)) > 0.3:
                    break
                path.append(q)
                last = q
            if len(path) < steps:
                continue
            if not (
                self.shared.free(state.conf.with_arm(arm, q_pre), ignore)
                and self.shared.free(state.conf.with_arm(arm, q_handle), ignore)
            ):
                continue
            provisional = OpenData(arm, pull, q_pre, q_handle, tuple(path), q_handle)
            if self._pull_hits(state, provisional, ignore):
                continue  # the arm runs into itself, the robot or the cabinet as it pulls
            handle_out = self._handle_tool(pull, roll)
            q_release = self._release(state.conf, arm, arm_base, handle_out, last, ignore, rng)
            if q_release is None:
                continue
            data = replace(provisional, q_release=q_release)
            return data
        return None

    def _release(
        self,
        conf: RobotConf,
        arm: str,
        arm_base: Pose,
        handle: Pose,
        q_held: ArmConf,
        ignore: frozenset[str],
        rng: np.random.Generator,
    ) -> ArmConf | None:
        """Let go of the handle: back off towards the robot or, when the arm is folded, lift the
        fingers over the bar (scene loaded with the drawer opened)."""
        for away in (grasps.backed_off(handle, 0.0, RELEASE_BACKOFF), grasps.raised(handle, RELEASE_LIFT)):
            q = self.shared.ik(arm_base, away, [q_held], rng, 0)
            if q is not None and not self.shared.path_hits(conf, arm, (q_held, q), ignore):
                return q
        return None

    # refinement --------------------------------------------------------------------------
    def refine(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        if action.name == OPEN_DRAWER:
            return self._refine_open(action, candidate, state, index)
        if action.name == PICK_FROM_DRAWER:
            return self.shared.refine_pick(action, candidate, state, index)
        if action.name == MOVE:
            return self._refine_base_move(action, candidate, state, index)
        return self.shared.refine(action, candidate, state, index)

    def _opened(self, state: ManipulationState, pull: float) -> dict[str, Pose]:
        poses = {**state.object_poses, DRAWER: drawer_pose(pull)}
        if self._in_drawer(state, INNER):
            poses[INNER] = self.scene.inner_pose(pull)
        return poses

    def _pull_hits(self, state: ManipulationState, data: OpenData, ignore: frozenset[str]) -> set[str]:
        """What the drawer and the pulling arm run into as the drawer slides out (scene left opened)."""
        conf, hits = state.conf, set()
        steps = len(data.pull_path)
        for number, q in enumerate(data.pull_path, start=1):
            pull = data.pull * number / steps
            poses = self._opened(state, pull)
            self.cabinet.set_pull(pull)
            self.scene.checker.set_scene({k: v for k, v in poses.items() if k != DRAWER})
            hits |= self.scene.checker.colliding(conf.with_arm(data.arm, q), ignore, stop_at_first=False)
        return hits

    def _refine_open(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        arm, _, _, pull_ref = action.args
        data: OpenData = candidate.data
        conf = state.conf
        lower, upper = self.shared.arm_bounds(arm)
        tucked = conf.arm(arm)
        after = ManipulationState(
            conf=conf,
            object_poses=self._opened(state, data.pull),
            held=state.held,
            bindings={**state.bindings, **candidate.bindings},
        )

        def explain() -> list[Atom]:
            hits = self._pull_hits(state, data, frozenset())
            self.shared.load(state)
            blockers = set(hits) & self.shared.movables
            blockers |= self.shared.blockers_along(state, state.held, conf, arm, tucked, data.q_pre, True)
            return [("drawer-blocked", b, pull_ref) for b in sorted(blockers - {INNER})]

        def fail(message: str) -> StepFailure:
            return StepFailure(f"open the drawer {data.pull:.2f} m: {message}", explain)

        self.shared.load(state)
        free = self.shared.arm_valid(conf, arm)
        res = self.settings.check_resolution
        if not (free(data.q_pre) and free(data.q_handle)):
            return fail("the handle is blocked")
        if first_invalid(SpaceKind.JOINTS, (data.q_pre, data.q_handle), free, res) is not None:
            hits = self.shared.path_hits(conf, arm, (data.q_pre, data.q_handle))
            return fail(f"the approach to the handle runs into {sorted(hits)}")
        hits = self._pull_hits(state, data, frozenset())
        if hits:
            return fail(f"the pull runs into {sorted(hits)}")
        self.shared.load(after)
        free_after = self.shared.arm_valid(conf, arm)
        path = (data.pull_path[-1], data.q_release)
        if first_invalid(SpaceKind.JOINTS, path, free_after, res) is not None:
            return fail(
                f"letting go of the handle runs into {sorted(self.shared.path_hits(conf, arm, path))}"
            )
        planned = self.shared.plan_motion(SpaceKind.JOINTS, lower, upper, data.q_release, tucked, free_after)
        back = planned.path
        if back is None:
            return fail(f"no arm path back to the tucked pose ({planned.failure})")
        self.shared.load(state)
        planned = self.shared.plan_motion(SpaceKind.JOINTS, lower, upper, tucked, data.q_pre, free)
        reach = planned.path
        if reach is None:
            return fail(f"no arm path to the handle ({planned.failure})")
        label = str(action)
        segments = (
            Segment(index, label, "reach", arm, reach),
            Segment(index, label, "approach", arm, (data.q_pre, data.q_handle), attach=DRAWER),
            Segment(index, label, "pull", arm, (data.q_handle, *data.pull_path), detach=DRAWER),
            Segment(index, label, "release", arm, path),
            Segment(index, label, "tuck", arm, back),
        )
        return StepSuccess(segments, after)

    def _refine_base_move(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        result = self.shared.refine_move(action, candidate, state, index)
        if isinstance(result, StepSuccess):
            return result
        target, drawer_state = action.args[1], action.args[2]
        goal = tuple(candidate.data)
        self.shared.load(state)
        hits = self.scene.checker.colliding(state.conf.with_base(goal), stop_at_first=False)  # type: ignore[arg-type]
        facts: list[Atom] = [("base-blocked", target, drawer_state)] if DRAWER in hits else []
        return StepFailure(result.message, lambda: facts)

    def _pick_facts(
        self, action: GroundAction, blockers: set[str], state: ManipulationState, data: PickData
    ) -> list[Atom]:
        facts = grasp_obstructions(action, blockers, state, data)
        if action.name != PICK_FROM_DRAWER:
            return facts
        obj, arm, _, _, pull_ref = action.args
        self.shared.load(state)
        held = Attachment(arm, obj, data.tool_to_object)
        static: set[str] = set()
        for q, carried in (
            (data.q_pre, state.held),
            (data.q_grasp, state.held),
            (data.q_raise, (*state.held, held)),
        ):
            self.shared.load(state, carried)
            static |= self.scene.checker.colliding(
                state.conf.with_arm(arm, q), self.shared.movables, stop_at_first=False
            )
        if static & {DRAWER, CARCASS}:
            facts.append(("unreachable-at", obj, pull_ref))
        return facts
