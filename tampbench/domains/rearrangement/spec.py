"""The rearrangement problem spec (`problems/rearrangement.yaml`) and its instances.

The non-monotonic problem of Lagriffoul et al. (2018): a table stands against a wall, so the robot
reaches it from the aisle in front only. Green objects start near the front and must go to goal
places in a row at the back; red objects stand at their own goals in a row in front of it, and
`blocked` of them right in front of a green goal, so that they must leave their goal and come back.
An instance is a pure function of (spec, seed); `objects.fixed` types in a published layout instead.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from tampbench.contract.names import pddl_name_problem
from tampbench.contract.reader import Section, non_negative, number_range, numbers, positive
from tampbench.errors import ConfigError, InstanceGenerationError
from tampbench.manipulation.table import (
    Cylinder,
    CylinderObjects,
    TableSpec,
    arms_check,
    graspable_radius,
    number_pair,
    off_table,
    read_table,
    seeds_check,
    table_from_dict,
)

PLACEMENT_ATTEMPTS = 20000
FIXED_GAP = 0.005  # metres fixed objects (and goals) keep between their surfaces
AISLE = 1.6  # metres in front of the table where the robot's base may go
IN_FRONT = 0.2  # metres: an object at its goal this near in front of another's goal blocks it


@dataclass(frozen=True)
class Goal:
    """Where object `name` must stand at the end (the axis of its cylinder)."""

    name: str
    x: float
    y: float


@dataclass(frozen=True)
class RearrangementSpec:
    """Everything an instance is generated from."""

    name: str
    table: TableSpec
    green: int
    red: int
    blocked: int
    radius: tuple[float, float]
    height: tuple[float, float]
    slot_spacing: float  # metres between neighbouring goals of the back row
    row_gap: float  # metres between the back row and the red row in front of it
    back_margin: float  # metres between the back row and the table's far edge
    min_spacing: float  # of the objects' random start places
    goal_tolerance: float
    robot_start: tuple[float, float, float]
    seeds: tuple[int, ...]
    fixed: tuple[tuple[Cylinder, Goal], ...] = ()
    arms: tuple[str, ...] = ("left", "right")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class RearrangementInstance(CylinderObjects):
    """One problem: the objects at their start places, their goals, and the robot's start."""

    problem: str
    seed: int
    table: TableSpec
    objects: tuple[Cylinder, ...]
    goals: tuple[Goal, ...]
    goal_tolerance: float
    robot_start: tuple[float, float, float]
    arms: tuple[str, ...] = ("left", "right")
    domain: str = "rearrangement-v0"
    extra: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def goal(self, name: str) -> Goal:
        return next(g for g in self.goals if g.name == name)

    def at_goal(self, name: str, x: float, y: float) -> bool:
        goal = self.goal(name)
        return math.hypot(x - goal.x, y - goal.y) <= self.goal_tolerance

    @property
    def staying(self) -> tuple[str, ...]:
        """The objects that start at their goals (the red ones)."""
        return tuple(o.name for o in self.objects if self.at_goal(o.name, o.x, o.y))

    def blockers(self) -> tuple[str, ...]:
        """The objects at their goals that stand right in front of another object's goal (less than
        IN_FRONT nearer the aisle, within 5 cm of its line to the aisle): each must leave and come
        back."""
        staying = set(self.staying)
        found = []
        for o in self.objects:
            if o.name not in staying:
                continue
            for g in self.goals:
                if (
                    g.name != o.name
                    and g.name not in staying
                    and 0 < g.x - o.x < IN_FRONT
                    and abs(g.y - o.y) < 0.05
                ):
                    found.append(o.name)
                    break
        return tuple(found)


