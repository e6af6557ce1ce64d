"""The dinner-layout problem spec (`problems/dinner_layout.yaml`) and its random instances.

Two tables of the same height in two rooms `room_distance` apart along y: the kitchen table at the
origin's side, the dining table beyond. In each room the robot works from one stance, facing +x at
(0, room_y); every position of the spec is (forward, lateral) from that stance, lateral positive to
the robot's left. The tray lies in the middle of the kitchen table; cups and bowls stand at random
on either side of it; pair i goes to place setting i of the dining table (its bowl at the setting,
its cup `cup_offset` further from the robot).
"""

from __future__ import annotations

import math
import string
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from tampbench.contract.reader import Section, count_or_range, number_range, numbers, positive
from tampbench.errors import InstanceGenerationError
from tampbench.manipulation.table import TableSpec, number_pair, seeds_check, table_from_dict

CUP, BOWL = "cup", "bowl"
STANDOFF = 0.20  # from the stance to the near edge of a table (the torso's front is at 0.15)
NEAR_REACH = 0.74  # an arm reaches a point on the table within this horizontal distance of its shoulder
SHOULDER = (-0.05, 0.20)  # the left arm's shoulder from the stance (forward, lateral); right: mirrored
PLACEMENT_TRIES = 4000
MAX_CUP_DIAMETER = 0.064  # leaves 8 mm either side in the open gripper


@dataclass(frozen=True)
class TraySpec:
    size: tuple[float, float]  # (forward, lateral) extent of the outside
    forward: float  # of its centre, from the stance
    slots: int  # stacks side by side
    wall: float = 0.008
    rim: float = 0.035  # height of the walls above the floor's underside
    floor: float = 0.01


@dataclass(frozen=True)
class Piece:
    """A cup or a bowl: where it starts (world x, y) and where its place setting is."""

    name: str
    kind: str
    diameter: float
    height: float
    x: float
    y: float
    setting: tuple[float, float]
    pair: int

    @property
    def radius(self) -> float:
        return self.diameter / 2


@dataclass(frozen=True)
class DinnerSpec:
    name: str
    pairs: tuple[int, int]
    room_distance: float
    move_cost: int
    table_size: tuple[float, float]  # (forward, lateral)
    table_height: float
    tray: TraySpec
    cup_diameter: tuple[float, float]
    cup_height: tuple[float, float]
    bowl_diameter: tuple[float, float]
    bowl_height: tuple[float, float]
    forward: tuple[float, float]  # where pieces start, from the kitchen stance
    lateral: tuple[float, float]  # |lateral|, either side of the tray
    settings: tuple[tuple[float, float], ...]  # bowl positions from the dining stance
    cup_offset: float
    min_gap: float
    random_names: bool
    seeds: tuple[int, ...]
    fixed: tuple[tuple[tuple[float, float], tuple[float, float]], ...] = ()  # (cup, bowl) starts per pair

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class DinnerInstance:
    problem: str
    seed: int
    kitchen: TableSpec
    dining: TableSpec
    room_distance: float
    move_cost: int
    tray: TraySpec
    tray_xy: tuple[float, float]  # world position of the tray's centre on the kitchen table
    pieces: tuple[Piece, ...]
    robot_start: tuple[float, float, float]
    arms: tuple[str, ...] = ("left", "right")
    domain: str = "dinner-layout-v0"
    extra: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @property
    def object_names(self) -> list[str]:
        return [p.name for p in self.pieces]

    def piece(self, name: str) -> Piece:
        for p in self.pieces:
            if p.name == name:
                return p
        raise KeyError(name)

    def stance(self, room: str) -> tuple[float, float, float]:
        """The nominal base pose of the robot at the room's table."""
        return (0.0, 0.0 if room == "kitchen" else self.room_distance, 0.0)


