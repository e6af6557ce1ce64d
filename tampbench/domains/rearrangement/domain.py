"""The rearrangement domain as the harness sees it: one declaration."""

from __future__ import annotations

from typing import Any

from tampbench.contract.columns import ResultColumn
from tampbench.contract.domain import DomainSpec, checked_generation
from tampbench.domains.rearrangement import model, spec
from tampbench.manipulation.action_names import PICK
from tampbench.manipulation.direct_moves import direct_moves


def solution_metrics(instance: spec.RearrangementInstance, steps: Any) -> dict[str, Any]:
    """How many objects that start at their goal the solution moves (and brings back)."""
    picked = {s.action.args[0] for s in steps if s.action.name == PICK}
    return {"returned": len(picked & set(instance.staying))}


DOMAIN = DomainSpec(
    name="rearrangement-v0",
    features=model.DOMAIN.features,
    read_spec=spec.read_spec,
    generate=checked_generation(spec),
    instance_from_dict=spec.instance_from_dict,
    initial_problem=model.initial_problem,
    n_objects=lambda instance: len(instance.objects),
    scene="tampbench.domains.rearrangement.scene:build_scene",
    refiner="tampbench.domains.rearrangement.refiner:make_refiner",
    refiner_settings="tampbench.manipulation.refinement_data:refiner_settings",
    validator="tampbench.domains.rearrangement.validation:validate",
    plan_view=direct_moves,  # runs of moves are refined as one
    solution_metrics=solution_metrics,
    result_columns=(
        ResultColumn(
            "returned",
            int,
            "solved runs: how many objects that start at their goal the solution picks up (and, being "
            "solved, brings back)",
        ),
    ),
)
