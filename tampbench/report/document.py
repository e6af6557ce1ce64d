"""The report: Markdown (and HTML) tables, an aggregates CSV, plots and instance thumbnails."""

from __future__ import annotations

import html
import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from tampbench.errors import TampbenchError
from tampbench.outcomes import Outcome
from tampbench.report import plots
from tampbench.report.aggregate import aggregate, outcome_counts, records_frame
from tampbench.report.paired import Paired, between, within
from tampbench.report.run_index import VIEWERS, write_run_index
from tampbench.results.record import RunRecord
from tampbench.results.store import ResultStore, write_atomic


def load_records(folder: Path) -> list[RunRecord]:
    if not folder.is_dir():
        raise TampbenchError(f"{folder}: no such results folder")
    records = ResultStore(folder).finished_records()
    if not records:
        raise TampbenchError(f"{folder}: no finished runs (expected runs/*/result.json)")
    return records


def fmt(value: float, digits: int = 2) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if isinstance(value, float) and value.is_integer() and digits == 0:
        return str(int(value))
    return f"{value:.{digits}f}"


def table(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join(" --- " for _ in headers) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return lines


SUMMARY = [  # (header, cell of an aggregate row)
    ("problem", lambda r: str(r.problem)),
    ("variant", lambda r: str(r.variant) or "–"),
    ("objects", lambda r: str(int(r.n_objects))),
    ("approach", lambda r: str(r.approach)),
    ("task planner", lambda r: str(r.task_planner)),
    ("motion planner", lambda r: str(r.motion_planner)),
    ("runs", lambda r: str(int(r.runs))),
    ("solved", lambda r: str(int(r.solved))),
    (
        "solved (95% CI)",
        lambda r: f"{100 * r.solved_rate:.0f}% ({100 * r.ci_low:.0f}–{100 * r.ci_high:.0f})",
    ),
    ("compared", lambda r: str(int(r.common_instances))),
    ("time q1 / median / q3 (s)", lambda r: f"{fmt(r.time_q1)} / {fmt(r.time_median)} / {fmt(r.time_q3)}"),
    ("task s", lambda r: fmt(r.task_time_median)),
    ("motion s", lambda r: fmt(r.motion_time_median)),
    ("state updates", lambda r: fmt(r.state_updates_median, 1)),
    ("task calls", lambda r: fmt(r.task_planner_calls_median, 1)),
    ("motion calls", lambda r: fmt(r.motion_planner_calls_median, 1)),
    ("IK calls", lambda r: fmt(r.ik_calls_median, 0)),
    ("collision checks", lambda r: fmt(r.collision_checks_median, 0)),
    ("plan length", lambda r: fmt(r.plan_length_median, 1)),
    ("trajectory length", lambda r: fmt(r.trajectory_length_median)),
    ("plan cost (first plan's)", lambda r: f"{fmt(r.plan_cost_median)} ({fmt(r.first_plan_cost_median)})"),
    ("peak MB", lambda r: fmt(r.peak_rss_mb_max, 0)),
    ("timeout / memout / crash", lambda r: f"{r.timeouts} / {r.memouts} / {r.crashs}"),
]

PAIRED_HEADERS = [
    "instances",
    "A",
    "B",
    "runs",
    "solved A",
    "solved B",
    "both",
    "only A",
    "only B",
    "median s A",
    "median s B",
    "median ratio B/A",
    "Wilcoxon p",
    "McNemar p",
]

PER_INSTANCE_ROWS = 50  # per pair in the Markdown; every row is in paired.csv


def summary_table(rows: pd.DataFrame) -> list[str]:
    return table([h for h, _ in SUMMARY], [[cell(r) for _, cell in SUMMARY] for r in rows.itertuples()])


def paired_lines(pairs: Sequence[Paired]) -> list[str]:
    """The paired-comparison table and, per pair, its per-instance table."""
    lines = table(
        PAIRED_HEADERS,
        [
            [
                p.group,
                p.a,
                p.b,
                str(p.instances),
                str(p.solved_a),
                str(p.solved_b),
                str(p.both),
                str(p.only_a),
                str(p.only_b),
                fmt(p.median_a),
                fmt(p.median_b),
                fmt(p.median_ratio),
                fmt_p(p.wilcoxon_p),
                fmt_p(p.mcnemar_p),
            ]
            for p in pairs
        ],
    )
    lines += [
        "",
        "Medians over the instances both solved; the ratio is the median of the per-instance ratios "
        "(below 1: B is faster). Wilcoxon signed-rank (two-sided) on the times of the instances both "
        "solved; exact McNemar (two-sided) on solved / unsolved; `–` where nothing differs.",
        "",
        "### Per instance",
        "",
    ]
    for p in pairs:
        lines += [f"**{p.group}**: A = {p.a}, B = {p.b}", ""]
        shown = p.table.head(PER_INSTANCE_ROWS)
        lines += table(
            ["instance seed", "planner seed", "A", "time A (s)", "B", "time B (s)", "B/A"],
            [
                [
                    str(r.instance_seed),
                    str(r.planner_seed),
                    str(r.outcome_a),
                    fmt(r.time_a),
                    str(r.outcome_b),
                    fmt(r.time_b),
                    fmt(r.ratio),
                ]
                for r in shown.itertuples()
            ],
        )
        if len(p.table) > len(shown):
            lines.append(f"({len(p.table) - len(shown)} more rows in `paired.csv`)")
        lines.append("")
    return lines


def fmt_p(value: float) -> str:
    if value != value:  # NaN
        return "–"
    return f"{value:.3g}"


def write_report(
    folder: Path, out: Path, thumbnails: bool = True, with_plots: bool = True, viewers: int = VIEWERS
) -> Path:
    """Everything for one results folder (without the plots section unless `with_plots`), with the
    index of runs and the viewers of up to `viewers` of them; returns the Markdown file."""
    records = load_records(folder)
    frame = records_frame(records)
    rows = aggregate(records)
    pairs = within(frame)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "aggregates.csv", rows.to_csv(index=False))
    images = _plots(frame, rows, out) if with_plots else {}
    scatters = _scatters(pairs, out)
    thumbs = _thumbnails(folder, records, out) if thumbnails else {}
    lines = [f"# tampbench report: {folder.name}", "", f"Results folder: `{folder}`", ""]
    lines += _provenance(folder)
    unexplained = [r for r in records if r.outcome is Outcome.UNEXPLAINED]
    if unexplained:
        lines += ["## Unexplained outcomes", ""]
        lines += [f"- `{r.run_id}`: {r.reason}" for r in unexplained]
        lines.append("")
    lines += ["## Outcomes", ""]
    lines += table(["outcome", "runs"], [[k, str(v)] for k, v in outcome_counts(records).items()])
    lines += [
        "",
        "## Per problem, variant, size and combination",
        "",
        "Times (wall clock, task planning, motion planning) are medians over the instances that "
        "*every* combination (approach, task planner, motion planner) of the same problem, variant "
        "and size solved (`compared` of them); the other columns are over each combination's own "
        "solved runs; peak MB is the largest run's.",
        "",
    ]
    lines += summary_table(rows)
    index, viewable = write_run_index(folder, records, out, viewers)
    lines += [
        "",
        f"Every run, with its 3D viewer (`tampbench view`; {viewable} of {len(records)} written): "
        f"[{index.name}]({index.name}).",
    ]
    if pairs:
        lines += ["", "## Paired comparisons (instance by instance)", ""]
        lines += paired_lines(pairs)
        write_atomic(out / "paired.csv", _paired_csv(pairs))
        lines += [f"![{name}]({path.name})" for name, path in scatters.items()]
    if images:
        lines += ["", "## Plots", "", "Every plot is also written as SVG beside its PNG.", ""]
        lines += [f"![{name}]({path.name})" for name, path in images.items()]
    if thumbs:
        lines += ["", "## Instances", ""]
        lines += [f"![{problem}]({path.name})" for problem, path in thumbs.items()]
    markdown = "\n".join(lines) + "\n"
    write_atomic(out / "report.md", markdown)
    write_atomic(out / "report.html", _html(markdown, folder.name))
    return out / "report.md"


