"""The tray's load, counted, where the tray cannot carry every piece at once.

Where fewer pieces fit on the tray than travel, every plan makes a second trip, and an optimal
planner must prove that no plan with fewer trips exists: a count no relaxation and no pattern of a
few pieces sees (docs/benchmarks.md). This adds two counters that say nothing new, kept by the
actions that move pieces: `(tray-load l)`, the pieces on the tray (up to the most the tray's stacks
hold within their height with every stacking allowed, `stack_height.most_on_tray`, so no plan the
model allows is lost), and `(unplaced k)`, the pieces not yet at their settings (`(unplaced k0)`
joins the goal). Two preconditions that hold anyway tie a hand's load to the pieces: a piece is
placed, or handed over, only from a hand that holds something, and never while the tray is held.
A pattern database over the counters, the hands, the robot and the tray then counts the trips
(`PATTERN_PREDICATES`, for the `fd-seq-opt-ipdb-pattern` task planner).
"""

from __future__ import annotations

from dataclasses import replace

from tampbench.domains.dinner_layout.actions import HANDOFF, OFF_TRAY, ONTO_TRAY
from tampbench.taskplan.fd_pattern import PATTERN_KEY
from tampbench.taskplan.pddl import ActionSchema, Domain, Problem

PATTERN_PREDICATES = ("robot-in", "tray-in", "tray-down", "tray-held", "empty", "tray-load", "unplaced")


def _counting(action: ActionSchema, fact: str, kind: str, up: bool) -> ActionSchema:
    """`action` with the counter `(fact c)` one up (or down) along its `(next-<kind> a b)` steps."""
    a, b = f"?{fact[0]}a", f"?{fact[0]}b"  # ?ta ?tb for the tray load, ?ua ?ub for the unplaced
    before, after = (a, b) if up else (b, a)
    return replace(
        action,
        parameters=(*action.parameters, (a, kind), (b, kind)),
        pre=(*action.pre, (fact, before), (f"next-{kind}", a, b)),
        add=(*action.add, (fact, after)),
        delete=(*action.delete, (fact, before)),
    )


def _from_a_full_hand(action: ActionSchema, *, tray_down: bool) -> ActionSchema:
    return replace(
        action,
        pre=(*action.pre, *((("tray-down",),) if tray_down else ())),
        pre_not=(*action.pre_not, ("empty", "?g")),
    )


def counted_domain(domain: Domain) -> Domain:
    """`domain` with the two counters kept by its actions."""
    actions = []
    for action in domain.actions:
        if action.name in ONTO_TRAY:
            action = _counting(action, "tray-load", "load", up=True)
        elif action.name in OFF_TRAY:
            action = _counting(_counting(action, "tray-load", "load", up=False), "unplaced", "left", up=False)
        elif action.name.startswith("place-"):
            action = _counting(_from_a_full_hand(action, tray_down=True), "unplaced", "left", up=False)
        elif action.name == HANDOFF:
            action = _from_a_full_hand(action, tray_down=False)
        actions.append(action)
    return Domain(
        name=domain.name,
        types=(*domain.types, "load", "left"),
        predicates=(
            *domain.predicates,
            ("tray-load", (("?l", "load"),)),
            ("next-load", (("?a", "load"), ("?b", "load"))),
            ("unplaced", (("?k", "left"),)),
            ("next-left", (("?a", "left"), ("?b", "left"))),
        ),
        actions=tuple(actions),
    )


def count_loads(problem: Problem, capacity: int) -> Problem:
    """`problem` with the counters: the tray holds at most `capacity` pieces at once."""
    pieces = len(problem.objects_of("obj"))
    objects = dict(problem.objects)
    init = set(problem.init)
    for name, kind, top, step in (("l", "load", capacity, "next-load"), ("k", "left", pieces, "next-left")):
        for i in range(top + 1):
            objects[f"{name}{i}"] = kind
            if i:
                init.add((step, f"{name}{i - 1}", f"{name}{i}"))
    init |= {("tray-load", "l0"), ("unplaced", f"k{pieces}")}
    return Problem(
        name=problem.name,
        domain=counted_domain(problem.domain),
        objects=objects,
        init=frozenset(init),
        goal=(*problem.goal, ("unplaced", "k0")),
        extra={**problem.extra, PATTERN_KEY: ",".join(PATTERN_PREDICATES)},
    )
