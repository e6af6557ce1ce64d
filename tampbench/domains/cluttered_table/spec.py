"""The cluttered-table problem spec (`problems/cluttered_table.yaml`) and its random instances."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from tampbench.contract.names import pddl_name_problem
from tampbench.contract.reader import (
    Section,
    count_or_range,
    non_negative,
    number_range,
    numbers,
    one_of,
    positive,
)
from tampbench.errors import ConfigError, InstanceGenerationError
from tampbench.manipulation.table import (
    BASE_HALF_LENGTH,
    Cylinder,
    CylinderObjects,
    TableSpec,
    arms_check,
    graspable_radius,
    number_pair,
    off_table,
    read_table,
    read_torso,
    seeds_check,
    table_from_dict,
    torso_height,
)

TARGET_RULES = ("random", "center", "farthest", "deepest")
PLACEMENT_ATTEMPTS = 20000
FIXED_GAP = 0.005  # metres fixed objects keep between their surfaces


@dataclass(frozen=True)
class ClutteredTableSpec:
    """Everything an instance is generated from; an instance is a pure function of (spec, seed)."""

    name: str
    table: TableSpec
    count: tuple[int, int]
    radius: tuple[float, float]
    height: tuple[float, float]
    min_spacing: float
    edge_margin: float
    target: str
    robot_start: tuple[float, float, float]
    seeds: tuple[int, ...]
    fixed_objects: tuple[Cylinder, ...] = ()
    grasps: str = "side"
    arms: tuple[str, ...] = ("left", "right")
    torso: float | str | None = None  # the torso lift (`manipulation.table.read_torso`; None: auto)

    def to_dict(self) -> dict[str, Any]:
        return _without_default_torso(asdict(self), "torso")


def _without_default_torso(data: dict[str, Any], key: str) -> dict[str, Any]:
    """`data` without `key` when it is None: specs that set no torso keep the form (and so the run
    ids) they had before the torso lift, and so do instances made before it."""
    if data.get(key) is None:
        data.pop(key, None)
    return data


@dataclass(frozen=True)
class ClutteredTableInstance(CylinderObjects):
    """One generated problem: the table, the objects with their poses, the target, the robot start."""

    problem: str
    seed: int
    table: TableSpec
    objects: tuple[Cylinder, ...]
    target: str
    robot_start: tuple[float, float, float]
    arms: tuple[str, ...] = ("left", "right")
    domain: str = "cluttered-table-v0"
    extra: dict[str, Any] = field(default_factory=dict)
    torso_height: float | None = None  # of the arm mounts (None, in instances made before: 0.72 m)

    def to_dict(self) -> dict[str, Any]:
        return _without_default_torso(asdict(self), "torso_height")


def read_spec(section: Section, name: str) -> ClutteredTableSpec:
    """Validate a cluttered-table problem mapping (already past its `domain` key)."""
    table = read_table(section.section("table", required=False), [1.05, 0.0], [0.8, 1.2], 0.64)

    obj_s = section.section("objects", required=False)
    count = obj_s.take("count", (int, list), 5, count_or_range("objects"))
    radius = number_pair(obj_s.take("radius", (float, list), [0.02, 0.026], number_range))
    height = number_pair(obj_s.take("height", (float, list), [0.12, 0.16], number_range))
    if radius[0] <= 0:
        raise obj_s.error("radius", f"must be > 0, got {radius[0]}")
    radius_problem = graspable_radius(radius[1])
    if radius_problem:
        raise obj_s.error("radius", radius_problem)
    spacing = obj_s.take("min_spacing", float, 0.09, positive)
    edge = obj_s.take("edge_margin", float, 0.05, non_negative)
    fixed = tuple(_read_fixed(obj_s))
    obj_s.finish()
    count_pair = (count, count) if isinstance(count, int) else (int(count[0]), int(count[1]))
    if fixed:
        count_pair = (len(fixed), len(fixed))
        for index, problem in _fixed_problems(table, fixed):
            raise obj_s.error(f"fixed[{index}]", problem)
    else:
        room = _room_problem(table, count_pair[1], spacing, edge, radius[1])
        if room:
            raise obj_s.error(*room)

    target = section.take("target", str, "random")
    if target not in TARGET_RULES and target not in {o.name for o in fixed}:
        raise section.error("target", one_of(*TARGET_RULES)(target) or "")
    grasps = section.take("grasps", str, "side", one_of("side"))
    start = tuple(section.take("robot_start", list, [0.15, 0.0, 0.0], numbers(3)))
    if all(abs(start[i] - table.center[i]) < table.size[i] / 2 + BASE_HALF_LENGTH for i in (0, 1)):
        raise section.error(
            "robot_start",
            f"({start[0]}, {start[1]}): the base would stand in the table (its centre must be at least "
            f"{BASE_HALF_LENGTH} m from the table's edges)",
        )
    arms = tuple(section.take("arms", list, ["left", "right"], arms_check))
    torso = read_torso(section)
    seeds = section.take("seeds", list, [0, 1, 2], seeds_check)
    section.finish()
    return ClutteredTableSpec(
        name=name,
        table=table,
        count=count_pair,
        radius=radius,
        height=height,
        min_spacing=spacing,
        edge_margin=edge,
        target=target,
        robot_start=start,  # type: ignore[arg-type]
        seeds=tuple(seeds),
        fixed_objects=fixed,
        grasps=grasps,
        arms=arms,
        torso=torso,
    )


def _read_fixed(obj_s: Section) -> list[Cylinder]:
    entries = obj_s.take("fixed", list, [])
    result: list[Cylinder] = []
    for index, entry in enumerate(entries):
        item = Section(entry, obj_s.source, obj_s.key_path(f"fixed[{index}]"))
        result.append(
            Cylinder(
                name=item.take("name", str, f"b{index + 1}", pddl_name_problem),
                x=item.take("x", float),
                y=item.take("y", float),
                radius=item.take("radius", float, 0.024, graspable_radius),
                height=item.take("height", float, 0.14, positive),
            )
        )
        item.finish()
    names = [c.name for c in result]
    if len(set(names)) != len(names):
        raise obj_s.error("fixed", f"object names must be unique, got {names}")
    return result


def generate(spec: ClutteredTableSpec, seed: int) -> ClutteredTableInstance:
    """The instance for `seed`: objects placed uniformly with rejection, then the target chosen."""
    rng = np.random.default_rng([seed, 0xC1])
    if spec.fixed_objects:
        objects = list(spec.fixed_objects)
    else:
        count = int(rng.integers(spec.count[0], spec.count[1] + 1))
        objects = _place(spec, count, rng)
    target = _choose_target(spec, objects, rng)
    return ClutteredTableInstance(
        problem=spec.name,
        seed=seed,
        table=spec.table,
        objects=tuple(objects),
        target=target,
        robot_start=spec.robot_start,
        arms=spec.arms,
        torso_height=torso_height(spec.table, spec.torso),
    )


def _room_problem(
    table: TableSpec, count: int, spacing: float, edge: float, radius: float
) -> tuple[str, str] | None:
    """(the `objects` key at fault, why) when `count` objects cannot be placed at `spacing` on
    `table`, or None when they may fit."""
    half_x = table.size[0] / 2 - edge - radius
    half_y = table.size[1] / 2 - edge - radius
    if half_x <= 0 or half_y <= 0:
        return (
            "edge_margin",
            f"the table ({table.size[0]} x {table.size[1]} m) is too small for an edge margin of {edge} m",
        )
    capacity = (2 * half_x / spacing + 1) * (2 * half_y / spacing + 1)
    if count > capacity:
        return "count", (
            f"{count} objects with min_spacing {spacing} m cannot fit on a {table.size[0]} x "
            f"{table.size[1]} m table (at most about {int(capacity)}); lower objects.count or "
            "objects.min_spacing"
        )
    return None


def _fixed_problems(table: TableSpec, objects: Sequence[Cylinder]) -> Iterator[tuple[int, str]]:
    """(index, why) for each fixed object off the table or too close to an earlier one."""
    for index, o in enumerate(objects):
        if off_table(table, o.x, o.y, o.radius):
            yield index, f"object `{o.name}` at ({o.x}, {o.y}) is not on the table"
        for other in objects[:index]:
            if math.hypot(o.x - other.x, o.y - other.y) < o.radius + other.radius + FIXED_GAP:
                rule = f"fixed objects stand {FIXED_GAP * 1000:.0f} mm apart or more"
                yield index, f"objects `{other.name}` and `{o.name}` overlap ({rule})"


def _place(spec: ClutteredTableSpec, count: int, rng: np.random.Generator) -> list[Cylinder]:
    t = spec.table
    half_x = t.size[0] / 2 - spec.edge_margin - spec.radius[1]
    half_y = t.size[1] / 2 - spec.edge_margin - spec.radius[1]
    room = _room_problem(t, count, spec.min_spacing, spec.edge_margin, spec.radius[1])
    if room:
        raise InstanceGenerationError(f"{spec.name}: {room[1]}")
    placed: list[Cylinder] = []
    attempts = 0
    while len(placed) < count:
        attempts += 1
        if attempts > PLACEMENT_ATTEMPTS:
            raise InstanceGenerationError(
                f"{spec.name}: could place only {len(placed)} of {count} objects with min_spacing "
                f"{spec.min_spacing} m after {PLACEMENT_ATTEMPTS} attempts; lower objects.count or "
                "objects.min_spacing"
            )
        x = t.center[0] + float(rng.uniform(-half_x, half_x))
        y = t.center[1] + float(rng.uniform(-half_y, half_y))
        if any(math.hypot(x - o.x, y - o.y) < spec.min_spacing for o in placed):
            continue
        placed.append(
            Cylinder(
                name=f"b{len(placed) + 1}",
                x=round(x, 4),
                y=round(y, 4),
                radius=round(float(rng.uniform(*spec.radius)), 4),
                height=round(float(rng.uniform(*spec.height)), 4),
            )
        )
    return placed


def _choose_target(spec: ClutteredTableSpec, objects: list[Cylinder], rng: np.random.Generator) -> str:
    if spec.target == "random":
        return objects[int(rng.integers(len(objects)))].name
    if spec.target in ("center", "farthest", "deepest"):
        sx, sy = spec.robot_start[0], spec.robot_start[1]
        cx, cy = spec.table.center
        half_x, half_y = spec.table.size[0] / 2, spec.table.size[1] / 2

        def key(o: Cylinder) -> tuple[float, float]:
            centre = math.hypot(o.x - cx, o.y - cy)
            if spec.target == "center":
                return centre, 0.0
            if spec.target == "deepest":  # farthest from every edge the base stands at; ties: central
                return -min(half_x - abs(o.x - cx), half_y - abs(o.y - cy)), centre
            return -math.hypot(o.x - sx, o.y - sy), 0.0

        return min(objects, key=key).name
    return spec.target


def check_instance(instance: ClutteredTableInstance) -> None:
    """Refuse instances whose objects overlap or stand off the table (a problem file's fixed
    objects are refused, with their key, when it is read)."""
    for _, problem in _fixed_problems(instance.table, instance.objects):
        raise ConfigError(problem)


def instance_from_dict(data: Any) -> ClutteredTableInstance:
    """The inverse of `ClutteredTableInstance.to_dict` (instances travel to run processes as JSON)."""
    return ClutteredTableInstance(
        problem=data["problem"],
        seed=int(data["seed"]),
        table=table_from_dict(data["table"]),
        objects=tuple(Cylinder(**o) for o in data["objects"]),
        target=data["target"],
        robot_start=tuple(data["robot_start"]),  # type: ignore[arg-type]
        arms=tuple(data.get("arms", ("left", "right"))),
        domain=data.get("domain", "cluttered-table-v0"),
        extra=dict(data.get("extra", {})),
        torso_height=data.get("torso_height"),
    )
