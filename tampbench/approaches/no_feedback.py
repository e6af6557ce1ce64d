"""The `no-feedback` baseline: the naive combination the paper argues against (its Sec. I and V).

One task plan of the initial state, then TryRefine in error-free mode again and again, each time
with freshly seeded pose generators, until a refinement is found or the time runs out. No failure
becomes a fact and the task planner is never asked again.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from tampbench.interface.loop import LoopResult, PlanView, TaskPlanFn
from tampbench.interface.refinement import GeoState, Refiner
from tampbench.interface.settings import InterfaceSettings
from tampbench.interface.trace import new_iteration
from tampbench.interface.tryrefine import Mode, RefinementFound, SearchLimits, SearchStats, try_refine
from tampbench.taskplan.pddl import Problem


def no_feedback_loop(
    problem: Problem,
    refiner: Refiner,
    start: GeoState,
    plan_task: TaskPlanFn,
    settings: InterfaceSettings,
    *,
    seed: int,
    deadline: float,
    task_time_limit_s: float,
    motion_time: Callable[[], float] = lambda: 0.0,
    plan_view: PlanView = lambda plan: plan,
) -> LoopResult:
    """Refine the first task plan with reseeded generators until found or out of time (its one
    plan is `plan_task`'s, in the domain's view already: `plan_view` has nothing to join).

    `settings.max_resets` bounds the reseeded searches after the first (None: until the deadline);
    `settings.max_refine_attempts` bounds each search, as in the interface layer.
    """
    result = LoopResult()
    remaining = deadline - time.perf_counter()
    if remaining <= 0.05:
        return result
    first = plan_task(problem, min(task_time_limit_s, remaining))
    result.task_planner_calls, result.task_plan_time_s = 1, first.time_s
    plan = result.accept_first_plan(first)
    if plan is None:
        return result
    epoch = 0
    while time.perf_counter() < deadline:
        clock, motion_before = time.perf_counter(), motion_time()
        stats = SearchStats()
        search = try_refine(
            refiner,
            plan,
            0,
            (),
            start,
            Mode.ERROR_FREE,
            seed=seed,
            epoch=epoch,
            limits=SearchLimits(deadline, settings.max_refine_attempts, settings.backjumping),
            stats=stats,
        )
        found = next(search, None)
        record = new_iteration(epoch + 1, epoch, 0, plan)
        record["error_free_attempts"] = stats.attempts
        record["result"] = "refined" if isinstance(found, RefinementFound) else "reseeded"
        record["time_s"] = round(time.perf_counter() - clock, 4)
        record["task_plan_time_s"] = 0.0
        record["motion_plan_time_s"] = round(motion_time() - motion_before, 4)
        result.trace.append(record)
        if isinstance(found, RefinementFound):
            result.failure, result.steps, result.plan = None, found.steps, plan
            return result
        if time.perf_counter() >= deadline:
            break
        epoch += 1
        if result.count_reset(settings.max_resets, "reseeded searches"):
            return result
    return result
