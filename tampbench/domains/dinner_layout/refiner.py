"""Pose generators and motion refinement of the dinner-layout actions.

The robot works from one stance per room (the pose generator of a move samples it near the room's
nominal stance). Every piece is taken from above: a cup across its top, a bowl by its rim. Segments
of the actions (each starts and ends with the arms tucked, except while the tray is held):
  move, move-with-tray   base path between the rooms (OMPL), arms as they are
  pick-*          tucked -> above (OMPL) -> grasp -> raise -> tucked
  place-*         tucked -> above (OMPL) -> place, let go -> lift -> tucked
  put-on-tray, stack-on-tray, serve-from-tray, serve-from-stack   a pick, then a place, by one hand
                  (from the kitchen table onto the tray, or from the tray to the piece's setting)
  handoff         through the table: the giving hand sets the piece down in front of the robot's
                  middle, the other hand takes it (the Panda hands are too wide to meet on a cup)
  lift-tray       each hand to the tray's front rim (OMPL + straight), then both arms lift it
                  together (one straight 14-joint segment); the pieces on the tray move with it
  set-tray-down   both arms lower it, then each hand lets go and tucks
Stackability is the interface layer's module (`stackability`): a `stack-on-tray` it refuses fails,
before any grasp is sampled, with `(unstackable a b)` for every pair it refuses. Collisions with
other pieces are checked by the pose generators themselves: this domain has no obstruction facts.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from tampbench.domains.dinner_layout.actions import (
    HANDOFF,
    LIFT_TRAY,
    MOVES,
    PICKS,
    PLACES,
    PUT_ON_TRAY,
    SERVE_FROM_STACK,
    SERVE_FROM_TRAY,
    SET_TRAY_DOWN,
    STACK_ON_TRAY,
)
from tampbench.domains.dinner_layout.scene import (
    TRAY,
    DinnerScene,
    piece_pose,
    pieces_on_tray,
    tray_handles,
    tray_spots,
)
from tampbench.domains.dinner_layout.spec import BOWL, DinnerInstance
from tampbench.domains.dinner_layout.stack_height import BOWL_WALL, MAX_STACK_HEIGHT, stacked_base
from tampbench.domains.dinner_layout.stackability import CUP_GRASP_DEPTH, refusal_reason, refused_stackings
from tampbench.interface.refinement import Candidate, StepFailure, StepSuccess
from tampbench.interface.trajectory import BOTH, Segment
from tampbench.manipulation import grasps
from tampbench.manipulation.refinement_data import TOP_SEEDS, PickData, PutdownData, RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import REST_GAP
from tampbench.motion.query import SpaceKind, first_invalid
from tampbench.taskplan.pddl import Atom, GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.robot import ArmConf, RobotConf
from tampbench.world.transforms import Pose, invert, multiply, planar_pose

RIM_GRASP_DEPTH = 0.015  # and below a bowl's rim
RELEASE_LIFT = 0.08  # the hand rises this far after letting go
TRAY_LIFT = 0.06  # both hands raise the tray this much to carry it
STANCE_JITTER = (0.04, 0.03, 0.06)  # forward, lateral (m) and yaw (rad) around the nominal stance
HANDOFF_SPOT = (0.29, 0.0)  # where a handed-off piece is set down, from the stance
HANDOFF_JITTER = (0.02, 0.05)
SPOT_TOLERANCE = 0.03  # a tray spot is taken when a piece's axis stands this close to it
HEIGHT_TOLERANCE = 1e-6  # m: poses carried with the tray may drift this much
Placements = Callable[[str, str, ManipulationState, np.random.Generator], Iterator[Candidate]]  # obj, arm


@dataclass(frozen=True)
class Refusal:
    """A stacking the stackability module refuses, and the facts it answers with."""

    message: str
    facts: tuple[Atom, ...]


@dataclass(frozen=True)
class TrayData:
    lift: tuple[ArmConf, ArmConf]  # pregrasp, grasp and raised confs of the left and the right arm
    pre: tuple[ArmConf, ArmConf]
    grasp: tuple[ArmConf, ArmConf]
    carried: tuple[Attachment, ...]  # the tray and the pieces on it, held by the left hand


@dataclass(frozen=True)
class TrayDownData:
    down: tuple[ArmConf, ArmConf]
    release: tuple[ArmConf, ArmConf]
    poses: dict[str, Pose]  # where the tray and its pieces come to rest


@dataclass(frozen=True)
class HandoffData:
    give: PutdownData
    take: PickData


@dataclass(frozen=True)
class CarryData:
    """A piece taken and set down again by one hand, in one action."""

    take: PickData
    put: PutdownData


def explain_nothing() -> list[Atom]:
    return []  # no obstruction facts in this domain


class DinnerRefiner:
    """Refiner of the dinner layout: its own actions (stances in the rooms, grasps from above and by
    the rim, place settings, the tray, stacking, handoffs) on top of the shared pick-and-place
    refiner's grasp checks and arm motions, which it holds with the dinner's movables (the pieces
    and the tray), both rooms as the base's bounds, and grasps that must be free of everything."""

    def __init__(
        self, scene: DinnerScene, motion_planner: Any, settings: RefinerSettings, deadline: float
    ) -> None:
        self.instance: DinnerInstance = scene.instance  # type: ignore[assignment]
        # nothing here to rank samples by: pose generators yield them as drawn
        self.settings = replace(settings, candidate_order="random")
        self.scene = scene
        self.deadline = deadline
        rooms = (-1.2, -1.4, -math.pi), (1.0, self.instance.room_distance + 1.4, math.pi)
        self.shared = PickPlaceRefiner(
            scene,  # type: ignore[arg-type]
            motion_planner,
            self.settings,
            deadline,
            movables=frozenset(self.instance.object_names) | {TRAY},
            base_bounds=rooms,  # both rooms: from behind the kitchen stance to past the dining table
            generator_ignore=lambda obj: frozenset(),  # no obstruction facts here: free of everything
        )
        self.counters = self.shared.counters
        self._last_take: tuple[ManipulationState, PickData, StepSuccess | StepFailure] | None = None

    def initial_state(self) -> ManipulationState:
        start = tuple(self.instance.robot_start)
        return ManipulationState(
            conf=RobotConf.tucked(start),
            object_poses=self.scene.initial_object_poses(),  # type: ignore[arg-type]
            bindings={},
        )

    # where things are ------------------------------------------------------------------------
    def _table_height(self) -> float:
        return self.instance.kitchen.height  # both tables have the same height

    def _on_tray(self, state: ManipulationState) -> list[str]:
        return pieces_on_tray(self.instance, state.object_poses, {h.obj for h in state.held})

    # pose generators -------------------------------------------------------------------------
    def candidates(
        self, plan: Sequence[GroundAction], index: int, state: ManipulationState, seed: int
    ) -> Iterator[Candidate]:
        action = plan[index]
        rng = np.random.default_rng(seed)
        self.shared.load(state)
        name, args = action.name, action.args
        if name in MOVES:
            return self._stance_candidates(args[1], state, rng)
        if name in PICKS:
            return self._grasp_candidates(args[0], args[1], state, rng)
        if name in PLACES:
            return self._setting_placements(args[0], args[1], state, rng)
        if name == PUT_ON_TRAY:
            return self._carries(args[0], args[1], state, rng, self._tray_placements)
        if name == STACK_ON_TRAY:
            refusal = self._refusal(args[0], args[1])
            if refusal is not None:
                return iter([Candidate({}, refusal, f"{args[0]} on {args[1]}: refused")])
            below = args[1]
            return self._carries(
                args[0], args[2], state, rng, lambda o, g, s, r: self._stack_placements(o, below, g, s, r)
            )
        if name == SERVE_FROM_TRAY:
            return self._carries(args[0], args[1], state, rng, self._setting_placements)
        if name == SERVE_FROM_STACK:
            return self._carries(args[0], args[2], state, rng, self._setting_placements)
        if name == HANDOFF:
            return self._handoffs(args[0], args[1], args[2], state, rng)
        if name == LIFT_TRAY:
            return self._tray_lifts(state, rng)
        if name == SET_TRAY_DOWN:
            return self._tray_set_downs(state)
        raise ValueError(f"no pose generator for action `{name}`")

    def _stance_candidates(
        self, room: str, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        """The room's nominal stance, then stances jittered around it."""
        nominal = self.instance.stance(room)
        found = 0
        for attempt in range(self.settings.base_samples):
            if found >= self.settings.samples_per_reference or time.perf_counter() > self.deadline:
                return
            jitter = (
                (0.0, 0.0, 0.0) if attempt == 0 else tuple(float(rng.uniform(-j, j)) for j in STANCE_JITTER)
            )
            base = (
                round(nominal[0] + jitter[0], 4),
                round(nominal[1] + jitter[1], 4),
                round(nominal[2] + jitter[2], 4),
            )
            if not self.shared.free(state.conf.with_base(base)) or not self._tray_lands(state, base):
                continue
            found += 1
            yield Candidate(
                {f"stance_{room}": base},
                base,
                f"stance in the {room} ({base[0]:.2f}, {base[1]:.2f}, {base[2]:.2f})",
            )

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

    def _grasp_candidates(
        self, obj: str, arm: str, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        if state.holding(arm) is not None or any(h.obj == obj for h in state.held):
            return
        yield from self.shared.ranked(self._grasp_samples_of(state, obj, arm, rng))

    def _grasp_samples_of(
        self, state: ManipulationState, obj: str, arm: str, rng: np.random.Generator
    ) -> Iterator[tuple[int, Candidate]]:
        """Cups across the top, fingers closing across the arm's direction give or take
        `approach_spread`; bowls by the rim on the arm's side, fingers closing across the rim."""
        piece = self.instance.piece(obj)
        arm_base = self.shared.arm_base(state.conf.base, arm)
        (x, y, z), _ = state.object_poses[obj]
        top = z + piece.height / 2
        facing = math.atan2(y - arm_base[0][1], x - arm_base[0][0])
        spread = self.settings.approach_spread
        for _ in range(self.settings.raw_samples):
            if time.perf_counter() > self.deadline:
                return
            if piece.kind == BOWL:
                rim = facing + math.pi + float(rng.uniform(-spread, spread))  # the rim nearer the arm
                mid = piece.radius - BOWL_WALL / 2
                point = (x + mid * math.cos(rim), y + mid * math.sin(rim), top - RIM_GRASP_DEPTH)
                yaw, what = rim + math.pi / 2, f"rim at {rim:.2f} rad"  # fingers close across yaw
            else:
                yaw = facing + float(rng.uniform(-spread, spread))
                point, what = (x, y, top - CUP_GRASP_DEPTH), f"from above, yaw {yaw:.2f} rad"
            tool = grasps.top_grasp_tool_pose(point, yaw)
            checked = self.shared.checked_grasp(
                state, obj, arm, tool, grasps.raised(tool, grasps.APPROACH_DISTANCE), TOP_SEEDS, rng
            )
            if checked is not None:
                yield checked[0], Candidate({f"grasp_{obj}": round(yaw, 4)}, checked[1], f"{obj}: {what}")

    def _carries(
        self, obj: str, arm: str, state: ManipulationState, rng: np.random.Generator, puts: Placements
    ) -> Iterator[Candidate]:
        """Each grasp of `obj` by `arm`, then each way `puts` sets it down from there: the two pose
        references of a compound action, bound together."""
        for grasp in self._grasp_candidates(obj, arm, state, rng):
            held = Attachment(arm, obj, grasp.data.tool_to_object)
            holding = ManipulationState(state.conf, state.object_poses, (*state.held, held), state.bindings)
            for put in puts(obj, arm, holding, rng):
                yield Candidate(
                    {**grasp.bindings, **put.bindings},
                    CarryData(grasp.data, put.data),
                    f"{grasp.description}; {put.description}",
                )

    def _setting_placements(
        self, obj: str, arm: str, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        setting = self.instance.piece(obj).setting
        return self._placements(obj, arm, setting, self.instance.dining.height, state, rng)

    def _placements(
        self,
        obj: str,
        arm: str,
        xy: tuple[float, float],
        support_z: float,
        state: ManipulationState,
        rng: np.random.Generator,
    ) -> Iterator[Candidate]:
        held = state.holding(arm)
        if held is None or held.obj != obj:
            return
        yield from self.shared.ranked(self._placement_samples_at(state, obj, arm, held, xy, support_z, rng))

    def _placement_samples_at(
        self,
        state: ManipulationState,
        obj: str,
        arm: str,
        held: Attachment,
        xy: tuple[float, float],
        support_z: float,
        rng: np.random.Generator,
    ) -> Iterator[tuple[int, Candidate]]:
        """The piece upright at `xy` on a surface at `support_z`, turned about its axis so that the
        hand comes from above on the arm's side; the hand rises straight up after letting go."""
        piece = self.instance.piece(obj)
        arm_base = self.shared.arm_base(state.conf.base, arm)
        rest = tuple(h for h in state.held if h.arm != arm)
        for _ in range(self.settings.raw_samples):
            if time.perf_counter() > self.deadline:
                return
            placed = piece_pose(piece, xy[0], xy[1], support_z, float(rng.uniform(-math.pi, math.pi)))
            tool = multiply(placed, invert(held.tool_to_object))
            q_place = self.shared.ik(arm_base, tool, TOP_SEEDS, rng)
            if q_place is None:
                continue
            q_above = self.shared.ik(arm_base, grasps.raised(tool), [q_place], rng)
            q_retreat = self.shared.ik(arm_base, grasps.raised(tool, RELEASE_LIFT), [q_place], rng)
            if q_above is None or q_retreat is None:
                continue
            self.shared.load(state)
            if not (
                self.shared.free(state.conf.with_arm(arm, q_above))
                and self.shared.free(state.conf.with_arm(arm, q_place))
            ):
                continue
            self.shared.load(ManipulationState(state.conf, {**state.object_poses, obj: placed}, rest))
            if not self.shared.free(state.conf.with_arm(arm, q_retreat)):
                continue
            yield (
                0,
                Candidate(
                    {f"place_{obj}": (round(xy[0], 4), round(xy[1], 4))},
                    PutdownData(arm, q_above, q_place, q_retreat, placed),
                    f"put {obj} at ({xy[0]:.2f}, {xy[1]:.2f}, {support_z:.3f})",
                ),
            )

    def _tray_placements(
        self, obj: str, arm: str, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        """The first free stack position of the tray."""
        tray = state.object_poses[TRAY]
        taken = [state.object_poses[o][0] for o in self._on_tray(state)]
        for spot in tray_spots(self.instance.tray, tray):
            if all(math.hypot(spot[0] - p[0], spot[1] - p[1]) > SPOT_TOLERANCE for p in taken):
                yield from self._placements(obj, arm, spot, tray[0][2] + self.instance.tray.floor, state, rng)
                return

    def _refusal(self, obj: str, below: str) -> Refusal | None:
        """The stackability module's answer to `obj` on `below`: None, or a refusal with every
        stacking of the instance it refuses, for either reason (both are properties of two pieces
        alone, wherever they stand, so the facts are true everywhere and one refusal does the work
        of all)."""
        reason = refusal_reason(self.instance.piece(obj), self.instance.piece(below))
        if reason is None:
            return None
        return Refusal(f"{obj} {reason} {below}", tuple(refused_stackings(self.instance.pieces)))

    def _stack_placements(
        self, obj: str, below: str, arm: str, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        """`obj` on or in `below`, a stacking the module allows. The stack's height needs no
        refusal: the task model only offers stackings within `MAX_STACK_HEIGHT` (`stack_height`),
        whose rises are rounded up; one the geometry finds taller is a fault of that model, not a
        fact to learn."""
        top, bottom = self.instance.piece(obj), self.instance.piece(below)
        (x, y, z), _ = state.object_poses[below]
        support = z - bottom.height / 2 + stacked_base(top, bottom)
        floor = state.object_poses[TRAY][0][2] + self.instance.tray.floor
        tall = support + REST_GAP + top.height - floor  # its top: it rests REST_GAP above `support`
        if tall > MAX_STACK_HEIGHT + HEIGHT_TOLERANCE:
            raise ValueError(
                f"the task model let {obj} stand on {below} {tall:.4f} m tall, "
                f"above the tray's {MAX_STACK_HEIGHT} m: its stack heights disagree with the geometry"
            )
        yield from self._placements(obj, arm, (x, y), support, state, rng)

    def _handoffs(
        self, obj: str, giver: str, taker: str, state: ManipulationState, rng: np.random.Generator
    ) -> Iterator[Candidate]:
        held = state.holding(giver)
        if held is None or held.obj != obj or state.holding(taker) is not None:
            return
        piece = self.instance.piece(obj)
        base = planar_pose(*state.conf.base)
        found = 0
        for _ in range(self.settings.raw_samples):
            if found >= self.settings.samples_per_reference or time.perf_counter() > self.deadline:
                return
            forward = HANDOFF_SPOT[0] + float(rng.uniform(-HANDOFF_JITTER[0], HANDOFF_JITTER[0]))
            lateral = HANDOFF_SPOT[1] + float(rng.uniform(-HANDOFF_JITTER[1], HANDOFF_JITTER[1]))
            spot = multiply(base, ((forward, lateral, 0.0), (0.0, 0.0, 0.0, 1.0)))[0]
            if not self._clear_spot(state, obj, (spot[0], spot[1]), piece.radius):
                continue
            for _, give in self._placement_samples_at(
                state, obj, giver, held, (spot[0], spot[1]), self._table_height(), rng
            ):
                after = self.shared.after_putdown(state, obj, give.data, {})
                take = next(self._grasp_samples_of(after, obj, taker, rng), None)
                if take is not None:
                    found += 1
                    yield Candidate(
                        {f"handoff_{obj}": (round(spot[0], 4), round(spot[1], 4))},
                        HandoffData(give.data, take[1].data),
                        f"hand {obj} over at ({spot[0]:.2f}, {spot[1]:.2f})",
                    )
                break

    def _clear_spot(self, state: ManipulationState, obj: str, xy: tuple[float, float], radius: float) -> bool:
        tray = multiply(invert(state.object_poses[TRAY]), ((xy[0], xy[1], 0.0), (0.0, 0.0, 0.0, 1.0)))[0]
        fx, fy = self.instance.tray.size[0] / 2, self.instance.tray.size[1] / 2
        if (
            not any(h.obj == TRAY for h in state.held)
            and abs(tray[0]) < fx + radius + 0.02
            and abs(tray[1]) < fy + radius + 0.02
        ):
            return False
        for name, pose in state.object_poses.items():
            if name in (obj, TRAY) or any(h.obj == name for h in state.held):
                continue
            gap = math.hypot(pose[0][0] - xy[0], pose[0][1] - xy[1])
            if gap < radius + self.instance.piece(name).radius + 0.03:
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

    # refinement ------------------------------------------------------------------------------
    def refine(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        name, args = action.name, action.args
        if name in MOVES:
            return self.shared.refine_move(action, candidate, state, index)
        if name in PICKS:
            return self.shared.pick_motion(
                str(action), index, args[0], candidate.data, state, candidate.bindings, explain_nothing
            )
        if name in PLACES:
            after = self.shared.after_putdown(state, args[0], candidate.data, candidate.bindings)
            what = f"{name} {args[0]}"
            return self.shared.putdown_motion(
                str(action), index, what, args[0], candidate.data, state, after, explain_nothing
            )
        if isinstance(candidate.data, Refusal):  # by the stackability module: no pose helps
            refusal: Refusal = candidate.data
            return StepFailure(refusal.message, lambda: list(refusal.facts), definite=True)
        if isinstance(candidate.data, CarryData):
            return self._refine_carry(action, candidate, state, index)
        if name == HANDOFF:
            return self._refine_handoff(action, candidate, state, index)
        if name == LIFT_TRAY:
            return self._refine_lift(action, candidate, state, index)
        return self._refine_set_down(action, candidate, state, index)

    def _refine_carry(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        """The pick, then the place, of a tray action, by the same hand."""
        data: CarryData = candidate.data
        obj, label = action.args[0], str(action)
        last = self._last_take
        if last is not None and last[0] is state and last[1] is data.take:
            taken = last[2]  # the same grasp with another place to put the piece: the same pick
        else:
            taken = self.shared.pick_motion(label, index, obj, data.take, state, {}, explain_nothing)
            self._last_take = (state, data.take, taken)
        if isinstance(taken, StepFailure):
            return StepFailure(f"{action.name} {obj}: {taken.message}")
        after = self.shared.after_putdown(taken.end, obj, data.put, candidate.bindings)
        put = self.shared.putdown_motion(
            label, index, f"{action.name} {obj}", obj, data.put, taken.end, after, explain_nothing
        )
        if isinstance(put, StepFailure):
            return StepFailure(put.message, segments=taken.segments)
        return StepSuccess(taken.segments + put.segments, put.end)

    def _refine_handoff(
        self, action: GroundAction, candidate: Candidate, state: ManipulationState, index: int
    ) -> StepSuccess | StepFailure:
        data: HandoffData = candidate.data
        obj = action.args[0]
        after = self.shared.after_putdown(state, obj, data.give, {})
        given = self.shared.putdown_motion(
            str(action), index, f"handoff {obj}", obj, data.give, state, after, explain_nothing
        )
        if isinstance(given, StepFailure):
            return given
        taken = self.shared.pick_motion(
            str(action), index, obj, data.take, given.end, candidate.bindings, explain_nothing
        )
        if isinstance(taken, StepFailure):
            return StepFailure(f"handoff {obj}: {taken.message}", segments=given.segments)
        return StepSuccess(given.segments + taken.segments, taken.end)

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
