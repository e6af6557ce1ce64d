"""The body of one run, executed in its own process: `python -m tampbench.execution.child DIR`.

It reads DIR/request.json, runs the interface layer with the configured planners, validates the
solution independently, and writes DIR/outcome.json (plus plan, trace and trajectory files).
"""

from __future__ import annotations

import json
import resource
import sys
import time
import traceback
from dataclasses import replace
from pathlib import Path
from typing import Any

from tampbench.execution.request import RunRequest
from tampbench.outcomes import Outcome
from tampbench.results.record import run_keys
from tampbench.results.store import write_json


def peak_rss_mb(who: int) -> float:
    return resource.getrusage(who).ru_maxrss / 1024.0  # kilobytes on Linux


def set_process_limits(request: RunRequest) -> None:
    """Address space (`memory_mb`) and CPU time (the hard wall-clock limit, so a spinning process
    dies even if nobody is left to kill it); planner subprocesses inherit both."""
    from tampbench.execution.runner import hard_limit_s

    memory = request.limits.memory_mb * 1024 * 1024
    resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
    cpu = int(hard_limit_s(request)) + 1
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))


def execute(request: RunRequest, folder: Path) -> dict[str, Any]:
    """Run one request; returns the outcome mapping that becomes the run's row."""
    from tampbench.approaches.registry import approach_function
    from tampbench.contract.domain import unchanged
    from tampbench.contract.registry import make_domain
    from tampbench.interface.memo import MemoizingRefiner
    from tampbench.interface.trajectory import path_length
    from tampbench.motion.ompl_planner import configure_ompl
    from tampbench.motion.recording import RecordingPlanner
    from tampbench.motion.registry import MOTION_PLANNERS
    from tampbench.taskplan.base import PlannerLimits, close_planner, planner_peak_rss_mb
    from tampbench.taskplan.pddl import plan_cost
    from tampbench.taskplan.registry import make_task_planner

    configure_ompl(request.planner_seed)
    domain = make_domain(request.domain)
    instance = domain.instance_from_dict(request.instance)
    problem = domain.initial_problem(instance)
    task_planner = make_task_planner(request.task_planner)
    iterations = request.limits.motion_planner_iterations
    overrides = {} if iterations is None else {"max_iterations": iterations}
    motion_planner = RecordingPlanner(MOTION_PLANNERS.make(request.motion_planner, **overrides))
    limits = request.limits
    calls = 0

    view = domain.task_view if request.interface.task_objects == "relevant" else unchanged
    merge = request.interface.merge_moves

    def plan_task(task: Any, time_limit: float) -> Any:
        nonlocal calls
        calls += 1
        answer = task_planner.solve(
            view(task),
            folder / "task" / f"call-{calls:03d}",
            PlannerLimits(time_s=time_limit, memory_mb=max(256, limits.memory_mb // 2)),
        )
        if merge and answer.plan:
            answer = replace(answer, plan=domain.plan_view(answer.plan))
        return answer

    costed = any(action.cost is not None for action in problem.domain.actions)  # a model with costs
    start = time.perf_counter()
    deadline = start + limits.time_s
    scene = domain.build_scene(instance)
    try:
        interface = request.interface
        refiner = domain.make_refiner(
            scene, motion_planner, interface, limits.motion_planner_time_s, deadline
        )
        loop = approach_function(request.approach)(
            problem,
            MemoizingRefiner(refiner),
            refiner.initial_state(),
            plan_task,
            settings=interface,
            seed=request.planner_seed,
            deadline=deadline,
            task_time_limit_s=limits.task_planner_time_s,
            motion_time=lambda: refiner.counters.motion_time_s,
            plan_view=domain.plan_view if merge else unchanged,
        )
        wall = time.perf_counter() - start
        counters = refiner.counters
        ik_calls, checks, ik_time = scene.ik.calls, scene.checker.checks, scene.ik.time_s
    finally:
        scene.close()
        close_planner(task_planner)  # its prestarted Python, reaped
    segments = [s for step in loop.steps for s in step.segments]
    plan = list(loop.plan)
    write_json(folder / "trace.json", {"iterations": loop.trace, "learned_facts": loop.learned_facts})
    write_json(folder / "motion_queries.json", {"queries": [q.to_dict() for q in motion_planner.records]})
    outcome, reason, states = Outcome.UNEXPLAINED, loop.message, 0
    validation_started = time.perf_counter()
    if loop.failure is None:
        report = domain.validate(instance, plan, segments)
        states = report.states_checked
        outcome = Outcome.SOLVED if report.valid else Outcome.INVALID_PLAN
        reason = report.reason
        (folder / "plan.txt").write_text("\n".join(map(str, plan)) + "\n", encoding="utf-8")
        write_json(folder / "trajectory.json", {"segments": [s.to_dict() for s in segments]})
    else:
        outcome = loop.failure
        reason = loop.message or loop.failure.value
    validation_time = time.perf_counter() - validation_started
    planner_peak = planner_peak_rss_mb(task_planner)  # measured per call, else the children's count
    return {
        **({} if planner_peak is None else {"planner_peak_rss_mb": planner_peak}),
        "outcome": outcome.value,
        "reason": reason,
        "wall_time_s": wall,
        "task_plan_time_s": loop.task_plan_time_s,
        "motion_plan_time_s": counters.motion_time_s,
        "ik_time_s": ik_time,
        "validation_time_s": validation_time,
        "task_planner_calls": loop.task_planner_calls,
        "state_updates": loop.state_updates,
        "resets": loop.resets,
        "motion_planner_calls": counters.motion_planner_calls,
        "motion_time_stops": sum(q.stopped_by_time for q in motion_planner.records),
        "ik_calls": ik_calls,
        "collision_checks": checks,
        "plan_length": len(plan) if loop.failure is None else 0,
        "max_plan_length": max((len(i["plan"]) for i in loop.trace), default=0),
        "first_plan_cost": plan_cost(problem, loop.first_plan) if loop.first_plan and costed else None,
        "trajectory_length": path_length(segments),
        "validation_states": states,
        "n_objects": domain.n_objects(instance),
        **(domain.solution_metrics(instance, loop.steps) if outcome is Outcome.SOLVED else {}),
    }


def die_with_parent() -> None:
    """Ask the kernel to kill this run when the process that started it dies (a `kill -9`ed sweep
    leaves no run behind writing into its folder); Linux only, elsewhere a no-op."""
    import ctypes
    import os
    import signal

    parent = os.getppid()
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the parent died before the request took effect
        os._exit(1)


def main(argv: list[str]) -> int:
    die_with_parent()
    folder = Path(argv[1])
    request = RunRequest.from_dict(json.loads((folder / "request.json").read_text("utf-8")))
    set_process_limits(request)
    try:
        result = execute(request, folder)
    except MemoryError:
        result = {"outcome": Outcome.MEMOUT.value, "reason": "MemoryError"}
    except Exception as error:  # noqa: BLE001 - a run's crash is an outcome, recorded with its cause
        traceback.print_exc()
        result = {"outcome": Outcome.CRASH.value, "reason": f"{type(error).__name__}: {error}"}
    result["peak_rss_mb"] = peak_rss_mb(resource.RUSAGE_SELF)
    if "planner_peak_rss_mb" not in result:  # an upper bound: a child counts from its parent's peak
        result["planner_peak_rss_mb"] = peak_rss_mb(resource.RUSAGE_CHILDREN)
    undeclared = sorted(set(result) - run_keys())
    if undeclared:  # a metric reported but declared nowhere (results.record): a bug, said so
        result = {
            "outcome": Outcome.CRASH.value,
            "reason": f"the run reported columns no declaration has: {', '.join(undeclared)}",
        }
    write_json(folder / "outcome.json", result)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
