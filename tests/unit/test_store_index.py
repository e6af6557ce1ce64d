"""What a results folder holds, read in one pass (`ResultStore.index`): a run's row in runs.jsonl
stands for its result.json unless the file is newer or the row does not read; the files stay the
truth."""

from __future__ import annotations

import json
import os
from pathlib import Path

from tampbench.results.record import RunRecord
from tampbench.results.store import ResultStore
from tests.unit.test_result_columns import BASE


def record(run_id: str, **values: object) -> RunRecord:
    return RunRecord.from_dict({**BASE, "run_id": run_id, **values})


def stored(folder: Path, *records: RunRecord) -> ResultStore:
    store = ResultStore(folder)
    for item in records:
        (folder / "runs" / item.run_id).mkdir(parents=True, exist_ok=True)
        store.record(item)
    return store


def test_the_index_reads_rows_and_the_files_they_do_not_stand_for(tmp_path: Path) -> None:
    store = stored(tmp_path, record("a"), record("b"), record("c", wall_time_s=3.0))
    # c's file changed after its row was written (a process stopped between the two): the file wins
    c_file = tmp_path / "runs" / "c" / "result.json"
    c_file.write_text(json.dumps(record("c", wall_time_s=9.0).to_dict()), encoding="utf-8")
    later = os.stat(tmp_path / "runs.jsonl").st_mtime_ns + 10**9
    os.utime(c_file, ns=(later, later))
    # d has a result.json and no row; e has a folder and no result; b's row is cut short
    (tmp_path / "runs" / "d").mkdir()
    (tmp_path / "runs" / "d" / "result.json").write_text(json.dumps(record("d").to_dict()), encoding="utf-8")
    (tmp_path / "runs" / "e").mkdir()
    lines = (tmp_path / "runs.jsonl").read_text(encoding="utf-8").splitlines()
    lines[1] = lines[1][:40]
    (tmp_path / "runs.jsonl").write_text("\n".join(lines) + "\n", encoding="utf-8")
    os.utime(tmp_path / "runs.jsonl", ns=(later - 1, later - 1))

    index = store.index()
    assert [index.outcome(r) for r in "abcde"] == ["solved"] * 4 + [None]
    records = index.records()
    assert set(records) == {"a", "b", "c", "d"} and list(records)[-1] == "c"  # c finished last
    assert records["c"].wall_time_s == 9.0 and records["b"] == record("b")


def test_a_row_that_does_not_make_a_record_falls_back_to_its_file(tmp_path: Path) -> None:
    store = stored(tmp_path, record("a", wall_time_s=2.0))
    row = {**record("a", wall_time_s=2.0).to_dict(), "outcome": "no-such-outcome"}
    (tmp_path / "runs.jsonl").write_text(json.dumps(row) + "\n", encoding="utf-8")
    index = store.index()
    assert index.get("a") == record("a", wall_time_s=2.0)
    (tmp_path / "runs" / "a" / "result.json").write_text("{", encoding="utf-8")  # and none that reads
    assert store.index().get("a") is None and "a" not in store.index().records()
