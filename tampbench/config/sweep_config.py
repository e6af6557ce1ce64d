"""Sweep files: a grid of problems (and problem parameters) x task planners x motion planners x seeds.

sweep: sweep-small                 # also the results folder's name (resumes in place)
output: results                    # results root, relative to the working directory
problems:
  - file: ../problems/cluttered_table.yaml
    overrides: {target: center}    # applied to every variant
    parameters:                    # a grid of dotted keys into the problem file
      objects.count: [5, 10]
task_planners: [fd-lama-first, lapkt-bfws]
motion_planners: [ompl-rrtconnect]
approaches: [interface-layer, no-feedback]   # default: [interface-layer]
instance_seeds: [0, 1, 2]
planner_seeds: [0]
limits: {time_s: 30}
interface: {max_traj_count: 5}
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any

from tampbench.approaches.registry import APPROACHES, DEFAULT_APPROACH
from tampbench.config.experiment_config import ExperimentConfig, ProblemVariant
from tampbench.config.problem import load_problem, merge, name_from_file
from tampbench.config.settings import (
    check_iterations_fit,
    check_name,
    check_planner_fits,
    read_interface,
    read_limits,
    seed_list,
)
from tampbench.contract.names import path_name_problem
from tampbench.contract.reader import Section, load_yaml
from tampbench.motion.registry import MOTION_PLANNERS
from tampbench.taskplan.registry import TASK_PLANNERS

MAX_VARIANTS = 10_000  # problem variants one sweep entry may make (each is generated and checked)


def _names(registry: Any) -> Any:
    single = check_name(registry)

    def check(value: list[Any]) -> str | None:
        if not value or not all(isinstance(v, str) for v in value):
            return "expected a non-empty list of names"
        for name in value:
            problem = single(name)
            if problem:
                return problem
        return None

    return check


def _nested(dotted: str, value: Any) -> dict[str, Any]:
    result: Any = value
    for part in reversed(dotted.split(".")):
        result = {part: result}
    return result  # type: ignore[no-any-return]


def load_sweep(path: str | Path, output: str | Path | None = None) -> ExperimentConfig:
    """A sweep file as its experiment grid."""
    path = Path(path)
    data = load_yaml(path)
    section = Section(data, str(path))
    name = section.take("sweep", str, None, path_name_problem) or name_from_file(section, "sweep", path)
    out = section.take("output", str, "results")
    seeds = section.take("instance_seeds", list, None, seed_list)
    planner_seeds = section.take("planner_seeds", list, [0], seed_list)
    task_planners = section.take("task_planners", list, ["fd-lama-first"], _names(TASK_PLANNERS))
    motion_planners = section.take("motion_planners", list, ["ompl-rrtconnect"], _names(MOTION_PLANNERS))
    approaches = section.take("approaches", list, [DEFAULT_APPROACH], _names(APPROACHES))
    limits = read_limits(section)
    check_iterations_fit(motion_planners, limits, section)
    interface = read_interface(section)
    entries = section.take(
        "problems", list, check=lambda v: None if v else "expected a non-empty list of problems"
    )
    section.finish()
    variants: list[ProblemVariant] = []
    for index, entry in enumerate(entries):
        item = Section(entry, str(path), f"problems[{index}]")
        file = (path.parent / item.take("file", str)).resolve()
        if not file.is_file():
            raise item.error("file", f"file not found: {file}")
        overrides = item.take("overrides", dict, {})
        grid = item.take("parameters", dict, {})
        for key, values in grid.items():
            if not isinstance(values, list) or not values:
                raise item.error(f"parameters -> {key}", "expected a non-empty list of values")
        item.finish()
        count = math.prod(len(values) for values in grid.values())
        if count > MAX_VARIANTS:
            raise item.error(
                "parameters",
                f"a grid of {count} problem variants; at most {MAX_VARIANTS} in one sweep (split it)",
            )
        keys = list(grid)
        for combination in itertools.product(*(grid[k] for k in keys)):
            variant_overrides = dict(overrides)
            for key, value in zip(keys, combination, strict=True):
                variant_overrides = merge(variant_overrides, _nested(key, value))
            label = ",".join(f"{k}={v}" for k, v in zip(keys, combination, strict=True))
            problem = load_problem(file, variant_overrides, override_source=f"{path} problems[{index}]")
            for planner in task_planners:
                check_planner_fits(planner, problem, str(path), "task_planners")
            variants.append(
                ProblemVariant(problem, label, tuple(seeds) if seeds else tuple(problem.spec.seeds))
            )
    return ExperimentConfig(
        kind="sweep",
        source=path,
        name=name,
        variants=tuple(variants),
        task_planners=tuple(task_planners),
        motion_planners=tuple(motion_planners),
        approaches=tuple(approaches),
        planner_seeds=tuple(planner_seeds),
        limits=limits,
        interface=interface,
        output=(Path(output) if output is not None else Path(out)).resolve(),
        raw=data,
    )
