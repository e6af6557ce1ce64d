"""The stackability module of the dinner layout's interface layer (Srivastava et al. 2014, V.C).

It decides whether a piece may go on or into another one on the tray, and answers a refusal with
`(unstackable a b)` for *every* ordered pair of the instance it refuses: both of its reasons are
properties of the two pieces alone, wherever they stand, so these facts are true everywhere and one
refusal teaches the task planner all it will ever learn from the module.
- by diameter: a piece stands stably only in or on one no narrower than itself (within 5 mm); a
  bowl on a cup would topple;
- by depth: a piece nested in a bowl must stand out of it far enough for the fingers to take it
  out again from above.
How tall a stack may stand is not the module's: it is the tray's capacity, in the task model
(`stack_height`).
"""

from __future__ import annotations

from collections.abc import Sequence

from tampbench.domains.dinner_layout.spec import Piece
from tampbench.domains.dinner_layout.stack_height import nests, stacked_base
from tampbench.taskplan.pddl import Atom

STACK_TOLERANCE = 0.005  # metres: a piece may be this much wider than what it stands in
CUP_GRASP_DEPTH = 0.012  # the tool point this far below a cup's top when it is taken from above
# a piece nested in a bowl must stand out of it this far for the fingers to take it from above
FINGER_REACH = CUP_GRASP_DEPTH + 0.011 + 0.004  # tool point below the top, fingertips below it, clearance


def can_stack(top: Piece, bottom: Piece) -> bool:
    """By diameter: a piece stands in or on another one no narrower than itself (a cup in a bowl,
    a bowl in a bowl of its size); a bowl on a cup would topple."""
    return top.diameter <= bottom.diameter + STACK_TOLERANCE


def sinks(top: Piece, bottom: Piece) -> bool:
    """Whether `top`, nested in the bowl `bottom`, would stand out of it less than the fingers need
    to take it out again."""
    return nests(top, bottom) and stacked_base(top, bottom) + top.height - bottom.height < FINGER_REACH


def refusal_reason(top: Piece, bottom: Piece) -> str | None:
    """Why the module refuses `top` on `bottom`, as words between their names, or None."""
    if not can_stack(top, bottom):
        return "cannot stand on"
    if sinks(top, bottom):
        return "would sink below the fingers' reach into"
    return None


def refused_stackings(pieces: Sequence[Piece]) -> list[Atom]:
    """The module's answer to any refusal: `(unstackable a b)` for every ordered pair it refuses."""
    return [
        ("unstackable", a.name, b.name)
        for a in pieces
        for b in pieces
        if a.name != b.name and refusal_reason(a, b) is not None
    ]
