"""The dinner layout's put-down locations: a piece's place setting, the tray's spots, a stack
(checked by the stackability module), and the spot in front of the robot where a handoff sets a
piece down."""

from __future__ import annotations

import math
import time
from collections.abc import Iterator

import numpy as np

from tampbench.domains.dinner_layout.refiner_data import (
    HANDOFF_JITTER,
    HANDOFF_SPOT,
    HEIGHT_TOLERANCE,
    RELEASE_LIFT,
    SPOT_TOLERANCE,
    HandoffData,
    Refusal,
)
from tampbench.domains.dinner_layout.scene import (
    TRAY,
    DinnerScene,
    piece_pose,
    tray_spots,
)
from tampbench.domains.dinner_layout.spec import DinnerInstance
from tampbench.domains.dinner_layout.stack_height import MAX_STACK_HEIGHT, stacked_base
from tampbench.domains.dinner_layout.stackability import refusal_reason, refused_stackings
from tampbench.interface.refinement import Candidate
from tampbench.manipulation import grasps
from tampbench.manipulation.refinement_data import TOP_SEEDS, PutdownData, RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import REST_GAP
from tampbench.world.collision import Attachment
from tampbench.world.transforms import invert, multiply, planar_pose


class Placements:
    """Where a piece can be set down: at its place setting, on a tray spot, on a stack (unless the
    stackability module refuses it), or in front of the robot for a handoff."""

    # set by `DinnerRefiner.__init__`
    instance: DinnerInstance
    settings: RefinerSettings
    scene: DinnerScene
    deadline: float
    shared: PickPlaceRefiner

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
