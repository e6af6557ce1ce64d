"""`tampbench sweep SWEEP.yaml`: a grid of runs, isolated, resumable, in parallel or on Dask."""

from __future__ import annotations

import json
import os
from pathlib import Path

import click

from tampbench.cli.errors import exit_for_failures, reports_errors, say, silence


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
    help="Address of the Dask scheduler for --executor dask, e.g. tcp://HOST:8786.",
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
    output: Path | None,
    progress: bool,
    resume_other_version: bool,
    as_json: bool,
) -> None:
    """Run every combination in SWEEP_FILE; finished runs are skipped, so running again resumes.

    Exit code 0 when no run crashed or ended unexplained, 3 when some did, 2 for bad input."""
    from tampbench.config.sweep_config import load_sweep
    from tampbench.errors import ConfigError
    from tampbench.execution.executors import check_scheduler_address
    from tampbench.execution.request import sweep_requests
    from tampbench.results.experiment import prepare_sweep
    from tampbench.results.folder import claim, results_folder
    from tampbench.results.lock import folder_lock

    config = load_sweep(sweep_file, output)
    if executor == "dask" and not scheduler:
        raise ConfigError("--executor dask needs --scheduler tcp://HOST:PORT (or TAMPBENCH_DASK_SCHEDULER)")
    if executor == "dask" and scheduler:
        scheduler = check_scheduler_address(scheduler)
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
    claim(folder, "sweep")
    with folder_lock(folder):
        execution = {"executor": executor, "workers": workers, "scheduler": scheduler}
        prepare_sweep(folder, config, execution, resume_other_version)
        if as_json:
            silence()
        bar = progress and not as_json
        records = _run_sweep(requests, folder, config.name, workers, executor, scheduler, bar)
    if as_json:
        click.echo(json.dumps([record.to_dict() for record in records], indent=2))
    exit_for_failures(records)


def _run_sweep(  # type: ignore[no-untyped-def]
    requests, folder: Path, name: str, workers: int, executor: str, scheduler: str | None, progress: bool
):
    """The runs not finished yet, on the executor; each record stored as it arrives. Returns every
    finished run of the folder."""
    from tampbench.execution.executors import run_locally, run_on_dask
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
    folders = [store.run_folder(r.run_id) for r in todo]
    if executor == "local":
        finished = run_locally(todo, folders, workers)
    else:
        finished = run_on_dask(
            todo, folders, scheduler=scheduler if executor == "dask" else None, workers=workers
        )
    solved = failed = 0
    bar = _progress(len(todo), progress)
    try:
        for record in finished:
            store.record(record)
            solved += record.solved
            failed += not record.solved
            if bar is not None:
                bar.set_postfix(solved=solved, failed=failed, refresh=False)
                bar.update(1)
            else:
                say(f"  {record.run_id}: {record.outcome} {record.wall_time_s:.1f} s")
            say(f"    {record.reason}; {store.run_folder(record.run_id)}", level=2)
    finally:
        if bar is not None:
            bar.close()
    store.reconcile()  # one row per run, also for the runs that ran again
    records = store.finished_records()
    say(f"done: {sum(r.solved for r in records)}/{len(records)} solved; tampbench report {folder}", level=0)
    return records


def _progress(total: int, enabled: bool):  # type: ignore[no-untyped-def]
    if not enabled or total == 0:
        return None
    from tqdm import tqdm

    return tqdm(total=total, unit="run", dynamic_ncols=True, desc="runs")
