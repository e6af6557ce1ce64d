"""`tampbench sweep`: parallel, resumable, isolated runs, and Dask, with the real planners."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tests.paths import DATA

pytestmark = pytest.mark.slow


def sweep(*args: str) -> str:
    result = CliRunner().invoke(cli, ["sweep", *args, "--no-progress"])
    assert result.exit_code == 0, result.output
    return result.output


def rows(folder: Path) -> list[dict]:  # type: ignore[type-arg]
    return [json.loads(line) for line in (folder / "runs.jsonl").read_text().splitlines() if line]


def test_sweep_on_two_workers_then_again_runs_nothing_new(tmp_path: Path) -> None:
    output = sweep(str(DATA / "sweep_tiny.yaml"), "--output", str(tmp_path), "--workers", "2")
    assert "4 runs, 0 already done, 4 to run on 2 workers" in output
    first = rows(tmp_path / "tiny")
    assert len(first) == 4 and all(r["solved"] for r in first)
    assert {r["task_planner"] for r in first} == {"fd-lama-first", "lapkt-bfws"}
    again = sweep(str(DATA / "sweep_tiny.yaml"), "--output", str(tmp_path), "--workers", "2")
    assert "4 already done, 0 to run" in again
    assert rows(tmp_path / "tiny") == first
    stored = json.loads((tmp_path / "tiny" / "config.json").read_text())
    assert stored["execution"] == {"executor": "local", "workers": 2, "scheduler": None}
    assert stored["machine"]["cpu_model"] and stored["resumed"][0]["execution"]["workers"] == 2
    as_json = json.loads(sweep(str(DATA / "sweep_tiny.yaml"), "--output", str(tmp_path), "--json"))
    assert sorted(r["run_id"] for r in as_json) == sorted(r["run_id"] for r in first)  # only the rows


def test_sweep_killed_with_sigkill_and_resumed_has_every_run_once(tmp_path: Path) -> None:
    command = [
        sys.executable,
        "-m",
        "tampbench",
        "sweep",
        str(DATA / "sweep_tiny.yaml"),
        "--output",
        str(tmp_path),
        "--workers",
        "1",
        "--no-progress",
    ]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    runs = tmp_path / "tiny" / "runs"
    deadline = time.time() + 120
    while time.time() < deadline and len(list(runs.glob("*/result.json"))) < 1:
        time.sleep(0.2)
    process.send_signal(signal.SIGKILL)
    process.wait()
    done_before = len(list(runs.glob("*/result.json")))
    assert 1 <= done_before < 4
    output = sweep(str(DATA / "sweep_tiny.yaml"), "--output", str(tmp_path), "--workers", "2")
    assert f"{done_before} already done" in output
    ids = [r["run_id"] for r in rows(tmp_path / "tiny")]
    assert len(ids) == 4 and len(set(ids)) == 4


def test_crashing_and_hanging_runs_are_recorded_and_the_sweep_goes_on(tmp_path: Path) -> None:
    file = tmp_path / "mixed.yaml"
    file.write_text(f"""