def _plots(frame: pd.DataFrame, rows: pd.DataFrame, out: Path) -> dict[str, Path]:
    """The report's plots, by their names in the report."""
    return {
        "coverage": plots.coverage_plot(frame, out / "coverage.png"),
        "solved rate vs objects": plots.solved_rate_plot(rows, out / "solved_vs_objects.png"),
        "time vs objects": plots.time_vs_objects_plot(rows, out / "time_vs_objects.png"),
        "time breakdown": plots.time_breakdown_plot(frame, out / "time_breakdown.png"),
        "state updates vs objects": plots.updates_vs_objects_plot(frame, out / "updates_vs_objects.png"),
        "outcomes": plots.outcomes_plot(frame, out / "outcomes.png"),
    }


def write_comparison(first: Path, second: Path, out: Path) -> Path:
    """Folder A against folder B (e.g. two versions), each combination paired with itself."""
    frame_a, frame_b = records_frame(load_records(first)), records_frame(load_records(second))
    pairs = between(frame_a, frame_b)
    out.mkdir(parents=True, exist_ok=True)
    lines = [
        f"# tampbench comparison: {first.name} (A) vs {second.name} (B)",
        "",
        f"A: `{first}`  ",
        f"B: `{second}`",
        "",
        "Each combination of each problem, variant and size in A is paired with the same in B, "
        "instance by instance.",
        "",
    ]
    if pairs:
        lines += paired_lines(pairs)
        write_atomic(out / "paired.csv", _paired_csv(pairs))
        lines += [f"![{name}]({path.name})" for name, path in _scatters(pairs, out).items()]
    else:
        lines.append("The two folders have no problem, variant, size and combination in common.")
    markdown = "\n".join(lines) + "\n"
    write_atomic(out / "comparison.md", markdown)
    write_atomic(out / "comparison.html", _html(markdown, "comparison"))
    return out / "comparison.md"


