"""An experiment is done only when every planned run has its row.

Executors yield a record for each run that finished and a `LostRun` for each run whose execution
came back with none (a lost worker, a cancelled task, an executor error). `run_to_completion`
stores every record as it arrives, then sends again, a bounded number of times, the planned runs
that still have no stored result; the ones left after that are returned for the command to name.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from tampbench.execution.request import RunRequest
from tampbench.results.record import RunRecord
from tampbench.results.store import ResultStore, StoredRuns, clear_attempts

ROUNDS = 3  # the first execution of a run, and two more while it comes back with no result


@dataclass(frozen=True)
class LostRun:
    """A run whose execution ended without a record, and why."""

    run_id: str
    reason: str


Outcomes = Iterable["RunRecord | LostRun"]
Executor = Callable[[Sequence[RunRequest], Sequence[Path]], Outcomes]


def run_to_completion(
    requests: Sequence[RunRequest],
    store: ResultStore,
    execute: Executor,
    *,
    on_record: Callable[[RunRecord], None] = lambda record: None,
    on_lost: Callable[[LostRun, int], None] = lambda lost, attempt: None,
    rounds: int = ROUNDS,
    known: StoredRuns | None = None,
) -> list[RunRequest]:
    """Execute the runs of `requests` not finished in `store` until each has a stored result, at
    most `rounds` times each; returns the requests left without one (empty when all are done).

    `on_record` sees each stored record, `on_lost` each lost execution with its attempt number
    (1 for the first); `known`: the store's records as a `scan` read them (else each run's is
    read)."""

    def finished(request: RunRequest) -> bool:
        if known is not None:
            return known.finished(request.run_id)
        return store.finished(request.run_id) is not None

    todo = [request for request in requests if not finished(request)]
    for attempt in range(1, rounds + 1):
        if not todo:
            break
        for item in execute(todo, [store.run_folder(request.run_id) for request in todo]):
            if isinstance(item, LostRun):
                on_lost(item, attempt)
                continue
            store.record(item)
            on_record(item)
        todo = [request for request in todo if store.stored(request.run_id) is None]
    return todo


def conclude(store: ResultStore, requests: Sequence[RunRequest], known: StoredRuns) -> list[RunRecord]:
    """After `run_to_completion`: one row per run in runs.jsonl and runs.csv (also for runs that ran
    again), no attempt folder left by executions lost on the way, and the planned runs' records.

    `known`: the store's runs as its `index` found them before the runs; the records of the runs
    executed since are read into it in the order they finished (as a new `index` would order
    them, so that the rows come out the same however many workers ran them)."""
    executed = []
    for request in requests:
        if known.finished(request.run_id):
            continue  # skipped, not run
        if (record := store.stored(request.run_id)) is not None:
            executed.append((store.finished_at(request.run_id), request.run_id, record))
    for _, _, record in sorted(executed, key=lambda item: item[:2]):
        known.put(record)
    records = known.records()
    store.reconcile(records)
    clear_attempts(store.folder)
    return [record for request in requests if (record := records.get(request.run_id)) is not None]


def lost_message(run: LostRun, attempt: int) -> str:
    """What a command says of an execution that came back without a record."""
    more = "running it again" if attempt < ROUNDS else "giving up"
    return f"no result ({run.reason}), attempt {attempt} of {ROUNDS}: {more}"


def missing_message(missing: Sequence[RunRequest], planned: int, folder: Path, resume: str) -> str:
    """The one line that names the runs left without a result and how to resume them."""
    names = ", ".join(request.run_id for request in missing[:5])
    more = f" and {len(missing) - 5} more" if len(missing) > 5 else ""
    return (
        f"{len(missing)} of {planned} planned runs have no result after {ROUNDS} attempts "
        f"({names}{more}); the other results are in {folder}; run `{resume}` again to resume"
    )
