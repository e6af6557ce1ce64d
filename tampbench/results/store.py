"""The results folder of an experiment: config.json, runs.jsonl, runs.csv and a folder per run.

A run executes in an attempt folder of its own (`runs/.<run_id>.attempt-<token>`, hidden beside
the run's folder) and its finished folder is published into `runs/<run_id>` by one rename, the
first finished attempt winning: a run executed twice (a Dask task recomputed after a lost worker,
a run sent again) leaves one folder, never two attempts mixed. Each file is written atomically (a
temporary file renamed into place, removed again when the write fails); rows are appended to
runs.jsonl and runs.csv as runs finish (a failed append is cut back), so an interrupted experiment
loses nothing already written, and running it again skips runs that have a result.
"""

from __future__ import annotations

import contextlib
import csv
import errno
import fcntl
import io
import json
import os
import shutil
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from tampbench.contract.names import path_name_problem
from tampbench.errors import ConfigError, ResultsUnwritableError
from tampbench.outcomes import Outcome
from tampbench.results.folder import inside
from tampbench.results.record import OUTCOME_NAMES, RunRecord

STORAGE_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EROFS})  # the folder takes no more


def is_storage_error(error: BaseException) -> bool:
    """An error that no retry can mend: the results folder cannot be written (full, read-only)."""
    return isinstance(error, OSError) and error.errno in STORAGE_ERRNOS


@contextlib.contextmanager
def storage_faults(folder: Path, resume: str, exit_code: int) -> Iterator[None]:
    """A results folder that cannot be written (disk full, quota, read-only) as one located line
    that says how to resume, with `exit_code` (2 before any run started, 3 after), not a traceback."""
    try:
        yield
    except OSError as error:
        if not is_storage_error(error):
            raise
        code = errno.errorcode.get(error.errno or 0, "")
        raise ResultsUnwritableError(
            f"cannot write the results in {folder}: {error.strerror} ({code}); nothing written is lost: "
            f"free space or make it writable, then run `{resume}` again to resume",
            exit_code=exit_code,
        ) from None


def write_atomic(path: Path, text: str) -> None:
    """`text` into `path` whole or not at all: a write that fails (a full disk) leaves `path` as it
    was and no temporary file behind."""
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}")
    try:
        with temporary.open("w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(OSError):
            temporary.unlink()
        raise


def write_json(path: Path, data: Any) -> None:
    write_atomic(path, json.dumps(data, indent=2, sort_keys=False, default=str) + "\n")


def _append_line(path: Path, line: str) -> None:
    """Append `line` whole or not at all: a failed append is cut back to the file's old end."""
    with path.open("a", encoding="utf-8") as handle:
        end = handle.tell()
        try:
            handle.write(line)
            handle.flush()
            os.fsync(handle.fileno())
        except BaseException:
            with contextlib.suppress(OSError):
                handle.truncate(end)
            raise


RETRIED = (Outcome.CRASH, Outcome.UNEXPLAINED)  # outcomes a resumed experiment runs again
ATTEMPT = ".attempt-"  # in the name of a folder of a run still executing


def read_result(run_folder: Path) -> RunRecord | None:
    """The record in `run_folder/result.json`, or None when there is none (or it cannot be read)."""
    path = run_folder / "result.json"
    if not path.is_file():
        return None
    try:
        return RunRecord.from_dict(json.loads(path.read_text(encoding="utf-8")))
    except (ValueError, KeyError, TypeError):
        return None


def new_attempt(run_folder: Path) -> Path:
    """A new, empty folder beside `run_folder` for one execution of its run."""
    attempt = run_folder.with_name(f".{run_folder.name}{ATTEMPT}{uuid.uuid4().hex[:12]}")
    attempt.mkdir(parents=True)
    return attempt


def publish(attempt: Path, run_folder: Path, record: RunRecord) -> RunRecord:
    """Make the finished `attempt` the run's folder, unless another execution of the run already
    published a result that counts (then `attempt` is discarded); returns the record that stands.

    Publication holds a lock on the folder of the runs, so two executions finishing together
    cannot interleave; an earlier folder of a run that must run again (`crash`, `unexplained`, or
    no result) is replaced whole."""
    write_json(attempt / "result.json", record.to_dict())
    descriptor = os.open(run_folder.parent, os.O_RDONLY | os.O_DIRECTORY)
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX)
        standing = read_result(run_folder)
        if standing is not None and standing.outcome not in RETRIED:
            shutil.rmtree(attempt, ignore_errors=True)
            return standing
        if run_folder.exists():
            replaced = attempt.with_name(f"{attempt.name}-replaced")
            os.rename(run_folder, replaced)
            shutil.rmtree(replaced, ignore_errors=True)
        os.rename(attempt, run_folder)
        return record
    finally:
        os.close(descriptor)