def read_spec(section: Section, name: str) -> RearrangementSpec:
    """Validate a rearrangement problem mapping (already past its `domain` key)."""
    table = read_table(section.section("table", required=False), [0.95, 0.0], [0.6, 1.2], 0.64)

    obj_s = section.section("objects", required=False)
    green = obj_s.take("green", int, 2, positive)
    red = obj_s.take("red", int, 2, non_negative)
    blocked = obj_s.take("blocked", int, min(green, red), non_negative)
    if blocked > min(green, red):
        raise obj_s.error(
            "blocked", f"at most min(green, red) = {min(green, red)} goals can be blocked, got {blocked}"
        )
    radius = number_pair(obj_s.take("radius", (float, list), [0.02, 0.026], number_range))
    if radius[0] <= 0:
        raise obj_s.error("radius", f"must be > 0, got {radius[0]}")
    radius_problem = graspable_radius(radius[1])
    if radius_problem:
        raise obj_s.error("radius", radius_problem)
    height = number_pair(obj_s.take("height", (float, list), [0.12, 0.16], number_range))
    if height[0] <= 0:
        raise obj_s.error("height", f"must be > 0, got {height[0]}")
    spacing = obj_s.take("min_spacing", float, 0.1, positive)
    fixed = tuple(_read_fixed(obj_s))
    obj_s.finish()

    rows_s = section.section("rows", required=False)
    slot = rows_s.take("slot_spacing", float, 0.13, positive)
    gap = rows_s.take("row_gap", float, 0.11, positive)
    back = rows_s.take("back_margin", float, 0.08, positive)
    rows_s.finish()
    if not fixed:
        problem = _layout_problem(table, green, slot, gap, back, radius[1])
        if problem:
            raise section.error("rows", problem)
    for index, problem in _fixed_problems(table, fixed):
        raise obj_s.error(f"fixed[{index}]", problem)

    tolerance = section.take("goal_tolerance", float, 0.01, positive)
    start = tuple(section.take("robot_start", list, [0.15, 0.0, 0.0], numbers(3)))
    near = table.center[0] - table.size[0] / 2
    if not (near - AISLE <= start[0] <= near and abs(start[1] - table.center[1]) <= table.size[1] / 2):
        raise section.error(
            "robot_start",
            f"({start[0]}, {start[1]}) lies outside the aisle where the base may go: up to {AISLE} m in "
            "front of the table's near edge, along its length",
        )
    arms = tuple(section.take("arms", list, ["left", "right"], arms_check))
    seeds = section.take("seeds", list, [0, 1, 2], seeds_check)
    section.finish()
    return RearrangementSpec(
        name=name,
        table=table,
        green=green,
        red=red,
        blocked=blocked,
        radius=radius,
        height=height,
        slot_spacing=slot,
        row_gap=gap,
        back_margin=back,
        min_spacing=spacing,
        goal_tolerance=tolerance,
        robot_start=start,  # type: ignore[arg-type]
        seeds=tuple(seeds),
        fixed=fixed,
        arms=arms,
    )


def _read_fixed(obj_s: Section) -> list[tuple[Cylinder, Goal]]:
    entries = obj_s.take("fixed", list, [])
    result: list[tuple[Cylinder, Goal]] = []
    for index, entry in enumerate(entries):
        item = Section(entry, obj_s.source, obj_s.key_path(f"fixed[{index}]"))
        name = item.take("name", str, f"o{index + 1}", pddl_name_problem)
        start = item.take("start", list, check=numbers(2))
        goal = item.take("goal", list, start, numbers(2))
        radius = item.take("radius", float, 0.024, graspable_radius)
        cylinder = Cylinder(
            name, float(start[0]), float(start[1]), radius, item.take("height", float, 0.14, positive)
        )
        result.append((cylinder, Goal(name, float(goal[0]), float(goal[1]))))
        item.finish()
    names = [c.name for c, _ in result]
    if len(set(names)) != len(names):
        raise obj_s.error("fixed", f"object names must be unique, got {names}")
    return result


def _layout_problem(
    table: TableSpec, green: int, slot: float, gap: float, back: float, radius: float
) -> str | None:
    """Why the rows do not fit on the table, or None."""
    if green * slot > table.size[1] - 2 * radius:
        return f"{green} goals {slot} m apart do not fit along the table ({table.size[1]} m)"
    if back + gap + 3 * radius + 0.1 > table.size[0]:
        return (
            f"the rows (back_margin {back} m, row_gap {gap} m) leave no room in front on a "
            f"{table.size[0]} m deep table"
        )
    return None


def _fixed_problems(table: TableSpec, fixed: Sequence[tuple[Cylinder, Goal]]) -> Iterator[tuple[int, str]]:
    """(index, why) for each fixed object or goal off the table, or too close to an earlier one."""
    for index, (o, g) in enumerate(fixed):
        for what, x, y in (("start", o.x, o.y), ("goal", g.x, g.y)):
            if off_table(table, x, y, o.radius):
                yield index, f"the {what} of `{o.name}` at ({x}, {y}) is not on the table"
        for other, other_goal in fixed[:index]:
            least = o.radius + other.radius + FIXED_GAP
            if math.hypot(o.x - other.x, o.y - other.y) < least:
                yield index, f"objects `{other.name}` and `{o.name}` overlap at their starts"
            if math.hypot(g.x - other_goal.x, g.y - other_goal.y) < least:
                yield index, f"the goals of `{other.name}` and `{o.name}` overlap"


