"""Fault injection: what a sweep or a run survives, with real runs where it matters.

- a Dask worker process killed mid-sweep, and a scheduler killed mid-sweep (real local processes
  on the loopback);
- a results folder on a full filesystem (a small tmpfs this test mounts, as root) and a write
  that fails with ENOSPC (injected), during a run and before any;
- output paths that cannot be folders;
- the completion rule itself: a run that comes back without a record is sent again, a bounded
  number of times, and a run executed twice leaves one folder and one row.

Each slow test prints what it survived (kills, rows, exit codes).
"""

from __future__ import annotations

import errno
import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator, Sequence
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.execution.completion import ROUNDS, LostRun, run_to_completion
from tampbench.execution.request import RunRequest
from tampbench.outcomes import Outcome
from tampbench.results.record import RunRecord
from tampbench.results.store import ResultStore, new_attempt, publish
from tests.paths import DATA

OUTCOMES = {o.value for o in Outcome}
EIGHT = f"""sweep: eight
problems:
  - file: {DATA / "open_table.yaml"}
task_planners: [fd-lama-first]
motion_planners: [ompl-rrtconnect]
instance_seeds: [0]
planner_seeds: [0, 1, 2, 3, 4, 5, 6, 7]
limits: {{time_s: 30}}
"""


def rows(folder: Path) -> list[dict]:  # type: ignore[type-arg]
    path = folder / "runs.jsonl"
    return [json.loads(line) for line in path.read_text().splitlines()] if path.is_file() else []


def planned(sweep_file: Path) -> set[str]:
    result = CliRunner().invoke(cli, ["check", str(sweep_file), "--json"])
    assert result.exit_code == 0, result.output
    return {run["run_id"] for run in json.loads(result.output)["runs"]}


