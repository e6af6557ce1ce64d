"""Run configs (`configs/*.yaml`): one problem, seeds, one planner pair, limits and interface
settings; read as a 1 x 1 experiment grid (`ExperimentConfig` of kind "run")."""

from __future__ import annotations

from pathlib import Path

from tampbench.approaches.registry import APPROACHES, DEFAULT_APPROACH
from tampbench.config.experiment_config import ExperimentConfig, ProblemVariant
from tampbench.config.problem import load_problem, name_from_file
from tampbench.config.settings import (
    check_iterations_fit,
    check_name,
    check_planner_fits,
    read_interface,
    read_limits,
    seed_list,
)
from tampbench.contract.names import path_name_problem
from tampbench.contract.reader import Section, load_yaml, non_negative
from tampbench.motion.registry import MOTION_PLANNERS
from tampbench.taskplan.registry import TASK_PLANNERS


def load_run_config(path: str | Path, output: str | Path | None = None) -> ExperimentConfig:
    """A run config as a 1 x 1 experiment grid."""
    path = Path(path)
    section = Section(load_yaml(path), str(path))
    experiment = section.take("experiment", str, None, path_name_problem) or name_from_file(
        section, "experiment", path
    )
    problem_path = section.take("problem", str)
    overrides = section.take("problem_overrides", dict, {})
    resolved_problem = (path.parent / problem_path).resolve()
    if not resolved_problem.is_file():
        raise section.error("problem", f"file not found: {resolved_problem}")
    problem = load_problem(resolved_problem, overrides, override_source=str(path))
    seeds = section.take("instance_seeds", list, list(problem.spec.seeds), seed_list)
    if section.has("planner_seed") and section.has("planner_seeds"):
        raise section.error(
            "planner_seeds", "give `planner_seed` (one) or `planner_seeds` (a list), not both"
        )
    if section.has("planner_seeds"):
        planner_seeds = tuple(section.take("planner_seeds", list, [0], seed_list))
    else:
        planner_seeds = (section.take("planner_seed", int, 0, non_negative),)
    approach = section.take("approach", str, DEFAULT_APPROACH, check_name(APPROACHES))
    task_planner = section.take("task_planner", str, "fd-lama-first", check_name(TASK_PLANNERS))
    motion_planner = section.take("motion_planner", str, "ompl-rrtconnect", check_name(MOTION_PLANNERS))
    limits = read_limits(section)
    check_iterations_fit([motion_planner], limits, section)
    interface = read_interface(section)
    out = section.take("output", str, "results")
    section.finish()
    check_planner_fits(task_planner, problem, str(path), "task_planner")
    output_dir = Path(output) if output is not None else Path(out)
    return ExperimentConfig(
        kind="run",
        source=path,
        name=experiment,
        variants=(ProblemVariant(problem, "", tuple(seeds)),),
        task_planners=(task_planner,),
        motion_planners=(motion_planner,),
        approaches=(approach,),
        planner_seeds=planner_seeds,
        limits=limits,
        interface=interface,
        output=output_dir.resolve(),
        raw=section.data,
    )
