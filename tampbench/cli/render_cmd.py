"""`tampbench render`: pictures of an instance or of a run's solution (pybullet, headless)."""

from __future__ import annotations

from pathlib import Path

import click

from tampbench.cli.errors import reports_errors
from tampbench.cli.quiet import load_pybullet_quietly


@click.command()
@click.argument("source", type=click.Path(path_type=Path))
@click.option("--seed", type=int, default=None, help="With a config or problem file: the instance seed.")
@click.option(
    "--out",
    "-o",
    type=click.Path(path_type=Path),
    default=Path("render"),
    show_default=True,
    help="Folder for the PNG files (and solution.gif).",
)
@click.option("--gif/--no-gif", default=True, help="With a run folder: also write an animated GIF.")
@reports_errors
def render(source: Path, seed: int | None, out: Path, gif: bool) -> None:
    """Render SOURCE: a run folder (key frames + GIF of its solution), or a problem or run config
    (the instance of --seed, default the first seed)."""
    load_pybullet_quietly()
    from tampbench.config.problem import load_problem
    from tampbench.contract.reader import Section, load_yaml
    from tampbench.errors import ConfigError
    from tampbench.report.render import render_instance, render_run

    if source.is_dir():
        for path in render_run(source, out, gif=gif):
            click.echo(str(path))
        return
    data = load_yaml(source)
    if isinstance(data, dict) and "problem" in data and "domain" not in data:
        from tampbench.config.run_config import load_run_config

        config = load_run_config(source)
        problem, seeds = config.variants[0].problem, config.instance_seeds
    else:
        Section(data, str(source))
        problem = load_problem(source)
        seeds = problem.spec.seeds
    chosen = seeds[0] if seed is None else seed
    if chosen < 0:
        raise ConfigError(f"--seed must be >= 0, got {chosen}")
    instance = problem.domain.generate(problem.spec, chosen)
    path = render_instance(problem.domain, instance, out / f"{problem.name}-seed{chosen}.png")
    click.echo(str(path))
