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
from collections.abc import Callable, Iterator, Sequence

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


Allowed = Callable[[Piece, Piece], bool]  # may the first piece stand on or in the second?


def _anything(top: Piece, bottom: Piece) -> bool:
    return True


def stacks(
    pieces: Sequence[Piece], allowed: Allowed = _anything
) -> Iterator[tuple[tuple[str, ...], Piece, int]]:
    """Every stack of distinct pieces within the limit, each on or in the one below where
    `allowed(top, bottom)`: its pieces' names from the bottom up, its top piece, and the top's
    height in model units."""
    todo = [((p.name,), p, height) for p, height in floor_tops(pieces)]
    while todo:
        names, top, height = todo.pop()
        yield names, top, height
        for other in pieces:
            if other.name not in names and allowed(other, top):
                above = height + steps_up(rise(other, top))
                if above <= LIMIT_STEPS:
                    todo.append(((*names, other.name), other, above))


def reachable_tops(pieces: Sequence[Piece]) -> set[tuple[str, int]]:
    """(piece, height) for every height within the limit the piece's top reaches in some stack of
    distinct pieces (each on or in the one below; stackability is not the model's to know)."""
    return {(top.name, height) for _, top, height in stacks(pieces)}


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


def most_on_tray(pieces: Sequence[Piece], slots: int, allowed: Allowed = _anything) -> int:
    """The most pieces the tray carries at once in `slots` stacks within the limit: where fewer
    than all travel, every plan makes a second trip (the tray takes both hands)."""
    bit = {p.name: 1 << i for i, p in enumerate(pieces)}
    sets = {sum(bit[name] for name in names) for names, _, _ in stacks(pieces, allowed)}  # as bit masks
    loads = {0}
    for _ in range(slots):
        loads |= {load | stack for load in loads for stack in sets if not load & stack}
    return max(bin(load).count("1") for load in loads)
