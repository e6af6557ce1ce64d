"""The task planners, run for real on the cluttered-table PDDL."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from tampbench.domains.cluttered_table.model import DOMAIN, initial_problem
from tampbench.domains.cluttered_table.spec import generate
from tampbench.features import Feature
from tampbench.taskplan.base import PlannerLimits, TaskStatus
from tampbench.taskplan.fast_downward import EXIT_CODES, FastDownward
from tampbench.taskplan.pddl import ActionSchema, Domain, Problem, WhenAdd, reaches_goal
from tampbench.taskplan.registry import make_task_planner
from tests.helpers import spec_from


def problem_with(blockers: bool, solvable: bool = True) -> Problem:
    instance = generate(
        spec_from(
            {
                "objects": {
                    "fixed": [
                        {"name": "b1", "x": 0.9, "y": 0.0},
                        {"name": "b2", "x": 1.0, "y": 0.1},
                    ]
                },
                "target": "b1",
            }
        ),
        0,
    )
    problem = initial_problem(instance)
    init = set(problem.init)
    if blockers:
        init.add(("obstructs", "b2", "gp_b1"))
    if not solvable:
        init.add(("obstructs", "b1", "gp_b2"))  # cyclic: each blocks the other
        init.add(("obstructs", "b2", "gp_b1"))
    return problem.with_init(init)


@pytest.mark.parametrize("name", ["fd-lama-first", "fd-ff-ehc", "lapkt-bfws", "bfws-then-lama"])
def test_planner_solves_and_its_plan_reaches_the_goal(name: str, tmp_path: Path) -> None:
    planner = make_task_planner(name)
    problem = problem_with(blockers=True)
    result = planner.solve(problem, tmp_path, PlannerLimits(time_s=60))
    assert result.status is TaskStatus.SOLVED, (
        result.message,
        [log.read_text() for log in tmp_path.rglob("planner.log")],
    )
    assert result.plan is not None and reaches_goal(problem, result.plan)
    assert any(a.name == "pick" and a.args[0] == "b2" for a in result.plan)
    # a portfolio's members write theirs in folders of their own: `1-<member>`, ...
    assert next(tmp_path.rglob("domain.pddl"), None) and next(tmp_path.rglob("problem.pddl"), None)
    assert (tmp_path / "plan.txt").is_file()


@pytest.mark.parametrize("name", ["fd-lama-first", "lapkt-bfws"])
def test_planner_reports_unsolvable(name: str, tmp_path: Path) -> None:
    result = make_task_planner(name).solve(
        problem_with(True, solvable=False), tmp_path, PlannerLimits(time_s=60)
    )
    assert result.status is TaskStatus.UNSOLVABLE, result.message
    assert result.plan is None


@pytest.mark.parametrize("name", ["lapkt-1-bfws", "fd-lama-first"])
def test_a_planner_leaves_nothing_in_the_temporary_folder(
    name: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # Tarski (LAPKT's grounder) writes three files to $TMPDIR on every call and deletes none
    system_tmp = tmp_path / "system-tmp"
    system_tmp.mkdir()
    monkeypatch.setenv("TMPDIR", str(system_tmp))
    toy = strips_problem()  # `broken` is in no effect nor the initial state: gringo says so on stderr
    action = replace(toy.domain.actions[0], add_forall_when=(WhenAdd((), ("broken", "?t"), ("at-a", "?t")),))
    predicates = (*toy.domain.predicates, ("broken", (("?t", "thing"),)))
    problem = replace(toy, domain=replace(toy.domain, predicates=predicates, actions=(action,)))
    result = make_task_planner(name).solve(problem, tmp_path / "call", PlannerLimits(time_s=60))
    assert result.status is TaskStatus.SOLVED, result.message
    assert list(system_tmp.iterdir()) == []
    assert not (tmp_path / "call" / "tmp").exists()  # the call's own scratch folder, removed


def test_one_bfws_gives_up_and_the_portfolio_asks_lama(tmp_path: Path) -> None:
    problem = problem_with(blockers=False, solvable=False)
    alone = make_task_planner("lapkt-1-bfws").solve(problem, tmp_path / "alone", PlannerLimits(time_s=60))
    assert alone.status is TaskStatus.GAVE_UP, alone.message  # incomplete: not a proof
    both = make_task_planner("bfws-then-lama").solve(problem, tmp_path / "both", PlannerLimits(time_s=60))
    assert both.status is TaskStatus.UNSOLVABLE, both.message
    assert both.message.startswith("fd-lama-first: ") and "after lapkt-1-bfws gave up" in both.message
    assert (tmp_path / "both" / "1-lapkt-1-bfws" / "planner.log").is_file()
    assert (tmp_path / "both" / "2-fd-lama-first" / "planner.log").is_file()


def test_lmcut_refuses_axioms_with_exit_code_34(tmp_path: Path) -> None:
    """Once an obstruction is learned, FD compiles the forall-not preconditions into axioms."""
    planner = make_task_planner("fd-seq-opt-lmcut")
    assert Feature.QUANTIFIED_PRECONDITIONS not in planner.features
    result = FastDownward(name="lmcut", search="astar(lmcut())").solve(
        problem_with(blockers=True), tmp_path, PlannerLimits(time_s=60)
    )
    assert result.exit_code == 34 and result.status is TaskStatus.UNSUPPORTED


def conditional_problem() -> Problem:
    """A task whose one way to the goal has a conditional effect on a fluent condition."""
    thing = (("?t", "thing"),)
    domain = Domain(
        "conditional",
        ("thing",),
        (("ready", thing), ("marked", thing), ("done", thing)),
        (
            ActionSchema("mark", thing, pre=(("ready", "?t"),), add=(("marked", "?t"),)),
            ActionSchema(
                "finish",
                thing,
                pre=(("ready", "?t"),),
                add_forall_when=(WhenAdd((("?u", "thing"),), ("marked", "?u"), ("done", "?u")),),
            ),
        ),
    )
    init = frozenset({("ready", "x"), ("ready", "y")})
    return Problem("conditional-1", domain, {"x": "thing", "y": "thing"}, init, (("done", "y"),))


@pytest.mark.parametrize(
    ("name", "supported"),
    [
        ("fd-seq-opt-lmcut", False),
        ("fd-seq-opt-ipdb", False),
        ("fd-seq-opt-blind", True),
        ("fd-lama-first", True),
    ],
)
def test_conditional_effects_are_claimed_by_the_planners_that_take_them(
    name: str, supported: bool, tmp_path: Path
) -> None:
    planner = make_task_planner(name)
    problem = conditional_problem()
    assert Feature.CONDITIONAL_EFFECTS in problem.domain.features
    assert (Feature.CONDITIONAL_EFFECTS in planner.features) is supported
    result = FastDownward(
        name=name, alias=getattr(planner, "alias", None), search=getattr(planner, "search", None)
    )
    answer = result.solve(problem, tmp_path, PlannerLimits(time_s=60))
    if supported:
        assert answer.status is TaskStatus.SOLVED and answer.plan is not None
        assert reaches_goal(problem, answer.plan)
    else:
        assert answer.exit_code == 34 and answer.status is TaskStatus.UNSUPPORTED


def strips_problem() -> Problem:
    domain = Domain(
        "toy",
        ("thing",),
        (("at-a", (("?t", "thing"),)), ("at-b", (("?t", "thing"),))),
        (
            ActionSchema(
                "go",
                (("?t", "thing"),),
                pre=(("at-a", "?t"),),
                add=(("at-b", "?t"),),
                delete=(("at-a", "?t"),),
            ),
        ),
    )
    return Problem("toy-1", domain, {"x": "thing"}, frozenset({("at-a", "x")}), (("at-b", "x"),))


def test_pyperplan_and_lmcut_solve_a_strips_task(tmp_path: Path) -> None:
    problem = strips_problem()
    assert problem.domain.features <= make_task_planner("pyperplan-gbf-hff").features
    for name in ("pyperplan-gbf-hff", "fd-seq-opt-lmcut"):
        result = make_task_planner(name).solve(problem, tmp_path / name, PlannerLimits(time_s=60))
        assert result.status is TaskStatus.SOLVED, name
        assert [str(a) for a in result.plan or ()] == ["(go x)"]


def test_pyperplan_reports_unsolvable(tmp_path: Path) -> None:
    problem = strips_problem().with_init(set())
    result = make_task_planner("pyperplan-gbf-hff").solve(problem, tmp_path, PlannerLimits(60))
    assert result.status is TaskStatus.UNSOLVABLE


def test_a_planner_that_exceeds_its_time_limit_is_killed(tmp_path: Path) -> None:
    result = make_task_planner("fd-lama-first").solve(
        problem_with(True), tmp_path, PlannerLimits(time_s=0.01)
    )
    assert result.status is TaskStatus.TIMEOUT and result.plan is None


def test_every_documented_fast_downward_exit_code_is_mapped() -> None:
    assert {0, 10, 11, 12, 22, 23, 24, 33, 34} <= set(EXIT_CODES)
    planner = FastDownward(name="fd")
    status, message = planner.interpret(99, "", Path("/nonexistent"))
    assert status is TaskStatus.UNEXPLAINED and "99" in message
    assert planner.interpret(0, "", Path("/nonexistent"))[0] is TaskStatus.UNEXPLAINED
    assert DOMAIN.name == "cluttered-table"
