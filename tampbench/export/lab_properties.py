"""A Downward Lab `properties` file of a results folder (`tampbench export --format lab`).

Lab's reports (`downward.reports.absolute.AbsoluteReport`, `ScatterPlotReport`, ...) read an
evaluation directory holding one JSON file, `properties`: run key -> attributes, where every run has
`algorithm`, `domain` and `problem`. tampbench maps a combination (approach, task planner, motion
planner) to Lab's algorithm, a problem and its variant to Lab's domain, and an instance (instance
seed, planner seed) to Lab's problem, so Lab compares combinations instance by instance.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tampbench.results.record import RunRecord
from tampbench.results.store import write_atomic

LAB_ERRORS = {"solved": "success", "memout": "out-of-memory"}  # the rest keep tampbench's name
COUNTERS = (
    "n_objects",
    "state_updates",
    "task_planner_calls",
    "motion_planner_calls",
    "resets",
    "ik_calls",
    "collision_checks",
    "max_plan_length",
)
SOLVED_ONLY = {  # Lab attribute -> record field, set for solved runs only (as Lab's planners do)
    "total_time": "wall_time_s",
    "task_plan_time": "task_plan_time_s",
    "motion_plan_time": "motion_plan_time_s",
    "ik_time": "ik_time_s",
    "plan_length": "plan_length",
    "trajectory_length": "trajectory_length",
}


def lab_algorithm(record: RunRecord) -> str:
    return f"{record.approach}:{record.task_planner}:{record.motion_planner}"


def lab_run(record: RunRecord) -> dict[str, Any]:
    """One run as Lab's attributes."""
    algorithm = lab_algorithm(record)
    domain = record.problem + (f":{record.variant}" if record.variant else "")
    problem = f"s{record.instance_seed}-p{record.planner_seed}"
    run: dict[str, Any] = {
        "id": [algorithm, domain, problem],
        "algorithm": algorithm,
        "domain": domain,
        "problem": problem,
        "run_id": record.run_id,
        "coverage": int(record.solved),
        "error": LAB_ERRORS.get(record.outcome.value, record.outcome.value),
        "unexplained_errors": [record.reason or "unexplained"] if not record.outcome.explained else [],
        "memory": int(record.peak_rss_mb * 1024),  # KiB, as Lab's memory attribute
        "wall_time_limit": record.time_limit_s,
        **{name: getattr(record, name) for name in COUNTERS},
    }
    if record.solved:
        run.update({attribute: getattr(record, field) for attribute, field in SOLVED_ONLY.items()})
        run["cost"] = record.plan_cost if record.plan_cost is not None else record.plan_length
    return run


def lab_properties(records: Sequence[RunRecord]) -> dict[str, dict[str, Any]]:
    return {"-".join(run["id"]): run for run in map(lab_run, records)}


def write_lab_properties(records: Sequence[RunRecord], out: Path) -> Path:
    """Write `out/properties`; returns its path."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / "properties"
    write_atomic(path, json.dumps(lab_properties(records), indent=2, sort_keys=True) + "\n")
    return path
