"""The report's index of runs (`runs.html`): one row per run, each leading to its viewer.

Viewers (`tampbench view` pages, 1-2 MB and 0.5-1.1 s each on 20-object tables) are written in
bulk for at most `viewers` runs: the unsolved ones first (what a user opens a viewer for), then the
solved runs that replanned most. Every other row names the command that writes its page where the
link points, so a report of 10^4 runs costs the same few viewers, and the rest are made on demand."""

from __future__ import annotations

import html
import shlex
from collections.abc import Sequence
from pathlib import Path

from tampbench.errors import TampbenchError
from tampbench.results.record import RunRecord
from tampbench.results.store import write_atomic

VIEWERS = 10  # the report's default: ten pages, 5-10 s (docs/benchmarks.md, the harness at 10^5 runs)
# rows of the index at most (about 300 bytes each: a page a browser opens at once); beyond them the
# unsolved runs come first and runs.csv holds every run
INDEX_ROWS = 5000
COLUMNS = ("run", "problem", "variant", "objects", "combination", "seeds", "outcome", "time s", "updates")


def chosen_for_viewers(records: Sequence[RunRecord], limit: int) -> list[RunRecord]:
    """The runs whose viewers the report writes: unsolved first, then the most state updates."""
    ranked = sorted(records, key=lambda r: (r.solved, -r.state_updates, r.run_id))
    return ranked[: max(0, limit)]


def write_viewers(folder: Path, records: Sequence[RunRecord], out: Path) -> tuple[dict[str, Path], str]:
    """The viewer pages of `records` in `out/views/`; and why none were written, if none could be."""
    try:
        from tampbench.view.page import meshcat_client, write_page
        from tampbench.view.run_view import view_data

        meshcat_client()
    except TampbenchError as error:
        return {}, str(error)
    written: dict[str, Path] = {}
    for record in records:
        try:
            data = view_data(folder / "runs" / record.run_id)
        except TampbenchError:
            continue  # a folder without its request (an older layout): the row says the command
        written[record.run_id] = write_page(data, out / "views" / f"{record.run_id}.html")
    return written, ""


def write_run_index(
    folder: Path, records: Sequence[RunRecord], out: Path, viewers: int = VIEWERS
) -> tuple[Path, int]:
    """`out/runs.html`, with the viewers of up to `viewers` runs written; returns the page and how
    many viewers it links that exist."""
    written, why_not = write_viewers(folder, chosen_for_viewers(records, viewers), out)
    existing = {p.stem for p in (out / "views").glob("*.html")} if (out / "views").is_dir() else set()
    listed = sorted(records, key=lambda r: (r.problem, r.variant, r.n_objects, r.run_id))
    if len(listed) > INDEX_ROWS:
        listed = sorted(listed, key=lambda r: r.solved)[:INDEX_ROWS]  # stable: unsolved first
    rows = []
    for r in listed:
        target = f"views/{r.run_id}.html"
        if r.run_id in existing:  # written now, or by `tampbench view` before
            viewer = f"<a href='{html.escape(target)}'>view</a>"
        else:
            run_folder, page = shlex.quote(str(folder / "runs" / r.run_id)), shlex.quote(str(out / target))
            command = f"tampbench view {run_folder} --out {page}"
            viewer = f"<code>{html.escape(command)}</code>"
        cells = (
            html.escape(r.run_id),
            html.escape(r.problem),
            html.escape(r.variant),
            str(r.n_objects),
            html.escape(f"{r.approach} / {r.task_planner} / {r.motion_planner}"),
            f"{r.instance_seed} / {r.planner_seed}",
            html.escape(r.outcome.value),
            f"{r.wall_time_s:.2f}",
            str(r.state_updates),
        )
        rows.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + f"<td>{viewer}</td></tr>")
    note = (
        f"Viewers written for {len(written)} runs (unsolved first, then the most state updates; "
        f"<code>tampbench report --viewers N</code> for more); the other rows say the command."
        if not why_not
        else f"No viewers written: {html.escape(why_not)}."
    )
    shown = (
        f" (the first {len(listed):,} here, unsolved first; every run is in runs.csv)"
        if len(listed) < len(records)
        else ""
    )
    head = "".join(f"<th>{c}</th>" for c in (*COLUMNS, "viewer"))
    page = (
        "<!doctype html><html><head><meta charset='utf-8'>"
        f"<title>runs of {html.escape(folder.name)}</title><style>{STYLE}</style></head><body>"
        f"<h1>Runs of {html.escape(folder.name)}</h1><p>{len(records)} runs{shown}. {note} "
        "<a href='report.html'>Back to the report</a>.</p>"
        f"<div class='scroll'><table><thead><tr>{head}</tr></thead>"
        f"<tbody>{''.join(rows)}</tbody></table></div>"
        "</body></html>\n"
    )
    path = out / "runs.html"
    write_atomic(path, page)
    return path, len(existing)


STYLE = (
    "body{font-family:sans-serif;margin:1.5em;color:#222}.scroll{overflow-x:auto;max-width:100%}"
    "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:3px 6px;"
    "white-space:nowrap}th{background:#f3f3f3;position:sticky;top:0}tr:nth-child(even) td"
    "{background:#fafafa}code{font-size:11px}"
)
