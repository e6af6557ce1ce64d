"""`tampbench report RESULTS [OTHER]`: tables, plots and pictures from collected results."""

from __future__ import annotations

from pathlib import Path

import click

from tampbench.cli.errors import reports_errors
from tampbench.cli.quiet import load_pybullet_quietly


@click.command()
@click.argument("results", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option(
    "--out",
    "-o",
    type=click.Path(path_type=Path),
    default=None,
    help="Output folder (default: RESULTS/report, or RESULTS/comparison for two folders).",
)
@click.option("--thumbnails/--no-thumbnails", default=True, help="Render one instance per problem.")
@click.option(
    "--plots/--no-plots", default=True, help="Draw the plots (the tables alone are written in seconds)."
)
@click.option(
    "--viewers",
    type=click.IntRange(min=0),
    default=10,
    show_default=True,
    help="Write the 3D viewers of this many runs (unsolved first); runs.html says how to write the rest.",
)
@reports_errors
def report(results: tuple[Path, ...], out: Path | None, thumbnails: bool, plots: bool, viewers: int) -> None:
    """Report on one results folder, or compare two (A B). Reads results only; never reruns."""
    load_pybullet_quietly()
    from tampbench.errors import ConfigError
    from tampbench.report.document import write_comparison, write_report

    if len(results) == 1:
        path = write_report(
            results[0], out or results[0] / "report", thumbnails=thumbnails, with_plots=plots, viewers=viewers
        )
    elif len(results) == 2:
        path = write_comparison(results[0], results[1], out or results[1] / "comparison")
    else:
        raise ConfigError(f"expected one results folder, or two to compare; got {len(results)}")
    click.echo(f"report: {path}")
