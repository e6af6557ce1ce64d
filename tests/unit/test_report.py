"""`tampbench report` on a fixture results folder: values checked against pandas, images exist."""

from __future__ import annotations

import csv
import math
import zlib
from pathlib import Path

import pandas as pd
import pytest
from click.testing import CliRunner
from PIL import Image

from tampbench.cli.main import cli
from tampbench.report.aggregate import aggregate, wilson_interval
from tampbench.report.document import write_report
from tampbench.results.record import RunRecord
from tampbench.results.store import ResultStore


def record(
    seed: int,
    planner: str,
    size: int,
    outcome: str,
    time_s: float,
    updates: int = 0,
    *,
    problem: str = "table",
    variant: str | None = None,
    approach: str = "interface-layer",
) -> RunRecord:
    solved = outcome == "solved"
    return RunRecord(
        run_id=f"r-{problem}-{approach}-{planner}-{size}-{seed}"
        + ("" if variant is None else f"-{zlib.crc32(variant.encode())}"),
        problem=problem,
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
        variant=f"objects.count={size}" if variant is None else variant,
        approach=approach,
        ik_time_s=time_s / 8,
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


def store_of(folder: Path, records: list[RunRecord]) -> Path:
    store = ResultStore(folder)
    for r in records:
        store.record(r)
    return folder


@pytest.fixture
def results(tmp_path: Path) -> Path:
    return store_of(tmp_path / "fixture", RECORDS)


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
    assert "r-table-interface-layer-fd-lama-first-10-1" in markdown
    assert (
        "| table | objects.count=5 | 5 | interface-layer | fd-lama-first | ompl-rrtconnect | 3 | 3 | 100%"
        in markdown
    )
    assert "3.00 / 5.00 / 7.00" in markdown  # lama on the seeds both planners solved (0 and 2)
    html = (out / "report.html").read_text()
    assert html.startswith("<!doctype html>") and "<table>" in html and "<th>task planner</th>" in html
    names = ("coverage", "solved_vs_objects", "time_vs_objects", "time_breakdown", "updates_vs_objects")
    for name in (*names, "outcomes", "scatter-1"):
        with Image.open(out / f"{name}.png") as image:
            assert image.size[0] > 100 and image.size[1] > 100 and image.getextrema() != ((255, 255),) * 4
        assert (out / f"{name}.svg").read_text().lstrip().startswith("<?xml")


def test_wilson_interval() -> None:
    low, high = wilson_interval(9, 10)
    assert 0.59 < low < 0.6 and 0.98 < high < 0.99
    assert wilson_interval(0, 0) == (0.0, 0.0)


def test_aggregate_groups_by_size_and_planner() -> None:
    rows = aggregate(RECORDS)
    assert [(r.n_objects, r.task_planner) for r in rows.itertuples()] == [
        (5, "fd-lama-first"),
        (5, "lapkt-bfws"),
        (10, "fd-lama-first"),
        (10, "lapkt-bfws"),
    ]
    assert list(rows["crashs"]) == [0, 0, 0, 1] and list(rows["timeouts"]) == [0, 1, 0, 0]


MIXED = [  # two problems of one size, and one problem swept over `target`
    *(record(s, "fd-lama-first", 10, "solved", 1.0 + s, problem="dense", variant="") for s in range(3)),
    *(record(s, "fd-lama-first", 10, "timeout", 60.0, problem="sparse", variant="") for s in range(3)),
    *(
        record(
            s, "fd-lama-first", n, "solved", 2.0 + s, problem="swept", variant=f"objects.count={n},target={t}"
        )
        for s in range(2)
        for n in (5, 10)
        for t in ("center", "random")
    ),
]


def test_mixed_folders_give_a_row_per_problem_and_variant(tmp_path: Path) -> None:
    rows = aggregate(MIXED)
    keys = [(r.problem, r.variant, r.n_objects) for r in rows.itertuples()]
    assert keys == [
        ("dense", "", 10),
        ("sparse", "", 10),
        ("swept", "objects.count=5,target=center", 5),
        ("swept", "objects.count=10,target=center", 10),
        ("swept", "objects.count=5,target=random", 5),
        ("swept", "objects.count=10,target=random", 10),
    ]
    assert list(rows["solved"]) == [3, 0, 2, 2, 2, 2]
    # the size parameter is not part of a series: one line per target over the number of objects
    assert list(rows["series"]) == [
        "",
        "",
        "target=center",
        "target=center",
        "target=random",
        "target=random",
    ]
    from tampbench.report.plot_layout import labels, layout

    assert labels(rows).nunique() == 4
    assert layout(rows).kind == "lines" and layout(rows).x_name == "objects"
    folder = store_of(tmp_path / "mixed", MIXED)
    out = tmp_path / "report"
    result = CliRunner().invoke(
        cli, ["report", str(folder), "--out", str(out), "--no-thumbnails", "--no-plots"]
    )
    assert result.exit_code == 0, result.output
    markdown = (out / "report.md").read_text()
    assert "| dense | – | 10 |" in markdown and "| sparse | – | 10 |" in markdown
    assert "## Paired comparisons" not in markdown  # one combination per group: nothing to pair
    assert "## Plots" not in markdown and not (out / "coverage.png").exists()  # --no-plots


def test_the_plot_fits_its_data() -> None:
    """One size per problem: bars, one per problem and combination; a sweep over a numeric
    parameter at one size: that parameter on the x axis, one line per series."""
    from tampbench.report.plot_layout import layout

    two_problems = aggregate([r for r in MIXED if r.problem in ("dense", "sparse")])
    bars = layout(two_problems)
    assert bars.kind == "bars" and sorted(bars.points["label"]) == ["dense", "sparse"]
    spacing = aggregate(
        [
            record(s, planner, 40, "solved", 1.0 + s, problem="spaced", variant=f"objects.min_spacing={d}")
            for s in range(2)
            for d in (0.09, 0.1, 0.12)
            for planner in ("fd-lama-first", "lapkt-bfws")
        ]
    )
    lines = layout(spacing)
    assert lines.kind == "lines" and lines.x_name == "objects.min_spacing"
    assert sorted(lines.points["x"].unique()) == [0.09, 0.1, 0.12]
    assert lines.points["label"].nunique() == 2  # one line per task planner


def paired_records() -> list[RunRecord]:
    """Two approaches on ten instances: no-feedback is slower on the eight both solve, and solves
    none of the two only the interface layer solves."""
    records = []
    for seed in range(10):
        records.append(record(seed, "fd-lama-first", 20, "solved", 1.0 + seed))
        slower = "timeout" if seed >= 8 else "solved"
        records.append(
            record(
                seed,
                "fd-lama-first",
                20,
                slower,
                60.0 if seed >= 8 else 3.0 + 2 * seed,
                approach="no-feedback",
            )
        )
    return records


def test_paired_comparison_within_a_folder(tmp_path: Path) -> None:
    from scipy.stats import binomtest, wilcoxon

    folder = store_of(tmp_path / "paired", paired_records())
    out = tmp_path / "report"
    result = CliRunner().invoke(
        cli, ["report", str(folder), "--out", str(out), "--no-thumbnails", "--no-plots"]
    )
    assert result.exit_code == 0, result.output
    markdown = (out / "report.md").read_text()
    a = [1.0 + s for s in range(8)]
    b = [3.0 + 2 * s for s in range(8)]
    p_wilcoxon = wilcoxon(a, b).pvalue
    assert p_wilcoxon < 0.01
    p_mcnemar = binomtest(0, 2, 0.5).pvalue
    assert p_mcnemar == pytest.approx(0.5)
    row = (
        "| table objects.count=20 (20 objects) | interface-layer: fd-lama-first + ompl-rrtconnect "
        "| no-feedback: fd-lama-first + ompl-rrtconnect | 10 | 10 | 8 | 8 | 2 | 0 | 4.50 | 10.00 |"
    )
    assert row in markdown
    assert f"| {p_wilcoxon:.3g} | {p_mcnemar:.3g} |" in markdown
    paired = pd.read_csv(out / "paired.csv")
    assert len(paired) == 10 and set(paired["outcome_b"]) == {"solved", "timeout"}
    assert paired.loc[paired.instance_seed == 9, "time_b"].item() == 60.0  # unsolved: at the limit
    assert (out / "scatter-1.png").is_file() and (out / "scatter-1.svg").is_file()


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
        "| table objects.count=5 (5 objects) | A interface-layer: fd-lama-first + ompl-rrtconnect "
        "| B interface-layer: fd-lama-first + ompl-rrtconnect | 3 | 3 | 3 | 3 | 0 | 0 | 2.00 | 4.00 | 2.00 "
        "| 0.25 | 1 |" in text
    )
    assert (out / "paired.csv").is_file() and (out / "comparison.html").read_text().count("<table>") >= 2


