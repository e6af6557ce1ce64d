"""The results folder of an experiment: config.json, runs.jsonl, runs.csv and a folder per run.

Each finished run is written once, atomically (a temporary file renamed into place); rows are
appended to runs.jsonl and runs.csv as runs finish, so an interrupted experiment loses nothing
already written, and running it again skips runs that have a result.
"""

from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path
from typing import Any

from tampbench.config.names import path_name_problem
from tampbench.errors import ConfigError
from tampbench.outcomes import Outcome
from tampbench.results.folder import inside
from tampbench.results.record import RunRecord


def write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with temporary.open("w", encoding="utf-8") as handle:
        handle.write(text)
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(temporary, path)


def write_json(path: Path, data: Any) -> None:
    write_atomic(path, json.dumps(data, indent=2, sort_keys=False, default=str) + "\n")


def _append_line(path: Path, line: str) -> None:
    with path.open("a", encoding="utf-8") as handle:
        handle.write(line)
        handle.flush()
        os.fsync(handle.fileno())


RETRIED = (Outcome.CRASH, Outcome.UNEXPLAINED)  # outcomes a resumed experiment runs again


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
        path = self.run_folder(run_id) / "result.json"
        if not path.is_file():
            return None
        try:
            return RunRecord.from_dict(json.loads(path.read_text(encoding="utf-8")))
        except (ValueError, KeyError, TypeError):
            return None

    def record(self, record: RunRecord) -> None:
        """Store one finished run: its result.json, then a row in runs.jsonl and runs.csv (a run
        that ran again has two rows until `reconcile`, which the commands call when they end)."""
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
        if not self.runs_folder.is_dir():
            return []
        paths = sorted(self.runs_folder.glob("*/result.json"), key=lambda p: (p.stat().st_mtime, p))
        records = []
        for path in paths:
            try:
                records.append(RunRecord.from_dict(json.loads(path.read_text(encoding="utf-8"))))
            except (ValueError, KeyError, TypeError):
                continue
        return records

    def reconcile(self) -> int:
        """Rewrite runs.jsonl and runs.csv from the result.json files (after an interruption).

        A run killed between its result.json and its rows, or a row cut short, is set right here;
        returns the number of runs found.
        """
        records = self.finished_records()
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
