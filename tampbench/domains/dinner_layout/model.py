"""The symbolic model of laying out a table for dinner (Srivastava et al. 2014, section V.C).

Cups and bowls start on the kitchen table and go to their place settings on the dining table, in
another room. Moving between the rooms costs `MOVE_COST`, so a cost-optimal plan carries one or two
objects in its hands and more of them on the tray, which takes both hands. The tray holds
`tray_slots` stacks (a count, not named slots, whose symmetry multiplied the states: 3 pairs took
lmcut over 60 s with slots, 18-20 s with the count); an object may go onto another one on the tray
unless the interface layer's stackability module has learned `(unstackable a b)`. Hand choice has
conditional costs, modelled as in the paper with the relative-position facts `(near o g)` (o is on
g's side of the robot: cheap) and `(far o g)` (it is not: `FAR_COST`), and `(setting-near o g)` /
`(setting-far o g)` for o's place setting; `handoff` passes an object from one hand to the other.
The tray's stacks stand at most `stack_height.MAX_STACK_HEIGHT` tall: each object on the tray has
its top at a height `(top-at o h)` (in `stack_height.HEIGHT_STEP` units, rounded up), from the
static `(base-top o h)` and `(rise o b h k)` facts of the pieces' geometry, which only name heights
within that limit; so the model states the tray's height limit as it states its number of stacks.
The tray's four actions each take a piece the whole way, as `handoff` does: `put-on-tray` and
`stack-on-tray` take it from the kitchen table with the hand on its side and set it on the tray's
floor or on the top of a stack; `serve-from-tray` and `serve-from-stack` take the top of a stack and
set it at its place setting with the hand on the setting's side. No piece is held between the tray
and a table, where each one was a state of its own per hand (LM-cut's 3-pair first calls 22.8 and
27.3 s with separate picks and puts, 3.6 and 4.2 s so; docs/benchmarks.md). No cheaper plan is
lost: the tray takes both hands, so a piece held in the kitchen goes onto the tray before it is
lifted or travels in the hand; both hands are free while the tray is loaded and unloaded, and the
near hand is the cheapest. The tray is loaded in the kitchen only (`(kitchen-room r)`): putting a
piece onto it in the dining room, where every piece has its free place setting, never shortens a
plan. A piece leaves the tray only at its setting (there is no re-stacking), so a served piece's
`top-at` may stay: it never comes back to the tray.

No axioms and no quantified preconditions, so that `fd-seq-opt-lmcut` accepts it: "nothing is on
o" is the positive `(clear o)`, and the free hands and tray slots are facts maintained by effects;
no constants either (the rooms' roles and the pair of hands are static facts).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

from tampbench.domains.dinner_layout.actions import (
    FAR,
    HANDOFF,
    LIFT_TRAY,
    MOVE,
    MOVE_WITH_TRAY,
    MOVES,
    NEAR,
    PICK,
    PLACE,
    PUT_ON_TRAY,
    SERVE_FROM_STACK,
    SERVE_FROM_TRAY,
    SET_TRAY_DOWN,
    STACK_ON_TRAY,
)
from tampbench.domains.dinner_layout.stack_height import height_objects
from tampbench.taskplan.pddl import ActionSchema, Atom, Domain, Problem

KITCHEN, DINING = "kitchen", "dining"
ARMS = ("left", "right")
MOVE_COST = 20  # between the rooms
NEAR_COST, FAR_COST = 1, 3  # taking or placing with the hand on the object's side, or across
HANDOFF_COST = 1
TRAY_COST = 1  # each tray action and each object onto or off the tray

_o, _o2, _g, _g2, _r = ("?o", "obj"), ("?b", "obj"), ("?g", "gripper"), ("?h", "gripper"), ("?r", "room")
_top, _up = ("?t", "height"), ("?u", "height")  # a stack's top before and after
# a piece goes onto the tray from the kitchen table with its near hand, which must be free ...
_LOADING = (
    ("robot-in", "?r"),
    ("kitchen-room", "?r"),
    ("on-table", "?o", "?r"),
    ("near", "?o", "?g"),
    ("empty", "?g"),
    ("tray-in", "?r"),
    ("tray-down",),
)
# ... and comes off it, at the top of its stack, onto its setting with the setting's near hand
_SERVING = (
    ("clear", "?o"),
    ("setting-near", "?o", "?g"),
    ("empty", "?g"),
    ("robot-in", "?r"),
    ("dining-room", "?r"),
    ("tray-in", "?r"),
    ("tray-down",),
)


def _reach_variants(name: str, near: str, base: ActionSchema) -> tuple[ActionSchema, ...]:
    """The action twice: with the hand on the object's side (cheap) and reaching across."""
    return tuple(
        ActionSchema(
            name=f"{name}-{kind}",
            parameters=base.parameters,
            pre=(*base.pre, (fact, "?o", "?g")),
            pre_not=base.pre_not,
            add=base.add,
            delete=base.delete,
            cost=cost,
        )
        for kind, fact, cost in ((NEAR, near, NEAR_COST), (FAR, near.replace("near", "far"), FAR_COST))
    )


