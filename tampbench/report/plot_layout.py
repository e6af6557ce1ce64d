"""Which plot fits the data: what the report's "vs." plots put on their x axis, and their series.

A series is a problem, its variant (less the parameter on the x axis) and a combination (approach,
task planner, motion planner). The x axis is the number of objects when some series has more than
one; else a numeric problem parameter that the sweep varies within a series (`parameters:` in a
sweep file, e.g. `objects.min_spacing=0.09`); else there is nothing to draw lines over, and the
plot is bars, one per problem, variant and combination.
"""

from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from tampbench.report.aggregate import variant_parts

LABEL_PARTS = ("problem", "series", "combo")


@dataclass(frozen=True)
class Layout:
    """`kind` "lines" (x: the column `x` of `points`, named `x_name`) or "bars" (one per row);
    `points`: the rows with `x` and `label` columns added."""

    kind: str
    x_name: str
    points: pd.DataFrame


def variant_parameters(variant: str) -> dict[str, str]:
    """A variant's parameters by key."""
    return dict(part.partition("=")[::2] for part in variant_parts(variant))


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def labels(frame: pd.DataFrame, parts: tuple[str, ...] = LABEL_PARTS) -> pd.Series:
    """A legend label per row from the parts that differ between rows (the combination when none
    does); each distinct combination of parts is joined once."""
    varying = [p for p in parts if frame[p].nunique() > 1] or ["combo"]
    text = frame[varying].astype(str)
    joined = {
        key: " · ".join(v for v in key if v)
        for key in text.drop_duplicates().itertuples(index=False, name=None)
    }
    return pd.Series([joined[key] for key in text.itertuples(index=False, name=None)], index=frame.index)


def layout(rows: pd.DataFrame) -> Layout:
    """How to draw `rows` (aggregate rows, or runs: `problem`, `series`, `variant`, `n_objects`,
    `combo`)."""
    if rows.empty:
        return Layout("lines", "objects", rows.assign(x=[], label=[]))
    by_series = rows.groupby(list(LABEL_PARTS), dropna=False)["n_objects"].nunique()
    if (by_series > 1).any():
        return Layout("lines", "objects", rows.assign(x=rows["n_objects"], label=labels(rows)))
    parameter = _swept_parameter(rows)
    if parameter is not None:
        values = rows["variant"].map(lambda v: _number(variant_parameters(v).get(parameter, "")))
        rest = rows["variant"].map(
            lambda v: ",".join(f"{k}={x}" for k, x in variant_parameters(v).items() if k != parameter)
        )
        with_rest = rows.assign(series=rest)
        return Layout("lines", parameter, with_rest.assign(x=values, label=labels(with_rest)))
    bars = rows.assign(series=rows["variant"])
    return Layout("bars", "", bars.assign(x=range(len(rows)), label=labels(bars)))


def _swept_parameter(rows: pd.DataFrame) -> str | None:
    """A parameter of the variants with numbers for values that takes two or more of them within
    one problem and combination (the first such, by name)."""
    parts = rows["variant"].map(variant_parameters)
    keys = sorted({k for p in parts for k in p})
    for key in keys:
        values = parts.map(lambda p, key=key: _number(p.get(key, "")))
        if values.isna().any():
            continue
        spread = rows.assign(value=values).groupby(["problem", "combo"])["value"].nunique()
        if (spread > 1).any():
            return key
    return None