def _scatters(pairs: Sequence[Paired], out: Path) -> dict[str, Path]:
    """One scatter plot per (A, B), over every group they were compared on."""
    by_pair: dict[tuple[str, str], list[Paired]] = {}
    for pair in pairs:
        by_pair.setdefault((pair.a, pair.b), []).append(pair)
    images = {}
    for number, ((a, b), group) in enumerate(sorted(by_pair.items()), start=1):
        images[f"{a} vs {b}"] = plots.scatter_plot(group, out / f"scatter-{number}.png")
    return images


def _paired_csv(pairs: Sequence[Paired]) -> str:
    tables = [p.table.assign(group=p.group, a=p.a, b=p.b) for p in pairs]
    return pd.concat(tables, ignore_index=True).to_csv(index=False)


def _provenance(folder: Path) -> list[str]:
    path = folder / "config.json"
    if not path.is_file():
        return []
    data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    packages = data.get("packages", {})
    versions = ", ".join(
        f"{k} {v}"
        for k, v in packages.items()
        if k in ("tampbench", "pybullet", "ompl", "up-fast-downward", "lapkt")
    )
    return [f"Git commit `{data.get('git_commit', 'unknown')}`; {versions}.", ""]


def _thumbnails(folder: Path, records: Sequence[RunRecord], out: Path) -> dict[str, Path]:
    """One picture of an instance per problem (the first run's)."""
    from tampbench.report.render import render_instance
    from tampbench.view.run_folder import read_request

    pictures: dict[str, Path] = {}
    for record in records:
        label = f"{record.problem} {record.variant}".strip()
        if label in pictures:
            continue
        run_folder = folder / "runs" / record.run_id
        if not (run_folder / "request.json").is_file():
            continue
        domain, instance = read_request(run_folder)
        safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in label)
        pictures[label] = render_instance(
            domain, instance, out / f"instance-{safe}.png", width=400, height=300
        )
    return pictures


def _html(markdown_text: str, title: str) -> str:
    """A self-contained HTML page of the report's Markdown (the `markdown` package, with tables)."""
    import markdown

    body = markdown.markdown(markdown_text, extensions=["tables"])
    # a wide table scrolls inside its own box rather than pushing the page past the window's edge
    body = body.replace("<table>", "<div class='scroll'><table>").replace("</table>", "</table></div>")
    style = (
        "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;line-height:1.4;"
        "color:#222}h1{font-size:1.6em}h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ddd}"
        ".scroll{overflow-x:auto;max-width:100%;margin:0.5em 0}table{border-collapse:collapse;"
        "font-size:12px}td,th{border:1px solid #ccc;padding:3px 6px;white-space:nowrap}"
        "th{background:#f3f3f3}tr:nth-child(even) td{background:#fafafa}code{word-break:break-all}"
        "img{max-width:100%;height:auto;margin:6px 0;display:block}"
    )
    return (
        f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
        f"<style>{style}</style></head><body>{body}</body></html>\n"
    )
