"""The tabletop domain as the harness sees it: one declaration."""

from __future__ import annotations

from typing import Any

from tampbench.contract.columns import ResultColumn
from tampbench.contract.domain import DomainSpec, checked_generation
from tampbench.domains.tabletop import model, reading, spec
from tampbench.manipulation.action_names import PICK
from tampbench.manipulation.direct_moves import direct_moves


def solution_metrics(instance: spec.TabletopInstance, steps: Any) -> dict[str, Any]:
    """How many distinct objects the solution moves."""
    return {"objects_picked": len({s.action.args[0] for s in steps if s.action.name == PICK})}


DOMAIN = DomainSpec(
    name="tabletop-v0",
    features=model.DOMAIN.features,
    read_spec=reading.read_spec,
    generate=checked_generation(spec),
    instance_from_dict=spec.instance_from_dict,
    initial_problem=model.initial_problem,
    n_objects=lambda instance: len(instance.objects),
    scene="tampbench.domains.tabletop.scene:build_scene",
    refiner="tampbench.domains.tabletop.refiner:make_refiner",
    refiner_settings="tampbench.manipulation.refinement_data:refiner_settings",
    validator="tampbench.domains.tabletop.validation:validate",
    plan_view=direct_moves,
    solution_metrics=solution_metrics,
    result_columns=(
        ResultColumn(
            "objects_picked",
            int,
            "solved runs of tabletop-v0: how many distinct objects the solution picks up (goal objects too)",
        ),
    ),
)
