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
from collections.abc import Iterator, Sequence
from dataclasses import replace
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
from tampbench.domains.dinner_layout.placements import Placements
from tampbench.domains.dinner_layout.refiner_data import (
    RIM_GRASP_DEPTH,
    STANCE_JITTER,
    CarryData,
    HandoffData,
    Refusal,
    explain_nothing,
)
from tampbench.domains.dinner_layout.scene import (
    TRAY,
    DinnerScene,
    pieces_on_tray,
)
from tampbench.domains.dinner_layout.spec import BOWL, DinnerInstance
from tampbench.domains.dinner_layout.stack_height import BOWL_WALL
from tampbench.domains.dinner_layout.stackability import CUP_GRASP_DEPTH
from tampbench.domains.dinner_layout.tray_handling import TrayHandling
from tampbench.interface.refinement import Candidate, StepFailure, StepSuccess
from tampbench.manipulation import grasps
from tampbench.manipulation.refinement_data import TOP_SEEDS, PickData, RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.robot import RobotConf


class DinnerRefiner(Placements, TrayHandling):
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
