"""The dinner layout as the harness sees it."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from tampbench.config.reader import Section
from tampbench.domains.dinner_layout import model, spec
from tampbench.domains.dinner_layout.problem import initial_problem
from tampbench.features import Feature
from tampbench.results.columns import ResultColumn
from tampbench.taskplan.pddl import GroundAction, Problem, plan_cost

RESULT_COLUMNS = (
    ResultColumn("plan_cost", int, "solved runs: the task plan's cost (the action costs of the model)"),
    ResultColumn("used_tray", bool, "solved runs: whether the plan carries pieces on the tray"),
    ResultColumn("handoffs", int, "solved runs: how many times a piece passes from hand to hand"),
)


@dataclass(frozen=True)
class DinnerLayout:
    name: str = "dinner-layout-v0"
    result_columns: tuple[ResultColumn, ...] = RESULT_COLUMNS

    @property
    def features(self) -> frozenset[Feature]:
        return model.DOMAIN.features

    def read_spec(self, section: Section, name: str) -> spec.DinnerSpec:
        return spec.read_spec(section, name)

    def generate(self, problem_spec: spec.DinnerSpec, seed: int) -> spec.DinnerInstance:
        return spec.generate(problem_spec, seed)

    def instance_from_dict(self, data: Mapping[str, Any]) -> spec.DinnerInstance:
        return spec.instance_from_dict(data)

    def initial_problem(self, instance: spec.DinnerInstance) -> Problem:
        return initial_problem(instance)

    def task_view(self, problem: Problem) -> Problem:
        """What the task planner reads: the whole problem (every piece has a goal)."""
        return problem

    def plan_view(self, plan: tuple[GroundAction, ...]) -> tuple[GroundAction, ...]:
        """What the interface layer refines of a task plan: the plan as it is (its moves have costs)."""
        return plan

    def n_objects(self, instance: spec.DinnerInstance) -> int:
        return len(instance.pieces)

    def build_scene(self, instance: spec.DinnerInstance) -> Any:
        from tampbench.domains.dinner_layout.scene import build_scene

        return build_scene(instance)

    def make_refiner(
        self, scene: Any, motion_planner: Any, interface: Any, motion_time_s: float, deadline: float
    ) -> Any:
        from tampbench.domains.dinner_layout.refiner import DinnerRefiner
        from tampbench.manipulation.refiner import RefinerSettings

        settings = RefinerSettings(
            samples_per_reference=interface.samples_per_reference,
            candidate_order=interface.candidate_order,
            motion_time_s=motion_time_s,
        )
        return DinnerRefiner(scene, motion_planner, settings, deadline)

    def validate(self, instance: spec.DinnerInstance, plan: Any, segments: Any) -> Any:
        from tampbench.domains.dinner_layout.validation import validate

        return validate(instance, plan, segments)

    def replay_hooks(self, scene: Any) -> dict[str, Any]:
        from tampbench.domains.dinner_layout.validation import replay_hooks

        return replay_hooks(scene)

    def solution_metrics(self, instance: spec.DinnerInstance, steps: Any) -> dict[str, Any]:
        """The plan's cost, whether it uses the tray, and how many handoffs it makes."""
        names = [s.action.name for s in steps]
        problem = initial_problem(instance)
        return {
            "plan_cost": plan_cost(problem, [s.action for s in steps]),
            "used_tray": "lift-tray" in names,
            "handoffs": names.count("handoff"),
        }
