"""The same config and seeds give the same plan and trajectory on an idle and on a loaded machine
(motion planning is bounded by iterations, not by time)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tests.paths import DATA

pytestmark = pytest.mark.slow
BURN = "while True: pass"


def solve(tmp_path: Path, name: str) -> tuple[str, list, dict]:  # type: ignore[type-arg]
    config = tmp_path / f"{name}.yaml"
    config.write_text(f"experiment: {name}\nproblem: {DATA / 'blocked_table.yaml'}\ninstance_seeds: [0]\n")
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert result.exit_code == 0, result.output
    (run,) = (tmp_path / name / "runs").iterdir()
    record = json.loads((run / "result.json").read_text())
    assert record["solved"] and record["motion_planner_calls"] > 0, record["reason"]
    assert record["motion_time_stops"] == 0  # no call was decided by the clock
    trajectory = json.loads((run / "trajectory.json").read_text())["segments"]
    queries = json.loads((run / "motion_queries.json").read_text())["queries"]
    return (run / "plan.txt").read_text(), trajectory, {"iterations": [q["iterations"] for q in queries]}


def test_the_same_run_beside_cpu_burners_gives_the_same_plan_and_trajectory(tmp_path: Path) -> None:
    idle = solve(tmp_path, "idle")
    burners = [subprocess.Popen([sys.executable, "-c", BURN]) for _ in range(3)]
    try:
        loaded = solve(tmp_path, "loaded")
    finally:
        for burner in burners:
            burner.kill()
            burner.wait()
    assert loaded[0] == idle[0]
    assert loaded[2] == idle[2]  # every motion query took the same number of iterations
    assert loaded[1] == idle[1]  # and the trajectory is the same, state for state
