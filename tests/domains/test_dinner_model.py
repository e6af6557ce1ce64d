"""The dinner-layout PDDL model (groundwork for the domain), planned for real by fd-seq-opt-lmcut:
cost-optimal plans carry one pair by hand and more on the tray, avoid learned unstackable pairs,
keep the tray's stacks within its height, and prefer the hand on an object's side."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from tampbench.config.problem import load_problem
from tampbench.domains.dinner_layout.model import DINING, DOMAIN
from tampbench.domains.dinner_layout.model import initial_problem as model_problem
from tampbench.domains.dinner_layout.spec import CUP, Piece
from tampbench.domains.dinner_layout.stack_height import height_facts
from tampbench.domains.dinner_layout.tray_load import count_loads
from tampbench.features import Feature
from tampbench.taskplan.base import PlannerLimits, TaskStatus
from tampbench.taskplan.pddl import (
    ActionSchema,
    Domain,
    GroundAction,
    Problem,
    Quantified,
    apply,
    plan_cost,
    reaches_goal,
    unmet_preconditions,
)
from tampbench.taskplan.registry import make_task_planner
from tests.paths import ROOT

pytestmark = pytest.mark.slow


def solve(problem: Problem, folder: Path) -> list[GroundAction]:
    result = make_task_planner("fd-seq-opt-lmcut").solve(problem, folder, PlannerLimits(time_s=60))
    assert result.status is TaskStatus.SOLVED, result.message
    assert result.plan is not None and reaches_goal(problem, result.plan)
    return list(result.plan)


def initial_problem(
    name: str,
    objects: list[str],
    sides: dict[str, str],
    settings: dict[str, str],
    slots: int,
    *,
    height: float = 0.05,
) -> Problem:
    """The model's problem with every object a cup of `height` (its stack heights from geometry)."""
    cups = [Piece(o, CUP, 0.06, height, 0.0, 0.0, (0.0, 0.0), 0) for o in objects]
    return model_problem(name, objects, sides, settings, slots, heights=height_facts(cups))


def layout(n: int, side: str = "left", slots: int = 4, height: float = 0.05) -> Problem:
    objects = [f"o{i}" for i in range(n)]
    sides = {o: side for o in objects}
    return initial_problem("t", objects, sides, dict(sides), slots, height=height)


def test_the_model_needs_no_axioms_and_no_quantifiers() -> None:
    assert Feature.QUANTIFIED_PRECONDITIONS not in DOMAIN.features
    assert Feature.ACTION_COSTS in DOMAIN.features


def test_the_tray_is_loaded_in_the_kitchen_only() -> None:
    problem = layout(1)
    height = next(f[2] for f in problem.init if f[0] == "base-top")
    onto_tray = GroundAction("put-on-tray", ("o0", "left", "kitchen", "n0", "n1", height))
    assert not unmet_preconditions(problem, problem.init, onto_tray)  # from the table, in one action
    state = problem.init
    for step in [
        GroundAction("lift-tray", ("kitchen", "left", "right")),
        GroundAction("move-with-tray", ("kitchen", "dining")),
        GroundAction("set-tray-down", ("dining", "left", "right")),
        GroundAction("move", ("dining", "kitchen")),
        GroundAction("pick-near", ("o0", "left", "kitchen")),
        GroundAction("move", ("kitchen", "dining")),
    ]:
        state = apply(problem, state, step)
    in_dining = GroundAction("put-on-tray", ("o0", "left", "dining", "n0", "n1", height))
    assert "needs (kitchen-room dining)" in unmet_preconditions(problem, state, in_dining)


def test_a_piece_leaves_the_tray_only_for_its_setting() -> None:
    problem = layout(1)
    height = next(f[2] for f in problem.init if f[0] == "base-top")
    loaded = apply(
        problem, problem.init, GroundAction("put-on-tray", ("o0", "left", "kitchen", "n0", "n1", height))
    )
    assert ("holding", "o0", "left") not in loaded and ("on-tray", "o0") in loaded  # never held between
    serve = GroundAction("serve-from-tray", ("o0", "left", "kitchen", "n0", "n1"))
    assert "needs (dining-room kitchen)" in unmet_preconditions(problem, loaded, serve)
    state = loaded
    for step in [
        GroundAction("lift-tray", ("kitchen", "left", "right")),
        GroundAction("move-with-tray", ("kitchen", "dining")),
        GroundAction("set-tray-down", ("dining", "left", "right")),
        GroundAction("serve-from-tray", ("o0", "left", "dining", "n0", "n1")),
    ]:
        state = apply(problem, state, step)
    assert ("placed", "o0") in state and ("on-tray", "o0") not in state and ("tray-stacks", "n0") in state


def test_one_pair_is_carried_by_hand(tmp_path: Path) -> None:
    plan = solve(layout(2), tmp_path)
    assert not any("tray" in a.name for a in plan)
    assert [a.name for a in plan].count("move") == 1


