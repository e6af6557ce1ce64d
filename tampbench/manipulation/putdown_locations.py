"""Put-down locations drawn on a surface: clear of the objects resting there, of the approaches
the hand will sweep later and of reserved places, out of the other objects' goal places where
there is room, in as few ways of the hand to what is still to be picked as can be
(`approaches.expected_approaches`); on other surfaces when there is no room, on the fewest
reserved places when they fill every surface, and in a gap between the objects resting, closer to
them than the clearance, when no draw keeps it."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence

import numpy as np

from tampbench.manipulation.approaches import APPROACH_HALF_WIDTH, expected_approaches, segment_distance
from tampbench.manipulation.pose_references import reference_object
from tampbench.manipulation.scene_toolkit import SceneToolkit
from tampbench.manipulation.state import ManipulationState

Segment = tuple[tuple[float, float], tuple[float, float]]  # from one point to another in the plane

DRAWS = 20  # draws of a location per surface
GAP_GRID = 0.01  # metres between the points where a location among crowded objects is drawn


class PutdownLocations(SceneToolkit):
    """The put-down location generator of the pose samplers."""

    def _sample_location(
        self,
        state: ManipulationState,
        obj: str,
        rng: np.random.Generator,
        keep_clear: Sequence[Segment] = (),
        avoid: Sequence[tuple[float, float]] = (),
        loc: str | None = None,
    ) -> tuple[float, float] | None:
        """A put-down location for `obj` on the table (within `location_boxes[loc]` when the
        location has a box of its own, a goal region, however far from the base; else within
        `location_box(obj)` near the base), clear of the objects resting there now and
        of the approaches `keep_clear` (segments the hand will sweep later) and with room for the hand
        between the fixed bodies (`hand_room`): of 20 draws, the one
        reaching into the fewest goal places of other objects (`location_boxes`: a goal region
        where the goal's object would meet it), then in the fewest ways the hand may come at the
        points `avoid` (objects still to be picked, the goal's: `expected_approaches`, to the
        edges of the surface under each, `approach_surface`), and of those the one with the widest
        gap to its nearest neighbour (the 20 cm hand needs room around it). When none of the 20
        fits, 20 more are drawn on each of the `spare_boxes` (other surfaces), however far from
        the base. A goal region with no room left among the objects resting there gives the draw
        that meets them least: the put-down then fails on them and names them (`pdobstructs`),
        where an empty generator would teach nothing. Where other objects' goal poses (`reserved`)
        leave no room on any surface (a goal grid filling the table), the draw on the fewest of
        them: the put-down at such a goal pose later fails on this object and names it. Where still
        nothing is found (no draw keeps the clearance among crowded objects), 20 points drawn
        where the object meets none of them (`_gap_points`, the hole in a grid of blocks), in the
        fewest approaches `keep_clear` first but in them if every hole is (a full grid, whose
        every later pick comes across the holes): the put-down there fails on the neighbours it
        meets, or the later pick on it, and names them, where an empty generator would teach
        nothing."""
        own_box = self.location_boxes.get(loc) if loc is not None else None
        reach = self.settings.base_radius[1]
        ways = [
            way
            for point in avoid
            if (surface := self.approach_surface(point)) is not None
            for way in expected_approaches(point, surface, reach)
        ]
        resting = self._resting(state, obj)
        if own_box is not None:  # a goal region: within it, among what rests there if need be
            found = self._draw_location(state, obj, rng, own_box, False, keep_clear, ways, resting)
            if found is None:  # no room left: meet them least
                found = self._draw_location(
                    state, obj, rng, own_box, False, keep_clear, ways, resting, crowded=True
                )
            return found
        places = self._goal_places(obj)
        found = self._draw_on_surfaces(state, obj, rng, keep_clear, ways, resting, places)
        if found is None and self.reserved:  # other goal poses fill the room
            found = self._draw_on_surfaces(
                state, obj, rng, keep_clear, ways, resting, places, on_reserved=True
            )
        if found is None:  # nothing found (among crowded objects no draw keeps the clearance): the gaps
            found = self._draw_on_surfaces(
                state, obj, rng, keep_clear, ways, resting, places, on_reserved=True, in_gaps=True
            )
        return found

    def _draw_on_surfaces(
        self,
        state: ManipulationState,
        obj: str,
        rng: np.random.Generator,
        keep_clear: Sequence[Segment],
        ways: Sequence[Segment],
        resting: Sequence[tuple[str, float, float, float]],
        places: Sequence[tuple[float, float, float, float, float]],
        on_reserved: bool = False,
        in_gaps: bool = False,
    ) -> tuple[float, float] | None:
        """The first location `_draw_location` finds within `location_box(obj)` near the base, else
        on each of the `spare_boxes` (other surfaces) in turn, however far from the base; `in_gaps`:
        drawn among the points of the box where `obj` meets no object resting (`_gap_points`),
        closer to them than the clearance if need be."""
        for near, box in self._surface_boxes(obj):
            points = self._gap_points(state, obj, box, near, resting, rng) if in_gaps else None
            found = self._draw_location(
                state,
                obj,
                rng,
                box,
                near,
                keep_clear,
                ways,
                resting,
                places,
                crowded=in_gaps,
                on_reserved=on_reserved,
                points=points,
            )
            if found is not None:
                return found
        return None

    def _surface_boxes(self, obj: str) -> Iterator[tuple[bool, tuple[float, float, float, float]]]:
        """(near the base only?, box): `location_box(obj)`, then the `spare_boxes`, computed only
        when the draws before them found nothing."""
        yield True, self.location_box(obj)
        if self.spare_boxes is not None:
            for box in self.spare_boxes(obj):
                yield False, box

    def _draw_location(
        self,
        state: ManipulationState,
        obj: str,
        rng: np.random.Generator,
        box: tuple[float, float, float, float],
        near: bool,
        keep_clear: Sequence[Segment],
        ways: Sequence[Segment],
        resting: Sequence[tuple[str, float, float, float]],
        places: Sequence[tuple[float, float, float, float, float]] = (),
        crowded: bool = False,
        on_reserved: bool = False,
        points: Sequence[tuple[float, float]] | None = None,
    ) -> tuple[float, float] | None:
        """The best of `DRAWS` draws in `box` (`near`: within reach of the base only), `ways` the
        approaches to stay out of, `resting` the objects standing now and `places` the goal
        places to stay out of (`_goal_places`); `crowded`: a draw may meet the resting objects
        (the widest gap first, however small); `on_reserved`: a draw may stand where the hand
        will put another object down at its goal pose (`reserved`; the fewest first); `points`:
        these candidates instead of the draws, in `keep_clear` too if need be (the fewest
        first): `_sample_location`."""
        me = self.scene.instance.obj(obj)
        base = state.conf.base
        x_min, x_max, y_min, y_max = box
        reach = me.radius + APPROACH_HALF_WIDTH  # the hand's half-width beyond the object's side
        best: tuple[int, int, int, int, float, tuple[float, float]] | None = None
        for i in range(DRAWS if points is None else len(points)):
            if points is None:
                x = float(rng.uniform(x_min, x_max))
                y = float(rng.uniform(y_min, y_max))
            else:
                x, y = points[i]
            if near and math.hypot(x - base[0], y - base[1]) > self._near_radius():
                continue
            gap = min((math.hypot(x - ox, y - oy) - me.radius - r for _, ox, oy, r in resting), default=1.0)
            if gap < self.settings.putdown_clearance and not crowded:
                continue
            crossed = (segment_distance((x, y), a, b) < reach for a, b in keep_clear)
            if points is None:  # a draw: out of every approach to come (the first one crossed refuses it)
                if any(crossed):
                    continue
                kept = 0
            else:  # a gap point: the fewest approaches first
                kept = -sum(crossed)
            unreserved = -sum(math.hypot(x - rx, y - ry) < reach for rx, ry in self.reserved)
            if unreserved and not on_reserved:
                continue
            out = -sum(_box_distance((x, y), place[:4]) < place[4] for place in places)
            clear = -sum(segment_distance((x, y), a, b) < reach for a, b in ways)
            if best is not None and (kept, unreserved, out, clear, gap) <= best[:5]:
                continue
            if not self.hand_room.approaches(self.resting_point(obj, (x, y)), me.radius):
                continue  # fixed bodies leave the hand no way in (`hand_room`)
            best = (kept, unreserved, out, clear, gap, (round(x, 4), round(y, 4)))
        return None if best is None else best[5]

    def _near_radius(self) -> float:
        """How far from the base a location drawn near it may lie (`putdown_radius` and 0.6 m)."""
        return self.settings.putdown_radius + 0.6

    def _gap_points(
        self,
        state: ManipulationState,
        obj: str,
        box: tuple[float, float, float, float],
        near: bool,
        resting: Sequence[tuple[str, float, float, float]],
        rng: np.random.Generator,
    ) -> list[tuple[float, float]]:
        """`DRAWS` points drawn from a grid of `GAP_GRID` over `box` (`near`: within reach of the
        base), where `obj`'s circle meets no resting object's: a hole in a grid of blocks, which
        uniform draws on the whole table almost never hit."""
        x_min, x_max, y_min, y_max = box
        xs = np.arange(x_min, x_max + 1e-9, GAP_GRID)
        ys = np.arange(y_min, y_max + 1e-9, GAP_GRID)
        grid = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1).reshape(-1, 2)
        me = self.scene.instance.obj(obj).radius
        keep = np.ones(len(grid), dtype=bool)
        for _, ox, oy, r in resting:
            keep &= np.hypot(grid[:, 0] - ox, grid[:, 1] - oy) >= me + r
        if near:
            base = state.conf.base
            keep &= np.hypot(grid[:, 0] - base[0], grid[:, 1] - base[1]) <= self._near_radius()
        free = grid[keep]
        chosen = rng.choice(len(free), size=min(DRAWS, len(free)), replace=False) if len(free) else []
        return [(float(free[i, 0]), float(free[i, 1])) for i in chosen]

    def _goal_places(self, obj: str) -> list[tuple[float, float, float, float, float]]:
        """The boxes where other objects' centres go at their goals (`location_boxes` of a goal
        region, a sink, a stove), each with how near `obj`'s centre may come before its footprint
        meets that object's there."""
        instance = self.scene.instance
        me = instance.obj(obj)
        places = []
        for ref, box in self.location_boxes.items():
            owner = reference_object(ref)
            if owner is None or owner == obj:
                continue
            places.append((*box, me.radius + instance.obj(owner).radius))
        return places


def _box_distance(point: tuple[float, float], box: tuple[float, float, float, float]) -> float:
    """The distance from a point to an axis-aligned box (x_min, x_max, y_min, y_max) in the plane."""
    x, y = point
    x_min, x_max, y_min, y_max = box
    return math.hypot(max(x_min - x, 0.0, x - x_max), max(y_min - y, 0.0, y - y_max))
