"""A certain answer for base-pose draws: does the robot's base or torso stand inside a fixed body?

The base and the torso are boxes fixed in the base's frame (`robot_model.BaseGeometry`). The fixed
bodies made of boxes and cylinders standing upright (table tops, counters, walls, a sink) do not
move while a problem is solved. Where one of the robot's two boxes overlaps one of them by more
than `OVERLAP`, in the plane and in height, pybullet finds the robot in collision whatever its arms
hold or do, so a base-pose draw there can be refused with arithmetic and drawn again. This never
says that a pose is free: anything else is left to the full check.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import pybullet as p

from tampbench.world.robot_model import BaseGeometry
from tampbench.world.world import Solid, World

OVERLAP = 0.001  # metres: a penetration this deep is a collision whatever the checker's margin
UPRIGHT = 1e-9  # how far a shape's own vertical axis may lean (1 - |cos|) and still count


@dataclass(frozen=True)
class Prism:
    """An upright box or cylinder in the world: centre, the box's first axis (cos, sin), half
    sides (a cylinder's radius twice), its height range and the radius of a circle around it."""

    kind: str
    x: float
    y: float
    cos: float
    sin: float
    half_x: float
    half_y: float
    z_low: float
    z_high: float
    reach: float


def upright_prism(solid: Solid) -> Prism | None:
    """`solid` (a world `Solid`, where it stands) as a `Prism`; None when it is not upright."""
    kind, sizes, ((x, y, z), quat) = solid
    rows = p.getMatrixFromQuaternion(quat)
    if 1.0 - abs(rows[8]) > UPRIGHT:
        return None
    if kind == "box":
        half_x, half_y, half_z = sizes
        cos, sin = rows[0], rows[3]  # the box's own x axis in the world
    elif kind == "cylinder":
        half_x = half_y = sizes[0]
        half_z = sizes[1] / 2
        cos, sin = 1.0, 0.0
    else:
        return None
    return Prism(kind, x, y, cos, sin, half_x, half_y, z - half_z, z + half_z, math.hypot(half_x, half_y))


def fixed_prisms(world: World, skip: Iterable[str] = ()) -> list[Prism]:
    """The upright boxes and cylinders of the fixed bodies `world` made, less those named in `skip`."""
    skipped = set(skip)
    return [
        prism
        for info in world.bodies.values()
        if not info.movable and info.name not in skipped
        for solid in world.solids(info.body_id)
        if (prism := upright_prism(solid)) is not None
    ]


def overlap_in_height(a: Prism, b: Prism) -> bool:
    """`a` and `b` share more than OVERLAP of height."""
    return min(a.z_high, b.z_high) - max(a.z_low, b.z_low) > OVERLAP


def _box(x: float, half_x: float, half_y: float, z_low: float, z_high: float) -> Prism:
    return Prism("box", x, 0.0, 1.0, 0.0, half_x, half_y, z_low, z_high, math.hypot(half_x, half_y))


def robot_boxes(geometry: BaseGeometry) -> tuple[Prism, Prism]:
    """The base and the torso as boxes in the base's frame (the robot model's links)."""
    g = geometry
    torso_x = -g.length / 2 + g.torso_depth / 2
    return (
        _box(0.0, g.length / 2, g.width / 2, 0.0, g.height),
        _box(torso_x, g.torso_depth / 2, g.width / 2, g.height, g.torso_height),
    )


def _box_box(a: Prism, ax: float, ay: float, ac: float, as_: float, b: Prism) -> bool:
    """The separating-axis test: the two boxes overlap by more than OVERLAP along every axis."""
    dx, dy = b.x - ax, b.y - ay
    for nx, ny in ((ac, as_), (-as_, ac), (b.cos, b.sin), (-b.sin, b.cos)):
        reach_a = a.half_x * abs(nx * ac + ny * as_) + a.half_y * abs(-nx * as_ + ny * ac)
        reach_b = b.half_x * abs(nx * b.cos + ny * b.sin) + b.half_y * abs(-nx * b.sin + ny * b.cos)
        if reach_a + reach_b - abs(dx * nx + dy * ny) <= OVERLAP:
            return False
    return True


def _box_circle(a: Prism, ax: float, ay: float, ac: float, as_: float, b: Prism) -> bool:
    """The circle's centre lies within its radius less OVERLAP of the box."""
    dx, dy = b.x - ax, b.y - ay
    u, v = dx * ac + dy * as_, -dx * as_ + dy * ac  # the centre in the box's frame
    gap_u, gap_v = max(abs(u) - a.half_x, 0.0), max(abs(v) - a.half_y, 0.0)
    return math.hypot(gap_u, gap_v) < b.half_x - OVERLAP


def box_meets(a: Prism, ax: float, ay: float, ac: float, as_: float, b: Prism) -> bool:
    """The box `a`, its centre at (ax, ay) and its first axis at (ac, as_), overlaps the upright
    `b` in the plane by more than OVERLAP (the height is the caller's test)."""
    if math.hypot(b.x - ax, b.y - ay) >= a.reach + b.reach:
        return False
    test = _box_box if b.kind == "box" else _box_circle
    return test(a, ax, ay, ac, as_, b)


class BaseFootprint:
    """Refuses base poses at which the base or the torso stands inside a fixed upright body of
    `world` (made there as boxes or cylinders), skipping the bodies named in `skip` and the
    movable ones; build it once the scene is loaded."""

    def __init__(self, world: World, geometry: BaseGeometry, skip: Iterable[str] = ()) -> None:
        self.prisms = fixed_prisms(world, skip)
        self._parts = [
            (part, [s for s in self.prisms if overlap_in_height(part, s)]) for part in robot_boxes(geometry)
        ]
        self.refused = 0  # base poses refused here

    def blocks(self, base: tuple[float, float, float]) -> bool:
        """The robot's base or torso at `base` (x, y, yaw) overlaps a fixed body: surely in collision."""
        x, y, yaw = base
        c, s = math.cos(yaw), math.sin(yaw)
        for part, prisms in self._parts:
            px, py = x + c * part.x - s * part.y, y + s * part.x + c * part.y
            if any(box_meets(part, px, py, c, s, prism) for prism in prisms):
                self.refused += 1
                return True
        return False
