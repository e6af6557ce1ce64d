"""A certain answer for base-pose draws: can the base ever drive from its start to this place?

The base drives only along collision-free paths, and the fixed upright bodies (table tops, counters,
walls) never move. A disc inside the base's footprint (its radius half the base's shorter side) is
free wherever the whole base is, so every place the base can drive to, the disc can drive to as
well. The disc's free places do not depend on the yaw: on a grid of the base's bounds, a cell is
left out only when the disc stands inside a fixed body by more than `OVERLAP` from every point of
the cell, and the cells joined to the start's through sides or corners are the only ones a path can
pass (a path from one cell to the next crosses a side or a corner). A place outside them is a
pocket the base cannot enter (the corner behind two tables whose ends stand closer than the base is
wide): a base-pose draw there can be refused with arithmetic. This never says a place is reachable.

The same flood with a disc `NARROW` wide, grown back by the difference of the radii, marks the
places the base reaches only through a passage it passes with a few centimetres to spare (the
corner behind two table ends 0.56 m apart): base-pose generators offer those last.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from tampbench.world.base_footprint import OVERLAP, Prism, overlap_in_height, robot_boxes
from tampbench.world.robot_model import BaseGeometry

CELL = 0.02  # metres: the grid's side
NARROW = 0.62  # metres: a passage narrower than this lets the 0.50 m base through with < 6 cm a side


def _grown(cells: np.ndarray) -> np.ndarray:
    """`cells` and every cell beside one of them, through a side or a corner."""
    rows = cells.copy()
    rows[1:] |= cells[:-1]
    rows[:-1] |= cells[1:]
    grown = rows.copy()
    grown[:, 1:] |= rows[:, :-1]
    grown[:, :-1] |= rows[:, 1:]
    return grown


def _distances(prism: Prism, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """The distance in the plane from each grid point (xs by ys) to `prism` (0 inside it)."""
    dx, dy = xs[:, None] - prism.x, ys[None, :] - prism.y
    if prism.kind == "cylinder":
        return np.maximum(np.hypot(dx, dy) - prism.half_x, 0.0)
    u = dx * prism.cos + dy * prism.sin
    v = -dx * prism.sin + dy * prism.cos
    return np.hypot(np.maximum(np.abs(u) - prism.half_x, 0.0), np.maximum(np.abs(v) - prism.half_y, 0.0))


class ReachableFloor:
    """The places (x, y) within `lower`..`upper` that the base starting at `start` may reach among
    `prisms` (fixed upright bodies, as the base footprint keeps them); build it once per scene."""

    def __init__(
        self,
        prisms: Sequence[Prism],
        geometry: BaseGeometry,
        start: Sequence[float],
        lower: Sequence[float],
        upper: Sequence[float],
        cell: float = CELL,
    ) -> None:
        self.cell, self.lower = cell, (float(lower[0]), float(lower[1]))
        shape = (
            max(1, math.ceil((float(upper[0]) - self.lower[0]) / cell)),
            max(1, math.ceil((float(upper[1]) - self.lower[1]) / cell)),
        )
        self._shape = shape
        xs = self.lower[0] + (np.arange(shape[0]) + 0.5) * cell
        ys = self.lower[1] + (np.arange(shape[1]) + 0.5) * cell
        radius = min(geometry.length, geometry.width) / 2
        base_box = robot_boxes(geometry)[0]
        low = [s for s in prisms if overlap_in_height(base_box, s)]
        nearest = np.full(shape, np.inf)
        for prism in low:
            nearest = np.minimum(nearest, _distances(prism, xs, ys))
        # inside by more than OVERLAP from every point of the cell: nearer than this to its centre
        self._reachable = self._joined(nearest >= radius - OVERLAP - cell * math.sqrt(0.5), start)
        self._narrow = None
        if self._reachable is not None:  # where a disc NARROW wide goes, and the border it sweeps
            wide = self._joined(nearest >= NARROW / 2 - OVERLAP - cell * math.sqrt(0.5), start)
            if wide is not None:
                swept = wide
                for _ in range(math.ceil((NARROW / 2 - radius) / cell) + 1):
                    swept = _grown(swept)
                self._narrow = self._reachable & ~swept
        self.refused = 0  # places refused here

    def _joined(self, open_cells: np.ndarray, start: Sequence[float]) -> np.ndarray | None:
        """The cells of `open_cells` joined to the start's through sides or corners (grown from
        it one ring of neighbours at a time); None when the start's cell is not open."""
        cell = self._cell(start)
        if not open_cells[cell]:
            return None
        joined = np.zeros_like(open_cells)
        joined[cell] = True
        while True:
            grown = joined
            for _ in range(16):  # rings between the checks for an end
                grown = _grown(grown) & open_cells
            if np.array_equal(grown, joined):
                return joined
            joined = grown

    def _cell(self, place: Sequence[float]) -> tuple[int, int]:
        i = int((float(place[0]) - self.lower[0]) // self.cell)
        j = int((float(place[1]) - self.lower[1]) // self.cell)
        return min(max(i, 0), self._shape[0] - 1), min(max(j, 0), self._shape[1] - 1)

    def behind_a_narrow(self, base: Sequence[float]) -> bool:
        """The base's centre at `base` lies where the base may drive only through a passage
        narrower than NARROW (the corner behind two table ends 0.56 m apart): a sampling planner's
        base path there rarely finds its way. Never true of a place `reaches` refuses."""
        return self._narrow is not None and bool(self._narrow[self._cell(base)])

    def reaches(self, base: Sequence[float]) -> bool:
        """The base's centre at `base` (x, y, ...) lies in a cell joined to the start's: it may be
        reachable. False: no collision-free path from the start ends there."""
        if self._reachable is None or self._reachable[self._cell(base)]:
            return True
        self.refused += 1
        return False
