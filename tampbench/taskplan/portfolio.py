"""A sequential portfolio of task planners: each member in turn, the next one only where the one
before gave up (an incomplete search that ended without a plan), sharing the call's time limit.

Which member answers depends on what the members answered, never on the clock (a member that times
out ends the call), so the portfolio is as reproducible as its members. Each member writes its
files to a folder of its own inside the call's (`1-<name>`, `2-<name>`, ...); the plan found is
also written to the call's `plan.txt`.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

from tampbench.features import Feature
from tampbench.taskplan.base import (
    PlannerLimits,
    TaskPlanner,
    TaskPlanResult,
    TaskStatus,
    close_planner,
    planner_peak_rss_mb,
    planner_version,
    write_plan,
)
from tampbench.taskplan.pddl import Problem


@dataclass
class SequentialPortfolio:
    """`members`, in order; what the first one that does not give up answers."""

    name: str
    members: Sequence[TaskPlanner] = ()
    features: frozenset[Feature] = field(init=False)  # what every member takes

    def __post_init__(self) -> None:
        if not self.members:
            raise ValueError("a portfolio needs at least one member")
        self.features = frozenset.intersection(*(frozenset(m.features) for m in self.members))

    def solve(self, problem: Problem, folder: Path, limits: PlannerLimits) -> TaskPlanResult:
        folder.mkdir(parents=True, exist_ok=True)
        start = time.perf_counter()
        gave_up: list[str] = []
        answer: TaskPlanResult | None = None
        for number, member in enumerate(self.members, start=1):
            remaining = limits.time_s - (time.perf_counter() - start)
            if remaining <= 0.0:
                answer = None
                break
            own = folder / f"{number}-{member.name}"
            answer = member.solve(problem, own, replace(limits, time_s=remaining))
            if answer.status is not TaskStatus.GAVE_UP or number == len(self.members):
                break
            gave_up.append(member.name)
        elapsed = time.perf_counter() - start
        after = f" (after {', '.join(gave_up)} gave up)" if gave_up else ""
        if answer is None:
            message = f"no time left{after}"
            return TaskPlanResult(TaskStatus.TIMEOUT, None, elapsed, None, str(folder), message)
        message = f"{self.members[len(gave_up)].name}: {answer.message}{after}"
        if answer.plan is not None:
            write_plan(folder, answer.plan)
        return TaskPlanResult(answer.status, answer.plan, elapsed, answer.exit_code, str(folder), message)

    def version(self) -> str:
        return " + ".join(planner_version(m) for m in self.members)

    def peak_rss_mb(self) -> float | None:
        """The largest member call's peak memory; None where a member did not measure its own."""
        peaks = [planner_peak_rss_mb(m) for m in self.members]
        return None if any(peak is None for peak in peaks) else max(peaks, default=0.0)  # type: ignore[type-var]

    def close(self) -> None:
        """Close the members that hold a process (a prestarted Python)."""
        for member in self.members:
            close_planner(member)


def portfolio(name: str, members: Sequence[str]) -> SequentialPortfolio:
    """The portfolio of the registered task planners named `members`, in order."""
    from tampbench.taskplan.registry import make_task_planner  # the registry names this module

    return SequentialPortfolio(name, tuple(make_task_planner(m) for m in members))
