"""What a domain provides to the harness, declared in one record (cf. Gymnasium's `EnvSpec`).

A domain's `domain.py` holds one `DomainSpec`; `domains/registry.py` names it. The parts a run needs
inside its own process (the pybullet scene, the refiner, the validator) are named as
"module:attribute" and imported only when asked for, so that reading a problem file or a report
never loads pybullet or OMPL.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from tampbench.contract.columns import ResultColumn
from tampbench.contract.reader import Section
from tampbench.features import Feature
from tampbench.taskplan.pddl import GroundAction, Problem


def unchanged(value: Any) -> Any:
    """A view that shows everything: the whole problem, or the plan as it is."""
    return value


def no_metrics(instance: Any, steps: Any) -> dict[str, Any]:
    return {}


def checked_generation(spec_module: Any) -> Callable[[Any, int], Any]:
    """`generate(spec, seed)` of a domain's spec module followed by its `check_instance(instance)`
    (which raises on an instance whose objects overlap or stand off the table); both are looked up
    at each call."""

    def generate(problem_spec: Any, seed: int) -> Any:
        instance = spec_module.generate(problem_spec, seed)
        spec_module.check_instance(instance)
        return instance

    return generate


@dataclass(frozen=True)
class DomainSpec:
    """One domain: its versioned id, what its model needs of a task planner, how its problems are
    read and its instances made, its PDDL model, and its run-time parts."""

    name: str  # versioned id, e.g. "cluttered-table-v0" (as registered, with its summary)
    features: frozenset[Feature]  # of its PDDL model: a task planner must support them all
    read_spec: Callable[[Section, str], Any]  # the problem file's `spec:` (every bad value located)
    generate: Callable[[Any, int], Any]  # an instance: a pure function of (spec, seed)
    instance_from_dict: Callable[[Mapping[str, Any]], Any]  # the inverse of `instance.to_dict()`
    initial_problem: Callable[[Any], Problem]  # the PDDL problem of an instance
    n_objects: Callable[[Any], int]  # the movable objects of an instance (a column of every row)
    scene: str  # "module:function": build_scene(instance) -> the pybullet scene
    # "module:class" or "module:function": called (scene, motion_planner, settings, deadline), with
    # the settings that `refiner_settings` makes of the run's interface settings
    refiner: str
    validator: str  # "module:function": validate(instance, plan, segments) -> verdict
    # "module:function": replay_hooks(scene) -> keyword arguments of `manipulation.replay` for
    # moving parts or other objects than upright cylinders; None: none needed
    replay: str | None = None
    # what the task planner reads of a problem (the problem itself, or the part that can matter)
    task_view: Callable[[Problem], Problem] = unchanged
    # what the interface layer refines of a plan (the plan itself, or e.g. its runs of moves as one)
    plan_view: Callable[[tuple[GroundAction, ...]], tuple[GroundAction, ...]] = unchanged
    # a solved run's values of `result_columns`, from its refined steps
    solution_metrics: Callable[[Any, Any], dict[str, Any]] = no_metrics
    result_columns: tuple[ResultColumn, ...] = ()  # the columns this domain adds to every row
    # "module:function": (interface settings, motion_time_s) -> the refiner's settings; None: the
    # refiner is given the run's `InterfaceSettings` and the motion time as they are
    refiner_settings: str | None = None
    summary: str = ""  # one line for `tampbench list` (a plugin's; the registry has tampbench's own)

    # run-time parts -------------------------------------------------------------------------
    def build_scene(self, instance: Any) -> Any:
        return _load(self.scene)(instance)

    def make_refiner(
        self, scene: Any, motion_planner: Any, interface: Any, motion_time_s: float, deadline: float
    ) -> Any:
        """The refiner of `scene` with the run's settings (`interface`: the run config's)."""
        if self.refiner_settings is None:
            settings: Any = (interface, motion_time_s)
        else:
            settings = _load(self.refiner_settings)(interface, motion_time_s)
        return _load(self.refiner)(scene, motion_planner, settings, deadline)

    def validate(self, instance: Any, plan: Any, segments: Any) -> Any:
        return _load(self.validator)(instance, plan, segments)

    def replay_hooks(self, scene: Any) -> dict[str, Any]:
        return {} if self.replay is None else dict(_load(self.replay)(scene))


def _load(reference: str) -> Any:
    module, _, attribute = reference.partition(":")
    return getattr(importlib.import_module(module), attribute)