def tampbench(*args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "tampbench", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def wait_for_rows(folder: Path, count: int, process: subprocess.Popen[str], timeout: float = 120) -> None:
    deadline = time.monotonic() + timeout
    while len(rows(folder)) < count and process.poll() is None:
        assert time.monotonic() < deadline, f"fewer than {count} rows within {timeout} s"
        time.sleep(0.1)


def finished(process: subprocess.Popen[str], timeout: float = 240) -> tuple[int, str, str]:
    out, err = process.communicate(timeout=timeout)
    return process.returncode, out, err


def one_row_per_planned_run(folder: Path, ids: set[str]) -> None:
    found = rows(folder)
    assert sorted(r["run_id"] for r in found) == sorted(ids), "a run lost or duplicated"
    assert all(r["outcome"] in OUTCOMES for r in found)
    runs = folder / "runs"
    assert sorted(p.name for p in runs.iterdir()) == sorted(ids)  # no attempt left beside them
    assert all(json.loads((runs / i / "result.json").read_text())["run_id"] == i for i in ids)


# Dask: a worker and a scheduler lost mid-sweep --------------------------------------------------
@pytest.fixture
def dask_cluster(tmp_path: Path) -> Iterator:  # type: ignore[type-arg]
    pytest.importorskip("distributed")
    from tests.dask_processes import LocalDask

    logs = tmp_path / "dask-logs"
    logs.mkdir()
    cluster = LocalDask(logs)
    try:
        yield cluster
    finally:
        cluster.close()


@pytest.mark.slow
def test_a_worker_killed_mid_sweep_loses_no_row_and_duplicates_none(tmp_path: Path, dask_cluster) -> None:  # type: ignore[no-untyped-def]
    sweep_file = tmp_path / "eight.yaml"
    sweep_file.write_text(EIGHT)
    ids = planned(sweep_file)
    dask_cluster.start_scheduler()
    first = dask_cluster.start_worker(processes=2)
    dask_cluster.wait_for_workers(2)
    output = tmp_path / "out"
    args = ["--executor", "dask", "--scheduler", dask_cluster.address, "--output", str(output)]
    process = tampbench("sweep", str(sweep_file), *args, "--no-progress")
    wait_for_rows(output / "eight", 2, process)
    killed = dask_cluster.kill_a_worker_process(first)  # busy: it runs one of the six left
    dask_cluster.start_worker(processes=1)
    code, out, err = finished(process)
    print(f"killed worker process {killed} after 2 rows; exit {code}; {out.strip().splitlines()[-1]}")
    assert code == 0, out + err
    assert "done: 8/8 solved" in out and "Traceback" not in err
    one_row_per_planned_run(output / "eight", ids)


@pytest.mark.slow
def test_a_scheduler_lost_mid_sweep_is_one_line_exit_3_and_the_resume_completes(  # type: ignore[no-untyped-def]
    tmp_path: Path, dask_cluster
) -> None:
    sweep_file = tmp_path / "eight.yaml"
    sweep_file.write_text(EIGHT)
    ids = planned(sweep_file)
    dask_cluster.start_scheduler()
    dask_cluster.start_worker(processes=2)
    dask_cluster.wait_for_workers(2)
    output = tmp_path / "out"
    args = ["--executor", "dask", "--scheduler", dask_cluster.address, "--output", str(output)]
    process = tampbench("sweep", str(sweep_file), *args, "--no-progress")
    wait_for_rows(output / "eight", 1, process)
    dask_cluster.kill_scheduler()
    code, out, err = finished(process)
    lines = [line for line in err.splitlines() if line.strip()]
    print(f"scheduler killed after 1 row: exit {code}; {lines[-1] if lines else ''}")
    assert code == 3, out + err
    assert "Traceback" not in err and len(lines) == 1, err
    assert lines[0].startswith("error: lost the connection to the Dask scheduler")
    assert str(output / "eight") in lines[0] and f"tampbench sweep {sweep_file}" in lines[0]
    dask_cluster.close()
    dask_cluster.start_scheduler()
    dask_cluster.start_worker(processes=2)
    dask_cluster.wait_for_workers(2)
    code, out, err = finished(tampbench("sweep", str(sweep_file), *args, "--no-progress"))
    assert code == 0, out + err
    one_row_per_planned_run(output / "eight", ids)


# Dask with TLS: the credentials let a sweep in, nothing else does ------------------------------
@pytest.mark.slow
def test_a_tls_cluster_runs_a_sweep_and_refuses_a_client_without_its_credentials(tmp_path: Path) -> None:
    pytest.importorskip("cryptography")
    from distributed.security import Security

    from tests.dask_processes import LocalDask

    credentials = Security.temporary()
    files = {}
    for name, text in (
        ("ca", credentials.tls_ca_file),
        ("cert", credentials.tls_client_cert),
        ("key", credentials.tls_client_key),
    ):
        files[name] = tmp_path / f"{name}.pem"
        files[name].write_text(text)
    tls = [
        "--tls-ca-file",
        str(files["ca"]),
        "--tls-cert",
        str(files["cert"]),
        "--tls-key",
        str(files["key"]),
    ]
    logs = tmp_path / "dask-logs"
    logs.mkdir()
    cluster = LocalDask(logs, tls=tls)
    try:
        cluster.start_scheduler()
        cluster.start_worker(processes=2)
        cluster.wait_for_workers(2)
        base = ["sweep", str(DATA / "sweep_tiny.yaml"), "--executor", "dask", "--scheduler", cluster.address]
        base += ["--output", str(tmp_path / "out"), "--no-progress"]
        for refused_with in ([], _other_credentials(tmp_path)):
            result = CliRunner(env={"DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT": "5s"}).invoke(
                cli, [*base, *refused_with]
            )
            assert result.exit_code == 2, result.output
            assert "cannot reach the Dask scheduler" in result.output and "Traceback" not in result.output
            assert not rows(tmp_path / "out" / "tiny")
        result = CliRunner().invoke(cli, [*base, *tls])
        assert result.exit_code == 0, result.output
        assert len(rows(tmp_path / "out" / "tiny")) == 4
    finally:
        cluster.close()


def _other_credentials(folder: Path) -> list[str]:
    from distributed.security import Security

    other = Security.temporary()
    args = []
    for option, text in (
        ("--tls-ca-file", other.tls_ca_file),
        ("--tls-cert", other.tls_client_cert),
        ("--tls-key", other.tls_client_key),
    ):
        path = folder / f"other{option.replace('--tls', '')}.pem"
        path.write_text(text)
        args += [option, str(path)]
    return args


@pytest.mark.parametrize(
    ("address", "extra", "message"),
    [
        ("tcp://10.1.2.3:8786", [], "refusing plain tcp:// to 10.1.2.3"),
        ("tcp://head.cluster:8786", [], "refusing plain tcp:// to head.cluster"),
        ("ws://[2001:db8::1]:8786", [], "refusing plain ws://"),
        (
            "tcp://127.0.0.1:8786",
            ["--tls-ca-file", "X", "--tls-cert", "X", "--tls-key", "X"],
            "need a tls://",
        ),
        ("tls://head:8786", ["--tls-ca-file", "X"], "--tls-cert, --tls-key: needed with --tls-ca-file"),
        (
            "tls://head:8786",
            ["--tls-ca-file", "nope", "--tls-cert", "nope", "--tls-key", "nope"],
            "is not a file",
        ),
    ],
)
def test_who_may_submit_runs_is_checked_before_any_run(
    tmp_path: Path, address: str, extra: list[str], message: str
) -> None:
    extra = [str(DATA / "open_table.yaml") if a == "X" else a for a in extra]
    args = ["sweep", str(DATA / "sweep_tiny.yaml"), "--executor", "dask", "--scheduler", address, *extra]
    result = CliRunner().invoke(cli, [*args, "--output", str(tmp_path)])
    assert result.exit_code == 2, result.output
    assert message in result.output and "Traceback" not in result.output
    assert not (tmp_path / "tiny").exists()


def test_a_plain_scheduler_off_the_loopback_is_allowed_with_insecure(tmp_path: Path) -> None:
    from tampbench.execution.dask_access import check_scheduler_address

    assert check_scheduler_address("tcp://10.1.2.3:8786", insecure=True) == "tcp://10.1.2.3:8786"
    assert check_scheduler_address("tcp://localhost:8786") == "tcp://localhost:8786"
    assert check_scheduler_address("tcp://[::1]:8786") == "tcp://[::1]:8786"
    assert check_scheduler_address("tls://10.1.2.3:8786") == "tls://10.1.2.3:8786"


# a full disk -------------------------------------------------------------------------------------
def _config(folder: Path, seeds: str = "[0, 1, 2]") -> Path:
    config = folder / "exp.yaml"
    problem = DATA / "open_table.yaml"
    text = f"experiment: full\nproblem: {problem}\ninstance_seeds: {seeds}\nlimits: {{time_s: 30}}\n"
    config.write_text(text)
    return config


@pytest.fixture
def small_filesystem(tmp_path: Path) -> Iterator[Path]:
    """A 6 MB tmpfs mounted for the test (root only; else the test is skipped with the reason)."""
    mount = tmp_path / "small"
    mount.mkdir()
    if os.geteuid() != 0 or shutil.which("mount") is None:
        pytest.skip("mounting a small tmpfs needs root and mount(8)")
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=6m", "tmpfs", str(mount)], capture_output=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.decode(errors='replace').strip()}")
    try:
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], check=False)


