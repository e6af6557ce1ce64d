"""A box held one way that cannot be put down at its goal pose is put down elsewhere and taken
again (`grasp-unfit`, manipulation/goal_places_model.py; the tabletop refiner's `grasp_unfit`).
move_regrasp: `green` starts in a bay open toward the room, where the hand can only come at it
along +x (across its 7 cm); it must end turned a right angle in a 20 cm slot, where the 20.4 cm
hand can only come along +x too, so across its 3 cm, and at most 1.9 cm deep (the palm stays
outside the slot)."""

from __future__ import annotations

import math
from dataclasses import replace

from tampbench.config.problem import load_problem
from tampbench.domains.tabletop import model, spec
from tampbench.manipulation import grasps
from tampbench.manipulation.state import ManipulationState
from tampbench.taskplan.pddl import GroundAction, apply, unmet_preconditions
from tampbench.world.collision import Attachment
from tampbench.world.transforms import invert, multiply, yaw_quat
from tests.domains.published_refiners import published_refiner
from tests.paths import ROOT

FROM_THE_ROOM = 0.0  # the approach heading +x, into a bay's open side
OPEN = (1.9, 0.6)  # a spot on table1 clear of the bays (x 1.5-1.85, y -0.4-0.45)


def held(refiner, state: ManipulationState, approach: float, back: float | None = None) -> Attachment:  # type: ignore[no-untyped-def]
    """`green` held by the right hand as the side grasp from `approach` takes it in `state`, or
    with its tool point `back` behind the box's middle."""
    pose = state.object_poses["green"]
    tool = refiner.side_tool(state, "green", pose[0], approach, 0.0)
    if back is not None:
        (x, y, z), c, s = pose[0], math.cos(approach), math.sin(approach)
        tool = grasps.side_grasp_tool_pose((x - back * c, y - back * s, z), approach, 0.0, 0.0)
    return Attachment("right", "green", multiply(invert(tool), pose))


def test_the_grasp_green_starts_with_does_not_fit_its_slot_and_one_across_its_end_does() -> None:
    with published_refiner("move_regrasp") as refiner:
        start = refiner.initial_state()
        assert refiner.grasp_unfit(start, held(refiner, start, FROM_THE_ROOM), "gl_green")
        # in the open, turned: taken across its end from the side that faces the room at its goal
        z = start.object_poses["green"][0][2]
        there = replace(start, object_poses={**start.object_poses, "green": ((*OPEN, z), yaw_quat(0.0))})
        end_on = -math.pi / 2  # +x once it stands at its goal yaw (pi/2)
        back = refiner.grasp_setback(there, "green", end_on)
        assert abs(0.035 - back - 0.015) < 1e-9  # 1.5 cm deep: the palm stays out of the slot
        assert not refiner.grasp_unfit(there, held(refiner, there, end_on), "gl_green")
        # the nominal 3 cm would not fit the slot
        assert refiner.grasp_unfit(there, held(refiner, there, end_on, back=0.035 - 0.03), "gl_green")


def test_an_empty_base_generator_for_the_slot_is_explained_as_an_unfit_grasp() -> None:
    with published_refiner("move_regrasp") as refiner:
        start = refiner.initial_state()
        holding = replace(start, held=(held(refiner, start, FROM_THE_ROOM),))
        plan = [GroundAction("move", ("bp_green", "bgl_green"))]
        facts, why = refiner.explain_empty(plan, 0, holding)
        assert facts == [("grasp-unfit", "green", "gl_green")] and "green" in why
        assert refiner.explain_empty([GroundAction("move", ("bp_green", "bgl_blue"))], 0, holding) is None
        assert refiner.explain_empty(plan, 0, start) is None  # nothing held


def test_an_unfit_grasp_sends_the_box_elsewhere_until_it_is_picked_again() -> None:
    instance = spec.generate(load_problem(ROOT / "problems/published/move_regrasp.yaml").spec, 0)
    problem = model.initial_problem(instance)
    assert any(p[0] == "grasp-unfit" for p in problem.domain.predicates)
    held_there = {("in", "green", "right"), ("holding", "green"), ("grasp-unfit", "green", "gl_green")}
    state = (problem.init - {("empty", "right"), ("on-table", "green")}) | held_there
    to_goal = GroundAction("putdown", ("green", "right", "bgl_green", "gl_green"))
    assert unmet_preconditions(problem, state | {("robot-at", "bgl_green")}, to_goal)
    aside = GroundAction("putdown", ("green", "right", "bpd_green", "pdp_green"))
    state = apply(problem, state | {("robot-at", "bpd_green")}, aside)
    state = apply(
        problem,
        state | {("robot-at", "bp_green")},
        GroundAction("pick", ("green", "right", "bp_green", "gp_green")),
    )
    assert ("grasp-unfit", "green", "gl_green") not in state
    assert not unmet_preconditions(problem, state | {("robot-at", "bgl_green")}, to_goal)
