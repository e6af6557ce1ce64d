"""Aggregates of run records, built with pandas.

Runs are grouped by the instances they ran on, (domain, problem, problem variant, number of objects),
and compared by *combination*, (approach, task planner, motion planner). Times are compared only
over the instances that every combination of the group solved, so that a combination is not
rewarded for giving up early on hard instances.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

import pandas as pd

from tampbench.results.record import RunRecord

GROUP = ["domain", "problem", "variant", "n_objects"]  # runs on the same instances
COMBO = ["approach", "task_planner", "motion_planner"]  # what is compared
INSTANCE = ["problem", "variant", "instance_seed", "planner_seed"]  # one instance, one seed
FAILURES = ["timeout", "memout", "crash"]  # counted per combination in the table
_PART = re.compile(r",(?=[A-Za-z_][\w.]*=)")  # variant "a=1,b=[1, 2]" -> "a=1", "b=[1, 2]"


def wilson_interval(successes: int, total: int, z: float = 1.96) -> tuple[float, float]:
    """95% Wilson score interval of a proportion."""
    if total == 0:
        return (0.0, 0.0)
    p = successes / total
    denominator = 1 + z * z / total
    centre = (p + z * z / (2 * total)) / denominator
    half = z * math.sqrt(p * (1 - p) / total + z * z / (4 * total * total)) / denominator
    return (max(0.0, centre - half), min(1.0, centre + half))


def records_frame(records: Sequence[RunRecord]) -> pd.DataFrame:
    """One row per run, with `combo` (a readable label of the combination) and `series` (the
    problem variant without the parameters that only set the number of objects, so that a plot
    over the number of objects draws one line per series and combination)."""
    frame = pd.DataFrame([r.to_dict() for r in records], columns=RunRecord.columns())
    frame["combo"] = (
        frame["approach"].astype(str)
        + ": "
        + frame["task_planner"].astype(str)
        + " + "
        + frame["motion_planner"].astype(str)
    )  # combo_label of each row, in one pass
    frame["series"] = _series_variants(frame)
    return frame


def combo_label(approach: str, task_planner: str, motion_planner: str) -> str:
    return f"{approach}: {task_planner} + {motion_planner}"


def variant_parts(variant: str) -> list[str]:
    """A variant's parameters as "key=value" texts ("" has none)."""
    return [p for p in _PART.split(variant) if p] if variant else []


def _series_variants(frame: pd.DataFrame) -> pd.Series:
    """Each run's variant with its size parameters removed: a parameter is a size parameter of its
    problem when its values map one to one onto numbers of objects."""
    parts = frame["variant"].map(variant_parts)
    size_keys: dict[str, set[str]] = {}
    for problem, rows in frame.groupby("problem"):
        sizes: dict[str, dict[str, set[int]]] = {}
        for run_parts, n in zip(parts[rows.index], rows["n_objects"], strict=True):
            for part in run_parts:
                key, _, value = part.partition("=")
                sizes.setdefault(key, {}).setdefault(value, set()).add(int(n))
        size_keys[str(problem)] = {
            key
            for key, by_value in sizes.items()
            if len(by_value) > 1
            and all(len(ns) == 1 for ns in by_value.values())
            and len({next(iter(ns)) for ns in by_value.values()}) == len(by_value)
        }
    return pd.Series(
        [
            ",".join(p for p in run_parts if p.partition("=")[0] not in size_keys[problem])
            for problem, run_parts in zip(frame["problem"], parts, strict=True)
        ],
        index=frame.index,
        dtype=object,
    )


def common_instances(group: pd.DataFrame) -> pd.Series:
    """True for the solved runs whose instance every combination of `group` solved."""
    solved = group[group["solved"]]
    combos = group["combo"].nunique()
    solved_by = solved.groupby(INSTANCE)["combo"].nunique()
    everyone = solved_by[solved_by == combos].index
    keys = pd.MultiIndex.from_frame(group[INSTANCE])
    return pd.Series(keys.isin(everyone), index=group.index) & group["solved"]


def aggregate(records: Sequence[RunRecord]) -> pd.DataFrame:
    """One row per (group, combination): runs, solved rate with its Wilson interval, time
    quartiles over the commonly solved instances, medians of the effort counters, failures."""
    frame = records_frame(records).sort_values(
        ["domain", "problem", "series", "n_objects", "variant", *COMBO], kind="stable"
    )
    rows = []
    for _, group in frame.groupby(GROUP, sort=False, dropna=False):
        common = common_instances(group)
        for _, runs in group.groupby(COMBO, sort=False):
            solved = runs[runs["solved"]]
            compared = runs[common[runs.index]]
            low, high = wilson_interval(len(solved), len(runs))
            times = compared["wall_time_s"]
            first = runs.iloc[0]
            rows.append(
                {
                    **{key: first[key] for key in [*GROUP, "series", *COMBO, "combo"]},
                    "runs": len(runs),
                    "solved": len(solved),
                    "solved_rate": len(solved) / len(runs),
                    "ci_low": low,
                    "ci_high": high,
                    "common_instances": len(compared),
                    "time_q1": times.quantile(0.25),
                    "time_median": times.median(),
                    "time_q3": times.quantile(0.75),
                    "task_time_median": compared["task_plan_time_s"].median(),
                    "motion_time_median": compared["motion_plan_time_s"].median(),
                    "state_updates_median": solved["state_updates"].median(),
                    "task_planner_calls_median": solved["task_planner_calls"].median(),
                    "motion_planner_calls_median": solved["motion_planner_calls"].median(),
                    "ik_calls_median": solved["ik_calls"].median(),
                    "collision_checks_median": solved["collision_checks"].median(),
                    "plan_length_median": solved["plan_length"].median(),
                    "trajectory_length_median": solved["trajectory_length"].median(),
                    "plan_cost_median": pd.to_numeric(solved["plan_cost"], errors="coerce").median(),
                    "first_plan_cost_median": pd.to_numeric(
                        solved["first_plan_cost"], errors="coerce"
                    ).median(),
                    "peak_rss_mb_max": runs["peak_rss_mb"].max(),
                    **{f"{name}s": int((runs["outcome"] == name).sum()) for name in FAILURES},
                }
            )
    return pd.DataFrame(rows)


def outcome_counts(records: Sequence[RunRecord]) -> dict[str, int]:
    counts: dict[str, int] = {}
    for record in records:
        counts[record.outcome] = counts.get(record.outcome, 0) + 1
    return dict(sorted(counts.items(), key=lambda item: (item[0] != "unexplained", item[0])))
