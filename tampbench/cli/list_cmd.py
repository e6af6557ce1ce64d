"""`tampbench list`: the registered domains, task planners and motion planners."""

from __future__ import annotations

import json

import click


@click.command(name="list")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document (for scripts).")
def list_names(as_json: bool) -> None:
    """List the domains, planners and approaches that configs may name."""
    from tampbench.approaches.registry import APPROACHES
    from tampbench.contract.registry import DOMAINS
    from tampbench.features import describe
    from tampbench.motion.registry import MOTION_PLANNERS
    from tampbench.taskplan.registry import TASK_PLANNERS, make_task_planner

    features = {name: make_task_planner(name).features for name in TASK_PLANNERS}
    if as_json:
        document = {
            "domains": [{"name": n, "summary": DOMAINS.entry(n).summary} for n in DOMAINS],
            "task_planners": [
                {
                    "name": n,
                    "summary": TASK_PLANNERS.entry(n).summary,
                    "features": sorted(f.value for f in features[n]),
                }
                for n in TASK_PLANNERS
            ],
            "motion_planners": [
                {"name": n, "summary": MOTION_PLANNERS.entry(n).summary} for n in MOTION_PLANNERS
            ],
            "approaches": [{"name": n, "summary": APPROACHES.entry(n).summary} for n in APPROACHES],
        }
        click.echo(json.dumps(document, indent=2))
        return
    click.echo("domains:")
    for name in DOMAINS:
        click.echo(f"  {name:<24} {DOMAINS.entry(name).summary}")
    click.echo("task planners:")
    for name in TASK_PLANNERS:
        click.echo(f"  {name:<24} {TASK_PLANNERS.entry(name).summary}; supports: {describe(features[name])}")
    click.echo("motion planners:")
    for name in MOTION_PLANNERS:
        click.echo(f"  {name:<24} {MOTION_PLANNERS.entry(name).summary}")
    click.echo("approaches:")
    for name in APPROACHES:
        click.echo(f"  {name:<24} {APPROACHES.entry(name).summary}")
