"""The tabletop problem file (a scene, as `tampbench import pybullet-planning` writes it) and its
instance.

A problem is a fixed scene: surfaces (table tops, axis-aligned), regions on them, fixed obstacles
(boxes and cylinders), movable boxes and cylinders standing on the surfaces at any yaw, and goals:
objects on a region or a surface, an object (or any object of a class) held, the base at its
start or at a pose. An instance is the scene with a seed (which seeds the pose generators only).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

from tampbench.contract.names import pddl_name_problem
from tampbench.contract.reader import Section, numbers, one_of, positive
from tampbench.errors import ConfigError
from tampbench.manipulation.table import (
    CylinderObjects,
    TableSpec,
    arms_check,
    seeds_check,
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

    def kitchen_box(self, obj: str, kind: str) -> Box:
        """Where the axis of `obj` may be put down on the first surface of `kind` (sink, stove)."""
        surface = next(s for s in self.surfaces if s.kind == kind)
        x_min, x_max, y_min, y_max = surface.box
        r = self.obj(obj).radius + 0.02
        return (x_min + r, max(x_min + r, x_max - r), y_min + r, max(y_min + r, y_max - r))

    def goal_box(self, obj: str) -> Box | None:
        """Where the axis of `obj` must end (its goal region, less its radius), or None."""
        where = dict(self.goal.regions).get(obj)
        if where is None:
            return None
        x_min, x_max, y_min, y_max = self.place_box(where)
        r = self.obj(obj).radius
        return (x_min + r, max(x_min + r, x_max - r), y_min + r, max(y_min + r, y_max - r))

    def in_goal(self, obj: str, x: float, y: float) -> bool:
        box = self.goal_box(obj)
        return box is not None and box[0] - 1e-6 <= x <= box[1] + 1e-6 and box[2] - 1e-6 <= y <= box[3] + 1e-6

    def starts_in_goal(self, obj: str) -> bool:
        o = self.obj(obj)
        return self.in_goal(obj, o.x, o.y) or self.at_goal_pose(obj, o.x, o.y, o.yaw)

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

    def surface_under(self, x: float, y: float, radius: float) -> Surface | None:
        """The surface a footprint of `radius` at (x, y) stands on whole, if any."""
        for s in self.surfaces:
            x_min, x_max, y_min, y_max = s.box
            if x_min + radius <= x <= x_max - radius and y_min + radius <= y <= y_max - radius:
                return s
        return None


def _pair(value: Any) -> str | None:
    return numbers(2)(value) or (None if min(value) > 0 else f"both must be > 0, got {value}")


def read_spec(section: Section, name: str) -> TabletopSpec:
    """Validate a tabletop problem mapping (already past its `domain` key)."""
    source = section.take("source", dict, {})
    approximations = tuple(str(a) for a in section.take("approximations", list, []))
    start = tuple(section.take("robot_start", list, check=numbers(3)))
    surfaces = []
    surf_s = section.section("surfaces", required=False)
    for key in list(surf_s.data):
        s = surf_s.section(key)
        surfaces.append(
            Surface(
                _name(surf_s, key),
                tuple(s.take("center", list, check=numbers(2))),  # type: ignore[arg-type]
                tuple(s.take("size", list, check=_pair)),  # type: ignore[arg-type]
                s.take("height", float, check=positive),
                s.take("kind", str, "table", one_of("table", "sink", "stove")),
            )
        )
        s.finish()
    surf_s.finish()
    by_surface = {s.name: s for s in surfaces}
    regions = []
    reg_s = section.section("regions", required=False)
    for key in list(reg_s.data):
        r = reg_s.section(key)
        surface = r.take("surface", str)
        if surface not in by_surface:
            raise r.error("surface", f"no surface `{surface}`; the surfaces: {', '.join(by_surface)}")
        box = tuple(r.take("box", list, check=_box))
        r.finish()
        regions.append(Region(_name(reg_s, key), surface, box))  # type: ignore[arg-type]
    reg_s.finish()
    obstacles = []
    obs_s = section.section("obstacles", required=False)
    for key in list(obs_s.data):
        o = obs_s.section(key)
        boxes = tuple(tuple(float(v) for v in row) for row in o.take("boxes", list, [], _rows(3)))
        cylinders = tuple(tuple(float(v) for v in row) for row in o.take("cylinders", list, [], _rows(2)))
        o.finish()
        obstacles.append(Obstacle(str(key), boxes, cylinders))
    obs_s.finish()
    objects = []
    obj_s = section.section("objects", required=False)
    for key in list(obj_s.data):
        objects.append(_read_object(obj_s, key, by_surface))
    obj_s.finish()
    goal = _read_goal(section.section("goal"), {o.name for o in objects}, by_surface, regions, start)
    seeds = tuple(section.take("seeds", list, [0], seeds_check))
    arms = tuple(section.take("arms", list, ["left", "right"], arms_check))
    section.finish()
    return TabletopSpec(
        name=name,
        robot_start=start,  # type: ignore[arg-type]
        surfaces=tuple(surfaces),
        regions=tuple(regions),
        obstacles=tuple(obstacles),
        objects=tuple(objects),
        goal=goal,
        room=_room(surfaces, obstacles, start),
        seeds=seeds,
        source={str(k): str(v) for k, v in source.items()},
        approximations=approximations,
        arms=arms,
    )


def _name(section: Section, key: Any) -> str:
    problem = pddl_name_problem(key) if isinstance(key, str) else "must be a name"
    if problem:
        raise section.error(str(key), problem)
    return str(key)


def _box(value: Any) -> str | None:
    problem = numbers(4)(value)
    if problem:
        return problem
    return (
        None
        if value[0] < value[1] and value[2] < value[3]
        else f"expected x_min < x_max, y_min < y_max, got {value}"
    )


def _rows(sizes: int) -> Any:
    def check(value: Any) -> str | None:
        for row in value:
            if not (
                isinstance(row, list)
                and len(row) in (sizes + 4, sizes + 7)
                and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in row)
            ):
                return f"expected rows of {sizes + 4} or {sizes + 7} numbers, got {row!r}"
            if min(row[:sizes]) <= 0:
                return f"sizes must be > 0, got {row[:sizes]}"
        return None

    return check


def _read_object(section: Section, key: Any, surfaces: dict[str, Surface]) -> Movable:
    name = _name(section, key)
    o = section.section(key)
    shapes = [k for k in ("box", "cylinder") if o.has(k)]
    if len(shapes) != 1:
        raise section.error(
            name, "expected exactly one of `box` (half extents) or `cylinder` ([radius, height])"
        )
    shape = shapes[0]
    dims = tuple(float(v) for v in o.take(shape, list, check=numbers(3 if shape == "box" else 2)))
    if min(dims) <= 0:
        raise o.error(shape, f"sizes must be > 0, got {list(dims)}")
    x, y, yaw = o.take("at", list, check=numbers(3))
    surface = o.take("surface", str)
    o.finish()
    if surface not in surfaces:
        raise o.error("surface", f"no surface `{surface}`; the surfaces: {', '.join(surfaces)}")
    movable = Movable(name, shape, dims, float(x), float(y), float(yaw), surface)
    if not movable.grasp_faces() and shape == "box":
        raise o.error(
            shape,
            f"no face of `{name}` is narrow enough for the gripper ({2 * min(dims[:2]) * 100:.1f} cm; "
            f"at most {GRIPPER_LIMIT * 100:.1f} cm)",
        )
    if shape == "cylinder" and 2 * dims[0] > GRIPPER_LIMIT + 1e-6:
        raise o.error(
            shape, f"`{name}` is {2 * dims[0] * 100:.1f} cm wide; at most {GRIPPER_LIMIT * 100:.1f} cm"
        )
    return movable


def _read_goal(
    g: Section,
    objects: set[str],
    surfaces: dict[str, Surface],
    regions: list[Region],
    start: tuple[float, ...],
) -> Goal:
    places = {r.name for r in regions} | set(surfaces)
    goal_regions = g.take("regions", dict, {})
    for obj, where in goal_regions.items():
        if obj not in objects:
            raise g.error("regions", f"`{obj}` is no object of this problem")
        if where not in places:
            raise g.error("regions", f"`{obj}`: no region or surface `{where}`")
    poses = []
    for obj, pose in g.take("poses", dict, {}).items():
        if obj not in objects:
            raise g.error("poses", f"`{obj}` is no object of this problem")
        problem = numbers(3)(pose)
        if problem:
            raise g.error("poses", f"`{obj}`: {problem}")
        if not any(
            s.box[0] <= pose[0] <= s.box[1] and s.box[2] <= pose[1] <= s.box[3] for s in surfaces.values()
        ):
            raise g.error("poses", f"`{obj}`: ({pose[0]}, {pose[1]}) lies on no surface")
        poses.append((str(obj), float(pose[0]), float(pose[1]), float(pose[2])))
    holding: tuple[str, ...] = ()
    holding_class = None
    value = g.take("holding", (str, dict), None)
    if isinstance(value, str):
        holding = (value,)
    elif isinstance(value, dict):
        h = Section(value, g.source, g.key_path("holding"))
        holding_class = h.take("class", str)
        holding = tuple(h.take("objects", list))
        h.finish()
    for obj in holding:
        if obj not in objects:
            raise g.error("holding", f"`{obj}` is no object of this problem")
    kitchen = {}
    for key, kind in (("cleaned", "sink"), ("cooked", "stove")):
        names = g.take(key, list, [])
        for obj in names:
            if obj not in objects:
                raise g.error(key, f"`{obj}` is no object of this problem")
        if names and not any(s.kind == kind for s in surfaces.values()):
            raise g.error(key, f"no surface of kind `{kind}` to put them on")
        kitchen[key] = tuple(str(n) for n in names)
    config_value = g.take("config", (str, list), None)
    config = None
    if config_value == "initial":
        config = tuple(start)
    elif isinstance(config_value, list):
        problem = numbers(3)(config_value)
        if problem:
            raise g.error("config", problem)
        config = tuple(float(v) for v in config_value)
    elif config_value is not None:
        raise g.error("config", f"expected `initial` or a base pose [x, y, yaw], got {config_value!r}")
    g.finish()
    if not goal_regions and not poses and not holding and config is None and not any(kitchen.values()):
        raise g.error(
            "regions", "the goal is empty: expected regions, poses, holding, cleaned, cooked or config"
        )
    both = set(goal_regions) & {p[0] for p in poses}
    if both:
        raise g.error("poses", f"`{sorted(both)[0]}` has a goal region and a goal pose")
    return Goal(
        tuple(sorted(goal_regions.items())),  # type: ignore[arg-type]
        tuple(sorted(poses)),
        holding,
        holding_class,
        config,  # type: ignore[arg-type]
        kitchen["cleaned"],
        kitchen["cooked"],
    )


def _room(surfaces: list[Surface], obstacles: list[Obstacle], start: tuple[float, ...]) -> Box:
    """Where the base may go: REACH around the surfaces and the start, within the walls (BASE_MARGIN
    inside the box of every obstacle, when that box encloses the surfaces and the start)."""
    xs = [start[0]] + [x for s in surfaces for x in s.box[:2]]
    ys = [start[1]] + [y for s in surfaces for y in s.box[2:]]
    room = [min(xs) - REACH, max(xs) + REACH, min(ys) - REACH, max(ys) + REACH]
    wx, wy = [], []
    for o in obstacles:
        for row in o.boxes:
            wx += [row[3] - row[0], row[3] + row[0]]
            wy += [row[4] - row[1], row[4] + row[1]]
    gap = 0.2  # metres: walls at least this far out enclose the surfaces
    if (
        wx
        and min(wx) < min(xs) - gap
        and max(wx) > max(xs) + gap
        and min(wy) < min(ys) - gap
        and max(wy) > max(ys) + gap
    ):
        room = [
            max(room[0], min(wx) + BASE_MARGIN),
            min(room[1], max(wx) - BASE_MARGIN),
            max(room[2], min(wy) + BASE_MARGIN),
            min(room[3], max(wy) - BASE_MARGIN),
        ]
    return (room[0], room[1], room[2], room[3])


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
        ),
        room=tuple(data["room"]),  # type: ignore[arg-type]
        table=table_from_dict(data["table"]),
        torso_height=float(data["torso_height"]),
        arms=tuple(data.get("arms", ("left", "right"))),
        domain=data.get("domain", "tabletop-v0"),
        extra=dict(data.get("extra", {})),
    )
