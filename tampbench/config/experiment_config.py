"""The one config type: an experiment is a grid of problem variants x approaches x planner seeds x
task planners x motion planners, with its limits and interface settings.

A run config (`configs/*.yaml` with `problem:`) reads as a 1 x 1 grid (kind "run"); a sweep file
(`problems:`) as the grid it names (kind "sweep"). Both go down the same spine
(`tampbench.execution.experiment`).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any, Literal

from tampbench.approaches.registry import DEFAULT_APPROACH
from tampbench.config.problem import ProblemFile
from tampbench.config.settings import Limits
from tampbench.interface.settings import InterfaceSettings

Kind = Literal["run", "sweep"]


@dataclass(frozen=True)
class ProblemVariant:
    problem: ProblemFile
    variant: str  # "objects.count=10" ('' for the problem as written)
    instance_seeds: tuple[int, ...]


@dataclass(frozen=True)
class ExperimentConfig:
    """What runs, where its results go, and the file it was read from."""

    kind: Kind
    source: Path
    name: str  # the results folder's name
    variants: tuple[ProblemVariant, ...]
    task_planners: tuple[str, ...]
    motion_planners: tuple[str, ...]
    approaches: tuple[str, ...]
    planner_seeds: tuple[int, ...]
    limits: Limits
    interface: InterfaceSettings
    output: Path
    raw: dict[str, Any]  # the file as read

    def with_instance_seeds(self, seeds: tuple[int, ...]) -> ExperimentConfig:
        """The same grid over other instance seeds (`tampbench run --seeds`)."""
        return replace(self, variants=tuple(replace(v, instance_seeds=seeds) for v in self.variants))

    @property
    def key(self) -> str:
        """The file's key that names the experiment (error messages point at it)."""
        return "experiment" if self.kind == "run" else "sweep"

    def resolved(self) -> dict[str, Any]:
        """Everything that decides what runs, as plain JSON data (the `config` of config.json).
        A run config keeps the shape it always had, so that folders of earlier versions resume."""
        data = self._run_shape() if self.kind == "run" else self._sweep_shape()
        return json.loads(json.dumps(data, default=str))  # type: ignore[no-any-return]

    def _run_shape(self) -> dict[str, Any]:
        (variant,) = self.variants
        problem = variant.problem
        return {
            "experiment": self.name,
            "source": str(self.source),
            "problem": {
                "file": str(problem.path),
                "name": problem.name,
                "domain": problem.domain.name,
                "spec": problem.spec.to_dict(),
            },
            "instance_seeds": list(variant.instance_seeds),
            # one seed is stored as before, so that earlier results of the same config resume
            **(
                {"planner_seed": self.planner_seeds[0]}
                if len(self.planner_seeds) == 1
                else {"planner_seeds": list(self.planner_seeds)}
            ),
            "approach": self.approaches[0],
            "task_planner": self.task_planners[0],
            "motion_planner": self.motion_planners[0],
            "limits": asdict(self.limits),
            "interface": asdict(self.interface),
            "output": str(self.output),
        }

    def _sweep_shape(self) -> dict[str, Any]:
        return {
            "sweep": self.name,
            "source": str(self.source),
            "file": self.raw,
            "variants": [
                {
                    "problem": v.problem.name,
                    "variant": v.variant,
                    "spec": v.problem.spec.to_dict(),
                    "instance_seeds": list(v.instance_seeds),
                }
                for v in self.variants
            ],
            "task_planners": list(self.task_planners),
            "motion_planners": list(self.motion_planners),
            "planner_seeds": list(self.planner_seeds),
            "approaches": list(self.approaches),
            "limits": asdict(self.limits),
            "interface": asdict(self.interface),
        }

    @property
    def instance_seeds(self) -> tuple[int, ...]:
        """Every instance seed of the grid, in order of first appearance."""
        return tuple(dict.fromkeys(seed for v in self.variants for seed in v.instance_seeds))


def one_problem(
    problem: ProblemFile,
    seeds: tuple[int, ...],
    *,
    name: str,
    output: Path,
    limits: Limits,
    interface: InterfaceSettings | None = None,
    task_planner: str = "fd-lama-first",
    motion_planner: str = "ompl-rrtconnect",
    approach: str = DEFAULT_APPROACH,
) -> ExperimentConfig:
    """A run config made in code rather than read from a file (the domain checker's)."""
    return ExperimentConfig(
        kind="run",
        source=problem.path,
        name=name,
        variants=(ProblemVariant(problem, "", seeds),),
        task_planners=(task_planner,),
        motion_planners=(motion_planner,),
        approaches=(approach,),
        planner_seeds=(0,),
        limits=limits,
        interface=interface or InterfaceSettings(),
        output=output.resolve(),
        raw={},
    )
