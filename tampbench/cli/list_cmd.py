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
    from tampbench.errors import PluginError
    from tampbench.features import describe
    from tampbench.motion.registry import MOTION_PLANNERS
    from tampbench.taskplan.registry import TASK_PLANNERS, make_task_planner

    def features_of(name: str) -> frozenset:  # type: ignore[type-arg]
        try:
            return make_task_planner(name).features
        except PluginError:  # named by its summary
            return frozenset()

    features = {name: features_of(name) for name in TASK_PLANNERS}
    if as_json:
        document = {
            "domains": [{"name": n, "summary": DOMAINS.summary(n)} for n in DOMAINS],
            "task_planners": [
                {
                    "name": n,
                    "summary": TASK_PLANNERS.summary(n),
                    "features": sorted(f.value for f in features[n]),
                }
                for n in TASK_PLANNERS
            ],
            "motion_planners": [{"name": n, "summary": MOTION_PLANNERS.summary(n)} for n in MOTION_PLANNERS],
            "approaches": [{"name": n, "summary": APPROACHES.summary(n)} for n in APPROACHES],
        }
        click.echo(json.dumps(document, indent=2))
        return
    click.echo("domains:")
    for name in DOMAINS:
        click.echo(f"  {name:<24} {DOMAINS.summary(name)}")
    click.echo("task planners:")
    for name in TASK_PLANNERS:
        click.echo(f"  {name:<24} {TASK_PLANNERS.summary(name)}; supports: {describe(features[name])}")
    click.echo("motion planners:")
    for name in MOTION_PLANNERS:
        click.echo(f"  {name:<24} {MOTION_PLANNERS.summary(name)}")
    click.echo("approaches:")
    for name in APPROACHES:
        click.echo(f"  {name:<24} {APPROACHES.summary(name)}")
