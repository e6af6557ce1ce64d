"""TryRefine (the paper's Alg. 2): backtracking search over pose-reference instantiations.

Both modes share one generator. In error-free mode it returns the refinement through
`RefinementFound` at the end; in partial-trajectory mode it also *yields* a `PartialRefinement` at
every motion-planning failure and resumes from there on the next `next()`, like the paper's `yield`.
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
    records: list[RefinedStep] = list(prefix)
    generators: dict[int, Iterator[Candidate]] = {}
    yielded: dict[int, bool] = {}  # per open generator: has it given a candidate yet

    def state_now() -> GeoState:  # `start` is the state at `step`, where the prefix ends
        return records[-1].end if len(records) > len(prefix) else start

    def open_generator(index: int) -> None:
        generators[index] = refiner.candidates(
            plan, index, state_now(), generator_seed(seed, epoch, index, plan[index])
        )
        yielded[index] = False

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
        if candidate is None:  # exhausted: backtrack to the previous action's next candidate
            if not yielded[index]:
                stats.empty_generators[index] = stats.empty_generators.get(index, 0) + 1
            del generators[index]
            index -= 1
            if index >= step:
                records.pop()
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
        elif mode is Mode.PARTIAL:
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
