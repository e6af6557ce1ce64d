"""Reading a tabletop problem file (`tampbench import pybullet-planning` writes them): every bad
value located by its key."""

from __future__ import annotations

from typing import Any

from tampbench.contract.names import pddl_name_problem
from tampbench.contract.reader import Section, numbers, one_of, positive
from tampbench.domains.tabletop.spec import (
    BASE_MARGIN,
    GRIPPER_LIMIT,
    REACH,
    Box,
    Goal,
    Movable,
    Obstacle,
    Region,
    Surface,
    TabletopSpec,
)
from tampbench.manipulation.table import arms_check, seeds_check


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
    class_regions = []
    for kind, value in g.take("class_regions", dict, {}).items():
        c = Section(value, g.source, f"{g.key_path('class_regions')} -> {kind}")
        where = c.take("region", str)
        members = tuple(str(o) for o in c.take("objects", list))
        c.finish()
        if where not in places:
            raise g.error("class_regions", f"`{kind}`: no region or surface `{where}`")
        if not members or any(o not in objects for o in members):
            raise g.error("class_regions", f"`{kind}`: expected objects of this problem, got {list(members)}")
        if set(members) & set(goal_regions):
            raise g.error("class_regions", f"`{kind}`: an object of it has a goal region of its own")
        class_regions.append((str(kind), where, members))
    poses = []
    for obj, pose in g.take("poses", dict, {}).items():
        if obj not in objects:
            raise g.error("poses", f"`{obj}` is no object of this problem")
        problem = numbers(3)(pose)
        if problem:
            raise g.error("poses", f"`{obj}`: {problem}")
        if not any(s.holds(pose[0], pose[1]) for s in surfaces.values()):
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
    if not (goal_regions or class_regions or poses or holding or config is not None or any(kitchen.values())):
        raise g.error(
            "regions",
            "the goal is empty: expected regions, class_regions, poses, holding, cleaned, cooked or config",
        )
    both = (set(goal_regions) | {o for *_, m in class_regions for o in m}) & {p[0] for p in poses}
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
        tuple(class_regions),
    )


def _room(surfaces: list[Surface], obstacles: list[Obstacle], start: tuple[float, ...]) -> Box:
    """Where the base may go: inside the walls (BASE_MARGIN in from the box of every obstacle,
    when that box encloses the surfaces and the start: the way round an inner wall may lead far
    from any table), else REACH around the surfaces and the start."""
    xs = [start[0]] + [x for s in surfaces for x in s.box[:2]]
    ys = [start[1]] + [y for s in surfaces for y in s.box[2:]]
    wx, wy = [], []
    for o in obstacles:
        for row in o.boxes:
            wx += [row[3] - row[0], row[3] + row[0]]
            wy += [row[4] - row[1], row[4] + row[1]]
    gap = 0.05  # metres: walls at least this far out enclose the surfaces
    enclosed = (
        wx
        and min(wx) < min(xs) - gap
        and max(wx) > max(xs) + gap
        and min(wy) < min(ys) - gap
        and max(wy) > max(ys) + gap
    )
    if enclosed:
        return (min(wx) + BASE_MARGIN, max(wx) - BASE_MARGIN, min(wy) + BASE_MARGIN, max(wy) - BASE_MARGIN)
    return (min(xs) - REACH, max(xs) + REACH, min(ys) - REACH, max(ys) + REACH)
