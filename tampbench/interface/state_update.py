"""The symbolic state update of Alg. 1: the state at the failed step, plus the learned facts; or,
after a definite failure with `after_definite: restart`, the initial state with every definite fact
learned so far."""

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


def replanning_state(
    problem: Problem,
    plan: Sequence[GroundAction],
    failure_step: int,
    facts: Iterable[Atom],
    *,
    restart: bool,
    initial_state: State,
    definite_facts: Iterable[Atom],
    anchor_state: State,
    anchor_step: int,
) -> State:
    """The state the task planner replans from after plan[failure_step] failed and taught `facts`:
    with `restart`, the initial state with `definite_facts` and `facts` (the whole problem again);
    otherwise the state at the failed step (plan[anchor_step:failure_step] applied to `anchor_state`,
    the state plan[anchor_step:] was planned from) with `facts`."""
    if restart:
        return updated_state(initial_state, (*definite_facts, *facts))
    return updated_state(state_at(problem, anchor_state, plan, anchor_step, failure_step), facts)