def _fill(mount: Path, leave: int = 0) -> Path:
    """Fill `mount` to its last byte, then free `leave` bytes; returns the filler to delete."""
    filler = mount / "filler"
    with filler.open("wb", buffering=0) as handle:
        with pytest.raises(OSError) as error:  # noqa: PT012 - write until the disk says no
            while True:
                handle.write(b"\0" * 4096)
        assert error.value.errno == errno.ENOSPC
    os.truncate(filler, max(0, filler.stat().st_size - leave))
    return filler


def _no_partial_records(folder: Path) -> None:
    for line in (folder / "runs.jsonl").read_text().splitlines():
        json.loads(line)  # every row whole
    for result in (folder / "runs").glob("*/result.json"):
        json.loads(result.read_text())
    assert not list(folder.rglob("*.tmp-*")), "a temporary file left behind"


@pytest.mark.slow
def test_a_full_disk_mid_experiment_is_one_line_exit_3_and_the_resume_completes(
    tmp_path: Path, small_filesystem: Path
) -> None:
    config = _config(tmp_path)
    args = ["run", str(config), "--output", str(small_filesystem)]
    first = CliRunner().invoke(cli, [*args, "--seeds", "0"])
    assert first.exit_code == 0, first.output
    filler = _fill(small_filesystem, leave=32 * 1024)  # config.json's resume note fits, a run does not
    full = CliRunner().invoke(cli, args)
    print(f"disk full after 1 of 3 runs: exit {full.exit_code}; {full.output.strip().splitlines()[-1]}")
    assert full.exit_code == 3, full.output
    assert full.exception is None or isinstance(full.exception, SystemExit)
    last = full.output.strip().splitlines()[-1]
    assert last.startswith(f"error: cannot write the results in {small_filesystem / 'full'}: No space left")
    assert f"run `tampbench run {config}` again to resume" in last
    _no_partial_records(small_filesystem / "full")
    filler.unlink()
    again = CliRunner().invoke(cli, args)
    assert again.exit_code == 0, again.output
    assert len(rows(small_filesystem / "full")) == 3 and "(already done)" in again.output
    _no_partial_records(small_filesystem / "full")