_PICK = ActionSchema(
    name=PICK,
    parameters=(_o, _g, _r),
    pre=(("robot-in", "?r"), ("on-table", "?o", "?r"), ("clear", "?o"), ("empty", "?g")),
    add=(("holding", "?o", "?g"),),
    delete=(("on-table", "?o", "?r"), ("empty", "?g")),
)
_PLACE = ActionSchema(
    name=PLACE,
    parameters=(_o, _g, _r),
    pre=(("robot-in", "?r"), ("dining-room", "?r"), ("holding", "?o", "?g")),
    add=(("placed", "?o"), ("empty", "?g")),
    delete=(("holding", "?o", "?g"),),
)


def build_domain(move_cost: int = MOVE_COST) -> Domain:
    """The domain with `move_cost` for a move between the rooms (a spec option)."""
    moves = tuple(
        ActionSchema(
            name=a.name,
            parameters=a.parameters,
            pre=a.pre,
            pre_not=a.pre_not,
            add=a.add,
            delete=a.delete,
            cost=move_cost,
        )
        if a.name in MOVES
        else a
        for a in DOMAIN.actions
    )
    return (
        DOMAIN
        if move_cost == MOVE_COST
        else Domain(name=DOMAIN.name, types=DOMAIN.types, predicates=DOMAIN.predicates, actions=moves)
    )


DOMAIN = Domain(
    name="dinner-layout",
    types=("obj", "gripper", "room", "count", "height"),
    predicates=(
        ("robot-in", (_r,)),
        ("on-table", (_o, _r)),
        ("holding", (_o, _g)),
        ("empty", (_g,)),
        ("clear", (_o,)),
        ("placed", (_o,)),
        ("near", (_o, _g)),
        ("far", (_o, _g)),
        ("setting-near", (_o, _g)),
        ("setting-far", (_o, _g)),
        ("dining-room", (_r,)),
        ("kitchen-room", (_r,)),
        ("other-hand", (_g, _g2)),
        ("tray-in", (_r,)),
        ("tray-down", ()),
        ("tray-held", ()),
        ("on-tray", (_o,)),
        ("on-tray-base", (_o,)),
        ("tray-stacks", (("?n", "count"),)),
        ("next", (("?n", "count"), ("?m", "count"))),
        ("on", (_o, _o2)),
        ("unstackable", (_o, _o2)),
        ("top-at", (_o, _top)),
        ("base-top", (_o, _top)),
        ("rise", (_o, _o2, _top, _up)),
    ),
    actions=(
        ActionSchema(
            name=MOVE,
            parameters=(("?from", "room"), ("?to", "room")),
            pre=(("robot-in", "?from"),),
            add=(("robot-in", "?to"),),
            delete=(("robot-in", "?from"),),
            cost=MOVE_COST,
        ),
        ActionSchema(
            name=MOVE_WITH_TRAY,
            parameters=(("?from", "room"), ("?to", "room")),
            pre=(("robot-in", "?from"), ("tray-held",), ("tray-in", "?from")),
            add=(("robot-in", "?to"), ("tray-in", "?to")),
            delete=(("robot-in", "?from"), ("tray-in", "?from")),
            cost=MOVE_COST,
        ),
        *_reach_variants("pick", "near", _PICK),
        *_reach_variants("place", "setting-near", _PLACE),
        ActionSchema(
            name=HANDOFF,
            parameters=(_o, _g, _g2),
            pre=(("holding", "?o", "?g"), ("empty", "?h")),
            add=(("holding", "?o", "?h"), ("empty", "?g")),
            delete=(("holding", "?o", "?g"), ("empty", "?h")),
            cost=HANDOFF_COST,
        ),
        ActionSchema(
            name=PUT_ON_TRAY,
            parameters=(_o, _g, _r, ("?n", "count"), ("?m", "count"), _top),
            pre=(
                *_LOADING,
                ("tray-stacks", "?n"),
                ("next", "?n", "?m"),
                ("base-top", "?o", "?t"),
            ),
            add=(("on-tray", "?o"), ("on-tray-base", "?o"), ("tray-stacks", "?m"), ("top-at", "?o", "?t")),
            delete=(("on-table", "?o", "?r"), ("tray-stacks", "?n")),
            cost=NEAR_COST + TRAY_COST,
        ),
        ActionSchema(
            name=STACK_ON_TRAY,
            parameters=(_o, _o2, _g, _r, _top, _up),
            pre=(
                *_LOADING,
                ("on-tray", "?b"),
                ("clear", "?b"),
                ("top-at", "?b", "?t"),
                ("rise", "?o", "?b", "?t", "?u"),
            ),
            pre_not=(("unstackable", "?o", "?b"),),
            add=(("on-tray", "?o"), ("on", "?o", "?b"), ("top-at", "?o", "?u")),
            delete=(("on-table", "?o", "?r"), ("clear", "?b")),
            cost=NEAR_COST + TRAY_COST,
        ),
        ActionSchema(
            name=SERVE_FROM_TRAY,
            parameters=(_o, _g, _r, ("?n", "count"), ("?m", "count")),
            pre=(*_SERVING, ("on-tray-base", "?o"), ("tray-stacks", "?m"), ("next", "?n", "?m")),
            add=(("placed", "?o"), ("tray-stacks", "?n")),
            delete=(("on-tray-base", "?o"), ("on-tray", "?o"), ("tray-stacks", "?m")),
            cost=TRAY_COST + NEAR_COST,
        ),
        ActionSchema(
            name=SERVE_FROM_STACK,
            parameters=(_o, _o2, _g, _r),
            pre=(*_SERVING, ("on", "?o", "?b")),
            add=(("placed", "?o"), ("clear", "?b")),
            delete=(("on", "?o", "?b"), ("on-tray", "?o")),
            cost=TRAY_COST + NEAR_COST,
        ),
        ActionSchema(
            name=LIFT_TRAY,
            parameters=(_r, _g, _g2),
            pre=(
                ("robot-in", "?r"),
                ("tray-in", "?r"),
                ("tray-down",),
                ("other-hand", "?g", "?h"),
                ("empty", "?g"),
                ("empty", "?h"),
            ),
            add=(("tray-held",),),
            delete=(("tray-down",), ("empty", "?g"), ("empty", "?h")),
            cost=TRAY_COST,
        ),
        ActionSchema(
            name=SET_TRAY_DOWN,
            parameters=(_r, _g, _g2),
            pre=(("robot-in", "?r"), ("tray-in", "?r"), ("tray-held",), ("other-hand", "?g", "?h")),
            add=(("tray-down",), ("empty", "?g"), ("empty", "?h")),
            delete=(("tray-held",),),
            cost=TRAY_COST,
        ),
    ),
)


