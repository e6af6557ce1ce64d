"""The experiment spine: the one path from an experiment grid to its rows.

`Experiment(config, executor, ...).run(listener)` resolves the grid into run requests (instances
generated here), claims and locks the results folder, writes its provenance, skips the runs that
have a result, executes the others until each has one (`completion.run_to_completion`), stores and
reconciles the rows, and returns what it found. `tampbench run`, `tampbench sweep`, the benchmarks
and the domain checker all call it; what they print is a `Listener`'s business.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tampbench.config.experiment_config import ExperimentConfig
from tampbench.errors import RunsIncompleteError
from tampbench.execution.completion import Executor, LostRun, conclude, missing_message, run_to_completion
from tampbench.execution.request import RunRequest, requests_of
from tampbench.results.folder import claim, remove_results, results_folder
from tampbench.results.lock import folder_lock
from tampbench.results.provenance import write_provenance
from tampbench.results.record import RunRecord
from tampbench.results.store import RETRIED, ResultStore, StoredRuns, clear_attempts, storage_faults


@dataclass(frozen=True)
class Plan:
    """What an experiment found in its folder before running: every planned run, the ones with a
    finished result (skipped) and the ones stored as `crash` or `unexplained` (run again)."""

    folder: Path
    requests: Sequence[RunRequest]
    finished: dict[str, str] = field(default_factory=dict)  # run id -> its outcome
    again: dict[str, str] = field(default_factory=dict)

    @property
    def todo(self) -> list[RunRequest]:
        return [r for r in self.requests if r.run_id not in self.finished]


@dataclass(frozen=True)
class ExperimentResult:
    """The planned runs' records (in the grid's order) and the runs left without one."""

    folder: Path
    requests: Sequence[RunRequest]
    records: list[RunRecord]
    missing: list[RunRequest]

    def missing_message(self, resume: str) -> str:
        return missing_message(self.missing, len(self.requests), self.folder, resume)


class Listener:
    """What an experiment tells as it goes; each method does nothing unless overridden."""

    def planned(self, plan: Plan) -> None:
        """Before any run: what is done and what will run."""

    def stored(self, record: RunRecord) -> None:
        """A run's record, just stored."""

    def lost(self, run: LostRun, attempt: int) -> None:
        """An execution that came back without a record (`attempt` 1 for the first)."""

    def ended(self) -> None:
        """After the last execution, however it ended."""


class Experiment:
    """One experiment grid, its results folder and how its runs execute."""

    def __init__(
        self,
        config: ExperimentConfig,
        executor: Executor,
        execution: dict[str, Any],
        *,
        resume: str,
        overwrite: bool = False,
        allow_other_version: bool = False,
    ) -> None:
        """`execution`: how the runs execute (executor, workers, scheduler), recorded in
        config.json; `resume`: the command that resumes this experiment (error messages name it)."""
        self.config = config
        self.executor = executor
        self.execution = execution
        self.resume = resume
        self.overwrite = overwrite
        self.allow_other_version = allow_other_version
        self.requests = requests_of(config)
        self.folder = results_folder(config.output, config.name, source=str(config.source), key=config.key)

    def run(self, listener: Listener | None = None) -> ExperimentResult:
        listener = listener or Listener()
        claim(self.folder, self.config.key)
        with folder_lock(self.folder):
            with storage_faults(self.folder, self.resume, exit_code=2):
                store = self._prepare()
                known = store.index()  # the one read of the folder's runs
            listener.planned(self._plan(known))
            with storage_faults(self.folder, self.resume, exit_code=3):
                missing = self._complete(store, known, listener)
                records = conclude(store, self.requests, known)
        return ExperimentResult(self.folder, self.requests, records, missing)

    def _prepare(self) -> ResultStore:
        if self.overwrite:
            remove_results(self.folder, self.config.output)
        write_provenance(self.folder, self.config, self.execution, self.allow_other_version)
        clear_attempts(self.folder)
        return ResultStore(self.folder)

    def _plan(self, known: StoredRuns) -> Plan:
        finished: dict[str, str] = {}
        again: dict[str, str] = {}
        for request in self.requests:
            if (outcome := known.outcome(request.run_id)) is not None:
                (again if outcome in RETRIED else finished)[request.run_id] = outcome
        return Plan(self.folder, self.requests, finished, again)

    def _complete(self, store: ResultStore, known: StoredRuns, listener: Listener) -> list[RunRequest]:
        try:
            return run_to_completion(
                self.requests,
                store,
                self.executor,
                on_record=listener.stored,
                on_lost=listener.lost,
                known=known,
            )
        except RunsIncompleteError as error:  # the executor itself is gone (a lost scheduler)
            done = sum(store.stored(r.run_id) is not None for r in self.requests)
            raise RunsIncompleteError(
                f"{error}: {done} of {len(self.requests)} planned runs have their results in "
                f"{self.folder}; run `{self.resume}` again to resume"
            ) from None
        finally:
            listener.ended()
