"""The report: Markdown (and HTML) tables, an aggregates CSV, plots and instance thumbnails."""

from __future__ import annotations

import csv
import html
import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tampbench.errors import TampbenchError
from tampbench.report import plots
from tampbench.report.aggregate import Row, aggregate, instance_key, median, outcome_counts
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


SUMMARY_HEADERS = [
    "domain",
    "objects",
    "task planner",
    "motion planner",
    "runs",
    "solved",
    "solved (95% CI)",
    "compared",
    "time q1 / median / q3 (s)",
    "task s",
    "motion s",
    "state updates",
    "task calls",
    "motion calls",
    "plan length",
    "trajectory length",
    "plan cost",
]


def summary_cells(row: Row) -> list[str]:
    return [
        row.domain,
        str(row.n_objects),
        row.task_planner,
        row.motion_planner,
        str(row.runs),
        f"{row.solved}",
        f"{100 * row.solved_rate:.0f}% ({100 * row.ci_low:.0f}–{100 * row.ci_high:.0f})",
        str(row.common_instances),
        f"{fmt(row.time_q1)} / {fmt(row.time_median)} / {fmt(row.time_q3)}",
        fmt(row.task_time_median),
        fmt(row.motion_time_median),
        fmt(row.state_updates_median, 1),
        fmt(row.task_planner_calls_median, 1),
        fmt(row.motion_planner_calls_median, 1),
        fmt(row.plan_length_median, 1),
        fmt(row.trajectory_length_median),
        fmt(row.plan_cost_median),
    ]


def write_report(folder: Path, out: Path, thumbnails: bool = True) -> Path:
    """Everything for one results folder; returns the Markdown file."""
    records = load_records(folder)
    rows = aggregate(records)
    out.mkdir(parents=True, exist_ok=True)
    _write_aggregates(rows, out / "aggregates.csv")
    images = {
        "coverage": plots.coverage_plot(records, out / "coverage.png"),
        "time vs objects": plots.time_vs_objects_plot(rows, out / "time_vs_objects.png"),
        "time breakdown": plots.time_breakdown_plot(rows, out / "time_breakdown.png"),
        "state updates vs objects": plots.updates_vs_objects_plot(records, out / "updates_vs_objects.png"),
    }
    thumbs = _thumbnails(folder, records, out) if thumbnails else {}
    lines = [f"# tampbench report: {folder.name}", "", f"Results folder: `{folder}`", ""]
    lines += _provenance(folder)
    unexplained = [r for r in records if r.outcome == "unexplained"]
    if unexplained:
        lines += ["## Unexplained outcomes", ""]
        lines += [f"- `{r.run_id}`: {r.reason}" for r in unexplained]
        lines.append("")
    lines += ["## Outcomes", ""]
    lines += table(["outcome", "runs"], [[k, str(v)] for k, v in outcome_counts(records).items()])
    lines += [
        "",
        "## Per domain, size and planner combination",
        "",
        "Times (wall clock, task planning, motion planning) are medians over the instances that "
        "*every* planner combination of the same domain and size solved (`compared` of them); "
        "the other columns are over each combination's own solved runs.",
        "",
    ]
    lines += table(SUMMARY_HEADERS, [summary_cells(r) for r in rows])
    lines += ["", "## Plots", ""]
    lines += [f"![{name}]({path.name})" for name, path in images.items()]
    if thumbs:
        lines += ["", "## Instances", ""]
        lines += [f"![{problem}]({path.name})" for problem, path in thumbs.items()]
    markdown = "\n".join(lines) + "\n"
    write_atomic(out / "report.md", markdown)
    write_atomic(out / "report.html", _html(markdown, folder.name))
    return out / "report.md"