def generate(spec: RearrangementSpec, seed: int) -> RearrangementInstance:
    """The instance for `seed`: goal slots in the back row, `blocked` red objects in front of green
    goals, the other red ones and the green starts placed at random in front (with rejection)."""
    rng = np.random.default_rng([seed, 0x4EA])
    if spec.fixed:
        objects = tuple(o for o, _ in spec.fixed)
        goals = tuple(g for _, g in spec.fixed)
    else:
        objects, goals = _random_layout(spec, rng)
    return RearrangementInstance(
        problem=spec.name,
        seed=seed,
        table=spec.table,
        objects=objects,
        goals=goals,
        goal_tolerance=spec.goal_tolerance,
        robot_start=spec.robot_start,
        arms=spec.arms,
    )


def _random_layout(
    spec: RearrangementSpec, rng: np.random.Generator
) -> tuple[tuple[Cylinder, ...], tuple[Goal, ...]]:
    t = spec.table
    far = t.center[0] + t.size[0] / 2
    back_x = far - spec.back_margin
    front_x = back_x - spec.row_gap
    slots = [t.center[1] + (k - (spec.green - 1) / 2) * spec.slot_spacing for k in range(spec.green)]
    order = rng.permutation(spec.green)
    size = [
        (round(float(rng.uniform(*spec.radius)), 4), round(float(rng.uniform(*spec.height)), 4))
        for _ in range(spec.green + spec.red)
    ]
    greens = [f"g{k + 1}" for k in range(spec.green)]
    reds = [f"r{k + 1}" for k in range(spec.red)]
    goals = [Goal(name, round(back_x, 4), round(slots[int(order[k])], 4)) for k, name in enumerate(greens)]
    blocked_slots = rng.choice(spec.green, size=spec.blocked, replace=False)
    placed: list[tuple[str, float, float]] = [
        (reds[k], round(front_x, 4), round(slots[int(s)], 4)) for k, s in enumerate(blocked_slots)
    ]
    # the other objects start in front of the red row, apart from each other and from the rows
    x_lo = t.center[0] - t.size[0] / 2 + 0.06
    x_hi = front_x - spec.row_gap
    y_half = t.size[1] / 2 - 0.06
    taken = [(x, y) for _, x, y in placed] + [(g.x, g.y) for g in goals]
    for name in reds[spec.blocked :] + greens:
        for _ in range(PLACEMENT_ATTEMPTS):
            x = float(rng.uniform(x_lo, x_hi))
            y = t.center[1] + float(rng.uniform(-y_half, y_half))
            if all(math.hypot(x - px, y - py) >= spec.min_spacing for px, py in taken):
                break
        else:
            raise InstanceGenerationError(
                f"{spec.name}: no free start for `{name}` {spec.min_spacing} m from the others after "
                f"{PLACEMENT_ATTEMPTS} draws; lower objects.min_spacing or the number of objects"
            )
        placed.append((name, round(x, 4), round(y, 4)))
        taken.append((x, y))
    objects = tuple(
        Cylinder(name, x, y, *size[k])
        for k, (name, x, y) in enumerate(sorted(placed, key=lambda p: (p[0][0] != "g", p[0])))
    )
    goals += [Goal(name, x, y) for name, x, y in placed if name.startswith("r")]
    return objects, tuple(sorted(goals, key=lambda g: (g.name[0] != "g", g.name)))


def check_instance(instance: RearrangementInstance) -> None:
    """Refuse instances whose objects or goals overlap or lie off the table."""
    pairs = [(o, instance.goal(o.name)) for o in instance.objects]
    for _, problem in _fixed_problems(instance.table, pairs):
        raise ConfigError(problem)


def instance_from_dict(data: Any) -> RearrangementInstance:
    """The inverse of `RearrangementInstance.to_dict` (instances travel to run processes as JSON)."""
    return RearrangementInstance(
        problem=data["problem"],
        seed=int(data["seed"]),
        table=table_from_dict(data["table"]),
        objects=tuple(Cylinder(**o) for o in data["objects"]),
        goals=tuple(Goal(**g) for g in data["goals"]),
        goal_tolerance=float(data["goal_tolerance"]),
        robot_start=tuple(data["robot_start"]),  # type: ignore[arg-type]
        arms=tuple(data.get("arms", ("left", "right"))),
        domain=data.get("domain", "rearrangement-v0"),
        extra=dict(data.get("extra", {})),
    )