sweep: mixed
problems: [{{file: {DATA / "open_table.yaml"}}}]
instance_seeds: [0]
planner_seeds: [0]
limits: {{time_s: 30}}
""")
    starved = tmp_path / "starved.yaml"  # the run's process cannot get the memory it needs
    starved.write_text(
        file.read_text()
        .replace("sweep: mixed", "sweep: mixed")
        .replace("time_s: 30}", "time_s: 30, memory_mb: 256}")
    )
    # killed at 1.5 x 0.05 s, before its interpreter has even imported the planners (with 0.4 s, a
    # fast machine reached the run's own deadline first and recorded a plain timeout)
    hanging = tmp_path / "hanging.yaml"
    hanging.write_text(
        file.read_text().replace("time_s: 30}", "time_s: 0.05, task_planner_time_s: 0.02, grace_s: 0}")
    )
    for config in (starved, hanging, file):
        sweep(str(config), "--output", str(tmp_path), "--workers", "2")
    outcomes = sorted(r["outcome"] for r in rows(tmp_path / "mixed"))
    assert len(outcomes) == 3
    assert "solved" in outcomes and "timeout" in outcomes
    assert outcomes == ["memout", "solved", "timeout"]  # pybullet's failed allocation at 256 MB included
    reasons = {r["outcome"]: r["reason"] for r in rows(tmp_path / "mixed")}
    assert "killed at the hard wall-clock limit" in reasons["timeout"]


def test_dask_local_cluster_with_two_workers(tmp_path: Path) -> None:
    output = sweep(
        str(DATA / "sweep_tiny.yaml"), "--output", str(tmp_path), "--executor", "dask-local", "--workers", "2"
    )
    assert "(dask-local)" in output
    records = rows(tmp_path / "tiny")
    assert len(records) == 4 and all(r["solved"] for r in records)
    folders = sorted((tmp_path / "tiny" / "runs").iterdir())
    assert all((f / "result.json").is_file() and (f / "plan.txt").is_file() for f in folders)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("sweep: x\nproblems: []\n", "problems: expected a non-empty list of problems"),
        ("sweep: x\nproblems: [{file: nope.yaml}]\n", "problems[0] -> file: file not found"),
        (
            "sweep: x\nproblems: [{file: PROBLEM, parameters: {objects.count: 5}}]\n",
            "problems[0] -> parameters -> objects.count: expected a non-empty list of values",
        ),
        (
            "sweep: x\nproblems: [{file: PROBLEM}]\ntask_planners: [fd-lama-frist]\n",
            "task_planners: unknown task planner `fd-lama-frist` (did you mean `fd-lama-first`?)",
        ),
        (
            "sweep: x\nproblems: [{file: PROBLEM}]\ntask_planners: [pyperplan-gbf-hff]\n",
            "task_planners: planner `pyperplan-gbf-hff` does not support",
        ),
        (
            "sweep: x\nproblems: [{file: PROBLEM, parameters: {objects.count: [0]}}]\n",
            "objects -> count: must be >= 1",
        ),
        ("sweep: x\nproblemz: []\n", "problems: missing (expected a list); found `problemz`: did you mean"),
    ],
)
def test_bad_sweep_files_are_located_errors(tmp_path: Path, text: str, message: str) -> None:
    file = tmp_path / "bad.yaml"
    file.write_text(text.replace("PROBLEM", str(DATA / "open_table.yaml")))
    result = CliRunner().invoke(cli, ["sweep", str(file), "--output", str(tmp_path)])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output and message in result.output
    assert str(file) in result.output


def test_dask_executor_needs_a_scheduler(tmp_path: Path) -> None:
    result = CliRunner(env={"TAMPBENCH_DASK_SCHEDULER": None}).invoke(
        cli, ["sweep", str(DATA / "sweep_tiny.yaml"), "--executor", "dask", "--output", str(tmp_path)]
    )
    assert result.exit_code == 2 and "--executor dask needs --scheduler" in result.output
    assert os.environ.get("TAMPBENCH_DASK_SCHEDULER") is None


@pytest.mark.parametrize("address", ["not a url", "tcp://localhost:99999", "http://head:8786", "tcp://head"])
def test_a_scheduler_address_that_is_none_is_refused_before_any_run(tmp_path: Path, address: str) -> None:
    args = ["sweep", str(DATA / "sweep_tiny.yaml"), "--executor", "dask", "--scheduler", address]
    result = CliRunner().invoke(cli, [*args, "--output", str(tmp_path)])
    assert result.exit_code == 2 and "--scheduler: expected a Dask scheduler address" in result.output
    assert "Traceback" not in result.output and not (tmp_path / "tiny" / "runs").exists()


def test_a_run_killed_from_outside_is_a_crash_not_a_memout(tmp_path: Path) -> None:
    """SIGKILL far below the memory limit is somebody's kill, recorded with its signal."""
    import psutil

    file = tmp_path / "killed.yaml"
    file.write_text(
        f"sweep: killed\nproblems: [{{file: {DATA / 'blocked_table.yaml'}}}]\napproaches: [no-feedback]\n"
        "instance_seeds: [0]\nlimits: {time_s: 30}\n"
    )
    command = [
        sys.executable,
        "-m",
        "tampbench",
        "sweep",
        str(file),
        "--output",
        str(tmp_path),
        "--no-progress",
    ]
    sweep_process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    victim = None
    while time.time() < deadline and victim is None:
        for child in psutil.Process(sweep_process.pid).children(recursive=True):
            try:
                if "tampbench.execution.child" in " ".join(child.cmdline()):
                    victim = child
            except psutil.Error:
                continue
        time.sleep(0.05)
    assert victim is not None
    time.sleep(2.0)
    victim.kill()
    assert sweep_process.wait(timeout=60) == 3  # a run crashed: the sweep says so in its exit code
    (row,) = rows(tmp_path / "killed")
    assert row["outcome"] == "crash" and "SIGKILL" in row["reason"] and "peak memory" in row["reason"]
