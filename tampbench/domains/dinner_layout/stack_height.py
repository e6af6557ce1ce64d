"""How tall the stacks on the tray stand, in the dinner layout's task model.

The tray holds stacks up to `MAX_STACK_HEIGHT` above its floor (reach, and stability): a capacity of
the tray, like its number of stack positions, so the task model states it instead of learning it
one stacking at a time. The model counts a stack's height in `HEIGHT_STEP` units: `(base-top o h)`
says where o's top stands when o stands on the tray's floor, `(rise o b h k)` that o put on or into
b, whose top stands at h, has its top at k. Each piece's rise is rounded *up*, so a stack the model
allows is never taller than the geometry allows (the refiner still measures every stacking).

A piece's rise over the one below it is a property of the two pieces alone: its height when it
stands on the other's top, less the bowl's depth when it nests in a bowl (`stacked_base`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from tampbench.domains.dinner_layout.spec import BOWL, Piece
from tampbench.manipulation.table import REST_GAP
from tampbench.taskplan.pddl import Atom

MAX_STACK_HEIGHT = 0.25  # m above the tray's floor
HEIGHT_STEP = 0.005  # m: the task model's unit of stack height (docs/design.md: why 5 mm)
LIMIT_STEPS = round(MAX_STACK_HEIGHT / HEIGHT_STEP)
_FLOAT_SLACK = 1e-9  # 0.08 / 0.01 is 8.000000000000002 in floating point: still 8 steps
BOWL_WALL, BOWL_FLOOR = 0.005, 0.006
NEST_CLEARANCE = 0.01  # a piece nests inside a bowl when it is this much narrower than the bowl's inside


def nests(top: Piece, bottom: Piece) -> bool:
    return bottom.kind == BOWL and top.diameter <= bottom.diameter - 2 * BOWL_WALL - NEST_CLEARANCE


def stacked_base(top: Piece, bottom: Piece) -> float:
    """How far above the bottom piece's underside the top piece's underside rests."""
    return BOWL_FLOOR if nests(top, bottom) else bottom.height


def height_name(steps: int) -> str:
    """The task model's object for a height of `steps` units (`h24`: 24 x 5 mm, 12 cm)."""
    return f"h{steps}"


def steps_up(length: float) -> int:
    """`length` in model units, rounded up (never below the length itself)."""
    return max(0, math.ceil(length / HEIGHT_STEP - _FLOAT_SLACK))


def rise(top: Piece, bottom: Piece) -> float:
    """How much higher `top`'s top stands than `bottom`'s when it rests on or in `bottom`."""
    return REST_GAP + stacked_base(top, bottom) + top.height - bottom.height


def base_top(piece: Piece) -> float:
    """How high `piece`'s top stands above the tray's floor when it stands on the floor (it rests
    `REST_GAP` above it, as on any support)."""
    return REST_GAP + piece.height


def height_objects() -> list[str]:
    return [height_name(k) for k in range(LIMIT_STEPS + 1)]


def floor_tops(pieces: Sequence[Piece]) -> list[tuple[Piece, int]]:
    """Each piece that fits on the tray's floor, with its top's height there in model units."""
    tops = [(p, steps_up(base_top(p))) for p in pieces]
    return [(p, height) for p, height in tops if height <= LIMIT_STEPS]


def reachable_tops(pieces: Sequence[Piece]) -> set[tuple[str, int]]:
    """(piece, height) for every height within the limit the piece's top reaches in some stack of
    distinct pieces (each on or in the one below; stackability is not the model's to know)."""
    tops: set[tuple[str, int]] = set()
    stacks = [((p.name,), p, height) for p, height in floor_tops(pieces)]
    while stacks:
        names, top, height = stacks.pop()
        tops.add((top.name, height))
        for other in pieces:
            if other.name not in names:
                above = height + steps_up(rise(other, top))
                if above <= LIMIT_STEPS:
                    stacks.append(((*names, other.name), other, above))
    return tops


def height_facts(pieces: Sequence[Piece]) -> set[Atom]:
    """The static facts of the pieces' heights within the tray's limit: `base-top` of each piece
    that fits on the floor, `rise` of each ordered pair from every height the lower piece's top
    reaches in a stack of distinct pieces (`reachable_tops`: the planner's grounding would also
    reach heights of stacks that repeat a piece), to heights within the limit. The model names
    every pair, stackable or not: stackability stays the module's."""
    facts: set[Atom] = {("base-top", p.name, height_name(height)) for p, height in floor_tops(pieces)}
    by_name = {p.name: p for p in pieces}
    for name, height in reachable_tops(pieces):
        bottom = by_name[name]
        for top in pieces:
            if top.name != name:
                above = height + steps_up(rise(top, bottom))
                if above <= LIMIT_STEPS:
                    facts.add(("rise", top.name, name, height_name(height), height_name(above)))
    return facts


def stack_sets(pieces: Sequence[Piece], allowed: Callable[[Piece, Piece], bool]) -> set[int]:
    """Every set of pieces (a bit mask over `pieces`) that stands as one stack within the limit,
    each piece on or in the one below where `allowed(top, bottom)`."""
    index = {p.name: i for i, p in enumerate(pieces)}
    found: set[int] = set()
    stacks = [(1 << index[p.name], p, height) for p, height in floor_tops(pieces)]
    while stacks:
        mask, top, height = stacks.pop()
        found.add(mask)
        for i, other in enumerate(pieces):
            if not mask >> i & 1 and allowed(other, top):
                above = height + steps_up(rise(other, top))
                if above <= LIMIT_STEPS:
                    stacks.append((mask | 1 << i, other, above))
    return found


def most_on_tray(pieces: Sequence[Piece], slots: int, allowed: Callable[[Piece, Piece], bool]) -> int:
    """The most pieces the tray carries at once in `slots` stacks within the limit: where fewer
    than all travel, every plan makes a second trip (the tray takes both hands)."""
    stacks = stack_sets(pieces, allowed)
    loads = {0}
    for _ in range(slots):
        loads |= {load | stack for load in loads for stack in stacks if not load & stack}
    return max(bin(load).count("1") for load in loads)
