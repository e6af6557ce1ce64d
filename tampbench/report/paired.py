"""Instance-by-instance comparison of two combinations (or two results folders), with paired tests.

Runs are paired by instance (problem, variant, instance seed, planner seed). On the instances both
solved, the Wilcoxon signed-rank test asks whether one is faster; on solved/unsolved, the exact
McNemar test (a binomial test on the instances exactly one of the two solved) asks whether one
solves more. Both are two-sided; scipy computes them.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import pandas as pd

from tampbench.report.aggregate import INSTANCE

PER_INSTANCE = [*INSTANCE, "outcome_a", "time_a", "outcome_b", "time_b", "ratio"]


@dataclass(frozen=True)
class Paired:
    """A and B on the instances both ran: counts, medians and p-values, and the per-instance table."""

    group: str  # which instances (problem, variant, size), as a label
    a: str
    b: str
    instances: int
    solved_a: int
    solved_b: int
    both: int
    only_a: int
    only_b: int
    median_a: float  # wall time over the instances both solved
    median_b: float
    median_ratio: float  # median over those instances of time B / time A
    wilcoxon_p: float  # NaN when fewer than one instance has different times
    mcnemar_p: float
    table: pd.DataFrame  # PER_INSTANCE columns; unsolved runs are at their time limit


def mcnemar_exact(only_a: int, only_b: int) -> float:
    """Two-sided exact McNemar p-value from the discordant counts."""
    from scipy.stats import binomtest

    discordant = only_a + only_b
    if discordant == 0:
        return 1.0
    return float(binomtest(min(only_a, only_b), discordant, 0.5).pvalue)


def wilcoxon_p(times_a: pd.Series, times_b: pd.Series) -> float:
    """Two-sided Wilcoxon signed-rank p-value of paired times (NaN if every pair is tied)."""
    from scipy.stats import wilcoxon

    if len(times_a) == 0 or (times_a.to_numpy() == times_b.to_numpy()).all():
        return math.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns about small samples; the p-value says enough
        return float(wilcoxon(times_a.to_numpy(), times_b.to_numpy()).pvalue)


def compare(runs_a: pd.DataFrame, runs_b: pd.DataFrame, a: str, b: str, group: str) -> Paired:
    """Pair the runs of A and B by instance (runs of one side only are left out)."""
    columns = [*INSTANCE, "outcome", "solved", "wall_time_s", "time_limit_s"]
    merged = runs_a[columns].merge(runs_b[columns], on=INSTANCE, suffixes=("_a", "_b"))
    merged = merged.sort_values(INSTANCE, kind="stable").reset_index(drop=True)
    for side in ("a", "b"):  # an unsolved run counts as reaching its time limit
        merged[f"time_{side}"] = merged[f"wall_time_s_{side}"].where(
            merged[f"solved_{side}"], merged[f"time_limit_s_{side}"]
        )
    both = merged[merged["solved_a"] & merged["solved_b"]]
    merged["ratio"] = (merged["time_b"] / merged["time_a"]).where(
        merged["solved_a"] & merged["solved_b"] & (merged["time_a"] > 0)
    )
    only_a = int((merged["solved_a"] & ~merged["solved_b"]).sum())
    only_b = int((~merged["solved_a"] & merged["solved_b"]).sum())
    return Paired(
        group=group,
        a=a,
        b=b,
        instances=len(merged),
        solved_a=int(merged["solved_a"].sum()),
        solved_b=int(merged["solved_b"].sum()),
        both=len(both),
        only_a=only_a,
        only_b=only_b,
        median_a=float(both["time_a"].median()) if len(both) else math.nan,
        median_b=float(both["time_b"].median()) if len(both) else math.nan,
        median_ratio=float(merged["ratio"].median()) if merged["ratio"].notna().any() else math.nan,
        wilcoxon_p=wilcoxon_p(both["time_a"], both["time_b"]),
        mcnemar_p=mcnemar_exact(only_a, only_b),
        table=merged[PER_INSTANCE],
    )


def group_label(problem: str, variant: str, n_objects: int) -> str:
    return f"{problem} {variant} ({n_objects} objects)".replace("  ", " ")


def within(frame: pd.DataFrame) -> list[Paired]:
    """Every pair of combinations of every group of one results folder (groups with one
    combination compare nothing)."""
    pairs: list[Paired] = []
    for (problem, variant, size), group in frame.groupby(["problem", "variant", "n_objects"], sort=True):
        combos = sorted(group["combo"].unique())
        for i, a in enumerate(combos):
            for b in combos[i + 1 :]:
                pairs.append(
                    compare(
                        group[group["combo"] == a],
                        group[group["combo"] == b],
                        a,
                        b,
                        group_label(str(problem), str(variant), int(size)),
                    )
                )
    return pairs


def between(first: pd.DataFrame, second: pd.DataFrame) -> list[Paired]:
    """Each combination of each group in folder A against the same combination in folder B."""
    pairs: list[Paired] = []
    keys = ["problem", "variant", "n_objects", "combo"]
    b_groups = {key: rows for key, rows in second.groupby(keys, sort=True)}
    for key, rows in first.groupby(keys, sort=True):
        if key in b_groups:
            problem, variant, size, combo = key
            label = group_label(str(problem), str(variant), int(size))
            pairs.append(compare(rows, b_groups[key], f"A {combo}", f"B {combo}", label))
    return pairs
