"""The hand's straight legs (a pick's approach and lift, a put-down's descent and retreat) as
straight lines of the tool: inverse kinematics at waypoints every `LEG_STEP` along the line, from
the contact configuration (the grasp, the place) outwards, each waypoint seeded by the one before
(the same redundancy angle and branch), so that the leg is one smooth family of solutions.

A joint-space line between a leg's two ends bends the tool off its line: by 3.6-8.5 mm over the
10 cm approach of `invert`'s 7 cm boxes, which the open Panda hand (8 cm) clears by 5 mm a side,
so the fingers met the box they were to grasp in 32 of its first 71 blocked legs; and where the
two ends' solutions lie on different branches, by 20-28 cm. Between waypoints 2 cm apart it bends
by a fraction of a millimetre."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from tampbench.manipulation.refinement_data import PickData, PutdownData
from tampbench.manipulation.scene_toolkit import SceneToolkit
from tampbench.manipulation.state import ManipulationState
from tampbench.world.collision import Attachment
from tampbench.world.robot import ArmConf
from tampbench.world.transforms import Pose, invert, multiply

LEG_STEP = 0.02  # metres of tool motion between waypoints
MAX_JUMP = 0.3  # rad: a larger change of one joint between waypoints is a switch of branch: refused
# other solutions of the contact pose tried, each from one random seed, when a leg cannot be drawn
# from the first: the first may lie near a joint limit the leg runs into. Measured on dinner's shelf
# (the first grasp from 48 sampled bases: 15 legs failed, 8 drawn from another solution; rearrangement_6:
# 8 and 7) and on pink1 from one base close to the shelf, 20 rng seeds: a free grasp from 9 without
# redraws, 17 with 3, 20 with 6
LEG_REDRAWS = 6

Leg = tuple[ArmConf, ...]  # joint configurations along a straight leg, from one end to the other


class StraightLegs(SceneToolkit):
    """Straight legs of the tool, as the pose samplers draw and check them."""

    def legs_from(
        self,
        arm_base: Pose,
        contacts: Sequence[ArmConf],
        contact_tools: Sequence[Pose],
        far_tools: Sequence[Pose],
        rng: np.random.Generator,
    ) -> list[Leg | None]:
        """For each contact configuration (its tool at `contact_tools[i]`), the leg to the tool
        pose `far_tools[i]` (same orientation), from the contact to the far end inclusive; None
        where a waypoint has no solution near the one before."""
        lines = [_line(near[0], far[0], LEG_STEP) for near, far in zip(contact_tools, far_tools, strict=True)]
        legs: list[list[ArmConf] | None] = [[q] for q in contacts]
        for step in range(max((len(line) for line in lines), default=0)):
            live = [i for i, leg in enumerate(legs) if leg is not None and step < len(lines[i])]
            if not live:
                break
            targets = [(lines[i][step], far_tools[i][1]) for i in live]
            seeds = [[legs[i][-1]] for i in live]  # type: ignore[index]
            answers = self.ik_many([arm_base], targets, seeds, rng, random_seeds=0)
            for i, q in zip(live, answers, strict=True):
                leg = legs[i]
                assert leg is not None
                if q is None or max(abs(a - b) for a, b in zip(q, leg[-1], strict=True)) > MAX_JUMP:
                    legs[i] = None
                else:
                    leg.append(q)
        return [None if leg is None else tuple(leg) for leg in legs]

    def legs_out(
        self,
        arm_base: Pose,
        contact: ArmConf,
        contact_tool: Pose,
        far_tools: tuple[Pose, Pose],
        rng: np.random.Generator,
    ) -> tuple[Leg | None, Leg | None]:
        """The two legs from one contact configuration (a grasp's approach and lift, a place's
        descent and retreat), each from the contact outwards, drawn in one batch; where one cannot
        be drawn, both from up to `LEG_REDRAWS` other solutions of the contact pose, the first that
        gives both (each leg starts at its contact configuration: callers take it from there)."""
        first, second = self.legs_from(arm_base, [contact] * 2, [contact_tool] * 2, far_tools, rng)
        for _ in range(LEG_REDRAWS):
            if first is not None and second is not None:
                break
            other = self.ik(arm_base, contact_tool, (), rng, random_seeds=1)
            if other is None:
                continue
            first, second = self.legs_from(arm_base, [other] * 2, [contact_tool] * 2, far_tools, rng)
        return first, second

    def pick_checked(
        self, state: ManipulationState, obj: str, arm: str, approach: Leg, lift: Leg
    ) -> tuple[set[str], PickData] | None:
        """A grasp's poses and straight legs (`approach` from the pregrasp to the grasp, `lift`
        from the grasp to the raise) checked against everything but the other movables, with the
        movables its poses touch; None when a check fails."""
        robot = self.scene.robot
        grip: list[Pose] = []

        def take() -> None:
            robot.set_conf(state.conf.with_arm(arm, approach[-1]))
            grip.append(multiply(invert(robot.tool_pose(arm)), state.object_poses[obj]))
            self.load(state, (*state.held, Attachment(arm, obj, grip[0])))

        touched = self._legs_checked(state, obj, arm, (approach, lift), self.generator_ignore(obj), take)
        if touched is None:
            return None
        return touched, PickData(arm, approach[0], approach[-1], lift[-1], grip[0], (approach, lift))

    def putdown_checked(
        self, state: ManipulationState, obj: str, arm: str, held: Attachment, descent: Leg, retreat: Leg
    ) -> tuple[set[str], PutdownData] | None:
        """A put-down's poses and straight legs (`descent` from above to the place, `retreat` from
        the place back), checked as `pick_checked` checks a grasp's."""
        robot = self.scene.robot
        placed: list[Pose] = []

        def let_go() -> None:
            robot.set_conf(state.conf.with_arm(arm, descent[-1]))
            placed.append(multiply(robot.tool_pose(arm), held.tool_to_object))
            self.load(state, [h for h in state.held if h.arm != arm])
            self.scene.world.set_pose(obj, placed[0])

        touched = self._legs_checked(state, obj, arm, (descent, retreat), self.movables - {obj}, let_go)
        if touched is None:
            return None
        legs = (descent, retreat)
        return touched, PutdownData(arm, descent[0], descent[-1], retreat[-1], placed[0], legs)

    def _legs_checked(
        self,
        state: ManipulationState,
        obj: str,
        arm: str,
        legs: tuple[Leg, Leg],
        others: frozenset[str],
        contact: Callable[[], None],
    ) -> set[str] | None:
        """The leg into the contact and the leg out of it, their ends and waypoints, free of all but
        `others` (`contact` sets the scene after the hand takes or lets go); the movables the three
        key poses touch, or None when a check fails. The waypoints are 2 cm of tool motion apart;
        refinement re-checks each leg at `check_resolution` (`Motions.manoeuvre`), at about ten
        times the cost."""
        conf, (into, out_of) = state.conf, legs
        self.load(state)
        valid = self.arm_valid(conf, arm, others)
        if not (valid(into[0]) and valid(into[-1]) and all(map(valid, into[1:-1]))):
            return None
        contact()
        if not (valid(out_of[-1]) and all(map(valid, out_of[:-1]))):
            return None
        touched = self._touched(conf.with_arm(arm, out_of[-1]), obj)
        self.load(state)
        touched |= self._touched(conf.with_arm(arm, into[0]), obj)
        touched |= self._touched(conf.with_arm(arm, into[-1]), obj)
        return touched


def _line(start: Sequence[float], end: Sequence[float], step: float) -> list[tuple[float, float, float]]:
    """Points from `start` (excluded) to `end` (included) at most `step` apart."""
    n = max(1, math.ceil(math.dist(start, end) / step))
    return [
        tuple(float(a + (b - a) * k / n) for a, b in zip(start, end, strict=True)) for k in range(1, n + 1)
    ]  # type: ignore[misc]