def read_spec(section: Section, name: str) -> DinnerSpec:
    pairs_value = section.take("pairs", (int, list), 2, count_or_range("cup/bowl pairs"))
    pairs = (pairs_value, pairs_value) if isinstance(pairs_value, int) else (pairs_value[0], pairs_value[1])
    room_distance = section.take("room_distance", float, 3.0, positive)
    move_cost = section.take("move_cost", int, 20, _positive_int)
    tables = section.section("tables", required=False)
    table_size = tuple(tables.take("size", list, [0.6, 1.4], numbers(2)))
    table_height = tables.take("height", float, 0.55, positive)
    tables.finish()
    if room_distance < table_size[1] + 1.0:
        raise section.error(
            "room_distance",
            f"must leave at least 1 m between the tables: at least "
            f"{table_size[1] + 1.0:.2f} for tables {table_size[1]} m long",
        )
    tray_s = section.section("tray", required=False)
    tray = TraySpec(
        size=tuple(tray_s.take("size", list, [0.30, 0.46], numbers(2))),  # type: ignore[arg-type]
        forward=tray_s.take("forward", float, 0.52, positive),
        slots=tray_s.take("slots", int, 2, _positive_int),
    )
    tray_s.finish()
    pieces = section.section("pieces", required=False)
    cup = pieces.section("cup", required=False)
    cup_diameter = number_pair(cup.take("diameter", (float, list), [0.056, 0.062], number_range))
    cup_height = number_pair(cup.take("height", (float, list), [0.08, 0.09], number_range))
    cup.finish()
    bowl = pieces.section("bowl", required=False)
    bowl_diameter = number_pair(bowl.take("diameter", (float, list), [0.115, 0.125], number_range))
    bowl_height = number_pair(bowl.take("height", (float, list), [0.05, 0.06], number_range))
    bowl.finish()
    forward = number_pair(pieces.take("forward", list, [0.26, 0.62], number_range))
    lateral = number_pair(pieces.take("lateral", list, [0.28, 0.62], number_range))
    min_gap = pieces.take("min_gap", float, 0.03, positive)
    fixed = tuple(_read_fixed(pieces))
    pieces.finish()
    if cup_diameter[1] > MAX_CUP_DIAMETER:
        raise section.error(
            "pieces -> cup -> diameter",
            f"cups are taken from above by the 8 cm gripper: at "
            f"most {MAX_CUP_DIAMETER} m, got {cup_diameter[1]}",
        )
    if bowl_diameter[0] <= cup_diameter[1] + 0.03:
        raise section.error("pieces -> bowl -> diameter", "bowls must be wider than cups by more than 3 cm")
    settings_value = section.take(
        "settings", list, [[0.34, 0.36], [0.34, -0.36], [0.34, 0.54], [0.34, -0.54]], _settings_check
    )
    settings = tuple((float(a), float(b)) for a, b in settings_value)
    cup_offset = section.take("cup_offset", float, 0.17, positive)
    random_names = section.take("random_names", bool, True)
    seeds = tuple(section.take("seeds", list, [0, 1, 2], seeds_check))
    section.finish()
    if fixed:
        pairs = (len(fixed), len(fixed))
    for k, (ahead, side) in enumerate(settings):
        problem = _setting_problem(ahead, side, cup_offset, bowl_diameter[1] / 2, tray, table_size)
        if problem:
            raise section.error(f"settings -> {k}", problem)
    if pairs[1] > len(settings):
        raise section.error("pairs", f"at most {len(settings)}: one place setting per pair (see `settings`)")
    return DinnerSpec(
        name=name,
        pairs=pairs,
        room_distance=room_distance,
        move_cost=move_cost,
        table_size=table_size,
        table_height=table_height,
        tray=tray,  # type: ignore[arg-type]
        cup_diameter=cup_diameter,
        cup_height=cup_height,
        bowl_diameter=bowl_diameter,
        bowl_height=bowl_height,
        forward=forward,
        lateral=lateral,
        settings=settings,
        cup_offset=cup_offset,
        min_gap=min_gap,
        random_names=random_names,
        seeds=seeds,
        fixed=fixed,
    )


def _read_fixed(pieces: Section) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    """`fixed: [{cup: [forward, lateral], bowl: [forward, lateral]}, ...]`: where each pair starts."""
    fixed = []
    for k, entry in enumerate(pieces.take("fixed", list, [])):
        pair = Section(entry, pieces.source, pieces.key_path(f"fixed -> {k}"))
        cup = pair.take("cup", list, check=numbers(2))
        bowl = pair.take("bowl", list, check=numbers(2))
        pair.finish()
        fixed.append(((float(cup[0]), float(cup[1])), (float(bowl[0]), float(bowl[1]))))
    return fixed


def _setting_problem(
    ahead: float,
    side: float,
    cup_offset: float,
    bowl_radius: float,
    tray: TraySpec,
    table_size: tuple[float, float],
) -> str | None:
    """Why a place setting cannot be used, or None: it must leave the tray's middle free, lie on the
    table and be within the reach of the hand on its side."""
    if abs(side) - bowl_radius < tray.size[1] / 2 + 0.03:
        least = tray.size[1] / 2 + 0.03
        return (
            f"the bowl at lateral {side} would stand where the tray is set down (|lateral| less the "
            f"bowl's radius must be at least {least:.2f})"
        )
    arm = "left" if side > 0 else "right"
    if (
        ahead - bowl_radius < STANDOFF + 0.02
        or ahead + cup_offset > STANDOFF + table_size[0] - 0.04
        or abs(side) + bowl_radius > table_size[1] / 2 - 0.02
    ):
        return "bowl or cup off the dining table"
    if reach((ahead + cup_offset, side), arm) > NEAR_REACH:
        cup_at = f"({ahead + cup_offset:.2f}, {side})"
        return f"the cup at {cup_at} is out of the {arm} hand's reach ({NEAR_REACH} m from the shoulder)"
    return None


def _positive_int(value: int) -> str | None:
    return None if value >= 1 else f"must be >= 1, got {value}"


def _settings_check(value: Any) -> str | None:
    if value and all(numbers(2)(v) is None for v in value):
        return None
    return f"expected a non-empty list of [forward, lateral] bowl positions, got {value!r}"