def initial_problem(
    name: str,
    objects: Sequence[str],
    object_side: Mapping[str, str],
    setting_side: Mapping[str, str],
    tray_slots: int,
    *,
    heights: Iterable[Atom],
    move_cost: int = MOVE_COST,
    out_of_reach: Iterable[tuple[str, str, str]] = (),
) -> Problem:
    """Every object on the kitchen table, the robot and the tray in the kitchen; the goal: every
    object placed at its setting. `object_side[o]` / `setting_side[o]`: "left" or "right" of the
    robot as it stands at the table (the paper's OnLeft / OnRight). `heights`: the `base-top` and
    `rise` facts of `stack_height.height_facts`. `out_of_reach`: (fact, o, g) triples dropped
    because hand g cannot reach across that far, e.g. ("setting-far", o, "left")."""
    names: dict[str, str] = {KITCHEN: "room", DINING: "room", **{g: "gripper" for g in ARMS}}
    names.update({h: "height" for h in height_objects()})
    init: set[tuple[str, ...]] = {
        ("robot-in", KITCHEN),
        ("tray-in", KITCHEN),
        ("tray-down",),
        ("dining-room", DINING),
        ("kitchen-room", KITCHEN),
        ("other-hand", "left", "right"),
        ("other-hand", "right", "left"),
    }
    init |= {("empty", g) for g in ARMS}
    for n in range(tray_slots + 1):  # how many stacks stand on the tray: n0 .. n<slots>
        names[f"n{n}"] = "count"
        if n:
            init.add(("next", f"n{n - 1}", f"n{n}"))
    init.add(("tray-stacks", "n0"))
    for o in objects:
        names[o] = "obj"
        init |= {("on-table", o, KITCHEN), ("clear", o)}
        for g in ARMS:
            init.add(("near" if object_side[o] == g else "far", o, g))
            init.add(("setting-near" if setting_side[o] == g else "setting-far", o, g))
    init |= set(heights)
    init -= set(out_of_reach)
    return Problem(
        name=name,
        domain=build_domain(move_cost),
        objects=names,
        init=frozenset(init),
        goal=tuple(("placed", o) for o in objects),
    )