def test_three_objects_go_on_the_tray(tmp_path: Path) -> None:
    problem = layout(3)
    plan = solve(problem, tmp_path)
    names = [a.name for a in plan]
    assert "lift-tray" in names and "move-with-tray" in names and "move" not in names
    assert plan_cost(problem, plan) < 3 * 20  # cheaper than two trips by hand


def test_a_learned_unstackable_pair_is_avoided(tmp_path: Path) -> None:
    # two tray slots for three objects: one must be stacked on another
    problem = layout(3, slots=2)
    first = solve(problem, tmp_path / "first")
    stacked = next(a for a in first if a.name == "stack-on-tray")
    top, bottom = stacked.args[:2]
    learned = problem.with_init(problem.init | {("unstackable", top, bottom)})
    second = solve(learned, tmp_path / "second")
    assert all(a.args[:2] != (top, bottom) for a in second if a.name == "stack-on-tray")


def test_no_stack_stands_taller_than_the_tray_allows(tmp_path: Path) -> None:
    # 9 cm cups, one stack position: two cups stack (18 cm), a third would stand 27 cm tall
    problem = layout(3, slots=1, height=0.09)
    plan = solve(problem, tmp_path)
    assert [a.name for a in plan].count("stack-on-tray") <= 1  # not all three on the tray at once
    assert plan_cost(problem, plan) > plan_cost(
        layout(3, slots=1, height=0.05), solve(layout(3, slots=1), tmp_path / "low")
    )


def test_an_object_on_the_right_is_taken_with_the_right_hand(tmp_path: Path) -> None:
    problem = initial_problem("t", ["cup"], {"cup": "right"}, {"cup": "right"}, 4)
    plan = solve(problem, tmp_path)
    picks = [a for a in plan if a.name.startswith("pick")]
    assert [(a.name, a.args[1]) for a in picks] == [("pick-near", "right")]
    places = [a for a in plan if a.name.startswith("place")]
    assert places[0].name == "place-near" and places[0].args[2] == DINING


def test_a_handoff_when_the_object_and_its_setting_are_on_different_sides(tmp_path: Path) -> None:
    problem = initial_problem("t", ["cup"], {"cup": "right"}, {"cup": "left"}, 4)
    plan = solve(problem, tmp_path)
    names = [a.name for a in plan]
    assert "handoff" in names and "pick-near" in names and "place-near" in names


def test_the_cost_optimal_planners_agree_on_the_cost(tmp_path: Path) -> None:
    problem = initial_problem(
        "t",
        ["a", "b", "c", "d"],
        {"a": "left", "b": "right", "c": "left", "d": "right"},
        {"a": "right", "b": "left", "c": "left", "d": "right"},
        2,
    )
    costs = {}
    for name in ("fd-seq-opt-lmcut", "fd-seq-opt-ipdb", "fd-seq-opt-blind"):
        result = make_task_planner(name).solve(problem, tmp_path / name, PlannerLimits(time_s=60))
        assert result.status is TaskStatus.SOLVED and result.plan is not None, name
        assert reaches_goal(problem, result.plan)
        costs[name] = plan_cost(problem, result.plan)
    assert len(set(costs.values())) == 1, costs


def _hand_by_hand(problem: Problem) -> Problem:
    """The same problem in the model as it was until 2026-12-17: a piece goes onto the tray from a
    hand and comes off it into a hand, in either room, so it can also be re-stacked."""
    tray = ("tray-in", "?r"), ("tray-down",), ("robot-in", "?r")
    no_top = Quantified((("?t", "height"),), ("top-at", "?o", "?t"))
    o, b, g, r, n, m = (
        ("?o", "obj"),
        ("?b", "obj"),
        ("?g", "gripper"),
        ("?r", "room"),
        ("?n", "count"),
        ("?m", "count"),
    )
    t, u = ("?t", "height"), ("?u", "height")
    hand = (
        ActionSchema(
            name="put-from-hand",
            parameters=(o, g, r, n, m, t),
            pre=(
                *tray,
                ("holding", "?o", "?g"),
                ("kitchen-room", "?r"),
                ("tray-stacks", "?n"),
                ("next", "?n", "?m"),
                ("base-top", "?o", "?t"),
            ),
            add=(
                ("on-tray", "?o"),
                ("on-tray-base", "?o"),
                ("empty", "?g"),
                ("tray-stacks", "?m"),
                ("top-at", "?o", "?t"),
            ),
            delete=(("holding", "?o", "?g"), ("tray-stacks", "?n")),
            cost=1,
        ),
        ActionSchema(
            name="stack-from-hand",
            parameters=(o, b, g, r, t, u),
            pre=(
                *tray,
                ("holding", "?o", "?g"),
                ("kitchen-room", "?r"),
                ("on-tray", "?b"),
                ("clear", "?b"),
                ("top-at", "?b", "?t"),
                ("rise", "?o", "?b", "?t", "?u"),
            ),
            pre_not=(("unstackable", "?o", "?b"),),
            add=(("on-tray", "?o"), ("on", "?o", "?b"), ("empty", "?g"), ("top-at", "?o", "?u")),
            delete=(("holding", "?o", "?g"), ("clear", "?b")),
            cost=1,
        ),
        ActionSchema(
            name="take-into-hand",
            parameters=(o, g, r, n, m),
            pre=(
                *tray,
                ("on-tray-base", "?o"),
                ("clear", "?o"),
                ("empty", "?g"),
                ("tray-stacks", "?m"),
                ("next", "?n", "?m"),
            ),
            add=(("holding", "?o", "?g"), ("tray-stacks", "?n")),
            delete=(("on-tray-base", "?o"), ("on-tray", "?o"), ("empty", "?g"), ("tray-stacks", "?m")),
            delete_forall=(no_top,),
            cost=1,
        ),
        ActionSchema(
            name="unstack-into-hand",
            parameters=(o, b, g, r),
            pre=(*tray, ("on", "?o", "?b"), ("clear", "?o"), ("empty", "?g")),
            add=(("holding", "?o", "?g"), ("clear", "?b")),
            delete=(("on", "?o", "?b"), ("on-tray", "?o"), ("empty", "?g")),
            delete_forall=(no_top,),
            cost=1,
        ),
    )
    compound = {"put-on-tray", "stack-on-tray", "serve-from-tray", "serve-from-stack"}
    actions = (*(a for a in DOMAIN.actions if a.name not in compound), *hand)
    return replace(problem, domain=Domain(DOMAIN.name, DOMAIN.types, DOMAIN.predicates, actions))


