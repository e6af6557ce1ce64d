"""`tampbench`: the command group and `--debug` (errors: `tampbench.cli.errors`)."""

from __future__ import annotations

import click

from tampbench import __version__


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.option(
    "--debug",
    is_flag=True,
    envvar="TAMPBENCH_DEBUG",
    show_envvar=True,
    help="Show tracebacks instead of one-line errors.",
)
@click.option("-v", "--verbose", count=True, help="Say more: each run's reason and folder (run, sweep).")
@click.option("-q", "--quiet", is_flag=True, help="Say less: no line per run, only summaries and errors.")
@click.version_option(__version__, prog_name="tampbench")
@click.pass_context
def cli(context: click.Context, debug: bool, verbose: int, quiet: bool) -> None:
    """Benchmark task and motion planners with the Srivastava et al. (2014) interface layer."""
    context.obj = {"verbosity": 0 if quiet else 1 + verbose}


def _register() -> None:
    from tampbench.cli import (
        check_cmd,
        export_cmd,
        import_cmd,
        list_cmd,
        render_cmd,
        report_cmd,
        run_cmd,
        sweep_cmd,
        view_cmd,
    )

    cli.add_command(run_cmd.run)
    cli.add_command(sweep_cmd.sweep)
    cli.add_command(report_cmd.report)
    cli.add_command(export_cmd.export)
    cli.add_command(render_cmd.render)
    cli.add_command(view_cmd.view)
    cli.add_command(check_cmd.check)
    cli.add_command(import_cmd.import_group)
    cli.add_command(list_cmd.list_names)


_register()
