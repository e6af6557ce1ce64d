"""`tampbench export RESULTS --format lab|ompl --out DIR`: results for Downward Lab or Planner Arena."""

from __future__ import annotations

from pathlib import Path

import click

from tampbench.cli.errors import reports_errors


@click.command()
@click.argument("results", type=click.Path(path_type=Path))
@click.option(
    "--format",
    "kind",
    type=click.Choice(["lab", "ompl"]),
    required=True,
    help="lab: a Downward Lab `properties` file; ompl: OMPL benchmark logs of the motion queries.",
)
@click.option("--out", "-o", type=click.Path(path_type=Path), required=True, help="Folder to write into.")
@reports_errors
def export(results: Path, kind: str, out: Path) -> None:
    """Export the finished runs of RESULTS for the tools of the field. Reads results only."""
    from tampbench.errors import ConfigError
    from tampbench.export.lab_properties import write_lab_properties
    from tampbench.export.ompl_benchmark_log import write_ompl_logs
    from tampbench.report.document import load_records

    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out: {out} is a file, expected a folder")
    records = load_records(results)
    if kind == "lab":
        path = write_lab_properties(records, out)
        click.echo(f"{len(records)} runs -> {path}")
        click.echo("Lab: AbsoluteReport(attributes=[...])(eval_dir, 'report.html') with eval_dir = --out")
        return
    paths, missing = write_ompl_logs(results, records, out)
    for path in paths:
        click.echo(f"{path}")
    if missing:
        click.echo(f"{missing} runs have no motion_queries.json (results of an older tampbench): left out")
    if paths:
        click.echo(
            f"Planner Arena: ompl_benchmark_statistics {' '.join(str(p) for p in paths)} -d benchmark.db"
        )
