"""`tampbench report` on a fixture results folder: values checked against pandas, images exist."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import pandas as pd
import pytest
from click.testing import CliRunner
from PIL import Image

from tampbench.cli.main import cli
from tampbench.report.aggregate import aggregate, wilson_interval
from tampbench.results.record import RunRecord
from tampbench.results.store import ResultStore


def record(seed: int, planner: str, size: int, outcome: str, time_s: float, updates: int = 0) -> RunRecord:
    solved = outcome == "solved"
    return RunRecord(
        run_id=f"r-{planner}-{size}-{seed}",
        problem="table",
        domain="cluttered-table-v0",
        instance_seed=seed,
        planner_seed=0,
        task_planner=planner,
        motion_planner="ompl-rrtconnect",
        n_objects=size,
        outcome=outcome,
        solved=solved,
        reason="",
        wall_time_s=time_s,
        task_plan_time_s=time_s / 4,
        motion_plan_time_s=time_s / 2,
        task_planner_calls=1 + updates,
        state_updates=updates,
        resets=0,
        motion_planner_calls=3,
        ik_calls=10,
        collision_checks=100,
        plan_length=4 if solved else 0,
        trajectory_length=3.0 if solved else 0.0,
        validation_states=10,
        peak_rss_mb=200.0,
        planner_peak_rss_mb=30.0,
        time_limit_s=60.0,
        variant=f"objects.count={size}",
    )


RECORDS = [
    record(0, "fd-lama-first", 5, "solved", 1.0),
    record(1, "fd-lama-first", 5, "solved", 2.0),
    record(2, "fd-lama-first", 5, "solved", 9.0, 3),
    record(0, "lapkt-bfws", 5, "solved", 1.5),
    record(1, "lapkt-bfws", 5, "timeout", 60.0),
    record(2, "lapkt-bfws", 5, "solved", 4.0, 1),
    record(0, "fd-lama-first", 10, "solved", 3.0, 2),
    record(1, "fd-lama-first", 10, "unexplained", 5.0),
    record(0, "lapkt-bfws", 10, "solved", 6.0, 2),
    record(1, "lapkt-bfws", 10, "crash", 0.5),
]


@pytest.fixture
def results(tmp_path: Path) -> Path:
    folder = tmp_path / "fixture"
    store = ResultStore(folder)
    for r in RECORDS:
        store.record(r)
    return folder


def test_report_tables_match_pandas(results: Path, tmp_path: Path) -> None:
    out = tmp_path / "report"
    result = CliRunner().invoke(cli, ["report", str(results), "--out", str(out), "--no-thumbnails"])
    assert result.exit_code == 0, result.output
    frame = pd.DataFrame([r.to_dict() for r in RECORDS])
    aggregates = {
        (int(row["n_objects"]), row["task_planner"]): row
        for row in csv.DictReader((out / "aggregates.csv").open())
    }
    for (size, planner), group in frame.groupby(["n_objects", "task_planner"]):
        row = aggregates[(size, planner)]
        assert int(row["runs"]) == len(group)
        assert int(row["solved"]) == int(group["solved"].sum())
        # times only over the instances every planner of this size solved
        same_size = frame[frame.n_objects == size]
        solved_by = same_size[same_size.solved].groupby("instance_seed")["task_planner"].nunique()
        common = solved_by[solved_by == same_size.task_planner.nunique()].index
        mine = group[group.solved & group.instance_seed.isin(common)]
        assert int(row["common_instances"]) == len(mine)
        expected = mine.wall_time_s.median() if len(mine) else math.nan
        got = float(row["time_median"])
        assert (math.isnan(expected) and math.isnan(got)) or got == pytest.approx(expected)
        assert float(row["state_updates_median"]) == pytest.approx(group[group.solved].state_updates.median())
    markdown = (out / "report.md").read_text()
    assert markdown.index("## Unexplained outcomes") < markdown.index("## Outcomes")
    assert "r-fd-lama-first-10-1" in markdown
    assert "| 5 | fd-lama-first | ompl-rrtconnect | 3 | 3 | 100%" in markdown
    assert "3.00 / 5.00 / 7.00" in markdown  # lama on the seeds both planners solved (0 and 2)
    assert (out / "report.html").read_text().startswith("<!doctype html>")
    for name in ("coverage", "time_vs_objects", "time_breakdown", "updates_vs_objects"):
        with Image.open(out / f"{name}.png") as image:
            assert image.size[0] > 100 and image.size[1] > 100 and image.getextrema() != ((255, 255),) * 4


def test_wilson_interval() -> None:
    low, high = wilson_interval(9, 10)
    assert 0.59 < low < 0.6 and 0.98 < high < 0.99
    assert wilson_interval(0, 0) == (0.0, 0.0)


def test_aggregate_groups_by_size_and_planner() -> None:
    rows = aggregate(RECORDS)
    assert [(r.n_objects, r.task_planner) for r in rows] == [
        (5, "fd-lama-first"),
        (5, "lapkt-bfws"),
        (10, "fd-lama-first"),
        (10, "lapkt-bfws"),
    ]


def test_comparison_of_two_folders(results: Path, tmp_path: Path) -> None:
    other = tmp_path / "other"
    store = ResultStore(other)
    for r in RECORDS:
        store.record(RunRecord.from_dict({**r.to_dict(), "wall_time_s": r.wall_time_s * 2}))
    out = tmp_path / "cmp"
    result = CliRunner().invoke(cli, ["report", str(results), str(other), "--out", str(out)])
    assert result.exit_code == 0, result.output
    text = (out / "comparison.md").read_text()
    assert (
        "| cluttered-table-v0 | 5 | fd-lama-first | ompl-rrtconnect | 3/3 | 3/3 | 3 | 2.00 | 4.00 | 2.00 |"
        in text
    )


def test_report_errors(tmp_path: Path) -> None:
    result = CliRunner().invoke(cli, ["report", str(tmp_path / "missing")])
    assert result.exit_code == 2 and "no such results folder" in result.output
    (tmp_path / "empty").mkdir()
    result = CliRunner().invoke(cli, ["report", str(tmp_path / "empty")])
    assert result.exit_code == 2 and "no finished runs" in result.output
