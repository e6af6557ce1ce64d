"""`tampbench sweep SWEEP.yaml`: a grid of runs, isolated, resumable, in parallel or on Dask."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

from tampbench.cli.errors import exit_for_failures, reports_errors, say, silence

if TYPE_CHECKING:
    from tampbench.execution.completion import Executor, LostRun
    from tampbench.results.record import RunRecord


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
    from tampbench.config.sweep_config import load_sweep
    from tampbench.errors import ConfigError, RunsIncompleteError
    from tampbench.execution.completion import missing_message
    from tampbench.execution.dask_access import check_scheduler_address, dask_security
    from tampbench.execution.request import sweep_requests
    from tampbench.results.experiment import prepare_sweep
    from tampbench.results.folder import claim, results_folder
    from tampbench.results.lock import folder_lock
    from tampbench.results.store import ResultStore, clear_attempts, storage_faults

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
    requests = sweep_requests(config)
    ids = [r.run_id for r in requests]
    if len(set(ids)) != len(ids):
        raise ConfigError(
            "the sweep names the same run twice (duplicate problems or seeds)", source=str(sweep_file)
        )
    folder = results_folder(config.output, config.name, source=str(sweep_file), key="sweep")
    resume = f"tampbench sweep {sweep_file}"
    claim(folder, "sweep")
    with folder_lock(folder):
        execution = {"executor": executor, "workers": workers, "scheduler": scheduler}
        with storage_faults(folder, resume, exit_code=2):
            prepare_sweep(folder, config, execution, resume_other_version)
            clear_attempts(folder)
        if as_json:
            silence()
        bar = progress and not as_json
        run = _executor(executor, scheduler, workers, security)
        with storage_faults(folder, resume, exit_code=3):
            try:
                records, missing = _run_sweep(requests, folder, config.name, workers, executor, run, bar)
            except RunsIncompleteError as error:
                done = sum(ResultStore(folder).stored(r.run_id) is not None for r in requests)
                raise RunsIncompleteError(
                    f"{error}: {done} of {len(requests)} planned runs have their results in {folder}; "
                    f"run `{resume}` again to resume"
                ) from None
    if as_json:
        click.echo(json.dumps([record.to_dict() for record in records], indent=2))
    if missing:
        raise RunsIncompleteError(missing_message(missing, len(requests), folder, resume))
    exit_for_failures(records)


def _executor(executor: str, scheduler: str | None, workers: int, security: Any) -> Executor:
    """The chosen executor as a function of (requests, folders)."""
    from tampbench.execution.executors import run_locally, run_on_dask

    if executor == "local":
        return lambda requests, folders: run_locally(requests, folders, workers)
    address = scheduler if executor == "dask" else None
    return lambda requests, folders: run_on_dask(
        requests, folders, scheduler=address, workers=workers, security=security
    )


def _run_sweep(  # type: ignore[no-untyped-def]
    requests, folder: Path, name: str, workers: int, executor: str, run: Executor, progress: bool
):
    """The runs not finished yet, on the executor, each record stored as it arrives, until every
    planned run has its result (`run_to_completion`). Returns the planned runs' records and the
    runs left without one."""
    from tampbench.execution.completion import conclude, lost_message, run_to_completion
    from tampbench.results.store import ResultStore

    store = ResultStore(folder)
    store.reconcile()
    todo = [r for r in requests if store.finished(r.run_id) is None]
    again = sum(store.stored(r.run_id) is not None for r in todo)
    if again:
        say(f"{again} runs ended `crash` or `unexplained` before: running them again")
    say(
        f"{name}: {len(requests)} runs, {len(requests) - len(todo)} already done, "
        f"{len(todo)} to run on {workers} {'worker' if workers == 1 else 'workers'} "
        f"({executor}) -> {folder}"
    )
    counts = {"solved": 0, "failed": 0}
    bar = _progress(len(todo), progress)

    def stored(record: RunRecord) -> None:
        counts["solved" if record.solved else "failed"] += 1
        if bar is not None:
            bar.set_postfix(refresh=False, **counts)
            bar.update(1)
        else:
            say(f"  {record.run_id}: {record.outcome} {record.wall_time_s:.1f} s")
        say(f"    {record.reason}; {store.run_folder(record.run_id)}", level=2)

    def lost(run: LostRun, attempt: int) -> None:
        message = f"  {run.run_id}: {lost_message(run, attempt)}"
        if bar is not None:
            bar.write(message)
        else:
            say(message)

    try:
        missing = run_to_completion(requests, store, run, on_record=stored, on_lost=lost)
    finally:
        if bar is not None:
            bar.close()
    records = conclude(store, requests)
    without = f", {len(missing)} without a result" if missing else ""
    say(
        f"done: {sum(r.solved for r in records)}/{len(requests)} solved{without}; tampbench report {folder}",
        level=0,
    )
    return records, missing


def _progress(total: int, enabled: bool):  # type: ignore[no-untyped-def]
    if not enabled or total == 0:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="run", dynamic_ncols=True, desc="runs")
