"""TryRefine (the paper's Alg. 2): backtracking search over pose-reference instantiations.

Both modes share one generator. In error-free mode it returns the refinement through
`RefinementFound` at the end; in partial-trajectory mode it also *yields* a `PartialRefinement` at
every motion-planning failure and resumes from there on the next `next()`, like the paper's `yield`;
also where a pose generator gives nothing at all and the refiner can say why (`explain_empty`).
"""

from __future__ import annotations

import time
import zlib
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from tampbench.interface.refinement import Candidate, GeoState, RefinedStep, Refiner, StepSuccess
from tampbench.taskplan.pddl import Atom, GroundAction


class Mode(str, Enum):
    ERROR_FREE = "error-free"
    PARTIAL = "partial-trajectory"


@dataclass(frozen=True)
class PartialRefinement:
    """What partial-trajectory mode yields: the refined prefix, where it ends, and why it stopped."""

    prefix: tuple[RefinedStep, ...]
    end: GeoState
    fail_step: int
    facts: tuple[Atom, ...]
    message: str
    definite: bool = False  # no pose of the prefix could avoid it (see `StepFailure.definite`)
    target: Candidate | None = None  # the failed action's instantiation (TargetPose(axn) in Alg. 2)
    geometry: Mapping[str, Any] | None = None  # where it failed, as the refiner recorded it


@dataclass(frozen=True)
class RefinementFound:
    steps: tuple[RefinedStep, ...]


@dataclass
class SearchLimits:
    deadline: float  # time.perf_counter() value
    max_attempts: int  # refine() calls allowed in one TryRefine invocation
    backjumping: bool = False  # see `InterfaceSettings.backjumping`


@dataclass
class SearchStats:
    attempts: int = 0
    exhausted_budget: bool = False
    # plan positions whose pose generator yielded no candidate at all, with how often (the trace
    # shows them: a search that ends there has no failure to learn from)
    empty_generators: dict[int, int] = field(default_factory=dict)
    # every refine() call in order: "<plan position><+ or -> <seconds, candidate drawing included>"
    attempts_log: list[str] = field(default_factory=list)


def generator_seed(base_seed: int, epoch: int, index: int, action: GroundAction) -> int:
    """A stable seed per (run seed, reset epoch, plan position, action)."""
    return zlib.crc32(f"{base_seed}/{epoch}/{index}/{action}".encode())


def try_refine(
    refiner: Refiner,
    plan: Sequence[GroundAction],
    step: int,
    prefix: Sequence[RefinedStep],
    start: GeoState,
    mode: Mode,
    *,
    seed: int,
    epoch: int,
    limits: SearchLimits,
    stats: SearchStats,
) -> Iterator[PartialRefinement | RefinementFound]:
    """Search refinements of plan[step:] from `start`, keeping `prefix` (the refinement of
    plan[:step], which ends in `start`) fixed."""
    records: list[RefinedStep] = list(prefix)  # records[i] refines plan[i]
    generators: dict[int, Iterator[Candidate]] = {}
    yielded: dict[int, bool] = {}  # per open generator: has it given a candidate yet
    # per open generator: the earlier positions whose choices its failures (and those of the steps
    # after it that were given up) depend on; where the search backjumps when it is used up
    conflicts: dict[int, set[int]] = {}

    def culprits(index: int, depends_on: frozenset[str] | None) -> set[int]:
        """The positions in [step, index) a failure at `index` depends on: those whose candidate
        bound a pose reference plan[index] names, and those whose action names an object in
        `depends_on`; all of them when `depends_on` is not known."""
        if depends_on is None or not limits.backjumping:
            return set(range(step, index))
        names = set(plan[index].args)
        return {
            i
            for i in range(step, index)
            if names.intersection(records[i].candidate.bindings) or depends_on.intersection(plan[i].args)
        }

    def state_now() -> GeoState:  # `start` is the state at `step`, where the prefix ends
        return records[-1].end if len(records) > len(prefix) else start

    def open_generator(index: int) -> None:
        generators[index] = refiner.candidates(
            plan, index, state_now(), generator_seed(seed, epoch, index, plan[index])
        )
        yielded[index] = False
        conflicts[index] = set()

    if step >= len(plan):
        yield RefinementFound(tuple(records))
        return
    index = step
    open_generator(index)
    while index >= step:
        if time.perf_counter() > limits.deadline:
            return
        began = time.perf_counter()
        candidate = next(generators[index], None)
        if candidate is None:  # exhausted: back to the latest step its failures depend on
            if not yielded[index]:
                stats.empty_generators[index] = stats.empty_generators.get(index, 0) + 1
                conflicts[index].update(range(step, index))  # what it drew from, not known
                if mode is Mode.PARTIAL:
                    empty = _explained_emptiness(refiner, plan, index, state_now(), tuple(records))
                    if empty is not None:
                        yield empty
            depends = conflicts.pop(index)
            del generators[index], yielded[index]
            back = max(depends, default=step - 1) if limits.backjumping else index - 1
            for skipped in range(back + 1, index):  # given up with it
                del generators[skipped], yielded[skipped], conflicts[skipped]
            if back >= step:
                conflicts[back] |= depends - {back}
            del records[max(back, step) :]
            index = back
            continue
        yielded[index] = True
        if stats.attempts >= limits.max_attempts:
            stats.exhausted_budget = True
            return
        stats.attempts += 1
        result = refiner.refine(plan[index], candidate, state_now(), index)
        mark = "+" if isinstance(result, StepSuccess) else "-"
        stats.attempts_log.append(f"{index}{mark}{time.perf_counter() - began:.2f}")
        if isinstance(result, StepSuccess):
            records.append(RefinedStep(plan[index], candidate, result.segments, result.end))
            index += 1
            if index == len(plan):
                yield RefinementFound(tuple(records))
                return
            open_generator(index)
            continue
        conflicts[index] |= culprits(index, result.depends_on)
        if mode is Mode.PARTIAL:
            facts = tuple(result.explain())
            yield PartialRefinement(
                tuple(records),
                state_now(),
                index,
                facts,
                result.message,
                result.definite,
                candidate,
                result.geometry,
            )
            if result.definite:
                return
        elif result.definite:
            return


def _explained_emptiness(
    refiner: Refiner,
    plan: Sequence[GroundAction],
    index: int,
    state: GeoState,
    records: tuple[RefinedStep, ...],
) -> PartialRefinement | None:
    """A pose generator that gave nothing at all, as a failure to learn from where the refiner can
    say why (its optional `explain_empty(plan, index, state)`: facts and a message, or None); the
    prefix it yields is the refinement up to that step, as for a motion-planning failure."""
    explain = getattr(refiner, "explain_empty", None)
    answer = None if explain is None else explain(plan, index, state)
    if answer is None:
        return None
    facts, message = answer
    return PartialRefinement(records, state, index, tuple(facts), message)
