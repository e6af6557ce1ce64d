"""A cabinet with a real prismatic drawer, built with `createMultiBody` (pybullet_data has none).

The carcass (top, bottom, sides, back) is one static body open towards -x; the drawer is the single
link of a second body, on a prismatic joint along -x, with a bottom, a front panel, low side and
back walls and an upright handle bar in front of the panel (taken with a side grasp). The joint value
is how far the drawer is pulled.
"""

from __future__ import annotations

import pybullet as p

from tampbench.domains.drawer.cabinet_spec import CabinetSpec
from tampbench.world.transforms import IDENTITY_QUAT, Vec3
from tampbench.world.world import World

__all__ = ["Cabinet", "CabinetSpec"]


def _boxes(world: World, boxes: list[tuple[Vec3, Vec3]], rgba: tuple[float, ...]) -> tuple[int, int]:
    half = [b[0] for b in boxes]
    frames = [b[1] for b in boxes]
    collision = p.createCollisionShapeArray(
        [p.GEOM_BOX] * len(boxes),
        halfExtents=half,
        collisionFramePositions=frames,
        physicsClientId=world.client,
    )
    visual = p.createVisualShapeArray(
        [p.GEOM_BOX] * len(boxes),
        halfExtents=half,
        visualFramePositions=frames,
        rgbaColors=[rgba] * len(boxes),
        physicsClientId=world.client,
    )
    return collision, visual


class Cabinet:
    """The two bodies of a cabinet in a `World`; `set_pull(d)` slides the drawer out by d metres."""

    def __init__(self, world: World, spec: CabinetSpec) -> None:
        self.world, self.spec = world, spec
        s, w = spec, spec.wall
        hx, hy, hz = s.depth / 2, s.width / 2, s.height / 2
        origin = (s.front_x + hx, s.center_y, s.base_z + hz)  # the carcass centre
        carcass = [
            ((hx, hy, w / 2), (0, 0, hz - w / 2)),
            ((hx, hy, w / 2), (0, 0, -hz + w / 2)),
            ((hx, w / 2, hz), (0, hy - w / 2, 0)),
            ((hx, w / 2, hz), (0, -hy + w / 2, 0)),
            ((w / 2, hy, hz), (hx - w / 2, 0, 0)),
        ]
        collision, visual = _boxes(world, carcass, (0.55, 0.35, 0.2, 1.0))
        self.carcass = p.createMultiBody(
            0, collision, visual, origin, IDENTITY_QUAT, physicsClientId=world.client
        )
        # the drawer, in its link frame at the carcass centre (closed)
        dx, dy = hx - w - 0.005, hy - w - 0.005
        floor = -hz + w + 0.005 + w / 2
        walls = s.drawer_wall_height
        bx, by, bz = (s.handle_position[i] - origin[i] for i in range(3))  # the bar, in the link frame
        top = floor + w / 2  # the drawer's floor, where the walls stand
        parts = [
            ((dx, dy, w / 2), (0.0, 0, floor)),  # bottom
            ((w / 2, hy - w - 0.005, hz - w - 0.005), (-hx + w / 2, 0, 0)),  # front panel
            ((dx, w / 2, walls / 2), (0, dy - w / 2, top + walls / 2)),
            ((dx, w / 2, walls / 2), (0, -dy + w / 2, top + walls / 2)),
            ((w / 2, dy, walls / 2), (dx - w / 2, 0, top + walls / 2)),
            ((0.012, 0.012, 0.05), (bx, by, bz)),  # an upright handle bar
            ((0.0115, 0.008, 0.008), (bx + 0.0235, by, bz + 0.038)),  # its two posts
            ((0.0115, 0.008, 0.008), (bx + 0.0235, by, bz - 0.038)),
        ]
        link_collision, link_visual = _boxes(world, parts, (0.8, 0.6, 0.35, 1.0))
        self.drawer = p.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=-1,
            baseVisualShapeIndex=-1,
            basePosition=origin,
            linkMasses=[1.0],
            linkCollisionShapeIndices=[link_collision],
            linkVisualShapeIndices=[link_visual],
            linkPositions=[(0, 0, 0)],
            linkOrientations=[IDENTITY_QUAT],
            linkInertialFramePositions=[(0, 0, 0)],
            linkInertialFrameOrientations=[IDENTITY_QUAT],
            linkParentIndices=[0],
            linkJointTypes=[p.JOINT_PRISMATIC],
            linkJointAxis=[(-1, 0, 0)],
            physicsClientId=world.client,
        )
        self.pull = 0.0

    def set_pull(self, distance: float) -> None:
        if not 0.0 <= distance <= self.spec.travel + 1e-9:
            raise ValueError(f"pull {distance} outside [0, {self.spec.travel}]")
        p.resetJointState(self.drawer, 0, distance, physicsClientId=self.world.client)
        self.pull = distance

    def handle(self) -> Vec3:
        x, y, z = self.spec.handle_position
        return (x - self.pull, y, z)

    def drawer_contacts(self, body: int, margin: float = 0.0) -> list[float]:
        """Distances of the contacts between the drawer and `body` (negative: penetration)."""
        p.performCollisionDetection(physicsClientId=self.world.client)
        return [
            c[8]
            for c in p.getContactPoints(bodyA=self.drawer, bodyB=body, physicsClientId=self.world.client)
            if c[8] < margin
        ]