@pytest.mark.parametrize(
    ("objects", "slots", "height", "unstackable"),
    [
        (3, 2, 0.05, ()),
        (3, 1, 0.09, ()),  # two fit on the one stack, the third goes by hand
        (4, 2, 0.05, ()),
        (3, 1, 0.05, (("o1", "o0"), ("o2", "o0"))),  # learned refusals
    ],
)
def test_the_tray_actions_carrying_a_piece_the_whole_way_lose_no_cheaper_plan(
    tmp_path: Path, objects: int, slots: int, height: float, unstackable: tuple[tuple[str, str], ...]
) -> None:
    names = [f"o{i}" for i in range(objects)]
    sides = {o: ("left", "right")[i % 2] for i, o in enumerate(names)}
    settings = {o: ("right", "left", "left", "right")[i % 4] for i, o in enumerate(names)}
    problem = initial_problem("t", names, sides, settings, slots, height=height)
    problem = problem.with_init(problem.init | {("unstackable", a, b) for a, b in unstackable})
    compound = solve(problem, tmp_path / "compound")
    by_hand = _hand_by_hand(problem)
    assert plan_cost(problem, compound) == plan_cost(by_hand, solve(by_hand, tmp_path / "by-hand"))


def test_the_counted_tray_load_loses_no_plan_and_its_pattern_counts_the_trips(tmp_path: Path) -> None:
    # one stack for three 9 cm cups: two fit on the tray, the third makes a second trip
    sides = {"a": "left", "b": "right", "c": "left"}
    problem = initial_problem("t", ["a", "b", "c"], sides, dict(sides), 1, height=0.09)
    counted = count_loads(problem, 2)
    assert counted.extra["pattern_predicates"] and ("unplaced", "k0") in counted.goal
    result = make_task_planner("fd-seq-opt-ipdb-pattern").solve(
        counted, tmp_path / "counted", PlannerLimits(time_s=60)
    )
    assert result.status is TaskStatus.SOLVED and result.plan is not None, result.message
    assert reaches_goal(counted, result.plan)
    log = (tmp_path / "counted" / "planner.log").read_text()
    assert "pattern over robot-in" in log and "Initial heuristic value for pdb" in log
    assert plan_cost(counted, result.plan) == plan_cost(problem, solve(problem, tmp_path / "plain"))


def test_the_tray_load_is_counted_only_where_the_tray_cannot_carry_every_piece() -> None:
    shipped = ROOT / "problems" / "dinner_layout.yaml"
    for pairs, counted in ((4, False), (5, True)):
        loaded = load_problem(shipped, {"pairs": pairs})
        problem = loaded.domain.initial_problem(loaded.domain.generate(loaded.spec, 0))
        assert ("pattern_predicates" in problem.extra) is counted, pairs


def test_the_model_names_its_actions_as_the_refiner_compares_them() -> None:
    from tampbench.domains.dinner_layout import actions
    from tampbench.domains.dinner_layout.model import DOMAIN

    named = {*actions.MOVES, *actions.PICKS, *actions.PLACES, *actions.ONTO_TRAY, *actions.OFF_TRAY}
    named |= {actions.HANDOFF, actions.LIFT_TRAY, actions.SET_TRAY_DOWN}
    assert {a.name for a in DOMAIN.actions} == named
