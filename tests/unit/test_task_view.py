"""The task planner's view of a cluttered table (only the objects that can matter) and the plan it refines."""

from __future__ import annotations

from pathlib import Path

from tampbench.domains.cluttered_table.model import initial_problem
from tampbench.domains.cluttered_table.spec import generate
from tampbench.manipulation.direct_moves import direct_moves
from tampbench.manipulation.relevance import relevant_objects, relevant_part
from tampbench.taskplan.base import PlannerLimits, TaskStatus
from tampbench.taskplan.pddl import GroundAction, apply, reaches_goal
from tampbench.taskplan.registry import make_task_planner
from tests.helpers import spec_from


def problem_of_six():  # type: ignore[no-untyped-def]
    names = ["b1", "b2", "b3", "b4", "b5", "b6"]
    fixed = [{"name": n, "x": 0.8 + 0.1 * i, "y": 0.0} for i, n in enumerate(names)]
    return initial_problem(generate(spec_from({"objects": {"fixed": fixed}, "target": "b1"}), 0))


def test_the_goal_the_held_and_their_blockers_matter_transitively() -> None:
    problem = problem_of_six()
    state = problem.init | {
        ("obstructs", "b2", "gp_b1"),  # b2 blocks the target
        ("pdobstructs", "b3", "pdp_b2"),  # b3 blocks where b2 goes
        ("obstructs", "b4", "gp_b5"),  # about b5, which nothing needs
    }
    assert relevant_objects(problem.with_init(state)) == {"b1", "b2", "b3"}
    holding_b6 = (state - {("empty", "left"), ("on-table", "b6")}) | {("in", "b6", "left"), ("holding", "b6")}
    assert relevant_objects(problem.with_init(holding_b6)) == {"b1", "b2", "b3", "b6"}


def test_the_view_drops_the_others_references_and_facts_but_not_where_the_robot_stands() -> None:
    problem = problem_of_six()
    at_b5 = apply(problem, problem.init, GroundAction("move", ("base_init", "bp_b5")))
    view = relevant_part(problem.with_init(at_b5 | {("obstructs", "b2", "gp_b1")}))
    assert set(view.objects_of("obj")) == {"b1", "b2"}
    assert "gp_b5" not in view.objects and "bp_b5" in view.objects  # the robot stands there
    assert ("robot-at", "bp_b5") in view.init
    assert not any("b5" in arg or "b6" in arg for atom in view.init for arg in atom[1:] if arg != "bp_b5")


def test_a_plan_of_the_view_is_a_plan_of_the_whole_problem(tmp_path: Path) -> None:
    problem = problem_of_six()
    state = problem.with_init(problem.init | {("obstructs", "b2", "gp_b1"), ("obstructs", "b3", "gp_b2")})
    answer = make_task_planner("fd-lama-first").solve(
        relevant_part(state), tmp_path, PlannerLimits(time_s=60)
    )
    assert answer.status is TaskStatus.SOLVED and answer.plan is not None
    assert reaches_goal(state, answer.plan)
    assert {a.args[0] for a in answer.plan if a.name == "pick"} == {"b1", "b2", "b3"}
    assert "b6" not in (tmp_path / "problem.pddl").read_text()


def test_an_unsolvable_problem_stays_unsolvable(tmp_path: Path) -> None:
    problem = problem_of_six()
    cycle = problem.with_init(problem.init | {("obstructs", "b2", "gp_b1"), ("obstructs", "b1", "gp_b2")})
    answer = make_task_planner("fd-lama-first").solve(
        relevant_part(cycle), tmp_path, PlannerLimits(time_s=60)
    )
    assert answer.status is TaskStatus.UNSOLVABLE


def test_runs_of_moves_are_driven_as_one_and_the_plan_still_reaches_the_goal() -> None:
    problem = problem_of_six()
    state = problem.with_init(problem.init | {("obstructs", "b2", "gp_b1")})
    plan = tuple(
        GroundAction(name, tuple(args.split()))
        for name, args in [
            ("move", "base_init bp_b4"),
            ("move", "bp_b4 bp_b3"),
            ("move", "bp_b3 bp_b2"),
            ("pick", "b2 left bp_b2 gp_b2"),
            ("move", "bp_b2 bp_b5"),
            ("move", "bp_b5 bp_b2"),  # there and back: no move at all
            ("move", "bp_b2 bp_b1"),
            ("pick", "b1 right bp_b1 gp_b1"),
        ]
    )
    merged = direct_moves(plan)
    assert [str(a) for a in merged] == [
        "(move base_init bp_b2)",
        "(pick b2 left bp_b2 gp_b2)",
        "(move bp_b2 bp_b1)",
        "(pick b1 right bp_b1 gp_b1)",
    ]
    assert reaches_goal(state, plan) and reaches_goal(state, merged)