def clear_attempts(folder: Path) -> None:
    """Remove what executions interrupted before this one left in `folder/runs` (called with the
    folder's lock held, before any run starts)."""
    for attempt in (folder / "runs").glob(f".*{ATTEMPT}*"):
        shutil.rmtree(attempt, ignore_errors=True)


class StoredRuns:
    """A results folder's stored runs in the order they finished, by run id: each one's row (or
    None: read its result.json), made a `RunRecord` when first asked for."""

    def __init__(self, rows: dict[str, dict[str, Any] | None], runs_folder: Path) -> None:
        self._rows = rows
        self._records: dict[str, RunRecord] = {}
        self._runs_folder = runs_folder

    def outcome(self, run_id: str) -> str | None:
        """The stored outcome of a run (None: none stored), from its row when it has one."""
        if run_id not in self._rows:
            return None
        row = self._rows[run_id]
        if run_id not in self._records and row is not None and row.get("outcome") in OUTCOME_NAMES:
            return str(row["outcome"])
        record = self.get(run_id)
        return None if record is None else record.outcome.value

    def finished(self, run_id: str) -> bool:
        """Whether a run has a stored result that counts (not `crash` or `unexplained`, which a
        resumed experiment runs again)."""
        outcome = self.outcome(run_id)
        return outcome is not None and outcome not in RETRIED

    def get(self, run_id: str) -> RunRecord | None:
        if run_id in self._records:
            return self._records[run_id]
        if run_id not in self._rows:
            return None
        record = None
        row = self._rows[run_id]
        if row is not None:
            with contextlib.suppress(ValueError, KeyError, TypeError):
                record = RunRecord.from_dict(row)
        if record is None:
            record = read_result(self._runs_folder / run_id)
        if record is None or record.run_id != run_id:
            del self._rows[run_id]  # no record that reads: the run has none
            return None
        self._records[run_id] = record
        return record

    def put(self, record: RunRecord) -> None:
        """A record stored since the folder was read: it finished last."""
        self._rows.pop(record.run_id, None)
        self._records.pop(record.run_id, None)
        self._rows[record.run_id] = None
        self._records[record.run_id] = record

    def records(self) -> dict[str, RunRecord]:
        """Every stored run's record, in the order they finished."""
        return {run_id: record for run_id in list(self._rows) if (record := self.get(run_id)) is not None}


