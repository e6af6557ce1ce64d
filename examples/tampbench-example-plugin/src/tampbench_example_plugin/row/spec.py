"""The row's problem file keys and its instances: a pure function of (spec, seed)."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from tampbench.contract.reader import Section
from tampbench.manipulation.table import Cylinder, CylinderObjects, TableSpec, seeds_check, table_from_dict

TABLE = TableSpec(center=(1.05, 0.0), size=(0.8, 1.2), height=0.64, thickness=0.04)
SPACING = 0.11  # metres between neighbours' centres along the row
RADIUS, HEIGHT = 0.025, 0.14


@dataclass(frozen=True)
class RowSpec:
    name: str
    count: int
    seeds: tuple[int, ...]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class RowInstance(CylinderObjects):
    problem: str
    seed: int
    table: TableSpec
    objects: tuple[Cylinder, ...]
    target: str
    robot_start: tuple[float, float, float] = (0.15, 0.0, 0.0)
    arms: tuple[str, ...] = ("left", "right")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def read_spec(section: Section, name: str) -> RowSpec:
    """`count` (1 to 6 cylinders) and `seeds`; any other key is refused with its location."""
    count = section.take("count", int, 3, lambda v: None if 1 <= v <= 6 else f"expected 1 to 6, got {v}")
    seeds = section.take("seeds", list, [0], seeds_check)
    section.finish()
    return RowSpec(name, count, tuple(seeds))


def generate(spec: RowSpec, seed: int) -> RowInstance:
    """The row along x from the table's near edge, each centre shifted sideways by up to 3 cm."""
    rng = np.random.default_rng(seed)
    near = TABLE.center[0] - TABLE.size[0] / 2 + 0.08
    objects = tuple(
        Cylinder(
            f"c{i}", round(near + i * SPACING, 4), round(float(rng.uniform(-0.03, 0.03)), 4), RADIUS, HEIGHT
        )
        for i in range(spec.count)
    )
    return RowInstance(spec.name, seed, TABLE, objects, target=objects[-1].name)


def check_instance(instance: RowInstance) -> None:
    """Rows never overlap: SPACING exceeds two radii, whatever the seed."""


def instance_from_dict(data: Any) -> RowInstance:
    return RowInstance(
        problem=data["problem"],
        seed=int(data["seed"]),
        table=table_from_dict(data["table"]),
        objects=tuple(Cylinder(**o) for o in data["objects"]),
        target=data["target"],
        robot_start=tuple(data["robot_start"]),  # type: ignore[arg-type]
        arms=tuple(data["arms"]),
    )
