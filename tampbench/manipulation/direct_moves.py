"""Consecutive moves of a task plan, driven as one: `move a b`, `move b c` becomes `move a c`.

In the pick-and-place model a move goes from any base pose to any other, so a plan's run of moves
with nothing done in between reaches the same state in one move (and in none when it ends where it
began). Satisficing planners such as LAMA leave such runs in their plans (a third of the actions of
the plans tried on the dense table), and each move costs the interface layer a base-pose draw and a
base path. The plan the task planner wrote stays in its call folder; the interface layer refines
this one, and every prefix of it ends in a state the planner's plan passes through.
"""

from __future__ import annotations

from collections.abc import Sequence

from tampbench.manipulation.action_names import MOVE
from tampbench.taskplan.pddl import GroundAction


def direct_moves(plan: Sequence[GroundAction]) -> tuple[GroundAction, ...]:
    """`plan` with each run of consecutive moves replaced by one move from its first pose to its last."""
    out: list[GroundAction] = []
    for action in plan:
        if action.name == MOVE and out and out[-1].name == MOVE:
            start = out.pop().args[0]
            if start != action.args[1]:
                out.append(GroundAction(MOVE, (start, action.args[1])))
            continue
        out.append(action)
    return tuple(out)
