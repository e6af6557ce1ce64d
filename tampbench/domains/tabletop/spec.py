"""The tabletop problem (a scene, as `tampbench import pybullet-planning` writes it; the file is
read by `reading.py`) and its instance.

A problem is a fixed scene: surfaces (table tops, sinks, stoves; axis-aligned, at any height),
regions on them, fixed obstacles (boxes and cylinders), movable boxes and cylinders standing on
the surfaces at any yaw, and goals: objects on a region or a surface, at a pose, cleaned, cooked;
an object (or any object of a class) held; the base at its start or at a pose. An instance is the
scene with the seed asked for: every seed gives the same scene (a run's planner seed seeds the pose
generators).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

from tampbench.errors import ConfigError
from tampbench.manipulation.table import (
    CylinderObjects,
    TableSpec,
    table_from_dict,
    torso_height,
)

GRIPPER_LIMIT = 0.07  # metres: the widest face a side grasp closes on (the Panda's 8 cm less 1 cm)
NO_SURFACE_HEIGHT = 0.64  # metres: the torso of a problem with no surface stands as for the paper's table
POSE_TOLERANCE = (0.01, 0.05)  # metres and radians: an object at its goal pose
BASE_MARGIN = 0.3  # metres: the base's centre stays this far inside the room's walls
REACH = 1.0  # metres around the surfaces (and the start) where the base may stand
Box = tuple[float, float, float, float]  # x_min, x_max, y_min, y_max


@dataclass(frozen=True)
class Surface:
    name: str
    center: tuple[float, float]
    size: tuple[float, float]
    height: float
    kind: str = "table"  # table | sink (cleans what is put on it) | stove (cooks what is clean)

    @property
    def box(self) -> Box:
        return (
            self.center[0] - self.size[0] / 2,
            self.center[0] + self.size[0] / 2,
            self.center[1] - self.size[1] / 2,
            self.center[1] + self.size[1] / 2,
        )

    def holds(self, x: float, y: float) -> bool:
        """The point (x, y) lies on this surface's top (edges included)."""
        x_min, x_max, y_min, y_max = self.box
        return x_min <= x <= x_max and y_min <= y <= y_max


@dataclass(frozen=True)
class Region:
    name: str
    surface: str
    box: Box


@dataclass(frozen=True)
class Movable:
    """A movable box (half extents) or cylinder (radius, height) standing upright at (x, y, yaw)."""

    name: str
    shape: str  # "box" | "cylinder"
    dims: tuple[float, ...]
    x: float
    y: float
    yaw: float
    surface: str

    @property
    def height(self) -> float:
        return 2 * self.dims[2] if self.shape == "box" else self.dims[1]

    @property
    def radius(self) -> float:
        """Its footprint's circumscribed radius: the clearance put-downs and samplers keep."""
        return math.hypot(self.dims[0], self.dims[1]) if self.shape == "box" else self.dims[0]

    @property
    def half_width(self) -> float:
        """Half its narrowest horizontal side: the least room it needs about its axis."""
        return min(self.dims[0], self.dims[1]) if self.shape == "box" else self.dims[0]

    def footprint(self, yaw: float) -> tuple[float, float]:
        """Half extents along x and y of its footprint turned to `yaw` (world frame)."""
        if self.shape == "cylinder":
            return (self.dims[0], self.dims[0])
        c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
        return (c * self.dims[0] + s * self.dims[1], s * self.dims[0] + c * self.dims[1])

    def fits(self, box: Box, x: float, y: float, yaw: float) -> bool:
        """Whether its footprint at (x, y, yaw) lies within `box` (1 mm of slack)."""
        hx, hy = self.footprint(yaw)
        x_min, x_max, y_min, y_max = box
        slack = 1e-3
        return (
            x_min - slack <= x - hx
            and x + hx <= x_max + slack
            and y_min - slack <= y - hy
            and y + hy <= y_max + slack
        )

    def symmetries(self) -> tuple[float, ...] | None:
        """The turns about z that leave it as it is (a box: a half turn, a square one: quarter
        turns); None for a cylinder (any turn)."""
        if self.shape == "cylinder":
            return None
        if abs(self.dims[0] - self.dims[1]) < 1e-6:
            return (0.0, math.pi / 2, math.pi, -math.pi / 2)
        return (0.0, math.pi)

    def depth(self, approach: float) -> float:
        """Half the object's depth along a horizontal `approach` in its own frame (rad)."""
        if self.shape == "cylinder":
            return self.dims[0]
        return abs(math.cos(approach)) * self.dims[0] + abs(math.sin(approach)) * self.dims[1]

    def grasp_faces(self) -> tuple[float, ...]:
        """Approach directions of a side grasp in the object's frame (rad): along each axis whose
        crossing face the gripper can close on; any direction for a cylinder (empty tuple)."""
        if self.shape == "cylinder":
            return ()
        faces = []
        if 2 * self.dims[1] <= GRIPPER_LIMIT + 1e-6:  # approach along x, close across y
            faces += [0.0, math.pi]
        if 2 * self.dims[0] <= GRIPPER_LIMIT + 1e-6:
            faces += [math.pi / 2, -math.pi / 2]
        return tuple(faces)


