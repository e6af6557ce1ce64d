"""The seam between the generic interface layer and a domain's geometry.

A domain supplies a `Refiner`: for each action of a task plan, a pose generator (`candidates`) that
instantiates the action's pose references, and `refine`, which calls the motion planner to reach the
candidate's target poses from the current geometric state. A failed refinement can `explain` itself
as symbolic facts over pose references (the paper's GetMPErrors).
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, Self

from tampbench.interface.trajectory import Segment
from tampbench.taskplan.pddl import Atom, GroundAction

FAILED_PREFIX = "failed:"  # bindings under this prefix are remembered failed instantiations


class GeoState(Protocol):
    """The geometric state between two actions, as the interface layer sees it: the values bound
    to pose references so far, and a key of its geometry (two states with the same key and
    bindings refine alike). A domain family supplies the state itself (the manipulation domains:
    `tampbench.manipulation.state.ManipulationState`)."""

    @property
    def bindings(self) -> Mapping[str, Any]: ...

    def bind(self, values: Mapping[str, Any]) -> Self: ...

    def remember_failed(self, values: Mapping[str, Any]) -> Self:
        """Keep the instantiation whose failure the learned facts describe (Alg. 2 yields it with
        the facts), so that pose generators can offer it again once those facts are dealt with
        (bound under `FAILED_PREFIX`)."""
        ...

    def failed(self, reference: str) -> Any:
        """The value of `reference` in the failed instantiation remembered here, or None."""
        ...

    def geometry_key(self) -> Hashable: ...


@dataclass(frozen=True)
class Candidate:
    """One instantiation of an action's pose references, with what motion planning needs."""

    bindings: Mapping[str, Any]
    data: Any = None
    description: str = ""


@dataclass(frozen=True)
class StepSuccess:
    segments: tuple[Segment, ...]
    end: GeoState


@dataclass
class StepFailure:
    """A motion-planning failure; `explain()` computes the facts (expensive, only when needed)."""

    message: str
    explain: Callable[[], list[Atom]] = lambda: []
    segments: tuple[Segment, ...] = ()  # what was refined of the action before it failed
    # no other pose instantiation can avoid it (a stacking the stackability module refuses): the
    # search stops at it instead of backtracking over the poses of earlier actions
    definite: bool = False
    # where it happened, JSON-ready, for viewers (`trace.json`'s `geometry`; docs/run-folder.md)
    geometry: Mapping[str, Any] | None = None
    # the objects whose poses decide it, beside the pose references its action names (None: not
    # known, it may depend on anything refined before it); TryRefine's backjumping reads it
    depends_on: frozenset[str] | None = None


@dataclass(frozen=True)
class RefinedStep:
    action: GroundAction
    candidate: Candidate
    segments: tuple[Segment, ...]
    end: GeoState


class Refiner(Protocol):
    """A domain's pose generators and motion refinement of its actions. A refiner may also say why
    one of its generators gave nothing at all: `explain_empty(plan, index, state)` returns the
    facts and a message, or None (TryRefine's partial-trajectory mode then learns from it)."""

    def candidates(
        self, plan: Sequence[GroundAction], index: int, state: GeoState, seed: int
    ) -> Iterator[Candidate]: ...

    def refine(
        self, action: GroundAction, candidate: Candidate, state: GeoState, index: int
    ) -> StepSuccess | StepFailure: ...
