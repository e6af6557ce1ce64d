"""The interface layer's outer loop (the paper's Alg. 1): refine, explain failures, replan, reset."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from tampbench.interface.refinement import GeoState, RefinedStep, Refiner
from tampbench.interface.settings import InterfaceSettings
from tampbench.interface.state_update import replanning_state
from tampbench.interface.trace import IterationTrace, StateUpdate, new_iteration
from tampbench.interface.tryrefine import (
    Mode,
    RefinementFound,
    SearchLimits,
    SearchStats,
    try_refine,
)
from tampbench.outcomes import Outcome
from tampbench.taskplan.base import TaskPlanResult, TaskStatus
from tampbench.taskplan.pddl import Atom, GroundAction, Problem, State


@dataclass
class LoopResult:
    """A run of an approach: the refinement, or the outcome that says why there is none."""

    failure: Outcome | None = Outcome.TIMEOUT  # None once a refinement is found (validation decides)
    steps: tuple[RefinedStep, ...] = ()
    plan: tuple[GroundAction, ...] = ()
    first_plan: tuple[GroundAction, ...] = ()  # the task planner's plan of the initial state
    message: str = ""
    trace: list[IterationTrace] = field(default_factory=list)
    task_planner_calls: int = 0
    state_updates: int = 0
    resets: int = 0
    task_plan_time_s: float = 0.0
    learned_facts: list[str] = field(default_factory=list)

    def accept_first_plan(self, answer: TaskPlanResult) -> tuple[GroundAction, ...] | None:
        """The task planner's plan of the initial state, kept as `first_plan`; None, with the
        failure and its message recorded, when there is none."""
        if answer.status is not TaskStatus.SOLVED or answer.plan is None:
            self.failure = FIRST_PLAN_FAILURES.get(answer.status, Outcome.TASK_PLANNER_FAILED)
            self.message = f"first task plan: {answer.status.value}: {answer.message}"
            return None
        self.first_plan = answer.plan
        return answer.plan

    def count_reset(self, max_resets: int | None, searches: str) -> bool:
        """One more reset; True, with the failure recorded, when that is more than `max_resets`."""
        self.resets += 1
        if max_resets is not None and self.resets > max_resets:
            self.failure = Outcome.MOTION_FAILED
            self.message = f"no refinement after {max_resets} {searches}"
            return True
        return False


TaskPlanFn = Callable[[Problem, float], TaskPlanResult]
PlanView = Callable[[tuple[GroundAction, ...]], tuple[GroundAction, ...]]  # a domain's `plan_view`


def _fact(atom: tuple[str, ...]) -> str:
    return f"({' '.join(atom)})"


def interface_loop(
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
    partial_trajectories: bool = True,
    plan_view: PlanView = lambda plan: plan,
) -> LoopResult:
    """Run Alg. 1 until a refinement is found or a limit is reached.

    `motion_time` reports the motion-planning time spent so far (for the per-iteration trace);
    `partial_trajectories` False only for the `error-free-only` ablation: a failed error-free search
    resets at once. `plan_view`: the plan refinement starts over with after a reset (the domain's
    view of the available plan, as `plan_task` gives each new plan: a spliced plan's refined
    prefix is refined again then, and the view may join what the splices left apart).
    """
    result = LoopResult()
    initial_state: State = problem.init
    answers: dict[State, TaskPlanResult] = {}  # the planners are deterministic: ask once per state
    timeouts: dict[State, tuple[float, TaskPlanResult]] = {}  # ran out of time there, with this limit

    def asked(state: State) -> bool:
        return state in answers or state in timeouts

    def call_planner(state: State) -> TaskPlanResult | None:
        if state in answers:
            return answers[state]
        remaining = deadline - time.perf_counter()
        if remaining <= 0.05:
            return None
        limit = min(task_time_limit_s, remaining)
        if state in timeouts and timeouts[state][0] >= limit:  # no more time than then: out of time again
            return timeouts[state][1]
        answer = plan_task(problem.with_init(state), limit)
        result.task_planner_calls += 1
        result.task_plan_time_s += answer.time_s
        if answer.status in (TaskStatus.SOLVED, TaskStatus.UNSOLVABLE):
            answers[state] = answer
        elif answer.status is TaskStatus.TIMEOUT:
            timeouts[state] = (limit, answer)
        return answer

    def search(plan: tuple[GroundAction, ...], mode: Mode, stats: SearchStats) -> Any:
        return try_refine(
            refiner,
            plan,
            step,
            prefix,
            start_state,
            mode,
            seed=seed,
            epoch=epoch,
            limits=SearchLimits(deadline, settings.max_refine_attempts, settings.backjumping),
            stats=stats,
        )

    first = call_planner(initial_state)
    if first is None:
        return result
    accepted = result.accept_first_plan(first)
    if accepted is None:
        return result
    plan: tuple[GroundAction, ...] = accepted
    step, prefix, start_state = 0, (), start
    anchor_step, anchor_state = 0, initial_state
    definite_facts: tuple[Atom, ...] = ()  # learned from definite failures, kept until a reset
    epoch = 0
    while time.perf_counter() < deadline:
        record = new_iteration(len(result.trace) + 1, epoch, step, plan)
        result.trace.append(record)
        clock = (time.perf_counter(), result.task_plan_time_s, motion_time())
        stats = SearchStats()
        found = next(search(plan, Mode.ERROR_FREE, stats), None)
        record["error_free_attempts"] = stats.attempts
        record["error_free_log"] = " ".join(stats.attempts_log)
        if stats.empty_generators:
            record["empty_generators"] = {str(k): v for k, v in sorted(stats.empty_generators.items())}
        if isinstance(found, RefinementFound):
            return _finish(result, record, found, plan, clock, motion_time)
        if time.perf_counter() >= deadline:
            _timings(record, result, clock, motion_time)
            break
        new_plan_found = False
        # the ablation `error-free-only` skips this: a failed error-free search resets at once
        if partial_trajectories:
            partial_stats = SearchStats()
            updates: list[StateUpdate] = []
            record["updates"] = updates
            # `tried`: partial trajectories tried (MaxTrajCount), repeats and ones that taught nothing too
            for tried, failure in enumerate(search(plan, Mode.PARTIAL, partial_stats), start=1):
                if isinstance(failure, RefinementFound):  # a refinement the error-free budget missed
                    return _finish(result, record, failure, plan, clock, motion_time)
                update: StateUpdate = {
                    "fail_step": failure.fail_step,
                    "failed_action": str(plan[failure.fail_step]),
                    "cause": failure.message,
                    "facts": [_fact(f) for f in failure.facts],
                }
                if failure.geometry is not None:
                    update["geometry"] = dict(failure.geometry)
                updates.append(update)
                if failure.facts:
                    restart = failure.definite and settings.after_definite == "restart"
                    new_state = replanning_state(
                        problem,
                        plan,
                        failure.fail_step,
                        failure.facts,
                        restart=restart,
                        initial_state=initial_state,
                        definite_facts=definite_facts,
                        anchor_state=anchor_state,
                        anchor_step=anchor_step,
                    )
                    result.state_updates += not asked(new_state)  # a repeat asks nobody
                    answer = call_planner(new_state)
                    update["replan"] = answer.status.value if answer else "no time"
                    if answer is not None and answer.status is TaskStatus.SOLVED and answer.plan:
                        if restart:  # the whole problem again, the refined prefix dropped
                            definite_facts += failure.facts
                            plan, step, prefix, start_state = answer.plan, 0, (), start
                            anchor_step, anchor_state = 0, new_state
                            update["restart"] = True
                        else:
                            plan = plan[: failure.fail_step] + answer.plan
                            step, prefix = failure.fail_step, failure.prefix
                            start_state = failure.end
                            if failure.target is not None:  # the facts are about this instantiation
                                start_state = start_state.remember_failed(failure.target.bindings)
                            anchor_step, anchor_state = failure.fail_step, new_state
                        result.learned_facts += [_fact(f) for f in failure.facts]
                        update["new_plan"] = [str(a) for a in answer.plan]
                        new_plan_found = True
                        break
                if tried >= settings.max_traj_count or time.perf_counter() >= deadline:
                    break
            record["partial_attempts"] = partial_stats.attempts
            record["partial_log"] = " ".join(partial_stats.attempts_log)
            if partial_stats.empty_generators:
                record["partial_empty_generators"] = {
                    str(k): v for k, v in sorted(partial_stats.empty_generators.items())
                }
        _timings(record, result, clock, motion_time)
        if new_plan_found:
            record["result"] = "replanned"
            continue
        # MaxTrajCount reached (or nothing left to try): clear learned facts, reseed, start over
        record["result"] = "reset"
        if result.count_reset(settings.max_resets, "resets"):
            return result
        epoch += 1
        plan = plan_view(plan)
        step, prefix, start_state = 0, (), start
        anchor_step, anchor_state = 0, initial_state
        definite_facts = ()
    result.failure = Outcome.TIMEOUT
    return result


FIRST_PLAN_FAILURES = {
    TaskStatus.UNSOLVABLE: Outcome.UNSOLVABLE,
    TaskStatus.UNSUPPORTED: Outcome.UNSUPPORTED,
    TaskStatus.TIMEOUT: Outcome.TIMEOUT,
}


def _timings(
    record: IterationTrace,
    result: LoopResult,
    clock: tuple[float, float, float],
    motion_time: Callable[[], float],
) -> None:
    record["time_s"] = round(time.perf_counter() - clock[0], 4)
    record["task_plan_time_s"] = round(result.task_plan_time_s - clock[1], 4)
    record["motion_plan_time_s"] = round(motion_time() - clock[2], 4)


def _finish(
    result: LoopResult,
    record: IterationTrace,
    found: RefinementFound,
    plan: tuple[GroundAction, ...],
    clock: tuple[float, float, float],
    motion_time: Callable[[], float],
) -> LoopResult:
    record["result"] = "refined"
    _timings(record, result, clock, motion_time)
    result.failure, result.steps, result.plan = None, found.steps, plan
    return result
