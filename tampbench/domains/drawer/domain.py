"""The drawer domain as the harness sees it."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from tampbench.config.reader import Section
from tampbench.domains.drawer import model, spec
from tampbench.features import Feature
from tampbench.results.columns import ResultColumn
from tampbench.taskplan.pddl import GroundAction, Problem

RESULT_COLUMNS = (
    ResultColumn("pull_distance_m", float, "solved runs: how far the solution pulls the drawer open (m)"),
    ResultColumn("outer_moved", bool, "solved runs: whether the solution moves the outer object"),
)


@dataclass(frozen=True)
class Drawer:
    name: str = "drawer-v0"
    result_columns: tuple[ResultColumn, ...] = RESULT_COLUMNS

    @property
    def features(self) -> frozenset[Feature]:
        return model.DOMAIN.features

    def read_spec(self, section: Section, name: str) -> spec.DrawerSpec:
        return spec.read_spec(section, name)

    def generate(self, problem_spec: spec.DrawerSpec, seed: int) -> spec.DrawerInstance:
        instance = spec.generate(problem_spec, seed)
        spec.check_instance(instance)
        return instance

    def instance_from_dict(self, data: Mapping[str, Any]) -> spec.DrawerInstance:
        return spec.instance_from_dict(data)

    def initial_problem(self, instance: spec.DrawerInstance) -> Problem:
        return model.initial_problem(instance)

    def task_view(self, problem: Problem) -> Problem:
        """What the task planner reads: the whole problem (a few objects, each of which may matter)."""
        return problem

    def plan_view(self, plan: tuple[GroundAction, ...]) -> tuple[GroundAction, ...]:
        """What the interface layer refines of a task plan: the plan as it is."""
        return plan

    def n_objects(self, instance: spec.DrawerInstance) -> int:
        return len(instance.objects)

    def build_scene(self, instance: spec.DrawerInstance) -> Any:
        from tampbench.domains.drawer.scene import build_scene

        return build_scene(instance)

    def make_refiner(
        self, scene: Any, motion_planner: Any, interface: Any, motion_time_s: float, deadline: float
    ) -> Any:
        from tampbench.domains.drawer.refiner import DrawerRefiner
        from tampbench.manipulation.refiner import RefinerSettings

        settings = RefinerSettings(
            samples_per_reference=interface.samples_per_reference,
            candidate_order=interface.candidate_order,
            motion_time_s=motion_time_s,
        )
        return DrawerRefiner(scene, motion_planner, settings, deadline)

    def validate(self, instance: spec.DrawerInstance, plan: Any, segments: Any) -> Any:
        from tampbench.domains.drawer.validation import validate

        return validate(instance, plan, segments)

    def replay_hooks(self, scene: Any) -> dict[str, Any]:
        from tampbench.domains.drawer.validation import DrawerArticulation

        return {"articulation": DrawerArticulation(scene)}

    def solution_metrics(self, instance: spec.DrawerInstance, steps: Any) -> dict[str, Any]:
        """How far the solution pulls the drawer, and whether it moves the outer object first."""
        opened = [s for s in steps if s.action.name == "open-drawer"]
        pulls = [float(s.candidate.bindings[s.action.args[3]]) for s in opened]
        moved = any(s.action.name == "pick" and s.action.args[0] == spec.OUTER for s in steps)
        return {"pull_distance_m": pulls[-1] if pulls else None, "outer_moved": moved}
