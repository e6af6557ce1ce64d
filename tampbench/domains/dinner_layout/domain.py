"""The dinner layout as the harness sees it: one declaration."""

from __future__ import annotations

from typing import Any

from tampbench.contract.columns import ResultColumn
from tampbench.contract.domain import DomainSpec
from tampbench.domains.dinner_layout import model, spec
from tampbench.domains.dinner_layout.actions import HANDOFF, LIFT_TRAY
from tampbench.domains.dinner_layout.problem import initial_problem
from tampbench.taskplan.pddl import plan_cost


def solution_metrics(instance: spec.DinnerInstance, steps: Any) -> dict[str, Any]:
    """The plan's cost, whether it uses the tray, and how many handoffs it makes."""
    names = [s.action.name for s in steps]
    problem = initial_problem(instance)
    return {
        "plan_cost": plan_cost(problem, [s.action for s in steps]),
        "used_tray": LIFT_TRAY in names,
        "handoffs": names.count(HANDOFF),
    }


DOMAIN = DomainSpec(
    name="dinner-layout-v0",
    features=model.DOMAIN.features,
    read_spec=spec.read_spec,
    generate=spec.generate,
    instance_from_dict=spec.instance_from_dict,
    initial_problem=initial_problem,
    n_objects=lambda instance: len(instance.pieces),
    scene="tampbench.domains.dinner_layout.scene:build_scene",
    refiner="tampbench.domains.dinner_layout.refiner:DinnerRefiner",
    refiner_settings="tampbench.manipulation.refinement_data:refiner_settings",
    validator="tampbench.domains.dinner_layout.validation:validate",
    replay="tampbench.domains.dinner_layout.validation:replay_hooks",  # the tray and its pieces
    solution_metrics=solution_metrics,
    result_columns=(
        ResultColumn(
            "plan_cost",
            int,
            "solved runs: the task plan's cost under the model's action costs (a move between the rooms "
            "20, picking or placing 1 near and 3 across, handoff and tray actions 1)",
        ),
        ResultColumn(
            "used_tray", bool, "solved runs: whether the plan lifts the tray (carries pieces on it)"
        ),
        ResultColumn("handoffs", int, "solved runs: how many `handoff` actions the plan has"),
    ),
)
