"""The per-iteration trace of Alg. 1 (`runs/<id>/trace.json`'s `iterations`), as typed records.

Every approach writes the same schema (docs/metrics.md, "Per-iteration trace"); keys that an
iteration has nothing for are left out (`total=False`)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal, TypedDict

from tampbench.taskplan.pddl import GroundAction

IterationResult = Literal["refined", "replanned", "reset", "reseeded"]


class StateUpdate(TypedDict, total=False):
    """One partial trajectory that failed, what it taught, and the replan it led to."""

    fail_step: int
    failed_action: str
    cause: str
    facts: list[str]
    replan: str  # the task planner's status, or "no time"
    restart: bool  # the whole problem was planned again (a definite failure, `after_definite: restart`)
    new_plan: list[str]
    geometry: dict[str, Any]  # where it failed: the robot's configuration, the objects' poses


class IterationTrace(TypedDict, total=False):
    """One pass of the outer loop."""

    iteration: int
    epoch: int  # resets so far
    step: int  # where refinement resumed
    plan: list[str]  # the whole plan, refined prefix included
    error_free_attempts: int
    error_free_log: str  # every refine() call: `<plan position><+ or -><seconds>`
    empty_generators: dict[str, int]
    updates: list[StateUpdate]
    partial_attempts: int
    partial_log: str
    partial_empty_generators: dict[str, int]
    result: IterationResult
    time_s: float
    task_plan_time_s: float
    motion_plan_time_s: float


def new_iteration(number: int, epoch: int, step: int, plan: Sequence[GroundAction]) -> IterationTrace:
    return {"iteration": number, "epoch": epoch, "step": step, "plan": [str(a) for a in plan]}
