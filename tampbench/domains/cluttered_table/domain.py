"""The cluttered-table domain as the harness sees it: one declaration."""

from __future__ import annotations

from typing import Any

from tampbench.contract.columns import ResultColumn
from tampbench.contract.domain import DomainSpec, checked_generation
from tampbench.domains.cluttered_table import model, spec
from tampbench.manipulation.action_names import PICK
from tampbench.manipulation.direct_moves import direct_moves
from tampbench.manipulation.relevance import relevant_part


def solution_metrics(instance: spec.ClutteredTableInstance, steps: Any) -> dict[str, Any]:
    """How many distinct objects other than the target the solution picks up."""
    picked = {s.action.args[0] for s in steps if s.action.name == PICK}
    return {"objects_moved": len(picked - {instance.target})}


DOMAIN = DomainSpec(
    name="cluttered-table-v0",
    features=model.DOMAIN.features,
    read_spec=spec.read_spec,
    generate=checked_generation(spec),
    instance_from_dict=spec.instance_from_dict,
    initial_problem=model.initial_problem,
    n_objects=lambda instance: len(instance.objects),
    scene="tampbench.domains.cluttered_table.scene:build_scene",
    refiner="tampbench.manipulation.refiner:PickPlaceRefiner",  # the shared refiner as it is
    refiner_settings="tampbench.manipulation.refinement_data:refiner_settings",
    validator="tampbench.domains.cluttered_table.validation:validate",
    # the task planner reads the objects that can matter; runs of moves are refined as one
    task_view=relevant_part,
    plan_view=direct_moves,
    solution_metrics=solution_metrics,
    result_columns=(
        ResultColumn(
            "objects_moved",
            int,
            "solved runs: how many distinct objects other than the target the solution picks up",
        ),
    ),
)
