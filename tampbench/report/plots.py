"""The report's plots (matplotlib, headless), each written as PNG and SVG.

Lines over the number of objects are drawn per *series*: problem, problem variant without its size
parameters, and combination (approach, task planner, motion planner); parts that are the same for
every line are left out of the legend.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from tampbench.report.paired import Paired, group_label
from tampbench.report.plot_layout import layout

OUTCOME_ORDER = ["solved", "timeout", "motion-failed", "memout", "crash"]


def _pyplot():  # type: ignore[no-untyped-def]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def coverage_plot(frame: pd.DataFrame, path: Path) -> Path:
    """Fraction of runs solved within t seconds (log axis), one panel per group of instances."""
    plt = _pyplot()
    frame = frame.sort_values(["problem", "series", "n_objects", "variant"], kind="stable")
    groups = list(frame.groupby(["problem", "variant", "n_objects"], sort=False))
    columns = min(3, len(groups))
    rows = math.ceil(len(groups) / columns)
    figure, axes_grid = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.2 * rows), squeeze=False)
    for axes, ((problem, variant, size), group) in zip(axes_grid.flat, groups, strict=False):
        limit = float(group["time_limit_s"].max())
        for label, runs in group.groupby("combo", sort=True):
            times = sorted(runs.loc[runs["solved"], "wall_time_s"].clip(lower=1e-3))
            xs = [1e-3, *times, limit]
            ys = [0.0, *[(i + 1) / len(runs) for i in range(len(times))], len(times) / len(runs)]
            axes.step(xs, ys, where="post", label=label)
        axes.set_xscale("log")
        axes.set_xlim(left=max(1e-2, min(0.5, limit / 1000)), right=limit)
        axes.set_ylim(0, 1.05)
        axes.set_title(group_label(str(problem), str(variant), int(size)), fontsize=8)
        axes.set_xlabel("time (s)")
        axes.set_ylabel("fraction solved")
        axes.grid(alpha=0.3, which="both")
        axes.legend(fontsize=6)
    for axes in list(axes_grid.flat)[len(groups) :]:
        axes.set_visible(False)
    figure.suptitle("Coverage over time")
    return _save(figure, plt, path)


def _lines_over_objects(
    rows: pd.DataFrame,
    value: str,
    low: str,
    high: str,
    ylabel: str,
    title: str,
    path: Path,
    ylim: tuple[float, float] | None = None,
) -> Path:
    """`value` with bars from `low` to `high`: one line per series over what the data varies
    (`plot_layout.layout`: the number of objects, or a swept parameter), each line shifted a little
    so that equal points stay visible; or, where nothing varies within a series, one bar per
    problem, variant and combination."""
    plt = _pyplot()
    shape = layout(rows)
    points = shape.points
    if shape.kind == "bars":
        figure, axes = plt.subplots(figsize=(max(6.0, 0.9 * len(points) + 2.5), 4.5))
        errors = [points[value] - points[low], points[high] - points[value]]
        colours = [f"C{i % 10}" for i in range(len(points))]
        axes.bar(points["x"], points[value], yerr=errors, capsize=3, color=colours)
        axes.set_xticks(list(points["x"]), [_wrap(label) for label in points["label"]], fontsize=7)
        axes.set_title(f"{title.split(' vs. ')[0]} per problem and combination")
    else:
        groups = list(points.groupby("label", sort=True))
        figure, axes = plt.subplots(figsize=(7, 4.5 + 0.22 * len(groups)))
        span = float(points["x"].max() - points["x"].min()) if len(points) else 0.0
        for i, (label, series) in enumerate(groups):
            series = series.sort_values("x")
            shift = (i - (len(groups) - 1) / 2) * 0.012 * span
            errors = [series[value] - series[low], series[high] - series[value]]
            axes.errorbar(series["x"] + shift, series[value], yerr=errors, marker="o", capsize=3, label=label)
        xs = sorted(points["x"].unique())
        if 0 < len(xs) <= 12:
            axes.set_xticks(xs, [f"{x:g}" for x in xs])
        axes.set_xlabel(shape.x_name)
        axes.set_title(
            title.replace("number of objects", shape.x_name) if shape.x_name != "objects" else title
        )
        if len(points):  # below the axes, where it hides no point
            axes.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), frameon=False)
    axes.set_ylabel(ylabel, fontsize=9)
    if ylim is not None:
        axes.set_ylim(*ylim)
    axes.grid(alpha=0.3)
    return _save(figure, plt, path)


def _wrap(label: str, width: int = 22) -> str:
    """A bar's label over lines of about `width` characters, broken at its parts."""
    lines, line = [], ""
    for word in label.replace(" · ", " ·\n").replace(": ", ":\n").split("\n"):
        if line and len(line) + len(word) > width:
            lines.append(line)
            line = word
        else:
            line += word
    return "\n".join([*lines, line])


def solved_rate_plot(rows: pd.DataFrame, path: Path) -> Path:
    """Solved rate vs. number of objects, with 95% Wilson intervals."""
    return _lines_over_objects(
        rows,
        "solved_rate",
        "ci_low",
        "ci_high",
        "solved rate (95% Wilson interval)",
        "Solved rate vs. number of objects",
        path,
        ylim=(-0.02, 1.05),
    )


def time_vs_objects_plot(rows: pd.DataFrame, path: Path) -> Path:
    """Median time over the commonly solved instances, with quartile bars."""
    return _lines_over_objects(
        rows[rows["common_instances"] > 0],
        "time_median",
        "time_q1",
        "time_q3",
        "median time (s), commonly solved; bars: quartiles",
        "Median time vs. number of objects",
        path,
    )


