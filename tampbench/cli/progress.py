"""What `run` and `sweep` print as an experiment goes: listeners of the experiment spine."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tampbench.cli.errors import say
from tampbench.config.experiment_config import ExperimentConfig
from tampbench.execution.completion import LostRun, lost_message
from tampbench.execution.experiment import Listener, Plan
from tampbench.results.record import RunRecord


class RunLines(Listener):
    """One line per run: `[k/N] seed S  outcome  time  replans  objects`, the run's folder with -v."""

    def __init__(self, config: ExperimentConfig) -> None:
        self.config = config
        self.numbers: dict[str, int] = {}
        self.seeds: dict[str, int] = {}
        self.folder = Path()

    def prefix(self, run_id: str) -> str:
        return f"[{self.numbers[run_id]}/{len(self.numbers)}] seed {self.seeds[run_id]:>3}"

    def planned(self, plan: Plan) -> None:
        self.folder = plan.folder
        self.numbers = {request.run_id: n for n, request in enumerate(plan.requests, start=1)}
        self.seeds = {request.run_id: request.instance_seed for request in plan.requests}
        config = self.config
        say(
            f"{config.name}: {len(plan.requests)} runs of {config.variants[0].problem.name} with "
            f"{config.task_planners[0]} + {config.motion_planners[0]} -> {plan.folder}"
        )
        for request in plan.requests:
            if (done := plan.finished.get(request.run_id)) is not None:
                say(f"{self.prefix(request.run_id)}  {done:<20} (already done)")
            elif (earlier := plan.again.get(request.run_id)) is not None:
                again = f"ran before and ended `{earlier}`: running it again"
                say(f"{self.prefix(request.run_id)}  {again}")

    def stored(self, record: RunRecord) -> None:
        extra = "".join(
            f"  {name} {getattr(record, name)}"
            for name in RunRecord.optional_columns()
            if getattr(record, name) is not None
        )
        say(
            f"{self.prefix(record.run_id)}  {record.outcome:<20} {record.wall_time_s:7.1f} s  "
            f"replans {record.state_updates:>3}  objects {record.n_objects:>3}{extra}"
        )
        where = self.folder / "runs" / record.run_id
        say(f"{' ' * len(self.prefix(record.run_id))}  {record.reason}; {where}", level=2)

    def lost(self, run: LostRun, attempt: int) -> None:
        say(f"{self.prefix(run.run_id)}  {lost_message(run, attempt)}")


class SweepProgress(Listener):
    """A progress bar of the runs to do (solved / failed counts), or a line per run without it."""

    def __init__(self, name: str, workers: int, executor: str, bar: bool) -> None:
        self.name, self.workers, self.executor = name, workers, executor
        self.want_bar = bar
        self.bar: Any = None
        self.counts = {"solved": 0, "failed": 0}
        self.folder = Path()

    def planned(self, plan: Plan) -> None:
        self.folder = plan.folder
        todo = plan.todo
        if plan.again:
            say(f"{len(plan.again)} runs ended `crash` or `unexplained` before: running them again")
        workers = f"{self.workers} {'worker' if self.workers == 1 else 'workers'}"
        say(
            f"{self.name}: {len(plan.requests)} runs, {len(plan.requests) - len(todo)} already done, "
            f"{len(todo)} to run on {workers} ({self.executor}) -> {plan.folder}"
        )
        if self.want_bar and todo:
            from tqdm import tqdm

            self.bar = tqdm(total=len(todo), unit="run", dynamic_ncols=True, desc="runs")

    def stored(self, record: RunRecord) -> None:
        self.counts["solved" if record.solved else "failed"] += 1
        if self.bar is not None:
            self.bar.set_postfix(refresh=False, **self.counts)
            self.bar.update(1)
        else:
            say(f"  {record.run_id}: {record.outcome} {record.wall_time_s:.1f} s")
        say(f"    {record.reason}; {self.folder / 'runs' / record.run_id}", level=2)

    def lost(self, run: LostRun, attempt: int) -> None:
        message = f"  {run.run_id}: {lost_message(run, attempt)}"
        if self.bar is not None:
            self.bar.write(message)
        else:
            say(message)

    def ended(self) -> None:
        if self.bar is not None:
            self.bar.close()
