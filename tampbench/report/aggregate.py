"""Aggregates of run records per (domain, size, task planner, motion planner).

Times are compared only over the instances that every combination of the same (domain, size)
solved, so that a planner is not rewarded for giving up early on hard instances.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from tampbench.results.record import RunRecord

Combo = tuple[str, str]  # (task planner, motion planner)
Group = tuple[str, int]  # (domain, number of objects)


def instance_key(record: RunRecord) -> tuple[str, str, int, int]:
    return (record.problem, record.variant, record.instance_seed, record.planner_seed)


def wilson_interval(successes: int, total: int, z: float = 1.96) -> tuple[float, float]:
    """95% Wilson score interval of a proportion."""
    if total == 0:
        return (0.0, 0.0)
    p = successes / total
    denominator = 1 + z * z / total
    centre = (p + z * z / (2 * total)) / denominator
    half = z * math.sqrt(p * (1 - p) / total + z * z / (4 * total * total)) / denominator
    return (max(0.0, centre - half), min(1.0, centre + half))


def quartiles(values: Sequence[float]) -> tuple[float, float, float]:
    if not values:
        return (math.nan, math.nan, math.nan)
    if len(values) == 1:
        return (values[0], values[0], values[0])
    q1, q2, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return (q1, q2, q3)


def median(values: Iterable[float]) -> float:
    values = list(values)
    return statistics.median(values) if values else math.nan


@dataclass(frozen=True)
class Row:
    domain: str
    n_objects: int
    task_planner: str
    motion_planner: str
    runs: int
    solved: int
    solved_rate: float
    ci_low: float
    ci_high: float
    common_instances: int
    time_q1: float
    time_median: float
    time_q3: float
    task_time_median: float
    motion_time_median: float
    state_updates_median: float
    task_planner_calls_median: float
    motion_planner_calls_median: float
    plan_length_median: float
    trajectory_length_median: float
    plan_cost_median: float

    @staticmethod
    def columns() -> list[str]:
        return list(Row.__dataclass_fields__)


def aggregate(records: Sequence[RunRecord]) -> list[Row]:
    groups: dict[Group, dict[Combo, list[RunRecord]]] = {}
    for record in records:
        group = groups.setdefault((record.domain, record.n_objects), {})
        group.setdefault((record.task_planner, record.motion_planner), []).append(record)
    rows: list[Row] = []
    for (domain, size), combos in sorted(groups.items()):
        solved_sets = [{instance_key(r) for r in runs if r.solved} for runs in combos.values()]
        common = set.intersection(*solved_sets) if solved_sets else set()
        for (task_planner, motion_planner), runs in sorted(combos.items()):
            solved = [r for r in runs if r.solved]
            compared = [r for r in solved if instance_key(r) in common]
            low, high = wilson_interval(len(solved), len(runs))
            q1, q2, q3 = quartiles([r.wall_time_s for r in compared])
            costs = [float(r.plan_cost) for r in solved if r.plan_cost is not None]
            rows.append(
                Row(
                    domain=domain,
                    n_objects=size,
                    task_planner=task_planner,
                    motion_planner=motion_planner,
                    runs=len(runs),
                    solved=len(solved),
                    solved_rate=len(solved) / len(runs),
                    ci_low=low,
                    ci_high=high,
                    common_instances=len(compared),
                    time_q1=q1,
                    time_median=q2,
                    time_q3=q3,
                    task_time_median=median(r.task_plan_time_s for r in compared),
                    motion_time_median=median(r.motion_plan_time_s for r in compared),
                    state_updates_median=median(r.state_updates for r in solved),
                    task_planner_calls_median=median(r.task_planner_calls for r in solved),
                    motion_planner_calls_median=median(r.motion_planner_calls for r in solved),
                    plan_length_median=median(r.plan_length for r in solved),
                    trajectory_length_median=median(r.trajectory_length for r in solved),
                    plan_cost_median=median(costs),
                )
            )
    return rows


def outcome_counts(records: Sequence[RunRecord]) -> dict[str, int]:
    counts: dict[str, int] = {}
    for record in records:
        counts[record.outcome] = counts.get(record.outcome, 0) + 1
    return dict(sorted(counts.items(), key=lambda item: (item[0] != "unexplained", item[0])))
