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

OUTCOME_NAMES = frozenset(o.value for o in Outcome)
KIND_NAMES = {"int": int, "float": float, "bool": bool}  # the record's own typed fields, by annotation

# where a column's value comes from (every column is declared once, on `RunRecord` below; the run's
# process, the runner, and docs/metrics.md all read the declaration)
REQUEST = "request"  # the run's request: what it is
RUN = "run"  # the run's process says it (outcome, reason, what the instance holds)
MEASURED = "measured"  # the run's process measures it; zero when the process died before saying
HARNESS = "harness"  # the harness derives or measures it around the process


def column(doc: str, source: str, default: Any = MISSING) -> Any:
    """A field of `RunRecord` with its documentation and source."""
    metadata = {"doc": doc, "source": source}
    return field(metadata=metadata) if default is MISSING else field(default=default, metadata=metadata)


@dataclass(frozen=True)
class RunRecord:
    run_id: str = column(
        "stable id: problem, instance seed, planner seed, approach, planners and a hash of the "
        "spec, limits and interface settings; the same config gives the same id (resume skips it)",
        REQUEST,
    )
    problem: str = column("problem name (the problem file's `name`, default its file name)", REQUEST)
    domain: str = column("versioned domain id, e.g. `cluttered-table-v0`", REQUEST)
    instance_seed: int = column("seed the instance was generated from", REQUEST)
    planner_seed: int = column("seed of OMPL's RNG and of the pose generators", REQUEST)
    task_planner: str = column("registered task planner name (`tampbench list`)", REQUEST)
    motion_planner: str = column("registered motion planner name", REQUEST)
    n_objects: int = column("movable objects in the instance", RUN)
    outcome: Outcome = column(
        "one of `solved`, `unsolvable`, `timeout`, `memout`, `motion-failed`, "
        "`task-planner-failed`, `invalid-plan`, `unsupported`, `crash`, `unexplained`",
        RUN,
    )
    solved: bool = column(
        "true exactly when `outcome` is `solved`: the refinement passed independent validation", HARNESS
    )
    reason: str = column(
        "a sentence on the outcome (validation verdict, planner status, cause of death)", RUN
    )
    wall_time_s: float = column(
        "time of the interface layer (task planning + refinement), without validation", MEASURED
    )
    task_plan_time_s: float = column(
        "time spent in task-planner calls (PDDL writing and subprocess included)", MEASURED
    )
    motion_plan_time_s: float = column("time spent inside motion-planner calls", MEASURED)
    task_planner_calls: int = column(
        "task-planner calls (the first plan plus one per state update that was replanned)", MEASURED
    )
    state_updates: int = column(
        "times failure facts were added to the symbolic state and the task planner called", MEASURED
    )
    resets: int = column(
        "times MaxTrajCount was reached: learned facts cleared, pose generators reseeded (for the"
        " baselines: reseeded searches after the first)",
        MEASURED,
    )
    motion_planner_calls: int = column("OMPL calls (straight-line motions that are free need none)", MEASURED)
    ik_calls: int = column("inverse-kinematics solves (each tries several seeds at once)", MEASURED)
    collision_checks: int = column(
        "configurations checked by the refiner (validation's own checks not included)", MEASURED
    )
    plan_length: int = column(
        "actions in the final task plan as refined (with `interface.merge_moves`, runs of moves "
        "count as one; 0 when not refined)",
        MEASURED,
    )
    trajectory_length: float = column(
        "summed path length over all segments, in each segment's own space (m for x, y, rad for "
        "yaw and joints)",
        MEASURED,
    )
    validation_states: int = column("states the validator checked while replaying the solution", MEASURED)
    peak_rss_mb: float = column("peak resident memory of the run's process", MEASURED)
    planner_peak_rss_mb: float = column(
        "peak resident memory of the largest task-planner call, its own (each call is forked from a "
        "small prestarted process); where a call ran cold, the kernel's count for the run's children, "
        "an upper bound that starts at the run's own peak",
        MEASURED,
    )
    time_limit_s: float = column("the run's time limit", REQUEST)
    variant: str = column(
        "the sweep grid point of the problem, e.g. `objects.count=10` (empty for `tampbench run`)",
        REQUEST,
        "",
    )
    approach: str = column(
        "the TAMP approach (`interface-layer`, `no-feedback`, `error-free-only`; `tampbench list`)",
        REQUEST,
        "interface-layer",
    )
    process_wall_s: float = column(
        "wall-clock lifetime of the run's process: interpreter start-up, the run, validation and its files",
        HARNESS,
        0.0,
    )
    max_plan_length: int = column(
        "actions in the longest task plan the run tried to refine (the whole plan, refined prefix"
        " included), solved or not",
        MEASURED,
        0,
    )
    ik_time_s: float = column("time inside inverse-kinematics solves (part of `wall_time_s`)", MEASURED, 0.0)
    validation_time_s: float = column(
        "time re-checking the solution after the run (not in `wall_time_s`; in `process_wall_s`)",
        MEASURED,
        0.0,
    )
    motion_time_stops: int = column(
        "motion-planner calls ended by their time limit rather than their iteration budget "
        "(`limits.motion_planner_iterations`); when it is 0 the run does not depend on the "
        "machine's speed",
        MEASURED,
        0,
    )
    first_plan_cost: int | None = column(
        "models with action costs (the dinner layout): the cost of the task planner's first plan,"
        " of the initial state, solved or not; compare it with the solution's cost to see what replanning"
        " cost; empty for other domains and when there was no first plan",
        RUN,
        None,
    )
    # the columns the run's domain adds (its `result_columns`), by name; absent ones are empty
    domain_values: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.outcome, Outcome):
            if self.outcome not in OUTCOME_NAMES:
                raise ValueError(f"unknown outcome `{self.outcome}`")
            object.__setattr__(self, "outcome", Outcome(self.outcome))
        if self.solved != (self.outcome is Outcome.SOLVED):
            raise ValueError("`solved` is true exactly for the outcome `solved`")
        if self.plan_length < 0:  # 0 is a solution when the goal holds from the start
            raise ValueError(f"plan_length must be non-negative, got {self.plan_length}")
        for name, value in self.__dict__.items():
            if isinstance(value, float) and (math.isnan(value) or value < 0):
                raise ValueError(f"{name} must be a non-negative number, got {value}")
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
        values = self.__dict__
        row = {name: values[name] for name in _base_names()}
        row["outcome"] = self.outcome.value
        domain = self.domain_values
        for name in _domain_columns():
            row[name] = domain.get(name)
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
        for name, kind, optional, has_default in _parsers():
            if name in data:
                value = data[name]
            elif has_default:
                continue
            else:
                raise KeyError(name)
            if optional and (value is None or value == ""):
                kwargs[name] = None
            elif kind is None or type(value) is kind:  # a JSON row's values are typed already
                kwargs[name] = value
            else:
                kwargs[name] = parse_value(kind, value)
        values = {c.name: c.parse(data.get(c.name)) for c in result_columns()}
        return RunRecord(**kwargs, domain_values={k: v for k, v in values.items() if v is not None})