class ResultStore:
    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.runs_folder = folder / "runs"

    def run_folder(self, run_id: str) -> Path:
        """`runs/<run_id>`; a run id that is no plain name, or a folder that leads out, is refused."""
        problem = path_name_problem(run_id)
        if problem:
            raise ConfigError(f"run id {problem}")
        return inside(self.folder, self.runs_folder / run_id)

    def finished(self, run_id: str) -> RunRecord | None:
        """The stored result of a run, or None when it must (still, or again) run: it has none, or
        it ended `crash` or `unexplained`, which say nothing about the planners (so a resumed
        experiment runs them again)."""
        record = self.stored(run_id)
        return None if record is None or record.outcome in RETRIED else record

    def finished_at(self, run_id: str) -> int:
        """When a run's result was written (ns; the order `index` lists runs in), -1 if never."""
        try:
            return os.stat(self.run_folder(run_id) / "result.json").st_mtime_ns
        except OSError:
            return -1

    def stored(self, run_id: str) -> RunRecord | None:
        return read_result(self.run_folder(run_id))

    def record(self, record: RunRecord) -> None:
        """Store one finished run: its result.json, then a row in runs.jsonl and runs.csv (a run
        that ran again has two rows until `reconcile`, which the commands call when they end)."""
        if self.stored(record.run_id) != record:  # its execution published it already, as a rule
            write_json(self.run_folder(record.run_id) / "result.json", record.to_dict())
        _append_line(self.folder / "runs.jsonl", json.dumps(record.to_dict()) + "\n")
        csv_path = self.folder / "runs.csv"
        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, fieldnames=RunRecord.columns())
        if not csv_path.is_file():
            writer.writeheader()
        writer.writerow(record.to_dict())
        _append_line(csv_path, buffer.getvalue())

    def finished_records(self) -> list[RunRecord]:
        """Every run with a result.json (the source of truth), in the order they finished."""
        return list(self.scan().values())

    def scan(self) -> dict[str, RunRecord]:
        """Every run's stored record by run id, in the order they finished (what a report reads)."""
        return self.index().records()

    def index(self) -> StoredRuns:
        """The folder's stored runs, found in one pass: what a resume reads before its first run.

        The result.json files are the truth, and runs.jsonl their copy: a run's row is appended
        after its result.json is written, so a row stands for the file unless the file is newer
        than runs.jsonl (a process stopped between the two) or the run has no row that reads
        (then the file is read). Records are made from the rows only when asked for."""
        if not self.runs_folder.is_dir():
            return StoredRuns({}, self.runs_folder)
        rows, rows_written = self._rows()
        found = []
        with os.scandir(self.runs_folder) as entries:
            for entry in entries:
                if entry.name.startswith(".") or not entry.is_dir(follow_symlinks=False):
                    continue
                try:
                    written = os.stat(os.path.join(entry.path, "result.json")).st_mtime_ns
                except OSError:
                    continue  # no result
                found.append((written, entry.name))
        found.sort()
        index: dict[str, dict[str, Any] | None] = {}
        for written, name in found:
            row = rows.get(name)
            index[name] = row if row is not None and written <= rows_written else None
        return StoredRuns(index, self.runs_folder)

    def _rows(self) -> tuple[dict[str, dict[str, Any]], int]:
        """runs.jsonl's rows by run id (the last of a run's rows wins; a line that does not read
        is left out) and when the file was last written (ns; -1 when there is none)."""
        path = self.folder / "runs.jsonl"
        try:
            written = os.stat(path).st_mtime_ns
            text = path.read_text(encoding="utf-8")
        except OSError:
            return {}, -1
        rows: dict[str, dict[str, Any]] = {}
        for line in text.splitlines():
            try:
                row = json.loads(line)
                rows[row["run_id"]] = row
            except (ValueError, KeyError, TypeError):
                continue
        return rows, written

    def reconcile(self, known: dict[str, RunRecord] | None = None) -> int:
        """Rewrite runs.jsonl and runs.csv from the result.json files (after an interruption), or
        from `known`, the folder's records as a `scan` read them and this process stored since.

        A run killed between its result.json and its rows, or a row cut short, is set right here;
        returns the number of runs found.
        """
        records = list((self.scan() if known is None else known).values())
        if not records and not (self.folder / "runs.jsonl").exists():
            return 0
        write_atomic(self.folder / "runs.jsonl", "".join(json.dumps(r.to_dict()) + "\n" for r in records))
        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, fieldnames=RunRecord.columns())
        writer.writeheader()
        for record in records:
            writer.writerow(record.to_dict())
        write_atomic(self.folder / "runs.csv", buffer.getvalue())
        return len(records)

    def records(self) -> list[RunRecord]:
        path = self.folder / "runs.jsonl"
        if not path.is_file():
            return []
        rows = []
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.strip():
                try:
                    rows.append(RunRecord.from_dict(json.loads(line)))
                except (ValueError, KeyError, TypeError):
                    continue  # a line cut short by a kill
        return rows