@pytest.mark.slow
def test_a_full_disk_before_any_run_is_exit_2(tmp_path: Path, small_filesystem: Path) -> None:
    config = _config(tmp_path)
    (small_filesystem / "full").mkdir()  # the folder exists; its marker and config.json do not fit
    _fill(small_filesystem)
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(small_filesystem)])
    assert result.exit_code == 2, result.output
    assert "No space left on device" in result.output and "Traceback" not in result.output


@pytest.mark.slow
def test_a_read_only_filesystem_is_one_line_and_the_resume_completes(
    tmp_path: Path, small_filesystem: Path
) -> None:
    config = _config(tmp_path, "[0, 1]")
    args = ["run", str(config), "--output", str(small_filesystem)]
    assert CliRunner().invoke(cli, [*args, "--seeds", "0"]).exit_code == 0
    subprocess.run(["mount", "-o", "remount,ro", str(small_filesystem)], check=True)
    try:
        refused = CliRunner().invoke(cli, args)
        assert refused.exit_code == 2, refused.output
        assert "Read-only file system" in refused.output and "Traceback" not in refused.output
        assert refused.exception is None or isinstance(refused.exception, SystemExit)
    finally:
        subprocess.run(["mount", "-o", "remount,rw", str(small_filesystem)], check=True)
    again = CliRunner().invoke(cli, args)
    assert again.exit_code == 0, again.output
    assert len(rows(small_filesystem / "full")) == 2


@pytest.mark.slow
def test_a_row_that_cannot_be_written_is_cut_back_and_resumed(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """ENOSPC injected into the append of the first run's csv row (its jsonl row went in)."""
    from tampbench.results import store

    real = store._append_line

    def failing(path: Path, line: str) -> None:
        if path.name == "runs.csv":
            real(path, line[: len(line) // 2])  # half a row reaches the disk, then the disk is full
            raise OSError(errno.ENOSPC, "No space left on device")
        real(path, line)

    config = _config(tmp_path, "[0, 1]")
    monkeypatch.setattr(store, "_append_line", failing)
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path / "out")])
    assert result.exit_code == 3 and "(ENOSPC)" in result.output, result.output
    monkeypatch.setattr(store, "_append_line", real)
    again = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path / "out")])
    assert again.exit_code == 0, again.output
    found = rows(tmp_path / "out" / "full")
    assert len(found) == 2 and len({r["run_id"] for r in found}) == 2
    assert (tmp_path / "out" / "full" / "runs.csv").read_text().count("\n") == 3