def write_comparison(first: Path, second: Path, out: Path) -> Path:
    """A comparative report of two results folders (e.g. two planner versions), per combination."""
    a, b = load_records(first), load_records(second)
    out.mkdir(parents=True, exist_ok=True)

    def by_combo(records: list[RunRecord]) -> dict[tuple[str, int, str, str], list[RunRecord]]:
        groups: dict[tuple[str, int, str, str], list[RunRecord]] = {}
        for r in records:
            groups.setdefault((r.domain, r.n_objects, r.task_planner, r.motion_planner), []).append(r)
        return groups

    groups_a, groups_b = by_combo(a), by_combo(b)
    rows = []
    for key in sorted(set(groups_a) | set(groups_b)):
        runs_a, runs_b = groups_a.get(key, []), groups_b.get(key, [])
        solved_a = {instance_key(r): r for r in runs_a if r.solved}
        solved_b = {instance_key(r): r for r in runs_b if r.solved}
        common = sorted(set(solved_a) & set(solved_b))
        time_a = median(solved_a[k].wall_time_s for k in common)
        time_b = median(solved_b[k].wall_time_s for k in common)
        ratio = time_b / time_a if common and time_a > 0 else math.nan
        rows.append(
            [
                key[0],
                str(key[1]),
                key[2],
                key[3],
                f"{len(solved_a)}/{len(runs_a)}",
                f"{len(solved_b)}/{len(runs_b)}",
                str(len(common)),
                fmt(time_a),
                fmt(time_b),
                fmt(ratio),
            ]
        )
    lines = [
        f"# tampbench comparison: {first.name} (A) vs {second.name} (B)",
        "",
        f"A: `{first}`  ",
        f"B: `{second}`",
        "",
        "Median times over the instances both solved; ratio = B / A (below 1: B is faster).",
        "",
    ]
    lines += table(
        [
            "domain",
            "objects",
            "task planner",
            "motion planner",
            "solved A",
            "solved B",
            "both",
            "median s A",
            "median s B",
            "ratio",
        ],
        rows,
    )
    markdown = "\n".join(lines) + "\n"
    write_atomic(out / "comparison.md", markdown)
    write_atomic(out / "comparison.html", _html(markdown, "comparison"))
    return out / "comparison.md"


def _write_aggregates(rows: Sequence[Row], path: Path) -> None:
    import io

    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=Row.columns())
    writer.writeheader()
    for row in rows:
        writer.writerow(row.__dict__)
    write_atomic(path, buffer.getvalue())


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
    from tampbench.domains.registry import make_domain
    from tampbench.report.render import render_instance

    pictures: dict[str, Path] = {}
    for record in records:
        label = f"{record.problem} {record.variant}".strip()
        if label in pictures:
            continue
        request = folder / "runs" / record.run_id / "request.json"
        if not request.is_file():
            continue
        data = json.loads(request.read_text(encoding="utf-8"))
        domain = make_domain(data["domain"])
        instance = domain.instance_from_dict(data["instance"])
        safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in label)
        pictures[label] = render_instance(
            domain, instance, out / f"instance-{safe}.png", width=400, height=300
        )
    return pictures


def _html(markdown: str, title: str) -> str:
    """A self-contained HTML page of the (simple) Markdown this module writes."""
    body: list[str] = []
    in_table = False
    for line in markdown.splitlines():
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            if all(set(c) <= {"-", " "} for c in cells):
                continue
            if not in_table:
                body.append("<table>")
                in_table = True
                body.append("<tr>" + "".join(f"<th>{html.escape(c)}</th>" for c in cells) + "</tr>")
            else:
                body.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
            continue
        if in_table:
            body.append("</table>")
            in_table = False
        if line.startswith("# "):
            body.append(f"<h1>{html.escape(line[2:])}</h1>")
        elif line.startswith("## "):
            body.append(f"<h2>{html.escape(line[3:])}</h2>")
        elif line.startswith("!["):
            alt, _, rest = line[2:].partition("](")
            body.append(f'<img alt="{html.escape(alt)}" src="{html.escape(rest.rstrip(")"))}">')
        elif line.startswith("- "):
            body.append(f"<li>{html.escape(line[2:])}</li>")
        elif line.strip():
            body.append(f"<p>{html.escape(line)}</p>")
    if in_table:
        body.append("</table>")
    style = (
        "body{font-family:sans-serif;max-width:1200px;margin:2em auto}table{border-collapse:collapse;"
        "font-size:12px}td,th{border:1px solid #ccc;padding:3px 6px}img{max-width:600px;margin:4px}"
    )
    return (
        f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
        f"<style>{style}</style></head><body>{''.join(body)}</body></html>\n"
    )
