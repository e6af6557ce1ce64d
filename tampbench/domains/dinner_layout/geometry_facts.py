"""The dinner layout's geometric modules of the interface layer (section V.C): stackability by
diameter, and the relative positions OnLeft / OnRight that the conditional hand costs use.

Both turn geometry into facts over the task model's symbols: `(unstackable a b)` when a cannot
stand on b, and the `near` / `far` facts of `model.initial_problem` through `side_of`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from tampbench.taskplan.pddl import Atom

STACK_TOLERANCE = 0.005  # metres: a piece may be this much wider than what it stands in


@dataclass(frozen=True)
class Tableware:
    name: str  # random, so that the task planner cannot favour a stacking order by name
    kind: str  # "cup" or "bowl"
    diameter: float
    height: float


def can_stack(top: Tableware, bottom: Tableware) -> bool:
    """A piece stands stably in or on another one no narrower than itself (a cup in a bowl, a bowl
    in a bowl of its size); a bowl on a cup would topple."""
    return top.diameter <= bottom.diameter + STACK_TOLERANCE


def stacking_failure(top: Tableware, bottom: Tableware) -> tuple[Atom, ...]:
    """The facts a refused stacking teaches the task planner (empty when it is possible)."""
    return () if can_stack(top, bottom) else (("unstackable", top.name, bottom.name),)


def refused_stackings(pieces: Sequence[Tableware]) -> list[Atom]:
    """The module's answer when it refuses a stacking by diameter: every stacking of `pieces` it
    refuses for that reason (true of the pieces wherever they stand), so one refusal teaches all."""
    return [fact for a in pieces for b in pieces if a.name != b.name for fact in stacking_failure(a, b)]


def side_of(base: tuple[float, float, float], point: tuple[float, float]) -> str:
    """ "left" or "right": the side of the robot at `base` (x, y, yaw) that `point` lies on."""
    x, y, yaw = base
    dx, dy = point[0] - x, point[1] - y
    lateral = -math.sin(yaw) * dx + math.cos(yaw) * dy  # the point's y in the robot's frame
    return "left" if lateral >= 0.0 else "right"
