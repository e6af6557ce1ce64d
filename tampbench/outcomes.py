"""The closed list of outcomes of one run (after Downward Lab's outcomes)."""

from __future__ import annotations

from enum import Enum


class Outcome(str, Enum):
    """What happened in a run. Only SOLVED counts as a solution."""

    SOLVED = "solved"  # validated: every trajectory re-checked collision-free and goal reached
    UNSOLVABLE = "unsolvable"  # the task planner proved the initial symbolic state unsolvable
    TIMEOUT = "timeout"  # the run's wall-clock limit was reached
    MEMOUT = "memout"  # the run exceeded its memory limit
    MOTION_FAILED = "motion-failed"  # the interface layer ran out of refinements to try
    TASK_PLANNER_FAILED = "task-planner-failed"  # the task planner gave up or errored
    INVALID_PLAN = "invalid-plan"  # a refinement was found but independent validation rejected it
    UNSUPPORTED = "unsupported"  # the planner refused the domain's PDDL features
    CRASH = "crash"  # the run's process died (signal, exception)
    UNEXPLAINED = "unexplained"  # anything else: shown first in reports

    @property
    def explained(self) -> bool:
        return self is not Outcome.UNEXPLAINED

    # an outcome is its name in files and messages, and equal to it as a string (in sets and keys too)
    def __str__(self) -> str:
        return self.value

    def __format__(self, spec: str) -> str:
        return format(self.value, spec)

    def __hash__(self) -> int:
        return hash(self.value)
