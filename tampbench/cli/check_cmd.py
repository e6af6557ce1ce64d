"""`tampbench check CONFIG`: validate a config and generate its instances without running them."""

from __future__ import annotations

from pathlib import Path

import click

from tampbench.cli.errors import reports_errors


@click.command()
@click.argument("config", type=click.Path(path_type=Path))
@reports_errors
def check(config: Path) -> None:
    """Check CONFIG, a run config or a sweep file (keys, planners, feature support, instances),
    and print what would run, without running it."""
    from tampbench.config.reader import load_yaml
    from tampbench.config.run_config import load_run_config
    from tampbench.execution.request import requests_for, sweep_requests

    data = load_yaml(config)
    if isinstance(data, dict) and "problems" in data and "problem" not in data:
        from tampbench.config.sweep_config import load_sweep

        sweep = load_sweep(config)
        requests = sweep_requests(sweep)
        click.echo(f"{config}: ok, a sweep of {len(sweep.variants)} problem variants, {len(requests)} runs")
    else:
        requests = requests_for(load_run_config(config))
        click.echo(f"{config}: ok, {len(requests)} runs")
    from tampbench.domains.registry import make_domain

    domains = {name: make_domain(name) for name in {r.domain for r in requests}}
    for request in requests:
        domain = domains[request.domain]
        objects = domain.n_objects(domain.instance_from_dict(request.instance))
        target = request.instance.get("target")
        click.echo(f"  {request.run_id}  objects {objects}" + (f"  target {target}" if target else ""))
