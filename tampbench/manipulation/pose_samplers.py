"""The refiner's pose generators: base poses from which an object can be grasped or put down,
side grasps of an object, and put-down locations on the table, each drawn by seed and ranked by the
movables their key poses touch."""

from __future__ import annotations

import math
import time
from collections.abc import Iterator, Sequence
from typing import Any

import numpy as np

from tampbench.interface.refinement import Candidate
from tampbench.manipulation import grasps
from tampbench.manipulation.approaches import (
    APPROACH_HALF_WIDTH,
    FAILED_CORRIDOR,
    approach_of,
    approaches_from,
    in_the_way,
    segment_distance,
)
from tampbench.manipulation.pose_references import (
    grasp_ref,
    placement_location,
)
from tampbench.manipulation.putdown_locations import PutdownLocations
from tampbench.manipulation.refinement_data import REACH_SEEDS, PickData
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.straight_legs import StraightLegs
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.robot import ArmConf
from tampbench.world.transforms import Pose, invert, multiply, yaw_quat

BASE_CHUNK = 30  # raw base-pose draws whose nominal grasps are solved in one IK batch
BEHIND = (0.12, 0.32)  # metres behind a side grasp where wrist and forearm pass low over the table


class PoseSamplers(PutdownLocations, StraightLegs):
    """The pose generators of base poses, grasps and put-down locations."""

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
    ) -> Iterator[tuple[tuple[bool, int, int, int, int, int], Candidate]]:
        """Base poses, each with its rank: behind a passage barely wider than the base (last: its
        base path rarely succeeds), then the movables its nominal grasp (and, for a grasp, the
        stretch behind it) runs into, those the plan does not pick later first. Raw samples are
        drawn in chunks, and the IK of a chunk's nominal grasps solved in one batch."""
        arms = self.scene.instance.arms
        reach_ignore = self._reach_ignore(obj or placing)
        failed = None if obj is None else self._failed_approach(state, obj)
        waiting = frozenset() if obj is None else self._waiting_for(state, obj)
        for _ in range(0, self.settings.base_samples, BASE_CHUNK):
            proposals = []
            self.load(state)  # generators are lazy: refinement may have loaded another state
            for draw in range(BASE_CHUNK):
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
                    focus_xy = focus_xy or self._sample_location(state, placing, rng, keep_clear, avoid, loc)
                    if focus_xy is None:
                        continue
                    bindings[loc] = focus_xy
                    bindings[f"_for_{target_ref}"] = state.held_object(placing)
                    focus = self.resting_point(placing, focus_xy)
                facing = None
                if placing is not None:  # where fixed bodies leave the hand a few ways in: along one
                    room = self.hand_room.approaches(focus, self.scene.instance.obj(placing).radius)
                    if 0 < len(room) < len(self.hand_room.directions):
                        facing = room[int(rng.integers(len(room)))]
                if failed is not None and draw % 2 == 0:
                    # every second draw: the arm behind the failed grasp, so that it reaches it again
                    # (by draw, not by proposal: where no base stands behind it the others still come)
                    facing = failed[0]
                proposal = self._propose_base(focus, arm, state, rng, obj, facing, placing)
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
                cramped = self.reachable_floor.behind_a_narrow(base)
                yield (
                    (cramped, *in_the_way(touched, later, self.goal_objects, waiting)),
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
            if segment_distance((ox, oy), a, b) < APPROACH_HALF_WIDTH + radius
        }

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
        placing: str | None = None,
    ) -> tuple[tuple[float, float, float], Pose] | None:
        """A base pose facing `focus` within bounds and free of the scene, with the nominal grasp
        its arm must reach (a side grasp facing the arm); None when the draw fails. `facing`: an
        approach direction the arm should lie behind (within 0.2 rad). A draw outside the bounds,
        whose base or torso stands inside a fixed body (`base_footprint`), or in a pocket of the
        floor the base cannot drive into (`reachable_floor`), costs nothing but arithmetic: up to
        `base_redraws` are drawn until one lies inside, clear of them and within reach."""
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
            if self.sideways_bases and rng.random() < 0.5:  # the arm's side toward the focus
                yaw -= side * math.pi / 2
            base = (
                arm_xy[0] - (ox * math.cos(yaw) - oy * math.sin(yaw)),
                arm_xy[1] - (ox * math.sin(yaw) + oy * math.cos(yaw)),
                yaw,
            )
            if (
                all(
                    lo_ <= v <= hi_
                    for v, lo_, hi_ in zip(base, self.base_lower, self.base_upper, strict=False)
                )
                and not self.base_footprint.blocks(base)
                and self.reachable_floor.reaches(base)
            ):
                break
        else:
            return None
        if not self.free(state.conf.with_base(base)):
            return None
        approach = math.atan2(focus[1] - arm_xy[1], focus[0] - arm_xy[0])
        if placing is not None and self.place_reach is not None:
            return base, self.place_reach(focus, approach, placing, state)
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

    def side_tool(
        self,
        state: ManipulationState,
        obj: str,
        point: tuple[float, float, float],
        approach: float,
        roll: float,
    ) -> Pose:
        """The side grasp of `obj` at `point` from `approach`: moved back toward the gripper by
        `grasp_setback` (an object deeper than the fingers are long is held near its face), tilted
        down by `grasp_pitch` (an object low above its surface)."""
        back = self.grasp_setback(state, obj, approach) if self.grasp_setback is not None else 0.0
        if back > 0.0:
            point = (point[0] - back * math.cos(approach), point[1] - back * math.sin(approach), point[2])
        pitch = self.grasp_pitch(state, obj) if self.grasp_pitch is not None else 0.0
        return grasps.side_grasp_tool_pose(point, approach, roll, pitch)

    def _approach_yaws(
        self,
        arm_base: Pose,
        focus: tuple[float, float, float],
        rng: np.random.Generator,
        faces: Sequence[float] = (),
    ) -> Iterator[tuple[float, float]]:
        """(approach, roll) of side grasps: around the arm-to-object direction, or, when the
        object can be held by some `faces` only (a box's), each such approach within a right angle
        of that direction, nearest first, with either roll."""
        direction = math.atan2(focus[1] - arm_base[0][1], focus[0] - arm_base[0][0])
        if faces:
            for face in approaches_from(faces, direction):
                for roll in grasps.ROLLS:
                    yield (round(math.remainder(face, math.tau), 6), float(roll))
            return
        spread = self.settings.approach_spread
        for _ in range(self.settings.raw_samples):
            yield (
                direction + float(rng.uniform(-spread, spread)),
                float(grasps.ROLLS[int(rng.integers(len(grasps.ROLLS)))]),
            )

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
        tool = self.side_tool(state, obj, point, approach, roll)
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

    def _waiting_for(self, state: ManipulationState, obj: str) -> frozenset[str]:
        """The movables whose remembered failed grasp `obj` stands in the way of (within the hand's
        half-width of the FAILED_CORRIDOR behind them): each waits for `obj` to move, so a pose of
        `obj` with one of them in its way would make a cycle."""
        if obj not in state.object_poses:
            return frozenset()
        x, y = state.object_poses[obj][0][:2]
        radius = self.scene.instance.obj(obj).radius
        waiting = set()
        for other, ox, oy, _ in self._resting(state, obj):
            failed = self._failed_approach(state, other)
            if failed is None:
                continue
            back = (ox - FAILED_CORRIDOR * math.cos(failed[0]), oy - FAILED_CORRIDOR * math.sin(failed[0]))
            if segment_distance((x, y), (ox, oy), back) < APPROACH_HALF_WIDTH + radius:
                waiting.add(other)
        return frozenset(waiting)

    def _grasp_samples(
        self,
        state: ManipulationState,
        obj: str,
        arm: str,
        grasp_ref: str,
        rng: np.random.Generator,
        later: frozenset[str] = frozenset(),
    ) -> Iterator[tuple[tuple[int, int, int, int, int], Candidate]]:
        """Side grasps around the arm-to-object direction; IK of all raw samples' grasps in one
        batch, then, in order, each reached grasp's approach and lift drawn and checked (legs only
        for the samples the generator gets to before its pool is full)."""
        arm_base = self.arm_base(state.conf.base, arm)
        point = self.grasp_point(state, obj)
        faces = self.grasp_yaws(state, obj) if self.grasp_yaws is not None else ()
        approaches = list(self._approach_yaws(arm_base, point, rng, faces))
        tools = [self.side_tool(state, obj, point, approach, roll) for approach, roll in approaches]
        q_grasps = self.ik_many([arm_base], tools, [REACH_SEEDS] * len(tools), rng)
        reached = [i for i, q in enumerate(q_grasps) if q is not None]
        context = (arm, state.conf.base, state.object_poses[obj])
        waiting = self._waiting_for(state, obj)
        for i in reached:
            if time.perf_counter() > self.deadline:
                return
            tool, q = tools[i], q_grasps[i]
            assert q is not None
            back, lift = self.legs_out(
                arm_base, q, tool, (grasps.backed_off(tool, approaches[i][0]), grasps.raised(tool)), rng
            )
            if back is None or lift is None:
                continue
            checked = self.pick_checked(state, obj, arm, back[::-1], lift)
            if checked is None:
                continue
            touched, data = checked
            approach, roll = approaches[i]
            touched = touched | self._behind_grasp(state, obj, approach)
            yield (
                in_the_way(touched, later, self.goal_objects, waiting),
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
        back, lift = self.legs_out(arm_base, q_grasp, tool, (pregrasp, grasps.raised(tool)), rng)
        if back is None or lift is None:
            return None
        checked = self.pick_checked(state, obj, arm, back[::-1], lift)
        return None if checked is None else (len(checked[0]), checked[1])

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
        direction; IK of all raw samples' places in one batch, then each reached place's descent
        and retreat drawn and checked in order, as `_grasp_samples` does."""
        arm_base = self.arm_base(state.conf.base, arm)
        center = self.resting_point(obj, location)
        # rotate the held object about its axis so that the gripper approaches along each approach
        held_approach = approach_of(invert(held.tool_to_object))
        yaws = self.placement_yaws(obj, loc) if self.placement_yaws is not None else ()
        if yaws:  # the object must stand at one of these yaws: the approach that puts it so
            direction = math.atan2(center[1] - arm_base[0][1], center[0] - arm_base[0][0])
            approaches = approaches_from(
                [math.remainder(yaw + held_approach, math.tau) for yaw in yaws], direction
            )
        else:
            approaches = [approach for approach, _roll in self._approach_yaws(arm_base, center, rng)]
        if self.placement_check is not None:  # the object's footprint at the yaw each approach gives it
            approaches = [
                a
                for a in approaches
                if self.placement_check(
                    obj, loc, center[0], center[1], math.remainder(a - held_approach, math.tau)
                )
            ]
        tools = [
            multiply((center, yaw_quat(approach - held_approach)), invert(held.tool_to_object))
            for approach in approaches
        ]
        q_places = self.ik_many([arm_base], tools, [REACH_SEEDS] * len(tools), rng)
        reached = [i for i, q in enumerate(q_places) if q is not None]
        for i in reached:
            if time.perf_counter() > self.deadline:
                return
            tool, q = tools[i], q_places[i]
            assert q is not None
            up, retreat = self.legs_out(
                arm_base, q, tool, (grasps.raised(tool), grasps.backed_off(tool, approach_of(tool))), rng
            )
            if up is None or retreat is None:
                continue
            checked = self.putdown_checked(state, obj, arm, held, up[::-1], retreat)
            if checked is None:
                continue
            touched, data = checked
            approach = approaches[i]
            yield (
                len(touched),
                Candidate(
                    {f"gpd_{obj}_{loc}": round(approach, 4)},
                    data,
                    f"put {obj} at {loc}: approach {approach:.2f} rad",
                ),
            )
