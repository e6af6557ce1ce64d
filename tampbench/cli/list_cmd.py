"""`tampbench list`: the registered domains, task planners and motion planners."""

from __future__ import annotations

import click


@click.command(name="list")
def list_names() -> None:
    """List the domains, planners and approaches that configs may name."""
    from tampbench.approaches.registry import APPROACHES
    from tampbench.domains.registry import DOMAINS
    from tampbench.features import describe
    from tampbench.motion.registry import MOTION_PLANNERS
    from tampbench.taskplan.registry import TASK_PLANNERS, make_task_planner

    click.echo("domains:")
    for name in DOMAINS:
        click.echo(f"  {name:<24} {DOMAINS.entry(name).summary}")
    click.echo("task planners:")
    for name in TASK_PLANNERS:
        planner = make_task_planner(name)
        click.echo(
            f"  {name:<24} {TASK_PLANNERS.entry(name).summary}; supports: {describe(planner.features)}"
        )
    click.echo("motion planners:")
    for name in MOTION_PLANNERS:
        click.echo(f"  {name:<24} {MOTION_PLANNERS.entry(name).summary}")
    click.echo("approaches:")
    for name in APPROACHES:
        click.echo(f"  {name:<24} {APPROACHES.entry(name).summary}")
