"""The base's way out of a tight place, for the base paths the planner did not find.

A base pose that the footprint barely fits, such as one in panel's corridor behind its table (56 cm
between the table and a wall, for a base 50 cm deep), admits no turn at all. A sampling planner's
extensions towards random poses turn the base and collide, so RRTConnect at the config's work
bound finds 2 of 60 such paths. The way in is a drive with the yaw held: along the corridor, then
sideways out of it. `way_out` finds such a drive on a grid of `STEP` around the pose (breadth
first, along the base's own axes) to the nearest pose where the base can turn. A move plans to its
end and drives it (`Motions.refine_move`), and only after the planner alone found no path: every
path the planner finds stays as it was.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable

from tampbench.motion.query import SpaceKind, Vector, first_invalid

TURN = 0.35  # rad: a pose is roomy where the base can turn this far either way at it
STEP = 0.05  # m: the grid's spacing, along the base's axes
REACH = 1.5  # m: no grid point further than this from the pose (along either axis)

Cell = tuple[int, int]  # steps forward and to the left of the pose


def is_tight(pose: Vector, valid: Callable[[Vector], bool]) -> bool:
    """True where the base at `pose` cannot turn by `TURN` both ways."""
    x, y, yaw = pose
    return not (valid((x, y, yaw + TURN)) and valid((x, y, yaw - TURN)))


def way_out(
    pose: Vector,
    valid: Callable[[Vector], bool],
    resolution: float,
    lower: Vector,
    upper: Vector,
) -> tuple[Vector, ...] | None:
    """A drive from `pose` with its yaw held, along the base's forward and sideways axes on a grid
    of `STEP`, to the nearest grid pose where the base can turn: its corners from `pose` to that
    end, every state free at `resolution` and inside the bounds; None when there is none within
    `REACH`."""
    x, y, yaw = pose
    cos, sin = math.cos(yaw), math.sin(yaw)
    reach = round(REACH / STEP)

    def at(cell: Cell) -> Vector:
        forward, left = cell[0] * STEP, cell[1] * STEP
        return (x + cos * forward - sin * left, y + sin * forward + cos * left, yaw)

    came_from: dict[Cell, Cell] = {(0, 0): (0, 0)}
    frontier = deque([(0, 0)])
    while frontier:
        cell = frontier.popleft()
        for step in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            near = (cell[0] + step[0], cell[1] + step[1])
            if near in came_from or max(abs(near[0]), abs(near[1])) > reach:
                continue
            came_from[near] = cell
            state = at(near)
            inside = all(lo <= v <= hi for v, lo, hi in zip(state[:2], lower[:2], upper[:2], strict=True))
            if not inside or not valid(state):
                continue
            if not is_tight(state, valid):
                drive = _corners(near, came_from)
                states = tuple(at(c) for c in drive)
                if first_invalid(SpaceKind.SE2, states, valid, resolution) is None:
                    return (pose, *states[1:])
                continue
            frontier.append(near)
    return None


def _corners(end: Cell, came_from: dict[Cell, Cell]) -> list[Cell]:
    """The grid path from (0, 0) to `end`, only where it turns (and its two ends)."""
    cells = [end]
    while cells[-1] != (0, 0):
        cells.append(came_from[cells[-1]])
    cells.reverse()
    kept = [cells[0]]
    for before, cell, after in zip(cells, cells[1:], cells[2:], strict=False):
        if (cell[0] - before[0], cell[1] - before[1]) != (after[0] - cell[0], after[1] - cell[1]):
            kept.append(cell)
    kept.append(cells[-1])
    return kept
