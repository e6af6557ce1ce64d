"""What the benchmark scripts share: resumable experiments run one process per run, and quartiles."""

from __future__ import annotations

import argparse
import statistics
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


class _HelpFormat(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Defaults shown after each option's help, the description and epilog kept as written."""


def benchmark_parser(doc: str, duration: str) -> argparse.ArgumentParser:
    """The command line of a benchmark script: the first paragraph of its docstring, every
    option's default, and `duration` (how long the defaults take here, measured) as the epilog."""
    return argparse.ArgumentParser(
        description=doc.split("\n\n")[0], epilog=f"duration: {duration}", formatter_class=_HelpFormat
    )


def add_run_options(
    parser: argparse.ArgumentParser, seeds: int, task_planner: str = "fd-lama-first", per: str = ""
) -> None:
    """The options every benchmark of random instances shares: --seeds (0..N-1`per`),
    --time-limit, --jobs, --task-planner, --motion-planner, --output."""
    parser.add_argument("--seeds", type=int, default=seeds, help=f"instance seeds 0..N-1{per}")
    parser.add_argument("--time-limit", type=float, default=60.0, help="seconds per run")
    parser.add_argument("--jobs", type=int, default=1, help="runs at once (1 for clean timings)")
    parser.add_argument("--task-planner", default=task_planner, help="see `tampbench list`")
    parser.add_argument("--motion-planner", default="ompl-rrtconnect", help="see `tampbench list`")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results", help="results root")


def announce_bound(runs: int, time_limit: float, jobs: int) -> None:
    """Print the longest the benchmark can take: every run at its time limit (plus ~2 s of process
    start-up each), `jobs` at once."""
    minutes = runs * (time_limit + 2.0) / max(jobs, 1) / 60.0
    print(f"{runs} runs; at most about {minutes:.0f} min if every run used its {time_limit:g} s", flush=True)


def quartiles(values: list[float]) -> tuple[float, float, float]:
    if len(values) == 1:
        return values[0], values[0], values[0]
    q1, q2, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return q1, q2, q3


def run_experiment(
    config_text: str, config_path: Path, jobs: int, on_record: Callable[[Any], None], sweep: bool = False
) -> list[Any]:
    """Write the run config (or, `sweep`, the sweep file; kept beside its results as the record of
    what ran), run it on the experiment spine `jobs` at once (runs already stored are reused),
    return the records in the config's order."""
    from tampbench.config.run_config import load_run_config
    from tampbench.config.sweep_config import load_sweep
    from tampbench.execution.executors import local_executor
    from tampbench.execution.experiment import Experiment, Listener

    class Records(Listener):
        def stored(self, record: Any) -> None:
            on_record(record)

    config_path.parent.mkdir(parents=True, exist_ok=True)
    config_path.write_text(config_text, encoding="utf-8")
    config = (load_sweep if sweep else load_run_config)(config_path, config_path.parent)
    command = "python " + " ".join(sys.argv)
    experiment = Experiment(
        config, local_executor(jobs), {"executor": "threads", "workers": jobs}, resume=command
    )
    result = experiment.run(Records())
    if result.missing:
        raise SystemExit(result.missing_message(command))
    return result.records
