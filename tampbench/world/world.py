"""A `World` owns one pybullet DIRECT client and the bodies in it; close it (or use `with`)."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from types import TracebackType

import pybullet as p

from tampbench.world.transforms import IDENTITY_QUAT, Pose, Vec3, multiply

Solid = tuple[str, tuple[float, ...], Pose]


@dataclass(frozen=True)
class BodyInfo:
    """A body of the world with what collision checking needs to know of it."""

    name: str
    body_id: int
    movable: bool


_ORIGIN: Pose = ((0.0, 0.0, 0.0), IDENTITY_QUAT)


class World:
    """One pybullet physics client in DIRECT mode; no global state, several worlds may coexist."""

    def __init__(self) -> None:
        self.client = p.connect(p.DIRECT)
        if self.client < 0:
            raise RuntimeError("pybullet could not start a DIRECT client")
        self._tmpdir = tempfile.mkdtemp(prefix="tampbench-world-")
        self.bodies: dict[str, BodyInfo] = {}
        # the primitive shapes of each body made here: (kind "box" or "cylinder", sizes, pose in
        # the body's frame); box sizes are half extents, a cylinder's are (radius, height)
        self._solids: dict[int, tuple[Solid, ...]] = {}
        self._closers: list[Callable[[], None]] = []

    # context manager -------------------------------------------------------------------------
    def __enter__(self) -> World:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def on_close(self, closer: Callable[[], None]) -> None:
        """Run `closer` when the world closes (helpers that own a client of their own)."""
        self._closers.append(closer)

    def close(self) -> None:
        for closer in reversed(self._closers):
            closer()
        self._closers.clear()
        if self.client >= 0:
            p.disconnect(physicsClientId=self.client)
            self.client = -1
        shutil.rmtree(self._tmpdir, ignore_errors=True)

    # bodies ----------------------------------------------------------------------------------
    def write_file(self, name: str, text: str) -> str:
        path = os.path.join(self._tmpdir, name)
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text)
        return path

    def add_box(
        self,
        name: str,
        half_extents: Vec3,
        pose: Pose,
        *,
        movable: bool,
        rgba: tuple[float, float, float, float] = (0.7, 0.55, 0.4, 1.0),
    ) -> int:
        collision = p.createCollisionShape(p.GEOM_BOX, halfExtents=half_extents, physicsClientId=self.client)
        visual = p.createVisualShape(
            p.GEOM_BOX, halfExtents=half_extents, rgbaColor=rgba, physicsClientId=self.client
        )
        body = self._add(name, collision, visual, pose, movable)
        self._solids[body] = (("box", tuple(half_extents), _ORIGIN),)
        return body

    def add_cylinder(
        self,
        name: str,
        radius: float,
        height: float,
        pose: Pose,
        *,
        movable: bool,
        rgba: tuple[float, float, float, float] = (0.2, 0.4, 0.8, 1.0),
    ) -> int:
        collision = p.createCollisionShape(
            p.GEOM_CYLINDER, radius=radius, height=height, physicsClientId=self.client
        )
        visual = p.createVisualShape(
            p.GEOM_CYLINDER,
            radius=radius,
            length=height,
            rgbaColor=rgba,
            physicsClientId=self.client,
        )
        body = self._add(name, collision, visual, pose, movable)
        self._solids[body] = (("cylinder", (radius, height), _ORIGIN),)
        return body

    def add_boxes(
        self,
        name: str,
        boxes: list[tuple[Vec3, Pose]],
        pose: Pose,
        *,
        movable: bool,
        rgba: tuple[float, float, float, float] = (0.7, 0.55, 0.4, 1.0),
    ) -> int:
        """One body made of boxes, each (half extents, pose in the body's frame): a bowl, a tray."""
        halves = [list(h) for h, _ in boxes]
        positions = [list(b[0]) for _, b in boxes]
        orientations = [list(b[1]) for _, b in boxes]
        types = [p.GEOM_BOX] * len(boxes)
        collision = p.createCollisionShapeArray(
            types, halfExtents=halves, collisionFramePositions=positions,
            collisionFrameOrientations=orientations, physicsClientId=self.client,
        )
        # (colours passed to createVisualShapeArray crash pybullet 3.2.7: set them afterwards)
        visual = p.createVisualShapeArray(
            types, halfExtents=halves, visualFramePositions=positions,
            visualFrameOrientations=orientations, physicsClientId=self.client,
        )
        body = self._add(name, collision, visual, pose, movable)
        p.changeVisualShape(body, -1, rgbaColor=list(rgba), physicsClientId=self.client)
        self._solids[body] = tuple(("box", tuple(h), part) for h, part in boxes)
        return body

    def solids(self, body_id: int) -> list[Solid]:
        """The primitive shapes of a body made by `add_box`, `add_cylinder` or `add_boxes`, each
        with its pose in the world where the body stands now; [] for a body made elsewhere."""
        shapes = self._solids.get(body_id, ())
        if not shapes:
            return []
        base = p.getBasePositionAndOrientation(body_id, physicsClientId=self.client)
        return [(kind, sizes, multiply(base, local)) for kind, sizes, local in shapes]  # type: ignore[arg-type]

    def part_boxes(self, body_id: int) -> list[tuple[Vec3, Vec3]] | None:
        """The world-aligned bounds (low, high corners) of each box of a body made of several, where
        it stands now; None for any other body. Tighter than the body's one AABB: four walls around
        a room are four thin boxes, not the room."""
        solids = self.solids(body_id)
        if len(solids) < 2:
            return None
        bounds = []
        for _, half, (centre, quat) in solids:
            rows = p.getMatrixFromQuaternion(quat)
            reach = [sum(abs(rows[3 * i + j]) * half[j] for j in range(3)) for i in range(3)]
            bounds.append(
                (
                    (centre[0] - reach[0], centre[1] - reach[1], centre[2] - reach[2]),
                    (centre[0] + reach[0], centre[1] + reach[1], centre[2] + reach[2]),
                )
            )
        return bounds

    def add_visual_box(self, half_extents: Vec3, pose: Pose, rgba: tuple[float, float, float, float]) -> int:
        """A body with no collision shape (table legs, markers): seen in pictures, never checked."""
        visual = p.createVisualShape(
            p.GEOM_BOX, halfExtents=half_extents, rgbaColor=rgba, physicsClientId=self.client
        )
        return p.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=-1,
            baseVisualShapeIndex=visual,
            basePosition=pose[0],
            baseOrientation=pose[1],
            physicsClientId=self.client,
        )

    def _add(self, name: str, collision: int, visual: int, pose: Pose, movable: bool) -> int:
        if name in self.bodies:
            raise ValueError(f"body `{name}` already exists")
        body_id = p.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=collision,
            baseVisualShapeIndex=visual,
            basePosition=pose[0],
            baseOrientation=pose[1],
            physicsClientId=self.client,
        )
        self.bodies[name] = BodyInfo(name, body_id, movable)
        return body_id

    def register(self, name: str, body_id: int, *, movable: bool = False) -> int:
        """Name a body that was created directly with pybullet on this world's client."""
        if name in self.bodies:
            raise ValueError(f"body `{name}` already exists")
        self.bodies[name] = BodyInfo(name, body_id, movable)
        return body_id

    def load_urdf(self, name: str, path: str, *, flags: int = 0) -> int:
        body_id = p.loadURDF(path, useFixedBase=True, flags=flags, physicsClientId=self.client)
        self.bodies[name] = BodyInfo(name, body_id, movable=False)
        return body_id

    def set_pose(self, name: str, pose: Pose) -> None:
        p.resetBasePositionAndOrientation(
            self.bodies[name].body_id, pose[0], pose[1], physicsClientId=self.client
        )

    def get_pose(self, name: str) -> Pose:
        position, orientation = p.getBasePositionAndOrientation(
            self.bodies[name].body_id, physicsClientId=self.client
        )
        return (tuple(position), tuple(orientation))  # type: ignore[return-value]

    def movable_names(self) -> list[str]:
        return [b.name for b in self.bodies.values() if b.movable]

    def name_of(self, body_id: int) -> str | None:
        for info in self.bodies.values():
            if info.body_id == body_id:
                return info.name
        return None
