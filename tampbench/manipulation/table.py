"""Tables and the cylinders on them: spec pieces, the scene with the robot, resting poses.

Shared by every domain whose objects stand on tables (a domain's instance has a `table` and
`objects` made of `Cylinder`s, with the `CylinderObjects` lookups).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from tampbench.contract.reader import Section, numbers, positive

if TYPE_CHECKING:  # pybullet loads only where a scene is built (not for reading a problem file)
    from tampbench.world.collision import CollisionChecker
    from tampbench.world.ik import ArmIK
    from tampbench.world.robot import Robot
    from tampbench.world.transforms import Pose
    from tampbench.world.world import World

BASE_MARGIN = 1.6  # metres around the table where base poses are drawn (the start's own place added)
BASE_HALF_LENGTH = 0.25  # metres: half the base's shorter side (`BaseGeometry.length`)
# The torso lift, as the paper's PR2 has one (0.31 m of travel): the arm mounts stand
# TORSO_ABOVE_TABLE above the table top (`auto`, the default), as the lowest mount, TORSO_MOUNT,
# stands above the paper's 0.64 m table, within the lift's travel; a problem may set a height.
# Measured on the dense-table family (docs/benchmarks.md): with the mounts fixed at 0.72 m, a 0.80 m
# table solved 3/10 (IK a third of each run, reaching up); lifted to 0.88 m, as the 0.64 m one.
TORSO_MOUNT = 0.72  # metres: the arm mounts' height with the torso down
TORSO_LIFT = 0.31  # metres of travel above TORSO_MOUNT
TORSO_ABOVE_TABLE = 0.08  # metres: TORSO_MOUNT above the 0.64 m table
GRIPPER_OPENING = 0.08  # metres; objects must be thinner than this (less 1 cm) to be grasped
REST_GAP = 0.002  # objects rest this far above the table top, so resting is not touching
TARGET_RGBA = (0.85, 0.15, 0.15, 1.0)
OBJECT_RGBA = (0.2, 0.45, 0.85, 1.0)


@dataclass(frozen=True)
class Cylinder:
    name: str
    x: float
    y: float
    radius: float
    height: float


@dataclass(frozen=True)
class TableSpec:
    center: tuple[float, float]
    size: tuple[float, float]
    height: float  # height of the top surface
    thickness: float = 0.04


class CylinderObjects:
    """Lookups for an instance whose `objects` are `Cylinder`s (shared by the domains' instances)."""

    objects: tuple[Cylinder, ...]

    @property
    def object_names(self) -> list[str]:
        return [o.name for o in self.objects]

    def obj(self, name: str) -> Cylinder:
        for o in self.objects:
            if o.name == name:
                return o
        raise KeyError(name)


def table_from_dict(data: Any) -> TableSpec:
    """The inverse of `asdict(table)` (instances travel to run processes as JSON)."""
    return TableSpec(
        center=tuple(data["center"]),  # type: ignore[arg-type]
        size=tuple(data["size"]),  # type: ignore[arg-type]
        height=float(data["height"]),
        thickness=float(data["thickness"]),
    )


def read_table(section: Section, center: list[float], size: list[float], height: float) -> TableSpec:
    """A problem file's `table:` mapping (the defaults as given): its centre, size (both sides
    > 0) and height; other keys are refused."""
    table = TableSpec(
        center=tuple(section.take("center", list, center, numbers(2))),  # type: ignore[arg-type]
        size=tuple(section.take("size", list, size, numbers(2))),  # type: ignore[arg-type]
        height=section.take("height", float, height, positive),
    )
    if min(table.size) <= 0:
        raise section.error("size", f"both sides must be > 0, got {list(table.size)}")
    section.finish()
    return table


def read_torso(section: Section) -> float | str | None:
    """A problem file's `torso`: a height of the arm mounts within the lift's travel, or `auto`
    (None when absent: `auto` too)."""

    def check(value: Any) -> str | None:
        if value == "auto":
            return None
        if isinstance(value, float) and TORSO_MOUNT <= value <= TORSO_MOUNT + TORSO_LIFT:
            return None
        return (
            f"expected `auto` or a height of the arm mounts between {TORSO_MOUNT} and "
            f"{TORSO_MOUNT + TORSO_LIFT:.2f} m, got {value!r}"
        )

    return section.take("torso", (float, str), None, check)  # type: ignore[no-any-return]


def torso_height(table: TableSpec, torso: float | str | None) -> float:
    """The arm mounts' height for `torso` over `table` (None and `auto`: TORSO_ABOVE_TABLE above
    it, within the lift's travel)."""
    if isinstance(torso, float):
        return torso
    return min(TORSO_MOUNT + TORSO_LIFT, max(TORSO_MOUNT, round(table.height + TORSO_ABOVE_TABLE, 4)))


def off_table(table: TableSpec, x: float, y: float, radius: float) -> bool:
    """Whether a cylinder of `radius` at (x, y) overhangs the table's edge."""
    return (
        abs(x - table.center[0]) > table.size[0] / 2 - radius
        or abs(y - table.center[1]) > table.size[1] / 2 - radius
    )


def graspable_radius(value: float) -> str | None:
    """Why a cylinder of this radius cannot be grasped (not > 0, or too wide), or None."""
    if value <= 0:
        return f"must be > 0, got {value}"
    if 2 * value >= GRIPPER_OPENING - 0.01:
        return (
            f"objects must be thinner than the gripper's opening ({GRIPPER_OPENING * 100:.0f} cm) "
            f"less 1 cm: radius {value} is too large (at most 0.034)"
        )
    return None


def number_pair(value: Any) -> tuple[float, float]:
    """A value or a [low, high] list of a spec, as (low, high)."""
    if isinstance(value, list):
        return (float(value[0]), float(value[1]))
    return (float(value), float(value))


def arms_check(value: Any) -> str | None:
    if value and all(a in ("left", "right") for a in value) and len(set(value)) == len(value):
        return None
    return f"expected a non-empty list of distinct arms from [left, right], got {value!r}"


def seeds_check(value: Any) -> str | None:
    if value and all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in value):
        return None
    return f"expected a non-empty list of non-negative integers, got {value!r}"