@dataclass(frozen=True)
class Obstacle:
    """A fixed body's shapes: boxes (half x, y, z, x, y, z, yaw | qx, qy, qz, qw) and cylinders
    (r, h, x, y, z, yaw | qx, qy, qz, qw)."""

    name: str
    boxes: tuple[tuple[float, ...], ...]
    cylinders: tuple[tuple[float, ...], ...]


@dataclass(frozen=True)
class Goal:
    regions: tuple[tuple[str, str], ...] = ()  # (object, region or surface)
    poses: tuple[tuple[str, float, float, float], ...] = ()  # (object, x, y, yaw) at the end
    holding: tuple[str, ...] = ()  # one object, or a class's objects (any one of them)
    holding_class: str | None = None
    config: tuple[float, float, float] | None = None  # the base at the end; the start for `initial`
    cleaned: tuple[str, ...] = ()  # put down on a sink once at least
    cooked: tuple[str, ...] = ()  # put down on a stove once at least, after being cleaned
    class_regions: tuple[tuple[str, str, tuple[str, ...]], ...] = ()  # (class, region, its objects)

    def region_of(self, obj: str) -> str | None:
        """The region (or surface) `obj` must end in, or may end in for its class's goal."""
        where = dict(self.regions).get(obj)
        if where is None:
            where = next((r for _, r, members in self.class_regions if obj in members), None)
        return where

    @property
    def placed_in_regions(self) -> tuple[tuple[str, str], ...]:
        """(object, region) of every object with a goal region of its own or of its class."""
        members = tuple((o, r) for _, r, names in self.class_regions for o in names)
        return self.regions + members


@dataclass(frozen=True)
class TabletopSpec:
    name: str
    robot_start: tuple[float, float, float]
    surfaces: tuple[Surface, ...]
    regions: tuple[Region, ...]
    obstacles: tuple[Obstacle, ...]
    objects: tuple[Movable, ...]
    goal: Goal
    room: Box
    seeds: tuple[int, ...]
    source: dict[str, str] = field(default_factory=dict)
    approximations: tuple[str, ...] = ()
    arms: tuple[str, ...] = ("left", "right")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class TabletopInstance(CylinderObjects):
    """One problem: the scene and a seed. `table` is the room at the surfaces' height (what the
    shared samplers read a resting height from)."""

    problem: str
    seed: int
    robot_start: tuple[float, float, float]
    surfaces: tuple[Surface, ...]
    regions: tuple[Region, ...]
    obstacles: tuple[Obstacle, ...]
    objects: tuple[Movable, ...]  # type: ignore[assignment]
    goal: Goal
    room: Box
    table: TableSpec
    torso_height: float
    arms: tuple[str, ...] = ("left", "right")
    domain: str = "tabletop-v0"
    extra: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def surface(self, name: str) -> Surface:
        return next(s for s in self.surfaces if s.name == name)

    def place_box(self, where: str) -> Box:
        """The box of a region or a surface, by name."""
        for region in self.regions:
            if region.name == where:
                return region.box
        return self.surface(where).box

    @property
    def to_clean(self) -> tuple[str, ...]:
        """The objects the goal wants cleaned or cooked (cooking needs them clean)."""
        return tuple(sorted(set(self.goal.cleaned) | set(self.goal.cooked)))

    def kitchen_surface(self, kind: str) -> Surface:
        """The first surface of `kind` (sink, stove)."""
        return next(s for s in self.surfaces if s.kind == kind)

    def goal_place(self, obj: str) -> Box | None:
        """The box of the region (or surface) `obj` must end in, or None."""
        where = self.goal.region_of(obj)
        return None if where is None else self.place_box(where)

    def axis_box(self, obj: str, box: Box, margin: float = 0.0) -> Box:
        """Where the axis of `obj` may stand for some yaw to fit it in `box` (less its half width
        and `margin`; a box too narrow for that shrinks to its low edge)."""
        x_min, x_max, y_min, y_max = box
        r = self.obj(obj).half_width + margin
        return (x_min + r, max(x_min + r, x_max - r), y_min + r, max(y_min + r, y_max - r))

    def in_goal(self, obj: str, x: float, y: float, yaw: float) -> bool:
        box = self.goal_place(obj)
        return box is not None and self.obj(obj).fits(box, x, y, yaw)

    def at_goal_place(self, obj: str, x: float, y: float, yaw: float) -> bool:
        """`obj` at (x, y, yaw) stands at its goal place: in its goal region, or at its goal pose."""
        return self.in_goal(obj, x, y, yaw) or self.at_goal_pose(obj, x, y, yaw)

    def starts_in_goal(self, obj: str) -> bool:
        o = self.obj(obj)
        return self.at_goal_place(obj, o.x, o.y, o.yaw)

    def goal_pose(self, obj: str) -> tuple[float, float, float] | None:
        for name, x, y, yaw in self.goal.poses:
            if name == obj:
                return (x, y, yaw)
        return None

    def goal_yaws(self, obj: str) -> tuple[float, ...]:
        """The yaws `obj` may stand at on its goal pose (with its symmetries; () for any)."""
        goal = self.goal_pose(obj)
        turns = self.obj(obj).symmetries()
        if goal is None or turns is None:
            return ()
        return tuple(math.remainder(goal[2] + t, math.tau) for t in turns)

    def at_goal_pose(self, obj: str, x: float, y: float, yaw: float) -> bool:
        goal = self.goal_pose(obj)
        if goal is None or math.hypot(x - goal[0], y - goal[1]) > POSE_TOLERANCE[0]:
            return False
        yaws = self.goal_yaws(obj)
        return not yaws or min(abs(math.remainder(yaw - y0, math.tau)) for y0 in yaws) <= POSE_TOLERANCE[1]

    def surface_at(self, x: float, y: float) -> Surface | None:
        """The highest surface that holds the point (x, y), if any: a plate or a microwave standing
        on a table holds the points of its top, not the table beneath it."""
        return max((s for s in self.surfaces if s.holds(x, y)), key=lambda s: s.height, default=None)

    def surface_beneath(self, obj: str, x: float, y: float) -> Surface:
        """The surface under the point (x, y) where `obj` stands (the highest that holds the point;
        the object's own surface when none does)."""
        return self.surface_at(x, y) or self.surface(self.obj(obj).surface)

    def surface_holding(self, obj: str, x: float, y: float, yaw: float) -> Surface | None:
        """The surface `obj`'s footprint at (x, y, yaw) stands on whole, if any (the highest)."""
        under = [s for s in self.surfaces if self.obj(obj).fits(s.box, x, y, yaw)]
        return max(under, key=lambda s: s.height, default=None)


