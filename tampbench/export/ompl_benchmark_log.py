"""OMPL benchmark log files of a results folder's motion-planning queries (`--format ompl`).

Every run records its motion-planning queries (`runs/<id>/motion_queries.json`). This writes one
log per motion planner in the format of `ompl::tools::Benchmark`, one "run" per query, which the
`ompl_benchmark_statistics.py` script of the `ompl` wheel turns into the SQLite database that
Planner Arena (plannerarena.org) plots. Per query: time, solved, status, path length and states;
and where it came from: the space (arm joints or the base's SE(2)), its dimension and time limit,
and the tampbench run, approach, task planner, problem and number of objects.
"""

from __future__ import annotations

import json
import platform
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tampbench.motion.query import MotionStatus
from tampbench.results.record import RunRecord
from tampbench.results.store import write_atomic

STATUS = [s.value for s in MotionStatus]  # the `status` enum, in this order
PROPERTIES = [  # (name, SQL type, value of (query, record))
    ("time", "REAL", lambda q, r: q["time_s"]),
    ("solved", "BOOLEAN", lambda q, r: int(q["solved"])),
    ("status", "ENUM", lambda q, r: STATUS.index(q["status"])),
    ("length", "REAL", lambda q, r: "nan" if q["path_length"] is None else q["path_length"]),
    ("states", "INTEGER", lambda q, r: q["states"]),
    ("iterations", "INTEGER", lambda q, r: q.get("iterations", 0)),
    ("stopped_by_time", "BOOLEAN", lambda q, r: int(q.get("stopped_by_time", False))),
    ("space", "VARCHAR(16)", lambda q, r: q["space"]),
    ("dimension", "INTEGER", lambda q, r: q["dimension"]),
    ("time_limit", "REAL", lambda q, r: q["time_limit_s"]),
    ("tampbench_run", "VARCHAR(256)", lambda q, r: r.run_id),
    ("approach", "VARCHAR(64)", lambda q, r: r.approach),
    ("task_planner", "VARCHAR(64)", lambda q, r: r.task_planner),
    ("problem", "VARCHAR(128)", lambda q, r: r.problem),
    ("objects", "INTEGER", lambda q, r: r.n_objects),
]


def queries_of(folder: Path, record: RunRecord) -> list[dict[str, Any]] | None:
    path = folder / "runs" / record.run_id / "motion_queries.json"
    if not path.is_file():
        return None
    return list(json.loads(path.read_text(encoding="utf-8"))["queries"])


def benchmark_log(
    folder: Path, motion_planner: str, runs: Sequence[tuple[RunRecord, list[dict[str, Any]]]]
) -> str:
    """The log text of one motion planner's queries over `runs`."""
    from tampbench.motion.ompl_planner import ompl_version
    from tampbench.motion.registry import MOTION_PLANNERS

    entry = MOTION_PLANNERS.entry(motion_planner)
    planner_class = entry.kwargs.get("planner", motion_planner)
    rows = [(query, record) for record, queries in runs for query in queries]
    limit = max((q["time_limit_s"] for q, _ in rows), default=0.0)
    memory = max((r.peak_rss_mb for r, _ in runs), default=0.0)
    version = ompl_version().removeprefix("ompl ")
    lines = [
        f"OMPL version {version}",
        f"Experiment tampbench-{folder.name}-{motion_planner}",
        f"Running on {platform.node() or 'unknown'}",
        f"Starting at {time.strftime('%Y-%m-%d %H:%M:%S')}",
        "<<<|",
        f"tampbench results {folder.resolve()}: the motion-planning queries of {len(runs)} runs",
        "|>>>",
        "<<<|",
        f"{platform.machine()} {platform.processor()}".strip(),
        "|>>>",
        "0 is the random seed",
        f"{limit} seconds per run",
        f"{memory:.0f} MB per run",
        f"{len(rows)} runs per planner",
        f"{sum(q['time_s'] for q, _ in rows)} seconds spent to collect the data",
        "1 enum type",
        "|".join(["status", *STATUS]),
        "1 planners",
        f"geometric_{planner_class}",
        "2 common properties",
        "simplify BOOLEAN = 1",
        f"tampbench_name VARCHAR(64) = {motion_planner}",
        f"{len(PROPERTIES)} properties for each run",
        *(f"{name} {kind}" for name, kind, _ in PROPERTIES),
        f"{len(rows)} runs",
        *("".join(f"{value(q, r)}; " for _, _, value in PROPERTIES) for q, r in rows),
        ".",
    ]
    return "\n".join(lines) + "\n"


def write_ompl_logs(folder: Path, records: Sequence[RunRecord], out: Path) -> tuple[list[Path], int]:
    """One `<motion planner>.log` per motion planner in `out`; returns the files and how many runs
    had no recorded queries (results of a tampbench before the recording)."""
    by_planner: dict[str, list[tuple[RunRecord, list[dict[str, Any]]]]] = {}
    missing = 0
    for record in records:
        queries = queries_of(folder, record)
        if queries is None:
            missing += 1
            continue
        by_planner.setdefault(record.motion_planner, []).append((record, queries))
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for planner, runs in sorted(by_planner.items()):
        path = out / f"{planner}.log"
        write_atomic(path, benchmark_log(folder, planner, runs))
        paths.append(path)
    return paths, missing
