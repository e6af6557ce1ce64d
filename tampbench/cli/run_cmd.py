"""`tampbench run CONFIG`: generate the instances and run each in its own process."""

from __future__ import annotations

import json
import statistics
from pathlib import Path
from typing import Any

import click

from tampbench.cli.errors import exit_for_failures, reports_errors, say, silence


@click.command()
@click.argument("config", type=click.Path(path_type=Path))
@click.option(
    "--output",
    "-o",
    type=click.Path(path_type=Path),
    default=None,
    help="Results root (default: the config's `output`, else ./results).",
)
@click.option("--seeds", default=None, help="Comma-separated instance seeds overriding the config.")
@click.option("--overwrite", is_flag=True, help="Delete earlier results of this experiment first.")
@click.option(
    "--resume-other-version", is_flag=True, help="Add runs to results another tampbench version made."
)
@click.option("--json", "as_json", is_flag=True, help="Print only one JSON document: every run's row.")
@reports_errors
def run(
    config: Path,
    output: Path | None,
    seeds: str | None,
    overwrite: bool,
    resume_other_version: bool,
    as_json: bool,
) -> None:
    """Run the experiment described by CONFIG; results go to RESULTS/<experiment>/.

    Exit code 0 when every run ended with an outcome of the closed list other than `crash` and
    `unexplained`; 3 when some run crashed, ended unexplained or is left without a result (a full
    disk); 2 for bad input."""
    from dataclasses import replace

    from tampbench.config.run_config import load_run_config
    from tampbench.errors import ConfigError, RunsIncompleteError
    from tampbench.execution.completion import missing_message
    from tampbench.execution.request import requests_for
    from tampbench.results.experiment import prepare_experiment
    from tampbench.results.folder import claim, remove_results, results_folder
    from tampbench.results.lock import folder_lock
    from tampbench.results.store import clear_attempts, storage_faults

    run_config = load_run_config(config, output)
    if seeds is not None:
        try:
            chosen = tuple(int(s) for s in seeds.split(",") if s.strip())
        except ValueError:
            raise ConfigError(f"--seeds: expected comma-separated integers, got {seeds!r}") from None
        if not chosen or min(chosen) < 0:
            raise ConfigError(f"--seeds: expected non-negative integers, got {seeds!r}")
        run_config = replace(run_config, instance_seeds=chosen)
    requests = requests_for(run_config)
    folder = results_folder(run_config.output, run_config.experiment, source=str(config), key="experiment")
    resume = f"tampbench run {config}" + (f" --seeds {seeds}" if seeds is not None else "")
    claim(folder, "experiment")
    with folder_lock(folder):
        with storage_faults(folder, resume, exit_code=2):
            if overwrite:
                remove_results(folder, run_config.output)
            prepare_experiment(
                folder, run_config, {"executor": "sequential", "workers": 1}, resume_other_version
            )
            clear_attempts(folder)
        if as_json:
            silence()
        with storage_faults(folder, resume, exit_code=3):
            records, missing = _run_all(requests, folder, run_config)
    if as_json:
        click.echo(json.dumps([record.to_dict() for record in records], indent=2))
    if missing:
        raise RunsIncompleteError(missing_message(missing, len(requests), folder, resume))
    exit_for_failures(records)


def _run_all(requests: list, folder: Path, run_config: Any) -> tuple[list, list]:  # type: ignore[type-arg]
    """Each request in its own process, one after the other, skipping finished ones, until every
    run has its result; returns the planned runs' records and the runs left without one."""
    from tampbench.execution.completion import LostRun, conclude, lost_message, run_to_completion
    from tampbench.execution.executors import run_locally
    from tampbench.results.record import RunRecord
    from tampbench.results.store import ResultStore

    store = ResultStore(folder)
    say(
        f"{run_config.experiment}: {len(requests)} runs of {run_config.problem.name} with "
        f"{run_config.task_planner} + {run_config.motion_planner} -> {folder}"
    )
    numbers = {request.run_id: number for number, request in enumerate(requests, start=1)}
    seeds = {request.run_id: request.instance_seed for request in requests}

    def prefix(run_id: str) -> str:
        return f"[{numbers[run_id]}/{len(requests)}] seed {seeds[run_id]:>3}"

    for request in requests:
        done = store.finished(request.run_id)
        earlier = store.stored(request.run_id)
        if done is not None:
            say(f"{prefix(request.run_id)}  {done.outcome:<20} (already done)")
        elif earlier is not None:
            say(f"{prefix(request.run_id)}  ran before and ended `{earlier.outcome}`: running it again")

    def stored(record: RunRecord) -> None:
        extra = "".join(
            f"  {name} {getattr(record, name)}"
            for name in RunRecord.optional_columns()
            if getattr(record, name) is not None
        )
        say(
            f"{prefix(record.run_id)}  {record.outcome:<20} {record.wall_time_s:7.1f} s  "
            f"replans {record.state_updates:>3}  objects {record.n_objects:>3}{extra}"
        )
        say(
            f"{' ' * len(prefix(record.run_id))}  {record.reason}; {store.run_folder(record.run_id)}", level=2
        )

    def lost(run: LostRun, attempt: int) -> None:
        say(f"{prefix(run.run_id)}  {lost_message(run, attempt)}")

    missing = run_to_completion(
        requests, store, lambda todo, folders: run_locally(todo, folders, 1), on_record=stored, on_lost=lost
    )
    records = conclude(store, requests)
    say(summary_table(records, len(requests)), level=0)
    say(f"results: {folder / 'runs.csv'}", level=0)
    return records, missing


def summary_table(records: list, planned: int | None = None) -> str:  # type: ignore[type-arg]
    """Outcome counts, solved rate (of the `planned` runs) and median times, as a small text table;
    planned runs without a result are counted as such."""
    planned = len(records) if planned is None else planned
    if not planned:
        return "no runs"
    counts: dict[str, int] = {}
    for record in records:
        counts[record.outcome] = counts.get(record.outcome, 0) + 1
    solved = [r for r in records if r.solved]
    lines = ["", "outcome              runs"]
    lines += [f"{outcome:<20} {count:>4}" for outcome, count in sorted(counts.items())]
    if planned > len(records):
        lines.append(f"{'no result':<20} {planned - len(records):>4}")
    lines.append(f"{'solved rate':<20} {len(solved)}/{planned}")
    if solved:
        lines.append(f"{'median time (solved)':<20} {statistics.median(r.wall_time_s for r in solved):.2f} s")
        lines.append(f"{'median state updates':<20} {statistics.median(r.state_updates for r in solved):g}")
    return "\n".join(lines)