def generate(spec: TabletopSpec, seed: int) -> TabletopInstance:
    """The instance of `seed`: the scene as it is (the seed goes to the pose generators)."""
    x_min, x_max, y_min, y_max = spec.room
    height = max((s.height for s in spec.surfaces), default=NO_SURFACE_HEIGHT)
    table = TableSpec(
        center=((x_min + x_max) / 2, (y_min + y_max) / 2), size=(x_max - x_min, y_max - y_min), height=height
    )
    return TabletopInstance(
        problem=spec.name,
        seed=seed,
        robot_start=spec.robot_start,
        surfaces=spec.surfaces,
        regions=spec.regions,
        obstacles=spec.obstacles,
        objects=spec.objects,
        goal=spec.goal,
        room=spec.room,
        table=table,
        torso_height=torso_height(table, None),
        arms=spec.arms,
    )


def check_instance(instance: TabletopInstance) -> None:
    """Refuse a scene whose objects stand off their surface."""
    for o in instance.objects:
        s = instance.surface(o.surface)
        x_min, x_max, y_min, y_max = s.box
        if not (x_min <= o.x <= x_max and y_min <= o.y <= y_max):
            raise ConfigError(f"object `{o.name}` at ({o.x}, {o.y}) stands off its surface `{s.name}`")


def instance_from_dict(data: Any) -> TabletopInstance:
    """The inverse of `TabletopInstance.to_dict`."""
    goal = data["goal"]
    return TabletopInstance(
        problem=data["problem"],
        seed=int(data["seed"]),
        robot_start=tuple(data["robot_start"]),  # type: ignore[arg-type]
        surfaces=tuple(
            Surface(s["name"], tuple(s["center"]), tuple(s["size"]), s["height"], s.get("kind", "table"))  # type: ignore[arg-type]
            for s in data["surfaces"]
        ),
        regions=tuple(Region(r["name"], r["surface"], tuple(r["box"])) for r in data["regions"]),  # type: ignore[arg-type]
        obstacles=tuple(
            Obstacle(o["name"], tuple(map(tuple, o["boxes"])), tuple(map(tuple, o["cylinders"])))
            for o in data["obstacles"]
        ),
        objects=tuple(
            Movable(o["name"], o["shape"], tuple(o["dims"]), o["x"], o["y"], o["yaw"], o["surface"])
            for o in data["objects"]
        ),
        goal=Goal(
            tuple(map(tuple, goal["regions"])),  # type: ignore[arg-type]
            tuple(map(tuple, goal.get("poses", ()))),  # type: ignore[arg-type]
            tuple(goal["holding"]),
            goal["holding_class"],
            None if goal["config"] is None else tuple(goal["config"]),  # type: ignore[arg-type]
            tuple(goal.get("cleaned", ())),
            tuple(goal.get("cooked", ())),
            tuple((c, r, tuple(m)) for c, r, m in goal.get("class_regions", ())),
        ),
        room=tuple(data["room"]),  # type: ignore[arg-type]
        table=table_from_dict(data["table"]),
        torso_height=float(data["torso_height"]),
        arms=tuple(data.get("arms", ("left", "right"))),
        domain=data.get("domain", "tabletop-v0"),
        extra=dict(data.get("extra", {})),
    )
