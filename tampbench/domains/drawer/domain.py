"""The drawer domain as the harness sees it: one declaration."""

from __future__ import annotations

from typing import Any

from tampbench.contract.columns import ResultColumn
from tampbench.contract.domain import DomainSpec, checked_generation
from tampbench.domains.drawer import model, spec
from tampbench.domains.drawer.actions import OPEN_DRAWER
from tampbench.manipulation.action_names import PICK


def solution_metrics(instance: spec.DrawerInstance, steps: Any) -> dict[str, Any]:
    """How far the solution pulls the drawer, and whether it moves the outer object first."""
    opened = [s for s in steps if s.action.name == OPEN_DRAWER]
    pulls = [float(s.candidate.bindings[s.action.args[3]]) for s in opened]
    moved = any(s.action.name == PICK and s.action.args[0] == spec.OUTER for s in steps)
    return {"pull_distance_m": pulls[-1] if pulls else None, "outer_moved": moved}


DOMAIN = DomainSpec(
    name="drawer-v0",
    features=model.DOMAIN.features,
    read_spec=spec.read_spec,
    generate=checked_generation(spec),
    instance_from_dict=spec.instance_from_dict,
    initial_problem=model.initial_problem,
    n_objects=lambda instance: len(instance.objects),
    scene="tampbench.domains.drawer.scene:build_scene",
    refiner="tampbench.domains.drawer.refiner:DrawerRefiner",
    refiner_settings="tampbench.manipulation.refinement_data:refiner_settings",
    validator="tampbench.domains.drawer.validation:validate",
    replay="tampbench.domains.drawer.validation:replay_hooks",  # the drawer follows its handle
    solution_metrics=solution_metrics,
    result_columns=(
        ResultColumn(
            "pull_distance_m", float, "solved runs: how far the solution pulls the drawer open (metres)"
        ),
        ResultColumn(
            "outer_moved",
            bool,
            "solved runs: whether the solution picks the outer object up before opening the drawer",
        ),
    ),
)
