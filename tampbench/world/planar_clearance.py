"""A cheap, conservative answer for base motions: is the robot far enough from everything?

While the base drives, the arms and what they hold are fixed in the base's frame, so the robot is a
rigid body that moves in the plane. Each of its links (and each held object) is bounded by a circle
in the base's frame with its height range; every other body by its boxes in the world (a body
made of several boxes, such as the walls of a room, by each of them). A base pose
whose circles keep `margin` off every box whose height range they share cannot touch that box: it
is free without asking pybullet. Anything closer is left to the full check, which also stays the
judge of what does not change with the base (self collision, held objects against the robot), so
a pose is certified only after one full check of the same configuration found it free.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pybullet as p

from tampbench.world.collision import CollisionChecker
from tampbench.world.robot import Base, RobotConf

MARGIN = 0.03  # metres: pybullet's contact threshold (0.02) and the checker's margin, with room to spare


class PlanarClearance:
    """Free-space certificates for `conf`'s arms and held objects at any base pose, in the scene
    as loaded into `checker` (call after loading it, and make a new one when the scene changes)."""

    def __init__(self, checker: CollisionChecker, conf: RobotConf, margin: float = MARGIN) -> None:
        self.checker = checker
        self.conf = conf
        self.certified = 0  # poses answered here, without a pybullet check
        self._trusted = False  # a full check of this configuration has found it free
        circles, boxes, pairs = self._geometry(margin)
        self._outer = _bounds(circles, boxes) if pairs.any() else None
        # kept as plain floats: clear() is called per state of every base motion, on a few boxes
        self._plane = [(float(b[0]), float(b[1]), float(b[3]), float(b[4])) for b in boxes]
        self._rings = [(float(c[0]), float(c[1]), float(c[2])) for c in circles]
        self._pair_rows = [[bool(v) for v in row] for row in pairs]

    def _geometry(self, margin: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        checker, robot, client = self.checker, self.checker.robot, self.checker.world.client
        checker.robot.set_conf(self.conf.with_base((0.0, 0.0, 0.0)))
        checker.place_held_objects()
        held = {self.checker.world.bodies[name].body_id for name in checker.held_names()}
        moving = [(body, link) for body in (robot.body, *held) for link in _links(body, client)]
        circles = []
        for body, link in moving:
            lo, hi = p.getAABB(body, link, physicsClientId=client)
            if all(h - lo_ <= 0.0 for lo_, h in zip(lo, hi, strict=True)):
                continue  # a link without a collision shape
            centre = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2)
            circles.append((*centre, math.hypot(hi[0] - lo[0], hi[1] - lo[1]) / 2 + margin, lo[2], hi[2]))
        boxes = []
        for info in self.checker.world.bodies.values():
            if info.body_id == robot.body or info.body_id in held:
                continue
            parts = self.checker.world.part_boxes(info.body_id)  # walls: four boxes, not the room
            if parts is None:
                links = _links(info.body_id, client)
                parts = [p.getAABB(info.body_id, link, physicsClientId=client) for link in links]
            boxes += [(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]) for lo, hi in parts]
        c = np.array(circles, dtype=float).reshape(-1, 5)
        b = np.array(boxes, dtype=float).reshape(-1, 6)
        # the (circle, box) pairs whose height ranges meet: only those can ever touch
        pairs = (c[:, None, 3] <= b[None, :, 5] + margin) & (b[None, :, 2] - margin <= c[:, None, 4])
        rows, cols = pairs.any(axis=1), pairs.any(axis=0)
        return c[rows], b[cols], pairs[rows][:, cols]

    def clear(self, base: Base) -> bool:
        """True when no circle at `base` comes within the margin of a box it shares heights with."""
        if self._outer is None:
            return True  # nothing shares heights with the robot
        x, y, yaw = base
        cos, sin = math.cos(yaw), math.sin(yaw)
        cx, cy, radius, (x0, y0, x1, y1) = self._outer
        px, py = x + cos * cx - sin * cy, y + sin * cx + cos * cy
        if _box_distance2(px, py, x0, y0, x1, y1) > radius * radius:
            return True  # the whole robot is clear of everything at once (most states far away)
        reach = radius * radius
        circles: list[tuple[float, float, float]] | None = None
        # `_box_distance2` written out in both loops: the calls made this test 1.6 times slower
        # (benchmarks/base_clearance.py: 10.5 against 6.6 us a call in rearrangement_10)
        for column, (bx0, by0, bx1, by1) in enumerate(self._plane):
            dx = bx0 - px if px < bx0 else px - bx1 if px > bx1 else 0.0
            dy = by0 - py if py < by0 else py - by1 if py > by1 else 0.0
            if dx * dx + dy * dy > reach:
                continue  # out of the robot's one circle (in a room: its walls, mostly)
            if circles is None:  # the circles at this base, once a box is near
                circles = [(x + cos * a - sin * b, y + sin * a + cos * b, r) for a, b, r in self._rings]
            for row, (qx, qy, r) in enumerate(circles):
                if not self._pair_rows[row][column]:
                    continue
                dx = bx0 - qx if qx < bx0 else qx - bx1 if qx > bx1 else 0.0
                dy = by0 - qy if qy < by0 else qy - by1 if qy > by1 else 0.0
                if dx * dx + dy * dy <= r * r:
                    return False
        return True

    def is_free(self, base: Sequence[float]) -> bool:
        """The checker's answer for `conf` at `base` (x, y, yaw), without asking it where a
        certificate holds: the validity of a base motion."""
        if self._trusted and self.clear(base):  # type: ignore[arg-type]
            self.certified += 1
            return True
        free = self.checker.is_free(self.conf.with_base(base))  # type: ignore[arg-type]
        self._trusted = self._trusted or free
        return free


def _links(body: int, client: int) -> range:
    return range(-1, p.getNumJoints(body, physicsClientId=client))


def _box_distance2(x: float, y: float, x0: float, y0: float, x1: float, y1: float) -> float:
    """The squared distance from a point to an axis-aligned box in the plane."""
    dx = max(x0 - x, 0.0, x - x1)
    dy = max(y0 - y, 0.0, y - y1)
    return dx * dx + dy * dy


def _bounds(c: np.ndarray, b: np.ndarray) -> tuple[float, float, float, tuple[float, float, float, float]]:
    """One circle around all the circles `c` that matter and one box around all the boxes `b`."""
    cx, cy = float(c[:, 0].mean()), float(c[:, 1].mean())
    radius = float((np.hypot(c[:, 0] - cx, c[:, 1] - cy) + c[:, 2]).max())
    box = (float(b[:, 0].min()), float(b[:, 1].min()), float(b[:, 3].max()), float(b[:, 4].max()))
    return cx, cy, radius, box
