"""One run's result row: typed metrics (never strings for numbers), with invariants checked."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import MISSING, Field, dataclass, field, fields
from functools import lru_cache
from typing import Any

from tampbench.contract.columns import ResultColumn, parse_value
from tampbench.contract.registry import result_columns
from tampbench.outcomes import Outcome

KIND_NAMES = {"int": int, "float": float, "bool": bool}  # the record's own typed fields, by annotation


@dataclass(frozen=True)
class RunRecord:
    run_id: str
    problem: str
    domain: str
    instance_seed: int
    planner_seed: int
    task_planner: str
    motion_planner: str
    n_objects: int
    outcome: Outcome  # given as an Outcome or its name; stored as its name
    solved: bool
    reason: str
    wall_time_s: float
    task_plan_time_s: float
    motion_plan_time_s: float
    task_planner_calls: int
    state_updates: int
    resets: int
    motion_planner_calls: int
    ik_calls: int
    collision_checks: int
    plan_length: int
    trajectory_length: float
    validation_states: int
    peak_rss_mb: float
    planner_peak_rss_mb: float
    time_limit_s: float
    variant: str = ""  # the sweep's problem parameters, e.g. "objects.count=10"
    approach: str = "interface-layer"  # the TAMP approach (`tampbench list`)
    process_wall_s: float = 0.0  # the run's whole process: start-up, run, validation, files
    max_plan_length: int = 0  # the longest task plan the run tried to refine
    ik_time_s: float = 0.0  # inside inverse kinematics (part of wall_time_s)
    validation_time_s: float = 0.0  # re-checking the solution (after wall_time_s, inside process_wall_s)
    motion_time_stops: int = 0  # motion-planner calls ended by the time backstop, not their iterations
    first_plan_cost: int | None = None  # the first task plan's cost (None: no first plan)
    # the columns the run's domain adds (its `result_columns`), by name; absent ones are empty
    domain_values: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.outcome, Outcome):
            if self.outcome not in {o.value for o in Outcome}:
                raise ValueError(f"unknown outcome `{self.outcome}`")
            object.__setattr__(self, "outcome", Outcome(self.outcome))
        if self.solved != (self.outcome is Outcome.SOLVED):
            raise ValueError("`solved` is true exactly for the outcome `solved`")
        if self.solved and self.plan_length <= 0:
            raise ValueError("a solved run has a plan")
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and (math.isnan(value) or value < 0):
                raise ValueError(f"{f.name} must be a non-negative number, got {value}")
        known = _domain_columns()
        for name, value in self.domain_values.items():
            if name not in known:
                raise ValueError(f"`{name}` is no domain's result column (known: {', '.join(known)})")
            problem = known[name].check(value)
            if problem:
                raise ValueError(problem)

    def __getattr__(self, name: str) -> Any:
        """A domain's result column as an attribute: None where the run has none."""
        if not name.startswith("_") and name in _domain_columns():
            return self.__dict__.get("domain_values", {}).get(name)
        raise AttributeError(f"{type(self).__name__} has no attribute `{name}`")

    def to_dict(self) -> dict[str, Any]:
        """The row: every column of `columns()`, domain columns flat (None where empty)."""
        row = {f.name: getattr(self, f.name) for f in _base_fields()}
        row["outcome"] = self.outcome.value
        row.update({c.name: self.domain_values.get(c.name) for c in result_columns()})
        return row

    @staticmethod
    def columns() -> list[str]:
        return [f.name for f in _base_fields()] + [c.name for c in result_columns()]

    @staticmethod
    def optional_columns() -> list[str]:
        """The columns that are empty where a run has no such value: the record's own that default
        to None (`first_plan_cost`) and the domains' result columns."""
        return [f.name for f in _base_fields() if f.default is None] + [c.name for c in result_columns()]

    @staticmethod
    def from_dict(data: Mapping[str, Any]) -> RunRecord:
        kwargs: dict[str, Any] = {}
        for f in _base_fields():
            if f.name not in data and f.default is not MISSING:
                continue
            value = data[f.name]
            kind = f.type if isinstance(f.type, str) else f.type.__name__
            if kind.endswith(" | None"):
                if value is None or value == "":
                    kwargs[f.name] = None
                    continue
                kind = kind.removesuffix(" | None")
            if kind in KIND_NAMES:
                value = parse_value(KIND_NAMES[kind], value)
            kwargs[f.name] = value
        values = {c.name: c.parse(data.get(c.name)) for c in result_columns()}
        return RunRecord(**kwargs, domain_values={k: v for k, v in values.items() if v is not None})


@lru_cache(maxsize=1)
def _domain_columns() -> dict[str, ResultColumn]:
    """The domains' result columns by name (`domains.registry.result_columns`)."""
    return {c.name: c for c in result_columns()}


def _base_fields() -> list[Field[Any]]:
    """The record's own fields, without the domain values' mapping."""
    return [f for f in fields(RunRecord) if f.name != "domain_values"]
