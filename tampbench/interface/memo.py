"""A refiner wrapper that remembers pose-generator samples and refinement results within a run.

TryRefine re-creates an action's pose generator from the same seed whenever it backtracks past it,
and Alg. 1 runs the same search twice (error-free, then partial-trajectory mode) and again after
every replan. The generator's answer depends only on (plan position, action, seed, state), and a
refinement's only on (action, candidate, state), so both are computed once and replayed.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from tampbench.interface.refinement import Candidate, GeoState, Refiner, StepFailure, StepSuccess
from tampbench.taskplan.pddl import Atom, GroundAction


@dataclass
class _Draws:
    """A pose generator's candidates drawn so far, and the generator while it has more: a search
    that asks again (the partial-trajectory search after the error-free one, or a backtrack) gets
    the drawn ones replayed and the rest from the same generator, whether or not it ran to its end."""

    drawn: list[Candidate]
    source: Iterator[Candidate] | None


@dataclass
class MemoizingRefiner:
    inner: Refiner
    _candidates: dict[Any, _Draws] = field(default_factory=dict)
    _results: dict[Any, StepSuccess | StepFailure] = field(default_factory=dict)

    def candidates(
        self, plan: Sequence[GroundAction], index: int, state: GeoState, seed: int
    ) -> Iterator[Candidate]:
        after = plan[index + 1 :]
        key = (
            index,
            plan[index],
            tuple(after),
            seed,
            state.geometry_key(),
            tuple(sorted((k, repr(v)) for k, v in state.bindings.items())),
        )
        draws = self._candidates.get(key)
        if draws is None:
            draws = self._candidates[key] = _Draws([], self.inner.candidates(plan, index, state, seed))
        position = 0
        while True:
            if position < len(draws.drawn):
                yield draws.drawn[position]
                position += 1
                continue
            if draws.source is None:
                return
            candidate = next(draws.source, None)
            if candidate is None:
                draws.source = None
                return
            draws.drawn.append(candidate)

    def refine(
        self, action: GroundAction, candidate: Candidate, state: GeoState, index: int
    ) -> StepSuccess | StepFailure:
        key = (
            action,
            candidate.description,
            repr(sorted(candidate.bindings.items())),
            state.geometry_key(),
        )
        cached = self._results.get(key)
        if cached is not None:
            return _reindexed(cached, index)
        result = self.inner.refine(action, candidate, state, index)
        if isinstance(result, StepFailure):
            result = replace(result, explain=_once(result.explain))  # keeps `definite` and the rest
        self._results[key] = result
        return result

    def explain_empty(
        self, plan: Sequence[GroundAction], index: int, state: GeoState
    ) -> tuple[list[Atom], str] | None:
        """The inner refiner's reason for an empty generator, if it gives reasons."""
        explain = getattr(self.inner, "explain_empty", None)
        return None if explain is None else explain(plan, index, state)


def _once(explain: Callable[[], list[Atom]]) -> Callable[[], list[Atom]]:
    remembered: list[list[Atom]] = []

    def cached() -> list[Atom]:
        if not remembered:
            remembered.append(explain())
        return list(remembered[0])

    return cached


def _reindexed(result: StepSuccess | StepFailure, index: int) -> StepSuccess | StepFailure:
    """The same refinement at another plan position: segments carry their action's index."""
    if isinstance(result, StepFailure):
        return result
    return StepSuccess(tuple(replace(s, action_index=index) for s in result.segments), result.end)
