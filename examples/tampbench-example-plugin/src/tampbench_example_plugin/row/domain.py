"""The row domain's declaration: what `tampbench` reads through the `tampbench.domains` entry point."""

from __future__ import annotations

from tampbench.contract.domain import DomainSpec, checked_generation
from tampbench_example_plugin.row import parts, spec

DOMAIN = DomainSpec(
    name="example-row-v0",
    summary="an example plugin domain: pick the last of a row of cylinders",
    features=parts.MODEL.features,
    read_spec=spec.read_spec,
    generate=checked_generation(spec),
    instance_from_dict=spec.instance_from_dict,
    initial_problem=parts.initial_problem,
    n_objects=lambda instance: len(instance.objects),
    scene="tampbench_example_plugin.row.parts:build_scene",
    refiner="tampbench.manipulation.refiner:PickPlaceRefiner",
    refiner_settings="tampbench.manipulation.refinement_data:refiner_settings",
    validator="tampbench_example_plugin.row.parts:validate",
)
