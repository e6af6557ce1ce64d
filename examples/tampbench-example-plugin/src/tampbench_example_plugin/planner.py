"""A task planner wrapper: one more Fast Downward configuration under a name of its own."""

from __future__ import annotations

from tampbench.taskplan.fast_downward import FastDownward


def lazy_greedy_ff(name: str) -> FastDownward:
    """Fast Downward lazy greedy best-first search on FF with preferred operators."""
    return FastDownward(name=name, search="let(h, ff(), lazy_greedy([h], preferred=[h]))")
