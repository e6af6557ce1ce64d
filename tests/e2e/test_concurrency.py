"""One tampbench process per results folder, and runs that die with their sweep."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tests.paths import DATA

HOLD = """
import sys, time
from pathlib import Path
from tampbench.results.folder import claim
from tampbench.results.lock import folder_lock
folder = Path(sys.argv[1])
claim(folder, "sweep")
with folder_lock(folder):
    print("locked", flush=True)
    time.sleep(60)
"""


def test_a_second_process_on_a_results_folder_is_refused_with_the_holders_pid(tmp_path: Path) -> None:
    holder = subprocess.Popen(
        [sys.executable, "-c", HOLD, str(tmp_path / "tiny")], stdout=subprocess.PIPE, text=True
    )
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "locked"
        result = CliRunner().invoke(
            cli, ["sweep", str(DATA / "sweep_tiny.yaml"), "--output", str(tmp_path), "--no-progress"]
        )
        assert result.exit_code == 2, result.output
        assert f"in use by another tampbench process (pid {holder.pid})" in result.output
        assert not (tmp_path / "tiny" / "runs").exists()  # nothing ran
        config = tmp_path / "run.yaml"
        config.write_text(f"experiment: tiny\nproblem: {DATA / 'open_table.yaml'}\n")
        result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path), "--overwrite"])
        assert result.exit_code == 2 and f"pid {holder.pid}" in result.output
        assert (tmp_path / "tiny" / ".tampbench-results").is_file()  # --overwrite deleted nothing
    finally:
        holder.kill()
        holder.wait()
    # the kernel released the lock with its holder: the folder is free again
    result = CliRunner().invoke(cli, ["check", str(DATA / "sweep_tiny.yaml")])
    assert result.exit_code == 0, result.output


def _runs_of(process: psutil.Process) -> list[psutil.Process]:
    try:
        children = process.children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    found = []
    for child in children:
        try:
            if "tampbench.execution.child" in " ".join(child.cmdline()):
                found.append(child)
        except psutil.Error:
            continue
    return found


def _gone(process: psutil.Process) -> bool:
    try:
        return not process.is_running() or process.status() == psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return True


@pytest.mark.slow
def test_a_killed_sweep_leaves_no_run_behind(tmp_path: Path) -> None:
    """Runs that would go on for 30 s (no-feedback never solves the blocked table) end within
    seconds of their sweep's `kill -9`."""
    long = tmp_path / "long.yaml"
    long.write_text(
        f"sweep: long\nproblems: [{{file: {DATA / 'blocked_table.yaml'}}}]\napproaches: [no-feedback]\n"
        "planner_seeds: [0, 1]\ninstance_seeds: [0]\nlimits: {time_s: 30}\n"
    )
    command = [
        sys.executable,
        "-m",
        "tampbench",
        "sweep",
        str(long),
        "--output",
        str(tmp_path),
        "--workers",
        "2",
        "--no-progress",
    ]
    sweep = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    runs: list[psutil.Process] = []
    while time.time() < deadline and not runs:
        runs = _runs_of(psutil.Process(sweep.pid))
        time.sleep(0.05)
    assert runs, "no run started"
    time.sleep(1.0)
    sweep.send_signal(signal.SIGKILL)
    sweep.wait()
    deadline = time.time() + 5
    while time.time() < deadline and not all(_gone(r) for r in runs):
        time.sleep(0.1)
    assert all(_gone(r) for r in runs)
