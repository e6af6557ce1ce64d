"""A motion planner that remembers every query it answered (for OMPL benchmark exports)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

from tampbench.motion.query import MotionPlanner, MotionQuery, MotionResult, MotionStatus, difference


@dataclass(frozen=True)
class QueryRecord:
    """One motion-planning query: the space, the limit, and what the planner answered."""

    space: str  # "joints" or "se2"
    dimension: int
    time_limit_s: float
    time_s: float
    status: str  # a `MotionStatus` value
    solved: bool
    path_length: float | None  # summed straight-line length of the returned path, yaw wrapped
    states: int  # states of the returned path (0 when unsolved)
    iterations: int = 0  # the planner's iterations
    stopped_by_time: bool = False  # ended by the time backstop, not its iteration budget

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def path_length(query: MotionQuery, result: MotionResult) -> float | None:
    if result.path is None:
        return None
    return sum(
        math.sqrt(sum(d * d for d in difference(query.kind, a, b)))
        for a, b in zip(result.path, result.path[1:], strict=False)
    )


@dataclass
class RecordingPlanner:
    """Forwards every query to `planner` and keeps a `QueryRecord` of it."""

    planner: MotionPlanner
    records: list[QueryRecord] = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.planner.name

    def plan(self, query: MotionQuery, time_limit_s: float) -> MotionResult:
        result = self.planner.plan(query, time_limit_s)
        self.records.append(
            QueryRecord(
                space=query.kind.value,
                dimension=len(query.start),
                time_limit_s=time_limit_s,
                time_s=result.time_s,
                status=result.status.value,
                solved=result.status is MotionStatus.SOLVED,
                path_length=path_length(query, result),
                states=len(result.path) if result.path is not None else 0,
                iterations=result.iterations,
                stopped_by_time=result.stopped_by_time,
            )
        )
        return result
