"""What a motion planner is asked and what it answers."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum
from functools import lru_cache
from typing import Protocol

Vector = tuple[float, ...]

# Paths are accepted, and solutions validated, with states no further apart than this (rad or m).
CHECK_RESOLUTION = 0.005


class SpaceKind(str, Enum):
    JOINTS = "joints"  # a box of joint values
    SE2 = "se2"  # x, y, yaw (yaw wraps around)


@dataclass(frozen=True)
class MotionQuery:
    kind: SpaceKind
    lower: Vector
    upper: Vector
    start: Vector
    goal: Vector
    is_valid: Callable[[Vector], bool]
    resolution: float = 0.01  # largest step between checked states (radians or metres)


class MotionStatus(str, Enum):
    SOLVED = "solved"
    FAILED = "failed"  # no path within the time limit
    INVALID_START = "invalid-start"
    INVALID_GOAL = "invalid-goal"


@dataclass(frozen=True)
class MotionResult:
    status: MotionStatus
    path: tuple[Vector, ...] | None
    time_s: float
    iterations: int = 0  # the planner's iterations (its work; what bounds it, see `OmplPlanner`)
    stopped_by_time: bool = False  # the time backstop ended it before its iteration budget

    def __post_init__(self) -> None:
        if (self.status is MotionStatus.SOLVED) != (self.path is not None):
            raise ValueError("a motion result has a path exactly when it is solved")


class MotionPlanner(Protocol):
    name: str

    def plan(self, query: MotionQuery, time_limit_s: float) -> MotionResult: ...


def wrap_yaw(yaw: float) -> float:
    """`yaw` in [-pi, pi), the range of OMPL's SO(2) (pi becomes -pi)."""
    return (yaw + math.pi) % (2 * math.pi) - math.pi


def difference(kind: SpaceKind, a: Vector, b: Vector) -> Vector:
    """b - a, with yaw wrapped for SE(2)."""
    delta = [y - x for x, y in zip(a, b, strict=False)]
    if kind is SpaceKind.SE2:
        delta[2] = wrap_yaw(delta[2])
    return tuple(delta)


def interpolate(kind: SpaceKind, a: Vector, b: Vector, resolution: float) -> list[Vector]:
    """States from a to b (both included) no further apart than `resolution` in any coordinate."""
    delta = difference(kind, a, b)
    steps = max(1, math.ceil(max((abs(d) for d in delta), default=0.0) / resolution))
    return [tuple(x + d * i / steps for x, d in zip(a, delta, strict=False)) for i in range(steps + 1)]


@lru_cache(maxsize=256)
def bisection_order(steps: int) -> tuple[int, ...]:
    """The states 1..steps of a segment (0 is its start) in the order that halves the unchecked
    intervals: the end first, then midpoints, breadth first (OMPL's DiscreteMotionValidator
    checks in this order). A colliding segment is found after a few checks, wherever it collides;
    a free one costs exactly as many as in order."""
    order = [steps]
    queue = deque([(0, steps)])
    while queue:
        low, high = queue.popleft()
        middle = (low + high) // 2
        if middle in (low, high):
            continue
        order.append(middle)
        queue.extend(((low, middle), (middle, high)))
    return tuple(order)


def first_invalid(
    kind: SpaceKind, path: Sequence[Vector], is_valid: Callable[[Vector], bool], resolution: float
) -> int | None:
    """The index of the first segment of `path` with an invalid state, or None when all are valid.

    Every state `interpolate` makes is checked (the answer does not depend on the order); the
    segments in order, the states of each in `bisection_order`."""
    if path and not is_valid(path[0]):
        return 0
    for index, (a, b) in enumerate(zip(path, path[1:], strict=False)):
        states = interpolate(kind, a, b, resolution)
        for position in bisection_order(len(states) - 1):
            if not is_valid(states[position]):
                return index
    return None
