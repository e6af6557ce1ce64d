"""What a domain provides to the harness: spec reading, instances, the PDDL model, refinement."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Protocol

from tampbench.config.reader import Section
from tampbench.features import Feature
from tampbench.taskplan.pddl import Problem


class DomainDefinition(Protocol):
    name: str  # versioned id, e.g. "cluttered-table-v0"

    @property
    def features(self) -> frozenset[Feature]: ...

    def read_spec(self, section: Section, name: str) -> Any: ...

    def generate(self, spec: Any, seed: int) -> Any: ...

    def instance_from_dict(self, data: Mapping[str, Any]) -> Any: ...

    def initial_problem(self, instance: Any) -> Problem: ...

    def n_objects(self, instance: Any) -> int: ...

    def build_scene(self, instance: Any) -> Any: ...

    def make_refiner(
        self, scene: Any, motion_planner: Any, interface: Any, motion_time_s: float, deadline: float
    ) -> Any: ...

    def validate(self, instance: Any, plan: Any, segments: Any) -> Any: ...

    def replay_hooks(self, scene: Any) -> dict[str, Any]:
        """Keyword arguments of `validation.replay` for this domain's scene (moving parts, how pieces
        are taken and let go); {} for upright cylinders on a table."""
        ...

    def solution_metrics(self, instance: Any, steps: Any) -> dict[str, Any]:
        """Domain columns of a solved run's row (see `RunRecord`) from its refined steps; may be {}."""
        ...
