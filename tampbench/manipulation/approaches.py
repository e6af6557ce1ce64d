"""The ways a hand comes at an object on a table: the approach direction of a tool frame, the
approaches an object's grasp may still take, and a candidate's rank by the movables in its way."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from tampbench.world.transforms import Pose

# metres either side of a pending approach that put-downs keep clear: about half the Panda hand's
# width (its collision mesh spans 0.204 m across the fingers), less the margin a touch may have
APPROACH_HALF_WIDTH = 0.09
# metres behind an object, along its failed grasp's approach, kept clear: as far back as the wrist
# and forearm pass low over the table (`pose_samplers.BEHIND`'s far end, 0.32 m), and 3 cm
FAILED_CORRIDOR = 0.35


def in_the_way(
    touched: set[str], later: frozenset[str], goals: frozenset[str], waiting: frozenset[str] = frozenset()
) -> tuple[int, int, int, int, int]:
    """A candidate's rank: whether a movable in its way waits for this one (`waiting`: this object
    stands in the way of that one's failed grasp, so that is a cycle the task planner cannot
    break), whether a goal's object is in its way (every other pick is there to clear the goal's
    way, so that is a cycle too), then how many goal objects are (where the goal names many, as in
    a rearrangement, each one more is one more removal that may wait for this one), then the
    movables in its way that the plan does not pick up later anyway, then those it does (a pose in
    the way of removals the plan makes already costs no new one)."""
    in_goals = len(touched & goals)
    cycle = int(bool(touched & waiting))
    return cycle, int(in_goals > 0), in_goals, len(touched - later - goals), len(touched & later)


def approaches_from(directions: Sequence[float], direction: float) -> list[float]:
    """Those of `directions` (rad) within a right angle of `direction`, nearest first (ties kept in
    their order): the approaches an arm can take that comes from `direction`."""
    near = [d for d in directions if abs(math.remainder(d - direction, math.tau)) < math.pi / 2]
    return sorted(near, key=lambda d: abs(math.remainder(d - direction, math.tau)))


def expected_approaches(
    point: tuple[float, float], table: Any, reach: float
) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """The ways a hand may come at an object standing at `point` whose grasp is not chosen yet: from
    the object straight out to each edge of the table within `reach` (the arm base stands beyond
    the edge; the farthest it stands from what it grasps), and to the nearest edge always."""
    x, y = point
    cx, cy = table.center[0], table.center[1]
    hx, hy = table.size[0] / 2, table.size[1] / 2
    edges = (
        (x - (cx - hx), (cx - hx, y)),
        ((cx + hx) - x, (cx + hx, y)),
        (y - (cy - hy), (x, cy - hy)),
        ((cy + hy) - y, (x, cy + hy)),
    )
    nearest = min(distance for distance, _ in edges)
    return [(point, end) for distance, end in edges if distance <= reach or distance == nearest]


def segment_distance(point: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    """Distance from `point` to the segment a-b in the plane."""
    ax, ay = b[0] - a[0], b[1] - a[1]
    length2 = ax * ax + ay * ay
    along = ((point[0] - a[0]) * ax + (point[1] - a[1]) * ay) / length2 if length2 else 0.0
    t = max(0.0, min(1.0, along))
    return math.hypot(point[0] - (a[0] + t * ax), point[1] - (a[1] + t * ay))


def approach_of(tool: Pose) -> float:
    """The yaw of a tool frame's z axis (its approach direction) projected on the floor."""
    x, y, z, w = tool[1]
    zx = 2 * (x * z + w * y)
    zy = 2 * (y * z - w * x)
    return math.atan2(zy, zx)
