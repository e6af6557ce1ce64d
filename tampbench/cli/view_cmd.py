"""`tampbench view`: one run folder as a self-contained, interactive 3D page."""

from __future__ import annotations

from pathlib import Path

import click

from tampbench.cli.errors import reports_errors
from tampbench.cli.quiet import load_pybullet_quietly


@click.command()
@click.argument("run_folder", type=click.Path(path_type=Path, file_okay=False))
@click.option(
    "--out",
    "-o",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="The HTML file to write (default: view.html in RUN_FOLDER).",
)
@reports_errors
def view(run_folder: Path, out: Path | None) -> None:
    """Write an HTML viewer of RUN_FOLDER (a folder under an experiment's runs/): the scene in 3D,
    the validated trajectory on a timeline, the trace with its failures and learned facts. The
    file works offline, without a server."""
    load_pybullet_quietly()
    from tampbench.view.page import meshcat_client, write_page
    from tampbench.view.run_view import view_data

    meshcat_client()  # fails early, with the install line, before the scene is replayed
    path = write_page(view_data(run_folder), out or run_folder / "view.html")
    click.echo(str(path))