def resting_pose(table: TableSpec, obj: Cylinder, x: float, y: float) -> Pose:
    from tampbench.world.transforms import IDENTITY_QUAT  # here: reading a problem needs no pybullet

    return ((x, y, table.height + obj.height / 2 + REST_GAP), IDENTITY_QUAT)


def add_table(world: World, table: TableSpec, name: str = "table") -> None:
    from tampbench.world.transforms import IDENTITY_QUAT

    half = (table.size[0] / 2, table.size[1] / 2, table.thickness / 2)
    top = ((table.center[0], table.center[1], table.height - table.thickness / 2), IDENTITY_QUAT)
    world.add_box(name, half, top, movable=False, rgba=(0.72, 0.58, 0.42, 1.0))
    leg_height = table.height - table.thickness
    for sx in (-1, 1):
        for sy in (-1, 1):
            leg = (
                (
                    table.center[0] + sx * (half[0] - 0.04),
                    table.center[1] + sy * (half[1] - 0.04),
                    leg_height / 2,
                ),
                IDENTITY_QUAT,
            )
            world.add_visual_box((0.025, 0.025, leg_height / 2), leg, (0.5, 0.4, 0.3, 1.0))


@dataclass
class Scene:
    """The world of one instance with the robot, its IK solver and a collision checker."""

    world: World
    robot: Robot
    ik: ArmIK
    checker: CollisionChecker
    instance: Any  # the domain's instance: its `table` and `objects` (`Cylinder`s) at least
    camera_yaw: float = 50.0  # degrees: where pictures look from (pybullet's yaw about the target)

    def close(self) -> None:
        self.world.close()

    def camera(self, distance: float | None = None) -> tuple[tuple[float, float, float], float]:
        """Where pictures look (a point) and from how far (default 2.4 m)."""
        table = self.instance.table
        return (table.center[0] - 0.25, table.center[1], table.height * 0.6), distance or 2.4

    def initial_object_poses(self) -> dict[str, Pose]:
        return {o.name: resting_pose(self.instance.table, o, o.x, o.y) for o in self.instance.objects}


def build_table_scene(
    instance: Any, margin: float, add_bodies: Callable[[World], None], camera_yaw: float = 50.0
) -> Scene:
    """A new world with the bodies `add_bodies` puts in it, the robot, its IK and a collision
    checker (`margin`: how close counts as touching); the world is closed if building fails."""
    from tampbench.world.collision import CollisionChecker
    from tampbench.world.ik import ArmIK
    from tampbench.world.robot import Robot
    from tampbench.world.robot_model import BaseGeometry
    from tampbench.world.world import World

    world = World()
    try:
        add_bodies(world)
        torso = getattr(instance, "torso_height", None)
        robot = Robot(world, None if torso is None else BaseGeometry(torso_height=torso))
        ik = ArmIK(world)
        checker = CollisionChecker(world, robot, margin=margin)
    except Exception:
        world.close()
        raise
    return Scene(world, robot, ik, checker, instance, camera_yaw)


def cylinders_on_table(instance: Any, margin: float = 0.004) -> Scene:
    """The scene of an instance that is upright cylinders on one table (`table`, `objects`, the
    `target` coloured, `robot_start`, `torso_height` if any): the cluttered table's, and a plugin's
    of the same kind."""

    def add_bodies(world: World) -> None:
        add_table(world, instance.table)
        for obj in instance.objects:
            rgba = TARGET_RGBA if obj.name == getattr(instance, "target", None) else OBJECT_RGBA
            pose = resting_pose(instance.table, obj, obj.x, obj.y)
            world.add_cylinder(obj.name, obj.radius, obj.height, pose, movable=True, rgba=rgba)

    return build_table_scene(instance, margin, add_bodies)
