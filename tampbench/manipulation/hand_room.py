"""Room for the hand at a put-down location. A side grasp brings the Panda hand (20 cm across its
fingers), its wrist and its forearm in along the approach, level with the object. Fixed bodies
standing there at that height (the walls of a bay on a table, a post, an oven) leave a location
room along a few approaches or along none: a put-down there needs its base behind one of the
few, and one with none cannot be reached at all. Arithmetic on the upright prisms of the fixed
bodies (`base_footprint`). A refusal is an estimate (how good: below); an approach it lets through
is never called free: that is the full check's."""

from __future__ import annotations

import math
from collections.abc import Sequence

from tampbench.world.base_footprint import Prism, box_meets, overlap_in_height

DIRECTIONS = 16  # approaches tried, evenly spaced
# the strip behind the object's side that the hand, the wrist and the forearm sweep: metres along
# the approach and either side of it (half the Panda hand's 0.204 m across its fingers). Measured
# on 8 published scenes with fixed bodies on their tables (the nominal grasp of 3,200 draws checked
# by pybullet): 291 of 295 approaches refused met a fixed body. A strip of the hand 8 cm long and
# a forearm 12 cm wide behind it refused 285 of which 4 were free: no better.
SWEEP = 0.30
HALF_WIDTH = 0.10
HAND_HEIGHT = 0.05  # metres above the object's middle the hand spans (its fingers close there)

Point = tuple[float, float, float]  # an object's middle (x, y, z)


class HandRoom:
    """The approaches along which a hand may reach a location, among `prisms` (fixed bodies)."""

    def __init__(self, prisms: Sequence[Prism]) -> None:
        self.prisms = list(prisms)
        turns = (i * math.tau / DIRECTIONS for i in range(DIRECTIONS))
        self.directions = tuple(math.remainder(turn, math.tau) for turn in turns)

    def approaches(self, point: Point, radius: float) -> tuple[float, ...]:
        """The directions (of DIRECTIONS, rad) a hand may come along to an object of `radius`
        whose middle is at `point` (`blocked` along none of them); all where no fixed body is near."""
        prisms = self._near(point, radius)
        if not prisms:
            return self.directions
        return tuple(d for d in self.directions if not _meets(prisms, point, radius, d))

    def blocked(
        self, point: Point, standoff: float, direction: float, half_width: float = HALF_WIDTH
    ) -> bool:
        """A fixed body stands in the strip SWEEP long and `half_width` either side that begins
        `standoff` behind an object's middle `point` along `direction` (its radius, or where a
        grasp's palm stops short of it), from the middle to HAND_HEIGHT above: the hand coming
        along `direction` meets it."""
        return _meets(self._near(point, standoff), point, standoff, direction, half_width)

    def _near(self, point: Point, radius: float) -> list[Prism]:
        """The prisms within a strip's reach of `point` that share the hand's height there."""
        x, y, z = point
        band = Prism("box", x, y, 1.0, 0.0, 0.0, 0.0, z, z + HAND_HEIGHT, 0.0)
        near = radius + SWEEP + HALF_WIDTH
        return [
            prism
            for prism in self.prisms
            if overlap_in_height(band, prism) and math.hypot(prism.x - x, prism.y - y) < near + prism.reach
        ]


def _meets(
    prisms: Sequence[Prism], point: Point, radius: float, direction: float, half_width: float = HALF_WIDTH
) -> bool:
    """The strip behind `point` along `direction` overlaps one of `prisms` in the plane."""
    c, s = math.cos(direction), math.sin(direction)
    half = SWEEP / 2
    strip = Prism("box", 0.0, 0.0, c, s, half, half_width, 0.0, 0.0, math.hypot(half, half_width))
    x, y = point[0] - (radius + half) * c, point[1] - (radius + half) * s
    return any(box_meets(strip, x, y, c, s, prism) for prism in prisms)
