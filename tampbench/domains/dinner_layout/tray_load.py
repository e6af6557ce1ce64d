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

from tampbench.taskplan.pddl import ActionSchema, Domain, Problem

PATTERN_PREDICATES = ("robot-in", "tray-in", "tray-down", "tray-held", "empty", "tray-load", "unplaced")
PATTERN_KEY = "pattern_predicates"  # in `Problem.extra`: read by the pattern task planner

_LOAD = (("?la", "load"), ("?lb", "load"))  # the tray's load before and after (or after and before)
_LEFT = (("?ka", "left"), ("?kb", "left"))


def _loads(action: ActionSchema) -> ActionSchema:
    return replace(
        action,
        parameters=(*action.parameters, *_LOAD),
        pre=(*action.pre, ("tray-load", "?la"), ("next-load", "?la", "?lb")),
        add=(*action.add, ("tray-load", "?lb")),
        delete=(*action.delete, ("tray-load", "?la")),
    )


def _unloads(action: ActionSchema) -> ActionSchema:
    return replace(
        action,
        parameters=(*action.parameters, *_LOAD),
        pre=(*action.pre, ("tray-load", "?lb"), ("next-load", "?la", "?lb")),
        add=(*action.add, ("tray-load", "?la")),
        delete=(*action.delete, ("tray-load", "?lb")),
    )


def _places(action: ActionSchema) -> ActionSchema:
    return replace(
        action,
        parameters=(*action.parameters, *_LEFT),
        pre=(*action.pre, ("unplaced", "?kb"), ("next-left", "?ka", "?kb")),
        add=(*action.add, ("unplaced", "?ka")),
        delete=(*action.delete, ("unplaced", "?kb")),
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
        if action.name in ("put-on-tray", "stack-on-tray"):
            action = _loads(action)
        elif action.name in ("serve-from-tray", "serve-from-stack"):
            action = _places(_unloads(action))
        elif action.name.startswith("place-"):
            action = _places(_from_a_full_hand(action, tray_down=True))
        elif action.name == "handoff":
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
