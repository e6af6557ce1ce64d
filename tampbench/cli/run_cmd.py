"""`tampbench run CONFIG`: generate the instances and run each in its own process."""

from __future__ import annotations

import statistics
from pathlib import Path

import click

from tampbench.cli.errors import finish_experiment, reports_errors, say, silence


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
    from tampbench.cli.progress import RunLines
    from tampbench.config.run_config import load_run_config
    from tampbench.errors import ConfigError
    from tampbench.execution.executors import local_executor
    from tampbench.execution.experiment import Experiment

    run_config = load_run_config(config, output)
    if seeds is not None:
        try:
            chosen = tuple(int(s) for s in seeds.split(",") if s.strip())
        except ValueError:
            raise ConfigError(f"--seeds: expected comma-separated integers, got {seeds!r}") from None
        if not chosen or min(chosen) < 0:
            raise ConfigError(f"--seeds: expected non-negative integers, got {seeds!r}")
        run_config = run_config.with_instance_seeds(chosen)
    resume = f"tampbench run {config}" + (f" --seeds {seeds}" if seeds is not None else "")
    experiment = Experiment(
        run_config,
        local_executor(1),
        {"executor": "sequential", "workers": 1},
        resume=resume,
        overwrite=overwrite,
        allow_other_version=resume_other_version,
    )
    if as_json:
        silence()
    result = experiment.run(RunLines(run_config))
    say(summary_table(result.records, len(result.requests)), level=0)
    say(f"results: {result.folder / 'runs.csv'}", level=0)
    finish_experiment(result, as_json, resume)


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
