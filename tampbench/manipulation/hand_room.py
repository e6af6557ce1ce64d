"""Room for the hand at a put-down location. A side grasp brings the Panda hand (20 cm across its
fingers), its wrist and its forearm in along the approach, level with the object. Fixed bodies
standing there at that height (the walls of a bay on a table, a post, an oven) leave a location
room along a few approaches or along none: a put-down there needs its base behind one of the
few, and one with none cannot be reached at all. Arithmetic on the upright prisms of the fixed
bodies (`base_footprint`), never a claim that an approach is free: that is the full check's."""

from __future__ import annotations

import math
from collections.abc import Sequence

from tampbench.manipulation.approaches import APPROACH_HALF_WIDTH
from tampbench.world.base_footprint import Prism, box_meets, overlap_in_height

DIRECTIONS = 16  # approaches tried, evenly spaced
SWEEP = 0.30  # metres behind the object's side that the hand and the wrist sweep
HAND_HEIGHT = 0.05  # metres above the object's middle the hand spans (its fingers close there)


class HandRoom:
    """The approaches along which a hand may reach a location, among `prisms` (fixed bodies)."""

    def __init__(self, prisms: Sequence[Prism]) -> None:
        self.prisms = list(prisms)
        turns = (i * math.tau / DIRECTIONS for i in range(DIRECTIONS))
        self.directions = tuple(math.remainder(turn, math.tau) for turn in turns)
        half = SWEEP / 2
        reach = math.hypot(half, APPROACH_HALF_WIDTH)
        # the strip behind an object along each approach, centred on the origin (its height: the band's)
        self._strips = [
            Prism("box", 0.0, 0.0, math.cos(d), math.sin(d), half, APPROACH_HALF_WIDTH, 0.0, 0.0, reach)
            for d in self.directions
        ]

    def approaches(self, point: tuple[float, float, float], radius: float) -> tuple[float, ...]:
        """The directions (rad, of DIRECTIONS) a hand may come along to an object of `radius`
        whose middle is at `point`: the strip SWEEP long and the hand wide behind the object, from
        its middle to HAND_HEIGHT above, meets no fixed prism. All of them where none stands near."""
        x, y, z = point
        band = Prism("box", x, y, 1.0, 0.0, 0.0, 0.0, z, z + HAND_HEIGHT, 0.0)
        near = radius + SWEEP + APPROACH_HALF_WIDTH
        prisms = [
            prism
            for prism in self.prisms
            if overlap_in_height(band, prism) and math.hypot(prism.x - x, prism.y - y) < near + prism.reach
        ]
        if not prisms:
            return self.directions
        back = radius + SWEEP / 2
        return tuple(
            direction
            for direction, strip in zip(self.directions, self._strips, strict=True)
            if not any(
                box_meets(strip, x - back * strip.cos, y - back * strip.sin, strip.cos, strip.sin, prism)
                for prism in prisms
            )
        )
