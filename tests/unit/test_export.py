"""`tampbench export`: Downward Lab's reports and OMPL's benchmark script read what it writes."""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.results.record import RunRecord
from tests.paths import DATA

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The blocked table with the interface layer and no-feedback (which fails after one reseed)."""
    root = tmp_path_factory.mktemp("export")
    sweep = root / "export.yaml"
    sweep.write_text(
        "sweep: export\n"
        f"problems: [{{file: {DATA / 'blocked_table.yaml'}}}]\n"
        "approaches: [interface-layer, no-feedback]\n"
        "instance_seeds: [0]\n"
        "limits: {time_s: 60}\n"
        "interface: {max_resets: 1}\n"
    )
    result = CliRunner().invoke(cli, ["sweep", str(sweep), "--output", str(root), "--no-progress"])
    assert result.exit_code == 0, result.output
    return root / "export"


def records_of(folder: Path) -> list[RunRecord]:
    return [
        RunRecord.from_dict(json.loads((run / "result.json").read_text()))
        for run in sorted((folder / "runs").iterdir())
    ]


def test_every_motion_query_is_recorded(results: Path) -> None:
    for record in records_of(results):
        queries = json.loads((results / "runs" / record.run_id / "motion_queries.json").read_text())[
            "queries"
        ]
        assert len(queries) == record.motion_planner_calls > 0
        assert all(q["solved"] == (q["path_length"] is not None) for q in queries)
        assert sum(q["time_s"] for q in queries) == pytest.approx(record.motion_plan_time_s)


def test_lab_reads_the_export(results: Path, tmp_path: Path) -> None:
    absolute = pytest.importorskip("downward.reports.absolute")
    out = tmp_path / "lab-eval"
    result = CliRunner().invoke(cli, ["export", str(results), "--format", "lab", "--out", str(out)])
    assert result.exit_code == 0, result.output
    properties = json.loads((out / "properties").read_text())
    by_algorithm = {run["algorithm"]: run for run in properties.values()}
    ours = by_algorithm["interface-layer:fd-lama-first:ompl-rrtconnect"]
    theirs = by_algorithm["no-feedback:fd-lama-first:ompl-rrtconnect"]
    assert ours["coverage"] == 1 and ours["error"] == "success" and ours["total_time"] > 0
    assert theirs["coverage"] == 0 and theirs["error"] == "motion-failed" and "total_time" not in theirs
    assert ours["domain"] == theirs["domain"] and ours["problem"] == theirs["problem"]
    report = tmp_path / "lab.html"
    absolute.AbsoluteReport(attributes=["coverage", "total_time", "motion_planner_calls"])(
        str(out), str(report)
    )
    html = report.read_text()
    assert "interface-layer:fd-lama-first:ompl-rrtconnect" in html and "no-feedback" in html
    assert "coverage" in html and "motion_planner_calls" in html


def test_ompl_benchmark_statistics_reads_the_export(results: Path, tmp_path: Path) -> None:
    out = tmp_path / "ompl"
    result = CliRunner().invoke(cli, ["export", str(results), "--format", "ompl", "--out", str(out)])
    assert result.exit_code == 0, result.output
    log = out / "ompl-rrtconnect.log"
    database = tmp_path / "benchmark.db"
    subprocess.run(
        [sys.executable, "-m", "ompl.ompl_benchmark_statistics", str(log), "-d", str(database)],
        check=True,
        capture_output=True,
    )
    records = records_of(results)
    with sqlite3.connect(database) as db:
        (experiment,) = db.execute("SELECT name FROM experiments").fetchone()
        planners = [row[0] for row in db.execute("SELECT name FROM plannerConfigs")]
        runs = db.execute("SELECT time, solved, status, length, approach, tampbench_run FROM runs").fetchall()
        best = db.execute("SELECT COUNT(*) FROM bestPlannerConfigsPerExperiment").fetchone()[0]
    assert experiment == "tampbench-export-ompl-rrtconnect" and planners == ["geometric_RRTConnect"]
    assert len(runs) == sum(r.motion_planner_calls for r in records) and best == 1
    assert {row[4] for row in runs} == {"interface-layer", "no-feedback"}
    assert all((row[3] is not None) == bool(row[1]) for row in runs)  # a length exactly when solved
    assert all(row[0] >= 0 for row in runs)


def test_export_errors(tmp_path: Path) -> None:
    result = CliRunner().invoke(cli, ["export", str(tmp_path / "missing"), "--format", "lab", "--out", "x"])
    assert result.exit_code == 2 and "no such results folder" in result.output
    result = CliRunner().invoke(cli, ["export", str(tmp_path), "--format", "csv", "--out", "x"])
    assert result.exit_code == 2 and "'csv' is not one of" in result.output
    (tmp_path / "file").write_text("")
    result = CliRunner().invoke(
        cli, ["export", str(tmp_path), "--format", "lab", "--out", str(tmp_path / "file")]
    )
    assert result.exit_code == 2 and "is a file" in result.output