def table_of(spec: DinnerSpec, room_y: float) -> TableSpec:
    forward, lateral = spec.table_size
    return TableSpec(
        center=(STANDOFF + forward / 2, room_y), size=(forward, lateral), height=spec.table_height
    )


def reach(point: tuple[float, float], arm: str) -> float:
    """Horizontal distance from `arm`'s shoulder to a (forward, lateral) point at the stance."""
    side = 1.0 if arm == "left" else -1.0
    return math.hypot(point[0] - SHOULDER[0], point[1] - side * SHOULDER[1])


def generate(spec: DinnerSpec, seed: int) -> DinnerInstance:
    """Pieces placed uniformly with rejection on either side of the tray, within the near arm's reach."""
    rng = np.random.default_rng([seed, 0xD1])
    pairs = int(rng.integers(spec.pairs[0], spec.pairs[1] + 1))
    names = (
        _names(rng, 2 * pairs)
        if spec.random_names
        else [f"{kind}{i + 1}" for i in range(pairs) for kind in (CUP, BOWL)]
    )
    kitchen = table_of(spec, 0.0)
    half_tray = spec.tray.size[1] / 2
    placed: list[Piece] = []
    for i in range(pairs):
        for j, kind in enumerate((CUP, BOWL)):
            lo, hi = (
                (spec.cup_diameter, spec.cup_height)
                if kind == CUP
                else (spec.bowl_diameter, spec.bowl_height)
            )
            diameter = round(float(rng.uniform(*lo)), 4)
            height = round(float(rng.uniform(*hi)), 4)
            bowl_at = spec.settings[i]
            setting = (
                bowl_at[0] + (spec.cup_offset if kind == CUP else 0.0),
                spec.room_distance + bowl_at[1],
            )
            xy = (
                spec.fixed[i][j]
                if spec.fixed
                else _place(rng, spec, kitchen, diameter / 2, half_tray, placed)
            )
            if xy is None:
                raise InstanceGenerationError(
                    f"could not place {2 * pairs} cups and bowls on the kitchen table of "
                    f"`{spec.name}` (seed {seed}): make the table or the `pieces` ranges larger",
                )
            placed.append(
                Piece(
                    names[2 * i + j],
                    kind,
                    diameter,
                    height,
                    xy[0],
                    xy[1],
                    (round(setting[0], 4), round(setting[1], 4)),
                    i,
                )
            )
    return DinnerInstance(
        problem=spec.name,
        seed=seed,
        kitchen=kitchen,
        dining=table_of(spec, spec.room_distance),
        room_distance=spec.room_distance,
        move_cost=spec.move_cost,
        tray=spec.tray,
        tray_xy=(spec.tray.forward, 0.0),
        pieces=tuple(placed),
        robot_start=(0.0, 0.0, 0.0),
    )


def _names(rng: np.random.Generator, count: int) -> list[str]:
    """Distinct random names, so that no stacking order is favoured by the planner's name order."""
    letters = string.ascii_lowercase
    names: list[str] = []
    while len(names) < count:
        name = "".join(letters[int(k)] for k in rng.integers(0, 26, size=4))
        if name not in names:
            names.append(name)
    return names


def _place(
    rng: np.random.Generator,
    spec: DinnerSpec,
    table: TableSpec,
    radius: float,
    half_tray: float,
    placed: list[Piece],
) -> tuple[float, float] | None:
    for _ in range(PLACEMENT_TRIES):
        forward = float(rng.uniform(*spec.forward))
        lateral = float(rng.uniform(*spec.lateral)) * (1 if rng.random() < 0.5 else -1)
        arm = "left" if lateral > 0 else "right"
        if abs(lateral) - radius < half_tray + 0.04 or reach((forward, lateral), arm) > NEAR_REACH:
            continue
        if (
            forward - radius < STANDOFF + 0.02
            or forward + radius > STANDOFF + table.size[0] - 0.02
            or abs(lateral) + radius > table.size[1] / 2 - 0.02
        ):
            continue
        if all(math.hypot(forward - p.x, lateral - p.y) >= radius + p.radius + spec.min_gap for p in placed):
            return (round(forward, 4), round(lateral, 4))
    return None


def instance_from_dict(data: Any) -> DinnerInstance:
    tray = data["tray"]
    return DinnerInstance(
        problem=data["problem"],
        seed=int(data["seed"]),
        kitchen=table_from_dict(data["kitchen"]),
        dining=table_from_dict(data["dining"]),
        room_distance=float(data["room_distance"]),
        move_cost=int(data["move_cost"]),
        tray=TraySpec(**{**tray, "size": tuple(tray["size"])}),
        tray_xy=tuple(data["tray_xy"]),  # type: ignore[arg-type]
        pieces=tuple(Piece(**{**p, "setting": tuple(p["setting"])}) for p in data["pieces"]),
        robot_start=tuple(data["robot_start"]),
        arms=tuple(data["arms"]),  # type: ignore[arg-type]
        domain=data.get("domain", "dinner-layout-v0"),
        extra=dict(data.get("extra", {})),
    )
