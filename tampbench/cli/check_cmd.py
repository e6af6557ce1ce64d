"""`tampbench check CONFIG`: validate a config and generate its instances without running them."""

from __future__ import annotations

import json
from pathlib import Path

import click

from tampbench.cli.errors import reports_errors


@click.command()
@click.argument("config", type=click.Path(path_type=Path))
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document (for scripts).")
@reports_errors
def check(config: Path, as_json: bool) -> None:
    """Check CONFIG, a run config or a sweep file (keys, planners, feature support, instances),
    and print what would run, without running it."""
    from tampbench.config.load import load_config
    from tampbench.contract.registry import make_domain
    from tampbench.execution.request import requests_of

    experiment = load_config(config)
    requests = requests_of(experiment)
    variants = len(experiment.variants) if experiment.kind == "sweep" else None
    domains = {name: make_domain(name) for name in {r.domain for r in requests}}
    counted: dict[int, int] = {}  # the runs of one instance share its mapping: counted once
    runs = []
    for request in requests:
        if id(request.instance) not in counted:
            domain = domains[request.domain]
            counted[id(request.instance)] = domain.n_objects(domain.instance_from_dict(request.instance))
        objects = counted[id(request.instance)]
        runs.append(
            {
                "run_id": request.run_id,
                "domain": request.domain,
                "objects": objects,
                "target": request.instance.get("target"),
            }
        )
    if as_json:
        kind = "run" if variants is None else "sweep"
        click.echo(
            json.dumps({"config": str(config), "kind": kind, "variants": variants, "runs": runs}, indent=2)
        )
        return
    if variants is None:
        click.echo(f"{config}: ok, {len(requests)} runs")
    else:
        click.echo(f"{config}: ok, a sweep of {variants} problem variants, {len(requests)} runs")
    lines = []
    for run in runs:
        target = f"  target {run['target']}" if run["target"] else ""
        lines.append(f"  {run['run_id']}  objects {run['objects']}{target}")
    if lines:
        click.echo("\n".join(lines))  # one write: 10^5 runs print in a fraction of a second