def test_report_errors(tmp_path: Path) -> None:
    result = CliRunner().invoke(cli, ["report", str(tmp_path / "missing")])
    assert result.exit_code == 2 and "no such results folder" in result.output
    (tmp_path / "empty").mkdir()
    result = CliRunner().invoke(cli, ["report", str(tmp_path / "empty")])
    assert result.exit_code == 2 and "no finished runs" in result.output


def test_the_index_of_runs_has_a_row_per_run_and_says_how_to_view_each(results: Path, tmp_path: Path) -> None:
    out = tmp_path / "report"
    write_report(results, out, thumbnails=False, with_plots=False, viewers=3)
    page = (out / "runs.html").read_text()
    assert page.count("<tr><td>") == len(RECORDS)
    assert page.count("<code>tampbench view ") == len(RECORDS)  # no request.json here: no viewer written
    assert not (out / "views").exists()


def test_a_long_index_lists_the_unsolved_runs_first(
    results: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from tampbench.report import run_index

    monkeypatch.setattr(run_index, "INDEX_ROWS", 3)
    out = tmp_path / "report"
    write_report(results, out, thumbnails=False, with_plots=False, viewers=0)
    page = (out / "runs.html").read_text()
    unsolved = [r for r in RECORDS if not r.solved]
    assert page.count("<tr><td>") == 3 and "every run is in runs.csv" in page
    assert all(r.run_id in page for r in unsolved[:3])
