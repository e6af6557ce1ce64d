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
from tampbench.results.record import RunRecord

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
        """Every run's stored record by run id, read once from the result.json files, in the order
        they finished (one pass over the folder: what a resume reads)."""
        if not self.runs_folder.is_dir():
            return {}
        found = []
        with os.scandir(self.runs_folder) as entries:
            for entry in entries:
                if entry.name.startswith(".") or not entry.is_dir(follow_symlinks=False):
                    continue
                try:
                    found.append((os.stat(os.path.join(entry.path, "result.json")).st_mtime, entry.name))
                except OSError:
                    continue  # no result
        found.sort()
        records = {}
        for _, name in found:
            record = read_result(self.runs_folder / name)
            if record is not None:
                records[record.run_id] = record
        return records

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