def updates_vs_objects_plot(frame: pd.DataFrame, path: Path) -> Path:
    """Median state updates of the solved runs, per series, drawn as the other "vs." plots."""
    solved = frame[frame["solved"]]
    keys = ["problem", "series", "variant", "n_objects", "combo"]
    medians = solved.groupby(keys, sort=True)["state_updates"].median().reset_index()
    medians = medians.assign(low=medians["state_updates"], high=medians["state_updates"])
    return _lines_over_objects(
        medians,
        "state_updates",
        "low",
        "high",
        "median state updates (solved runs)",
        "State updates vs. number of objects",
        path,
    )


BREAKDOWN = [
    ("task planning", "task_plan_time_s"),
    ("motion planning", "motion_plan_time_s"),
    ("inverse kinematics", "ik_time_s"),
    ("other (collision checks, generators)", "other_time_s"),
    ("validation", "validation_time_s"),
]


def time_breakdown(frame: pd.DataFrame) -> pd.DataFrame:
    """Mean seconds per run of each part, per group and combination. Each run's parts add up to its
    time (other = wall - task - motion - IK) plus validation, so the bars add up too."""
    other = (
        frame["wall_time_s"] - frame["task_plan_time_s"] - frame["motion_plan_time_s"] - frame["ik_time_s"]
    )
    frame = frame.assign(other_time_s=other.clip(lower=0.0)).sort_values(
        ["problem", "series", "n_objects", "variant", "combo"], kind="stable"
    )
    columns = [column for _, column in BREAKDOWN]
    keys = ["problem", "variant", "n_objects", "combo"]
    return frame.groupby(keys, sort=False)[columns].mean().reset_index()


def time_breakdown_plot(frame: pd.DataFrame, path: Path) -> Path:
    """Horizontal stacked bars, one per group and combination, top to bottom."""
    plt = _pyplot()
    parts = time_breakdown(frame)
    figure, axes = plt.subplots(figsize=(11, 1.4 + 0.4 * len(parts)))
    labels = [
        f"{group_label(str(r.problem), str(r.variant), int(r.n_objects))} | {r.combo}"
        for r in parts.itertuples()
    ]
    positions = list(range(len(parts)))[::-1]
    left = [0.0] * len(parts)
    for name, column in BREAKDOWN:
        values = list(parts[column])
        axes.barh(positions, values, left=left, label=name)
        left = [a + b for a, b in zip(left, values, strict=True)]
    axes.set_yticks(positions, labels, fontsize=8)
    axes.set_xlabel("mean seconds per run (all runs)")
    axes.legend(fontsize=8, loc="lower right")
    axes.set_title("Where the time goes")
    return _save(figure, plt, path)


def outcomes_plot(frame: pd.DataFrame, path: Path) -> Path:
    """Runs per outcome, per combination (stacked)."""
    plt = _pyplot()
    counts = frame.groupby(["combo", "outcome"]).size().unstack(fill_value=0)
    order = [o for o in OUTCOME_ORDER if o in counts.columns]
    order += sorted(set(counts.columns) - set(order))
    figure, axes = plt.subplots(figsize=(max(6.0, 1.2 * len(counts) + 2), 4))
    bottom = [0] * len(counts)
    for outcome in order:
        values = list(counts[outcome])
        axes.bar(range(len(counts)), values, bottom=bottom, label=outcome)
        bottom = [a + b for a, b in zip(bottom, values, strict=True)]
    axes.set_xticks(list(range(len(counts))), [c.replace(": ", ":\n") for c in counts.index], fontsize=6)
    axes.set_ylabel("runs")
    axes.legend(fontsize=7)
    axes.set_title("Outcomes per combination")
    return _save(figure, plt, path)


def scatter_plot(pairs: Sequence[Paired], path: Path) -> Path:
    """Time of A vs. time of B per instance (log axes, unsolved at the time limit, the diagonal),
    one colour per group of instances."""
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(5, 5))
    low, high = math.inf, 0.0
    for pair in pairs:
        table = pair.table
        if table.empty:
            continue
        xs, ys = table["time_a"].clip(lower=1e-2), table["time_b"].clip(lower=1e-2)
        both = table["outcome_a"].eq("solved") & table["outcome_b"].eq("solved")
        points = axes.scatter(xs[both], ys[both], s=18, label=pair.group)
        axes.scatter(xs[~both], ys[~both], s=30, marker="x", color=points.get_facecolor()[0])
        low, high = min(low, float(xs.min()), float(ys.min())), max(high, float(xs.max()), float(ys.max()))
    if high > 0:
        low, high = low / 1.5, high * 1.5
        axes.plot([low, high], [low, high], color="grey", linewidth=0.8)
        axes.set_xlim(low, high)
        axes.set_ylim(low, high)
    axes.set_xscale("log")
    axes.set_yscale("log")
    first = pairs[0] if pairs else None
    axes.set_xlabel(f"A: {first.a if first else ''} (s)", fontsize=7)
    axes.set_ylabel(f"B: {first.b if first else ''} (s)", fontsize=7)
    axes.grid(alpha=0.3, which="both")
    axes.legend(fontsize=6, title="x: not solved by both (at the limit)", title_fontsize=6)
    axes.set_title("Time per instance")
    return _save(figure, plt, path)


def _save(figure, plt, path: Path) -> Path:  # type: ignore[no-untyped-def]
    """Write `path` (PNG) and the same figure as SVG beside it; returns the PNG."""
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    figure.savefig(path.with_suffix(".svg"))
    plt.close(figure)
    return path
