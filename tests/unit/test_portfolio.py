"""The sequential task-planner portfolio's rules, with small fake members (the real one, 1-BFWS
then LAMA, is run in test_task_planners.py): the next member only after one gave up, the call's
time shared, a timeout ends the call."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from tampbench.features import Feature
from tampbench.taskplan.base import PlannerLimits, TaskPlanResult, TaskStatus
from tampbench.taskplan.pddl import GroundAction, Problem
from tampbench.taskplan.portfolio import SequentialPortfolio


@dataclass
class Fake:
    name: str
    status: TaskStatus
    features: frozenset[Feature] = frozenset({Feature.TYPING, Feature.ACTION_COSTS})
    asked: list[float] = field(default_factory=list)

    def solve(self, problem: Problem, folder: Path, limits: PlannerLimits) -> TaskPlanResult:
        self.asked.append(limits.time_s)
        plan = (GroundAction("noop", ()),) if self.status is TaskStatus.SOLVED else None
        return TaskPlanResult(self.status, plan, 0.0, 0, str(folder), self.status.value)


PROBLEM: Problem = None  # type: ignore[assignment]  # the fakes never read it


def test_the_next_member_is_asked_only_after_one_gave_up(tmp_path: Path) -> None:
    first, second = Fake("a", TaskStatus.GAVE_UP), Fake("b", TaskStatus.SOLVED)
    answer = SequentialPortfolio("ab", (first, second)).solve(PROBLEM, tmp_path, PlannerLimits(time_s=30))
    assert answer.status is TaskStatus.SOLVED and answer.message == "b: solved (after a gave up)"
    assert 29 < first.asked[0] <= 30 and 0 < second.asked[0] <= first.asked[0]  # what is left
    assert (tmp_path / "plan.txt").read_text() == "(noop)\n"


def test_a_timeout_or_a_proof_ends_the_call(tmp_path: Path) -> None:
    for status in (TaskStatus.TIMEOUT, TaskStatus.UNSOLVABLE, TaskStatus.SOLVED):
        first, second = Fake("a", status), Fake("b", TaskStatus.SOLVED)
        answer = SequentialPortfolio("ab", (first, second)).solve(PROBLEM, tmp_path, PlannerLimits())
        assert answer.status is status and second.asked == []


def test_the_last_member_giving_up_is_the_answer_and_features_are_shared(tmp_path: Path) -> None:
    first = Fake("a", TaskStatus.GAVE_UP, frozenset({Feature.TYPING}))
    second = Fake("b", TaskStatus.GAVE_UP)
    portfolio = SequentialPortfolio("ab", (first, second))
    assert portfolio.features == frozenset({Feature.TYPING})  # what every member takes
    answer = portfolio.solve(PROBLEM, tmp_path, PlannerLimits())
    assert answer.status is TaskStatus.GAVE_UP and answer.message == "b: gave-up (after a gave up)"
