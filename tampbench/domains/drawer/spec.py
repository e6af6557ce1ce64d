"""The drawer problem spec (`problems/drawer.yaml`) and its random instances.

A counter with a cabinet at its far end; the cabinet's drawer holds the `inner` cylinder at some
depth; the `outer` cylinder stands on the counter in front of the cabinet, at a distance and lateral
offset drawn from ranges that sometimes block the drawer and sometimes do not.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from tampbench.contract.reader import Section, number_range, numbers, positive
from tampbench.domains.drawer.cabinet_spec import CabinetSpec
from tampbench.errors import ConfigError
from tampbench.manipulation.table import (
    Cylinder,
    CylinderObjects,
    TableSpec,
    arms_check,
    number_pair,
    seeds_check,
    table_from_dict,
)

INNER, OUTER = "inner", "outer"


@dataclass(frozen=True)
class DrawerSpec:
    name: str
    table: TableSpec  # the counter
    cabinet: CabinetSpec
    inner_radius: float
    inner_height: float
    inner_depth: tuple[float, float]  # from the drawer front's inner face to the object's axis
    inner_lateral: tuple[float, float]
    outer_radius: float
    outer_height: float
    outer_distance: tuple[float, float]  # from the cabinet's front to the object's axis
    outer_lateral: tuple[float, float]
    robot_start: tuple[float, float, float]
    arms: tuple[str, ...]
    seeds: tuple[int, ...]
    goal_region: tuple[float, float, float, float] | None = None  # (x_min, x_max, y_min, y_max)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class DrawerInstance(CylinderObjects):
    problem: str
    seed: int
    table: TableSpec
    cabinet: CabinetSpec
    objects: tuple[Cylinder, ...]  # (outer, inner); the inner one's x, y: with the drawer closed
    inner_depth: float
    robot_start: tuple[float, float, float]
    arms: tuple[str, ...] = ("right",)
    target: str = INNER
    domain: str = "drawer-v0"
    extra: dict[str, Any] = field(default_factory=dict)
    # None: the goal is the inner object held; else it must rest inside (x_min, x_max, y_min, y_max)
    goal_region: tuple[float, float, float, float] | None = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def read_spec(section: Section, name: str) -> DrawerSpec:
    counter = section.section("counter", required=False)
    table = TableSpec(
        center=tuple(counter.take("center", list, [1.05, 0.0], numbers(2))),  # type: ignore[arg-type]
        size=tuple(counter.take("size", list, [0.8, 1.0], numbers(2))),  # type: ignore[arg-type]
        height=counter.take("height", float, 0.55, positive),
    )
    counter.finish()
    cab = section.section("cabinet", required=False)
    d = CabinetSpec(front_x=0.0, center_y=0.0, base_z=0.0)
    cabinet = CabinetSpec(
        front_x=cab.take("front_x", float, table.center[0]),
        center_y=cab.take("center_y", float, table.center[1]),
        base_z=table.height,
        width=cab.take("width", float, d.width, positive),
        depth=cab.take("depth", float, d.depth, positive),
        height=cab.take("height", float, d.height, positive),
        travel=cab.take("travel", float, d.travel, positive),
    )
    cab.finish()
    if cabinet.travel > cabinet.depth - 2 * cabinet.wall:
        raise cab.error("travel", f"must be less than the depth less its walls ({cabinet.depth - 0.04:.2f})")
    inner = section.section("inner", required=False)
    inner_radius = inner.take("radius", float, 0.022, positive)
    inner_height = inner.take("height", float, 0.12, positive)
    inner_depth = number_pair(inner.take("depth", (float, list), [0.06, 0.30], number_range))
    inner_lateral = number_pair(inner.take("lateral", (float, list), [-0.08, 0.08], number_range))
    inner.finish()
    inside = cabinet.depth - 2 * cabinet.wall - 0.01
    if inner_depth[0] < inner_radius + 0.01 or inner_depth[1] > inside - inner_radius:
        raise section.error(
            "inner -> depth",
            f"must lie within [{inner_radius + 0.01:.3f}, {inside - inner_radius:.3f}] (inside the drawer)",
        )
    if max(abs(v) for v in inner_lateral) > cabinet.width / 2 - 0.04 - inner_radius:
        raise section.error("inner -> lateral", "the object would not fit in the drawer")
    if inner_height > cabinet.height - 0.06:
        raise section.error(
            "inner -> height", f"must be below {cabinet.height - 0.06:.2f} to fit in the drawer"
        )
    outer = section.section("outer", required=False)
    outer_radius = outer.take("radius", float, 0.03, positive)
    outer_height = outer.take("height", float, 0.15, positive)
    outer_distance = number_pair(outer.take("distance", (float, list), [0.10, 0.35], number_range))
    outer_lateral = number_pair(outer.take("lateral", (float, list), [-0.25, 0.25], number_range))
    outer.finish()
    room = cabinet.front_x - (table.center[0] - table.size[0] / 2)
    if outer_distance[0] < outer_radius or outer_distance[1] > room - outer_radius:
        raise section.error(
            "outer -> distance",
            f"must lie within [{outer_radius:.3f}, {room - outer_radius:.3f}] (on the counter in front)",
        )
    goal_region = _read_goal(section, table, cabinet)
    start = tuple(section.take("robot_start", list, [0.1, -0.6, 0.0], numbers(3)))
    arms = tuple(section.take("arms", list, ["right"], arms_check))
    seeds = tuple(section.take("seeds", list, list(range(5)), seeds_check))
    section.finish()
    return DrawerSpec(
        name=name,
        table=table,
        cabinet=cabinet,
        inner_radius=inner_radius,
        inner_height=inner_height,
        inner_depth=inner_depth,
        inner_lateral=inner_lateral,
        outer_radius=outer_radius,
        outer_height=outer_height,
        outer_distance=outer_distance,
        outer_lateral=outer_lateral,
        robot_start=start,
        arms=arms,  # type: ignore[arg-type]
        seeds=seeds,
        goal_region=goal_region,
    )


def _read_goal(section: Section, table: TableSpec, cabinet: CabinetSpec) -> tuple[float, ...] | None:
    """`goal: held` (the default) or `goal: {region: {center: [x, y], size: [w, h]}}` on the counter,
    in front of the cabinet."""
    value = section.take("goal", (str, dict), "held")
    if isinstance(value, str):
        if value != "held":
            raise section.error("goal", f"expected `held` or a mapping with `region`, got `{value}`")
        return None
    goal = section.section("goal")
    region = goal.section("region")
    cx, cy = region.take("center", list, check=numbers(2))
    w, h = region.take("size", list, check=numbers(2))
    region.finish()
    goal.finish()
    box = (cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2)
    tx, ty = table.center
    tw, th = table.size
    if (
        w <= 0
        or h <= 0
        or box[0] < tx - tw / 2
        or box[2] < ty - th / 2
        or box[3] > ty + th / 2
        or box[1] > cabinet.front_x
    ):
        raise section.error(
            "goal -> region",
            "must be a box of positive size on the counter, in front "
            f"of the cabinet (x below {cabinet.front_x})",
        )
    return box


def generate(spec: DrawerSpec, seed: int) -> DrawerInstance:
    rng = np.random.default_rng([seed, 0xD7])
    cabinet = spec.cabinet
    depth = round(float(rng.uniform(*spec.inner_depth)), 4)
    lateral = round(float(rng.uniform(*spec.inner_lateral)), 4)
    distance = round(float(rng.uniform(*spec.outer_distance)), 4)
    outer_y = round(cabinet.center_y + float(rng.uniform(*spec.outer_lateral)), 4)
    inner_x = cabinet.front_x + cabinet.wall + 0.005 + cabinet.wall + depth
    inner = Cylinder(
        INNER, round(inner_x, 4), round(cabinet.center_y + lateral, 4), spec.inner_radius, spec.inner_height
    )
    outer = Cylinder(
        OUTER, round(cabinet.front_x - distance, 4), outer_y, spec.outer_radius, spec.outer_height
    )
    return DrawerInstance(
        problem=spec.name,
        seed=seed,
        table=spec.table,
        cabinet=cabinet,
        objects=(outer, inner),
        inner_depth=depth,
        robot_start=spec.robot_start,
        arms=spec.arms,
        goal_region=spec.goal_region,
    )


def instance_from_dict(data: Any) -> DrawerInstance:
    table, cabinet = data["table"], data["cabinet"]
    return DrawerInstance(
        problem=data["problem"],
        seed=int(data["seed"]),
        table=table_from_dict(table),
        cabinet=CabinetSpec(**cabinet),
        objects=tuple(Cylinder(**o) for o in data["objects"]),
        inner_depth=float(data["inner_depth"]),
        robot_start=tuple(data["robot_start"]),  # type: ignore[arg-type]
        arms=tuple(data["arms"]),
        target=data.get("target", INNER),
        domain=data.get("domain", "drawer-v0"),
        extra=dict(data.get("extra", {})),
        goal_region=tuple(data["goal_region"]) if data.get("goal_region") else None,
    )  # type: ignore[arg-type]


def check_instance(instance: DrawerInstance) -> None:
    outer = instance.obj(OUTER)
    if abs(outer.y - instance.table.center[1]) > instance.table.size[1] / 2 - outer.radius:
        raise ConfigError(f"the outer object at y={outer.y} is not on the counter")