@lru_cache(maxsize=1)
def _domain_columns() -> dict[str, ResultColumn]:
    """The domains' result columns by name (`domains.registry.result_columns`)."""
    return {c.name: c for c in result_columns()}


@lru_cache(maxsize=1)
def _base_fields() -> tuple[Field[Any], ...]:
    """The record's own fields, without the domain values' mapping."""
    return tuple(f for f in fields(RunRecord) if f.name != "domain_values")


@lru_cache(maxsize=1)
def _base_names() -> tuple[str, ...]:
    return tuple(f.name for f in _base_fields())


@lru_cache(maxsize=1)
def _parsers() -> tuple[tuple[str, type | None, bool, bool], ...]:
    """Per own field: its name, the type its text is parsed as (None: kept as it is), whether it
    may be empty (None), and whether it has a default (may be absent from older rows)."""
    parsers = []
    for f in _base_fields():
        kind = f.type if isinstance(f.type, str) else f.type.__name__
        optional = kind.endswith(" | None")
        kind = kind.removesuffix(" | None")
        parsers.append((f.name, KIND_NAMES.get(kind), optional, f.default is not MISSING))
    return tuple(parsers)


@lru_cache(maxsize=1)
def measured_metrics() -> dict[str, Any]:
    """The columns the run's process measures, each with the value it has when the process died
    before saying (0 or 0.0)."""
    zero = {"int": 0, "float": 0.0}
    return {f.name: zero[str(f.type)] for f in _base_fields() if f.metadata["source"] == MEASURED}


def run_keys() -> frozenset[str]:
    """What a run's process may report: the measured columns, the run's own, and the domains'."""
    own = {f.name for f in _base_fields() if f.metadata["source"] in (RUN, MEASURED)}
    return frozenset(own | {c.name for c in result_columns()})
