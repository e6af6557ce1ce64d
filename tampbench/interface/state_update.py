"""The symbolic state update of Alg. 1: the state at the failed step, plus the learned facts."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from tampbench.taskplan.pddl import Atom, GroundAction, Problem, State, simulate


def state_at(
    problem: Problem, anchor_state: State, plan: Sequence[GroundAction], anchor_step: int, step: int
) -> State:
    """Apply plan[anchor_step:step] to the state for which plan[anchor_step:] was obtained."""
    return simulate(problem, plan[anchor_step:step], anchor_state)


def updated_state(state: State, facts: Iterable[Atom]) -> State:
    return frozenset(state | set(facts))
