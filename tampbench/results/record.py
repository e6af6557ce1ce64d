"""One run's result row: typed metrics (never strings for numbers), with invariants checked."""

from __future__ import annotations

import math
from dataclasses import MISSING, asdict, dataclass, fields
from typing import Any

from tampbench.outcomes import Outcome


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
    outcome: str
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
    # domain columns: empty (None) where the domain has no such notion or the run found no plan
    pull_distance_m: float | None = None  # drawer: how far the solution pulls the drawer
    outer_moved: bool | None = None  # drawer: whether the solution moves the outer object
    plan_cost: int | None = None  # dinner layout: the task plan's cost (action costs of the model)
    used_tray: bool | None = None  # dinner layout: whether the plan carries pieces on the tray
    handoffs: int | None = None  # dinner layout: how many times a piece passes from hand to hand
    objects_moved: int | None = None  # cluttered table: distinct objects other than the target picked

    def __post_init__(self) -> None:
        valid_outcomes = {o.value for o in Outcome}
        if self.outcome not in valid_outcomes:
            raise ValueError(f"unknown outcome `{self.outcome}`")
        if self.solved != (self.outcome == Outcome.SOLVED.value):
            raise ValueError("`solved` is true exactly for the outcome `solved`")
        if self.solved and self.plan_length <= 0:
            raise ValueError("a solved run has a plan")
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and (math.isnan(value) or value < 0):
                raise ValueError(f"{f.name} must be a non-negative number, got {value}")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @staticmethod
    def columns() -> list[str]:
        return [f.name for f in fields(RunRecord)]

    @staticmethod
    def domain_columns() -> list[str]:
        """The optional columns, empty where a run has no such value (most are a domain's own)."""
        return [f.name for f in fields(RunRecord) if f.default is None]

    @staticmethod
    def from_dict(data: dict[str, Any]) -> RunRecord:
        kwargs = {}
        for f in fields(RunRecord):
            if f.name not in data and f.default is not MISSING:
                continue
            value = data[f.name]
            kind = f.type if isinstance(f.type, str) else f.type.__name__
            if kind.endswith(" | None"):
                if value is None or value == "":
                    kwargs[f.name] = None
                    continue
                kind = kind.removesuffix(" | None")
            if kind == "int":
                value = int(value)
            elif kind == "float":
                value = float(value)
            elif kind == "bool":
                value = value if isinstance(value, bool) else str(value).lower() == "true"
            kwargs[f.name] = value
        return RunRecord(**kwargs)