def test_a_failed_append_is_cut_back_to_the_old_end(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from tampbench.results import store

    path = tmp_path / "rows.jsonl"
    path.write_text('{"a": 1}\n')

    def no_space(descriptor: int) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(store.os, "fsync", no_space)
    with pytest.raises(OSError):
        store._append_line(path, '{"b": 2}\n')
    with pytest.raises(OSError):
        store.write_atomic(tmp_path / "result.json", "{}")
    monkeypatch.undo()
    assert path.read_text() == '{"a": 1}\n'
    assert not (tmp_path / "result.json").exists() and not list(tmp_path.glob(".*tmp*"))


# paths that cannot be folders --------------------------------------------------------------------
@pytest.mark.parametrize(
    "output",
    ["/dev/null/x", "FILE/below", "FILE", "LONG", "/proc/version/x"],
)
def test_an_output_that_cannot_be_a_folder_is_refused_before_any_run(tmp_path: Path, output: str) -> None:
    file = tmp_path / "a-file"
    file.write_text("not a folder\n")
    output = output.replace("FILE", str(file)).replace("LONG", str(tmp_path / ("x" * 300)))
    for command in (["run", str(_config(tmp_path))], ["sweep", str(DATA / "sweep_tiny.yaml")]):
        result = CliRunner().invoke(cli, [*command, "--output", output])
        assert result.exit_code == 2, result.output
        assert result.output.startswith("error: ") and "Traceback" not in result.output
        assert result.exception is None or isinstance(result.exception, SystemExit)
    assert file.read_text() == "not a folder\n"


# the completion rule, with a fake executor -------------------------------------------------------
def _request(run_id: str) -> RunRequest:
    from tampbench.config.settings import Limits
    from tampbench.interface.settings import InterfaceSettings

    return RunRequest(
        run_id=run_id,
        problem="p",
        domain="cluttered-table-v0",
        instance={"objects": []},
        instance_seed=0,
        planner_seed=0,
        task_planner="fd-lama-first",
        motion_planner="ompl-rrtconnect",
        limits=Limits(),
        interface=InterfaceSettings(),
    )


def _record(request: RunRequest, folder: Path, wall: float = 1.0) -> RunRecord:
    """What execute_in_process returns: a record published from an attempt folder."""
    from tampbench.execution.runner import _record as record_of

    attempt = new_attempt(folder.resolve())
    (attempt / "plan.txt").write_text(f"wall {wall}\n")
    data = {"outcome": "solved", "reason": "", "wall_time_s": wall, "plan_length": 3}
    return publish(attempt, folder.resolve(), record_of(request, data, wall))


def test_runs_lost_are_sent_again_and_named_when_they_never_come_back(tmp_path: Path) -> None:
    store = ResultStore(tmp_path)
    requests = [_request(f"r{i}") for i in range(4)]
    sent: list[list[str]] = []

    def flaky(todo: Sequence[RunRequest], folders: Sequence[Path]) -> Iterator[RunRecord | LostRun]:
        sent.append([r.run_id for r in todo])
        for request, folder in zip(todo, folders, strict=True):
            if request.run_id == "r3" or (request.run_id == "r1" and len(sent) == 1):
                yield LostRun(request.run_id, "worker lost")
            else:
                yield _record(request, folder)

    lost: list[tuple[str, int]] = []
    missing = run_to_completion(requests, store, flaky, on_lost=lambda r, a: lost.append((r.run_id, a)))
    assert [r.run_id for r in missing] == ["r3"]
    assert sent == [["r0", "r1", "r2", "r3"], ["r1", "r3"], ["r3"]]
    assert lost == [("r1", 1), ("r3", 1), ("r3", 2), ("r3", 3)] and len(sent) == ROUNDS
    store.reconcile()
    assert sorted(r.run_id for r in store.records()) == ["r0", "r1", "r2"]


def test_a_run_executed_twice_leaves_one_folder_and_one_row(tmp_path: Path) -> None:
    store = ResultStore(tmp_path)
    request = _request("r0")
    folder = store.run_folder("r0")
    first = _record(request, folder, wall=1.0)
    second = _record(request, folder, wall=2.0)  # a recomputed task: it finds the run published
    assert second == first and (folder / "plan.txt").read_text() == "wall 1.0\n"
    store.record(first)
    store.record(second)
    store.reconcile()
    assert [r.run_id for r in store.records()] == ["r0"]
    assert [p.name for p in (tmp_path / "runs").iterdir()] == ["r0"]


def test_a_crashed_runs_folder_is_replaced_whole(tmp_path: Path) -> None:
    store = ResultStore(tmp_path)
    request = _request("r0")
    folder = store.run_folder("r0")
    folder.mkdir(parents=True)
    (folder / "trace.json").write_text("{}")
    crashed = RunRecord.from_dict(
        {**_record(request, tmp_path / "other" / "r0").to_dict(), "outcome": "crash", "solved": False}
    )
    (folder / "result.json").write_text(json.dumps(crashed.to_dict()))
    fresh = _record(request, folder, wall=3.0)
    assert fresh.outcome == "solved" and not (folder / "trace.json").exists()
    assert (folder / "plan.txt").read_text() == "wall 3.0\n"
