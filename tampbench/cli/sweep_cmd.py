"""`tampbench sweep SWEEP.yaml`: a grid of runs, isolated, resumable, in parallel or on Dask."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import click

from tampbench.cli.errors import finish_experiment, reports_errors, say, silence


def _credential(flag: str, text: str) -> Any:
    """A file option of Dask's TLS credentials, with its TAMPBENCH_TLS_* environment variable."""
    variable = "TAMPBENCH_" + flag.removeprefix("--").replace("-", "_").upper()
    return click.option(flag, type=click.Path(path_type=Path), envvar=variable, show_envvar=True, help=text)


@click.command()
@click.argument("sweep_file", type=click.Path(path_type=Path))
@click.option(
    "--workers",
    "-j",
    type=int,
    default=None,
    envvar="TAMPBENCH_WORKERS",
    show_envvar=True,
    help="Runs at once (default: the number of cores).",
)
@click.option(
    "--executor",
    type=click.Choice(["local", "dask", "dask-local"]),
    default="local",
    show_default=True,
    help="Local processes, an existing Dask cluster, or a Dask LocalCluster.",
)
@click.option(
    "--scheduler",
    envvar="TAMPBENCH_DASK_SCHEDULER",
    show_envvar=True,
    default=None,
    help="Address of the Dask scheduler for --executor dask, e.g. tls://HOST:8786 (plain tcp:// on "
    "the loopback only, unless --insecure).",
)
@_credential(
    "--tls-ca-file", "CA certificate of a tls:// scheduler (default: Dask's distributed.comm.tls config)."
)
@_credential("--tls-cert", "This client's certificate for a tls:// scheduler.")
@_credential("--tls-key", "This client's private key for a tls:// scheduler.")
@click.option(
    "--insecure",
    is_flag=True,
    help="Allow a plain tcp:// scheduler that is not on the loopback (a network only you can reach).",
)
@click.option(
    "--output",
    "-o",
    type=click.Path(path_type=Path),
    default=None,
    help="Results root (default: the sweep's `output`, else ./results).",
)
@click.option("--progress/--no-progress", default=True, help="Show a progress bar.")
@click.option(
    "--resume-other-version", is_flag=True, help="Add runs to results another tampbench version made."
)
@click.option("--json", "as_json", is_flag=True, help="Print only one JSON document: every run's row.")
@reports_errors
def sweep(
    sweep_file: Path,
    workers: int | None,
    executor: str,
    scheduler: str | None,
    tls_ca_file: Path | None,
    tls_cert: Path | None,
    tls_key: Path | None,
    insecure: bool,
    output: Path | None,
    progress: bool,
    resume_other_version: bool,
    as_json: bool,
) -> None:
    """Run every combination in SWEEP_FILE; finished runs are skipped, so running again resumes.

    Exit code 0 when every planned run has its result and none crashed or ended unexplained; 3
    when some did, or some run is left without a result (a lost worker or scheduler, a full disk);
    2 for bad input."""
    from tampbench.cli.progress import SweepProgress
    from tampbench.config.sweep_config import load_sweep
    from tampbench.errors import ConfigError
    from tampbench.execution.dask_access import check_scheduler_address, dask_security
    from tampbench.execution.executors import dask_executor, local_executor
    from tampbench.execution.experiment import Experiment

    config = load_sweep(sweep_file, output)
    if executor == "dask" and not scheduler:
        raise ConfigError("--executor dask needs --scheduler tcp://HOST:PORT (or TAMPBENCH_DASK_SCHEDULER)")
    security = dask_security(tls_ca_file, tls_cert, tls_key)
    if security is not None and executor != "dask":
        raise ConfigError("--tls-ca-file, --tls-cert and --tls-key are for --executor dask")
    if executor == "dask" and scheduler:
        scheduler = check_scheduler_address(scheduler, insecure=insecure, credentials=security is not None)
    if workers is not None and workers < 1:
        raise ConfigError(f"--workers must be >= 1, got {workers}")
    workers = workers or os.cpu_count() or 1
    run = (
        local_executor(workers)
        if executor == "local"
        else dask_executor(scheduler if executor == "dask" else None, workers, security)
    )
    resume = f"tampbench sweep {sweep_file}"
    experiment = Experiment(
        config,
        run,
        {"executor": executor, "workers": workers, "scheduler": scheduler},
        resume=resume,
        allow_other_version=resume_other_version,
    )
    if as_json:
        silence()
    result = experiment.run(SweepProgress(config.name, workers, executor, progress and not as_json))
    without = f", {len(result.missing)} without a result" if result.missing else ""
    solved = sum(r.solved for r in result.records)
    say(f"done: {solved}/{len(result.requests)} solved{without}; tampbench report {result.folder}", level=0)
    finish_experiment(result, as_json, resume)
