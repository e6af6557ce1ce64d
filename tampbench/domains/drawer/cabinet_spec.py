"""The cabinet's dimensions, as a problem file states them (no pybullet here: reading a drawer
problem does not load the simulator; `cabinet.Cabinet` builds the bodies)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from tampbench.world.transforms import Vec3


@dataclass(frozen=True)
class CabinetSpec:
    front_x: float  # x of the cabinet's open front (the drawer slides out towards -x)
    center_y: float
    base_z: float  # height the cabinet stands on (a counter top)
    width: float = 0.50  # outer size along y
    depth: float = 0.40  # outer size along x
    height: float = 0.22  # outer size along z
    wall: float = 0.02
    drawer_wall_height: float = 0.035  # the drawer's side and back walls
    travel: float = 0.36  # the drawer's full opening

    @property
    def drawer_floor_z(self) -> float:
        """Top of the drawer's bottom plate: inner objects stand here."""
        return self.base_z + self.wall + 0.005 + self.wall

    @property
    def handle_position(self) -> Vec3:
        """The handle bar's centre with the drawer closed."""
        return (self.front_x - 0.035, self.center_y, self.drawer_floor_z + 0.065)
