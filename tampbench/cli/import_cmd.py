"""`tampbench import`: problems published elsewhere as tampbench problem files."""

from __future__ import annotations

from pathlib import Path

import click

from tampbench.cli.errors import reports_errors, say


@click.group(name="import")
def import_group() -> None:
    """Convert problems published elsewhere into tampbench problem files."""


@import_group.command(name="pybullet-planning")
@click.argument("files", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--out",
    "-o",
    type=click.Path(path_type=Path, file_okay=False),
    required=True,
    help="The folder to write one tabletop-v0 problem file (.yaml) per converted file into.",
)
@click.option(
    "--commit",
    default=None,
    help="The caelan/pybullet-planning commit the files come from (recorded in each problem; "
    "default: the commit of the shared corpus, d536384).",
)
@reports_errors
def pybullet_planning(files: tuple[Path, ...], out: Path, commit: str | None) -> None:
    """Convert pybullet-planning JSON problems (FILES) into tabletop-v0 problem files in OUT, or
    refuse each with a one-line reason. Refusals are results: the exit code is 0 when every file
    was written or refused."""
    from tampbench.importers.corpus import import_files
    from tampbench.importers.pybullet_planning import COMMIT, Converted

    results = import_files(files, out, commit or COMMIT)
    written = [(r, p) for r, p in results if isinstance(r, Converted)]
    refused = [r for r, _ in results if not isinstance(r, Converted)]
    for result, path in written:
        extra = f" ({len(result.approximations)} approximations)" if result.approximations else ""
        say(f"wrote    {path}{extra}")
    for result in refused:
        say(f"refused  {result.name}: {result.reason}")  # type: ignore[union-attr]
    click.echo(f"{len(written)} converted, {len(refused)} refused, of {len(results)} files")
