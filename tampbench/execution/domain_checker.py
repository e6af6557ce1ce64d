"""A checker every registered domain must pass (cf. Gymnasium's env checker).

`check_domain(problem_file, seeds, folder)` asks of a domain, on a small problem of it:
- instances are a pure function of (spec, seed): generated twice, they are equal;
- the JSON round trip holds: `instance_from_dict(json(to_dict(i)))` gives `i` back;
- the initial PDDL is solved by every task planner that claims the domain's features, and every
  plan reaches the goal in the model;
- a full run (the real child process: interface layer, OMPL, pybullet, validation) solves it.
It returns what it found wrong (empty when the domain passes).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tampbench.config.problem import load_problem

Overrides = dict[str, Any] | None  # applied to the problem file, as a run config's `problem_overrides`


def check_instances(problem_file: Path, seeds: Sequence[int], overrides: Overrides = None) -> list[str]:
    problem = load_problem(problem_file, overrides)
    domain, spec = problem.domain, problem.spec
    problems = []
    for seed in seeds:
        first, second = domain.generate(spec, seed), domain.generate(spec, seed)
        if first.to_dict() != second.to_dict():
            problems.append(f"seed {seed}: two instances of the same (spec, seed) differ")
        again = domain.instance_from_dict(json.loads(json.dumps(first.to_dict())))
        if again.to_dict() != first.to_dict() or again != first:
            problems.append(f"seed {seed}: the JSON round trip changes the instance")
    return problems


def check_task_planners(
    problem_file: Path, seed: int, folder: Path, overrides: Overrides = None, time_s: float = 60.0
) -> list[str]:
    from tampbench.taskplan.base import PlannerLimits, TaskStatus
    from tampbench.taskplan.pddl import reaches_goal
    from tampbench.taskplan.registry import TASK_PLANNERS, make_task_planner

    problem = load_problem(problem_file, overrides)
    domain = problem.domain
    task = domain.initial_problem(domain.generate(problem.spec, seed))
    problems = []
    for name in TASK_PLANNERS:
        planner = make_task_planner(name)
        if not domain.features <= planner.features:
            continue
        # the planner reads the domain's task view; its plan, and the plan the interface layer
        # refines of it (the plan view), must reach the goal of the whole problem
        view = domain.task_view(task)
        answer = planner.solve(view, folder / name, PlannerLimits(time_s=time_s, memory_mb=2048))
        if answer.status is not TaskStatus.SOLVED or answer.plan is None:
            problems.append(f"{name}: {answer.status.value} ({answer.message})")
        elif not reaches_goal(task, answer.plan):
            problems.append(f"{name}: its plan does not reach the goal in the model")
        elif not reaches_goal(task, domain.plan_view(answer.plan)):
            problems.append(f"{name}: the plan view of its plan does not reach the goal in the model")
    return problems


def check_run(
    problem_file: Path, seed: int, folder: Path, overrides: Overrides = None, time_s: float = 60.0
) -> list[str]:
    """One full run with the default planners, on the experiment spine (its own process, its result
    stored in `folder`); it must be `solved`."""
    from tampbench.config.experiment_config import one_problem
    from tampbench.config.settings import Limits
    from tampbench.execution.executors import local_executor
    from tampbench.execution.experiment import Experiment

    problem = load_problem(problem_file, overrides)
    limits = Limits(time_s=time_s, task_planner_time_s=min(10.0, time_s))
    config = one_problem(problem, (seed,), name="check", output=folder, limits=limits)
    result = Experiment(config, local_executor(1), {"executor": "sequential", "workers": 1}, resume="").run()
    if result.missing:
        return [f"seed {seed}: no result ({result.missing_message('the check')})"]
    (record,) = result.records
    return [] if record.solved else [f"seed {seed}: {record.outcome}: {record.reason}"]


def check_domain(
    problem_file: Path, seeds: Sequence[int], folder: Path, overrides: Overrides = None
) -> list[str]:
    """Every check on a small problem of a domain (`problem_file` with `overrides`); what is
    wrong, or []."""
    return [
        *check_instances(problem_file, seeds, overrides),
        *check_task_planners(problem_file, seeds[0], folder / "planners", overrides),
        *check_run(problem_file, seeds[0], folder / "run", overrides),
    ]
