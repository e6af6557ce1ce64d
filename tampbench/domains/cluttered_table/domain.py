"""The cluttered-table domain as the harness sees it."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from tampbench.config.reader import Section
from tampbench.domains.cluttered_table import model, spec
from tampbench.features import Feature
from tampbench.manipulation.direct_moves import direct_moves
from tampbench.manipulation.relevance import relevant_part
from tampbench.results.columns import ResultColumn
from tampbench.taskplan.pddl import GroundAction, Problem

RESULT_COLUMNS = (
    ResultColumn(
        "objects_moved",
        int,
        "solved runs: how many distinct objects other than the target the solution picks up",
    ),
)


@dataclass(frozen=True)
class ClutteredTable:
    name: str = "cluttered-table-v0"
    result_columns: tuple[ResultColumn, ...] = RESULT_COLUMNS

    @property
    def features(self) -> frozenset[Feature]:
        return model.DOMAIN.features

    def read_spec(self, section: Section, name: str) -> spec.ClutteredTableSpec:
        return spec.read_spec(section, name)

    def generate(self, problem_spec: spec.ClutteredTableSpec, seed: int) -> spec.ClutteredTableInstance:
        instance = spec.generate(problem_spec, seed)
        spec.check_instance(instance)
        return instance

    def instance_from_dict(self, data: Mapping[str, Any]) -> spec.ClutteredTableInstance:
        return spec.instance_from_dict(data)

    def initial_problem(self, instance: spec.ClutteredTableInstance) -> Problem:
        return model.initial_problem(instance)

    def task_view(self, problem: Problem) -> Problem:
        """What the task planner reads: the objects that can matter (`manipulation.relevance`)."""
        return relevant_part(problem)

    def plan_view(self, plan: tuple[GroundAction, ...]) -> tuple[GroundAction, ...]:
        """What the interface layer refines of a task plan: its runs of moves driven as one."""
        return direct_moves(plan)

    def n_objects(self, instance: spec.ClutteredTableInstance) -> int:
        return len(instance.objects)

    # run-time pieces (imported lazily: pybullet and OMPL load only inside a run's process)
    def build_scene(self, instance: spec.ClutteredTableInstance) -> Any:
        from tampbench.domains.cluttered_table.scene import build_scene

        return build_scene(instance)

    def make_refiner(
        self, scene: Any, motion_planner: Any, interface: Any, motion_time_s: float, deadline: float
    ) -> Any:
        from tampbench.domains.cluttered_table.refiner import ClutteredTableRefiner, RefinerSettings

        settings = RefinerSettings(
            samples_per_reference=interface.samples_per_reference,
            candidate_order=interface.candidate_order,
            motion_time_s=motion_time_s,
        )
        return ClutteredTableRefiner(scene, motion_planner, settings, deadline)

    def validate(self, instance: spec.ClutteredTableInstance, plan: Any, segments: Any) -> Any:
        from tampbench.domains.cluttered_table.validation import validate

        return validate(instance, plan, segments)

    def replay_hooks(self, scene: Any) -> dict[str, Any]:
        return {}

    def solution_metrics(self, instance: spec.ClutteredTableInstance, steps: Any) -> dict[str, Any]:
        """How many distinct objects other than the target the solution picks up."""
        picked = {s.action.args[0] for s in steps if s.action.name == "pick"}
        return {"objects_moved": len(picked - {instance.target})}
