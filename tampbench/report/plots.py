"""PNG plots of a results folder (matplotlib, headless)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from tampbench.report.aggregate import Row, median
from tampbench.results.record import RunRecord


def _pyplot():  # type: ignore[no-untyped-def]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def combo_label(task_planner: str, motion_planner: str) -> str:
    return f"{task_planner} + {motion_planner}"


def coverage_plot(records: Sequence[RunRecord], path: Path) -> Path:
    """Fraction of runs solved within t seconds, per planner combination (a cactus plot)."""
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(6, 4))
    combos: dict[str, list[RunRecord]] = {}
    for r in records:
        combos.setdefault(combo_label(r.task_planner, r.motion_planner), []).append(r)
    for label, runs in sorted(combos.items()):
        times = sorted(r.wall_time_s for r in runs if r.solved)
        limit = max((r.time_limit_s for r in runs), default=1.0)
        xs = [0.0] + [t for t in times for _ in (0, 1)] + [limit]
        ys = [0.0] + [v for i in range(len(times)) for v in (i / len(runs), (i + 1) / len(runs))]
        ys.append(len(times) / len(runs))
        axes.plot(xs, ys, label=label)
    axes.set_xlabel("time (s)")
    axes.set_ylabel("fraction of runs solved")
    axes.set_ylim(0, 1.05)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=7)
    axes.set_title("Coverage")
    return _save(figure, plt, path)


def time_vs_objects_plot(rows: Sequence[Row], path: Path) -> Path:
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(6, 4))
    for label, points in _series(rows, "time_median").items():
        axes.plot([x for x, _ in points], [y for _, y in points], marker="o", label=label)
    axes.set_xlabel("objects")
    axes.set_ylabel("median time (s), commonly solved")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=7)
    axes.set_title("Median time vs. number of objects")
    return _save(figure, plt, path)


def updates_vs_objects_plot(records: Sequence[RunRecord], path: Path) -> Path:
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(6, 4))
    combos: dict[str, dict[int, list[int]]] = {}
    for r in records:
        if r.solved:
            by_size = combos.setdefault(combo_label(r.task_planner, r.motion_planner), {})
            by_size.setdefault(r.n_objects, []).append(r.state_updates)
    for label, by_size in sorted(combos.items()):
        sizes = sorted(by_size)
        axes.plot(sizes, [median(by_size[s]) for s in sizes], marker="s", label=label)
    axes.set_xlabel("objects")
    axes.set_ylabel("median state updates (solved runs)")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=7)
    axes.set_title("State updates vs. number of objects")
    return _save(figure, plt, path)


def time_breakdown_plot(rows: Sequence[Row], path: Path) -> Path:
    """Median task-planning, motion-planning and other time per (size, combination)."""
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(7, 4))
    labels, task, motion, other = [], [], [], []
    for row in rows:
        if row.common_instances == 0:
            continue
        labels.append(f"{row.n_objects} obj\n{row.task_planner}\n{row.motion_planner}")
        task.append(row.task_time_median)
        motion.append(row.motion_time_median)
        other.append(max(0.0, row.time_median - row.task_time_median - row.motion_time_median))
    positions = range(len(labels))
    axes.bar(positions, task, label="task planning")
    axes.bar(positions, motion, bottom=task, label="motion planning")
    axes.bar(
        positions,
        other,
        bottom=[a + b for a, b in zip(task, motion, strict=True)],
        label="other (IK, checks, generators)",
    )
    axes.set_xticks(list(positions), labels, fontsize=6)
    axes.set_ylabel("median time (s)")
    axes.legend(fontsize=7)
    axes.set_title("Where the time goes")
    return _save(figure, plt, path)


def _series(rows: Sequence[Row], field: str) -> dict[str, list[tuple[int, float]]]:
    series: dict[str, list[tuple[int, float]]] = {}
    for row in rows:
        value = getattr(row, field)
        if value == value:  # not NaN
            series.setdefault(combo_label(row.task_planner, row.motion_planner), []).append(
                (row.n_objects, value)
            )
    return {k: sorted(v) for k, v in sorted(series.items())}


def _save(figure, plt, path: Path) -> Path:  # type: ignore[no-untyped-def]
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path
