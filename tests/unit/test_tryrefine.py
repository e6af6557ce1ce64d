"""TryRefine and the outer loop with small fakes (the real planners are tested end to end)."""

from __future__ import annotations

import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from tampbench.interface.loop import interface_loop
from tampbench.interface.refinement import FAILED_PREFIX, Candidate, GeoState, StepFailure, StepSuccess
from tampbench.interface.settings import InterfaceSettings
from tampbench.interface.trace import IterationTrace, StateUpdate
from tampbench.interface.tryrefine import (
    Mode,
    PartialRefinement,
    RefinementFound,
    SearchLimits,
    SearchStats,
    try_refine,
)
from tampbench.outcomes import Outcome
from tampbench.taskplan.base import TaskPlanResult, TaskStatus
from tampbench.taskplan.pddl import GroundAction, Problem


@dataclass(frozen=True)
class BindingsOnly:
    """A `GeoState` that is nothing but bindings: all the interface layer itself needs of one."""

    bindings: Mapping[str, Any] = field(default_factory=dict)

    def bind(self, values: Mapping[str, Any]) -> BindingsOnly:
        return replace(self, bindings={**self.bindings, **values})

    def remember_failed(self, values: Mapping[str, Any]) -> BindingsOnly:
        return self.bind({f"{FAILED_PREFIX}{k}": v for k, v in values.items()})

    def failed(self, reference: str) -> Any:
        return self.bindings.get(f"{FAILED_PREFIX}{reference}")

    def geometry_key(self) -> tuple[()]:
        return ()


START: GeoState = BindingsOnly()


class GridRefiner:
    """Action i has candidates 0..2; (action, candidate) pairs in `bad` fail with a fact."""

    def __init__(
        self, bad: set[tuple[str, int]], fact: tuple[str, ...] = ("blocked", "x"), distinct: bool = False
    ) -> None:
        self.bad = bad
        self.fact = fact
        self.distinct = distinct  # a different fact for every failing candidate
        self.calls: list[tuple[str, int]] = []

    def candidates(
        self, plan: Sequence[GroundAction], index: int, state: GeoState, seed: int
    ) -> Iterator[Candidate]:
        for value in range(3):
            yield Candidate({plan[index].name: value}, value)

    def refine(
        self, action: GroundAction, candidate: Candidate, state: GeoState, index: int
    ) -> StepSuccess | StepFailure:
        self.calls.append((action.name, candidate.data))
        if (action.name, candidate.data) in self.bad:
            fact = (*self.fact, str(candidate.data)) if self.distinct else self.fact
            return StepFailure(f"{action.name} #{candidate.data} fails", lambda: [fact])
        return StepSuccess((), state.bind(candidate.bindings))


def plan_of(*names: str) -> tuple[GroundAction, ...]:
    return tuple(GroundAction(n, ()) for n in names)


def run(refiner: GridRefiner, plan: tuple[GroundAction, ...], mode: Mode):  # type: ignore[no-untyped-def]
    return try_refine(
        refiner,
        plan,
        0,
        (),
        START,
        mode,
        seed=0,
        epoch=0,
        limits=SearchLimits(time.perf_counter() + 10, 100),
        stats=SearchStats(),
    )


def test_error_free_mode_backtracks_to_an_earlier_action() -> None:
    # b fails after a=0 and a=1 only through c: every c fails unless a == 2
    bad = {("c", 0), ("c", 1), ("c", 2)}

    class Coupled(GridRefiner):
        def refine(self, action, candidate, state, index):  # type: ignore[no-untyped-def]
            if action.name == "c" and state.bindings.get("a") == 2:
                return StepSuccess((), state.bind(candidate.bindings))
            return super().refine(action, candidate, state, index)

    refiner = Coupled(bad)
    found = next(run(refiner, plan_of("a", "b", "c"), Mode.ERROR_FREE))
    assert isinstance(found, RefinementFound)
    assert found.steps[-1].end.bindings == {"a": 2, "b": 0, "c": 0}
    assert ("a", 1) in refiner.calls and ("a", 2) in refiner.calls


def test_partial_mode_yields_each_failure_and_resumes() -> None:
    refiner = GridRefiner({("b", 0), ("b", 1), ("b", 2), ("b", 0)})
    failures = list(run(refiner, plan_of("a", "b"), Mode.PARTIAL))
    assert all(isinstance(f, PartialRefinement) for f in failures)
    assert len(failures) == 9  # 3 candidates of a x 3 failing candidates of b
    first = failures[0]
    assert first.fail_step == 1 and first.facts == (("blocked", "x"),)
    assert [s.action.name for s in first.prefix] == ["a"]


def test_error_free_mode_stops_at_its_budget() -> None:
    refiner = GridRefiner({("b", 0), ("b", 1), ("b", 2)})
    stats = SearchStats()
    result = list(
        try_refine(
            refiner,
            plan_of("a", "b"),
            0,
            (),
            START,
            Mode.ERROR_FREE,
            seed=0,
            epoch=0,
            limits=SearchLimits(time.perf_counter() + 10, 4),
            stats=stats,
        )
    )
    assert result == [] and stats.exhausted_budget and stats.attempts == 4


def test_loop_updates_the_state_replans_and_keeps_the_refined_prefix(tmp_path: Path) -> None:
    """The first plan's step 1 fails with a fact; the planner then returns a plan that avoids it."""
    problem = Problem("p", _toy_domain(), {}, frozenset(), ())
    seen_states: list[frozenset] = []  # type: ignore[type-arg]

    def plan_task(task: Problem, limit: float) -> TaskPlanResult:
        seen_states.append(task.init)
        plan = plan_of("a", "b") if ("blocked", "x") not in task.init else plan_of("c")
        return TaskPlanResult(TaskStatus.SOLVED, plan, 0.0, 0, str(tmp_path))

    refiner = GridRefiner({("b", 0), ("b", 1), ("b", 2)})
    result = interface_loop(
        problem,
        refiner,
        START,
        plan_task,
        InterfaceSettings(),
        seed=0,
        deadline=time.perf_counter() + 10,
        task_time_limit_s=1,
    )
    assert result.failure is None
    assert [a.name for a in result.plan] == ["a", "c"]
    assert result.state_updates == 1 and result.learned_facts == ["(blocked x)"]
    assert ("blocked", "x") in seen_states[1]


def test_loop_resets_after_max_traj_count(tmp_path: Path) -> None:
    problem = Problem("p", _toy_domain(), {}, frozenset(), ())

    def plan_task(task: Problem, limit: float) -> TaskPlanResult:
        if any(atom[0] == "blocked" for atom in task.init):
            return TaskPlanResult(TaskStatus.UNSOLVABLE, None, 0.0, 11, str(tmp_path))
        return TaskPlanResult(TaskStatus.SOLVED, plan_of("a", "b"), 0.0, 0, str(tmp_path))

    refiner = GridRefiner({("b", 0), ("b", 1), ("b", 2)}, distinct=True)
    result = interface_loop(
        problem,
        refiner,
        START,
        plan_task,
        InterfaceSettings(max_traj_count=2, max_resets=1),
        seed=0,
        deadline=time.perf_counter() + 10,
        task_time_limit_s=1,
    )
    assert result.failure is Outcome.MOTION_FAILED and result.resets == 2
    assert [it["result"] for it in result.trace] == ["reset", "reset"]
    assert all(len(it["updates"]) == 2 for it in result.trace)
    for iteration in result.trace:  # the trace keeps to its typed schema
        assert set(iteration) <= set(IterationTrace.__annotations__), set(iteration)
        for update in iteration["updates"]:
            assert set(update) <= set(StateUpdate.__annotations__), set(update)


def _toy_domain():  # type: ignore[no-untyped-def]
    from tampbench.taskplan.pddl import ActionSchema, Domain

    return Domain("toy", (), (), tuple(ActionSchema(n, ()) for n in "abc"))


def planner_until_blocked(tmp_path: Path, blocked: TaskStatus, calls: list) -> Any:  # type: ignore[type-arg]
    """A fake task planner: plan a b, or `blocked` once a `blocked` fact is known; it notes each
    state and time limit it is asked with in `calls`."""

    def plan_task(task: Problem, limit: float) -> TaskPlanResult:
        calls.append((task.init, limit))
        if any(atom[0] == "blocked" for atom in task.init):
            return TaskPlanResult(
                blocked, None, limit if blocked is TaskStatus.TIMEOUT else 0.0, 11, str(tmp_path)
            )
        return TaskPlanResult(TaskStatus.SOLVED, plan_of("a", "b"), 0.0, 0, str(tmp_path))

    return plan_task


def loop_on_toy(refiner: GridRefiner, plan_task: Any, settings: InterfaceSettings, **kwargs: Any) -> Any:
    """`interface_loop` on the toy problem from START, 10 s, 1 s a task-planner call unless said."""
    problem = Problem("p", _toy_domain(), {}, frozenset(), ())
    kwargs.setdefault("task_time_limit_s", 1)
    return interface_loop(
        problem, refiner, START, plan_task, settings, seed=0, deadline=time.perf_counter() + 10, **kwargs
    )


def test_repeated_facts_count_towards_max_traj_count(tmp_path: Path) -> None:
    """A partial trajectory whose facts repeat an earlier state is a try (MaxTrajCount counts
    attempted refinements, as in Alg. 1), answered from the cache without asking the planner."""
    calls: list = []  # type: ignore[type-arg]
    refiner = GridRefiner({("b", 0), ("b", 1), ("b", 2)})  # the same fact every time
    plan_task = planner_until_blocked(tmp_path, TaskStatus.UNSOLVABLE, calls)
    result = loop_on_toy(refiner, plan_task, InterfaceSettings(max_traj_count=2, max_resets=0))
    assert result.failure is Outcome.MOTION_FAILED
    assert len(result.trace[0]["updates"]) == 2  # MaxTrajCount tries, the repeat included
    assert len(calls) == 2  # the planner was asked once about the one new state
    assert result.state_updates == 1


def test_a_state_the_planner_ran_out_of_time_on_is_not_asked_again(tmp_path: Path) -> None:
    """The same facts again after a timeout: the planner would get no more time than it had, so
    the loop takes the timeout it got then instead of waiting for it a second time."""
    calls: list = []  # type: ignore[type-arg]
    refiner = GridRefiner({("b", 0), ("b", 1), ("b", 2)})  # the same fact every time
    plan_task = planner_until_blocked(tmp_path, TaskStatus.TIMEOUT, calls)
    settings = InterfaceSettings(max_traj_count=3, max_resets=1)
    result = loop_on_toy(refiner, plan_task, settings, task_time_limit_s=0.01)
    assert result.failure is Outcome.MOTION_FAILED
    replans = [u["replan"] for it in result.trace for u in it["updates"]]
    assert replans == ["timeout"] * 6  # MaxTrajCount tries in each of the two epochs
    blocked = [c for c in calls if any(atom[0] == "blocked" for atom in c[0])]
    assert len(blocked) == 1 and result.state_updates == 1
    assert result.task_plan_time_s == 0.01  # the one wait, counted once


def test_after_a_reset_refinement_starts_over_with_the_domains_view_of_the_spliced_plan(
    tmp_path: Path,
) -> None:
    """Step b fails with a fact; the new plan (a b) is spliced after the refined a, giving a a b,
    which is not in the view (each new plan is; the splice is the loop's). After MaxTrajCount the
    loop starts over with the view of it: a b."""

    class NewFactEachTime(GridRefiner):
        def refine(self, action, candidate, state, index):  # type: ignore[no-untyped-def]
            result = super().refine(action, candidate, state, index)
            fact = ("blocked", str(len(self.calls)))
            return StepFailure(result.message, lambda: [fact]) if isinstance(result, StepFailure) else result

    def plan_task(task: Problem, limit: float) -> TaskPlanResult:
        if sum(atom[0] == "blocked" for atom in task.init) > 1:  # a second fact: unsolvable
            return TaskPlanResult(TaskStatus.UNSOLVABLE, None, 0.0, 11, str(tmp_path))
        return TaskPlanResult(TaskStatus.SOLVED, plan_of("a", "b"), 0.0, 0, str(tmp_path))

    def joined(plan: tuple[GroundAction, ...]) -> tuple[GroundAction, ...]:
        return tuple(a for i, a in enumerate(plan) if i == 0 or a.name != plan[i - 1].name)

    refiner = NewFactEachTime({("b", 0), ("b", 1), ("b", 2)})
    result = loop_on_toy(
        refiner, plan_task, InterfaceSettings(max_traj_count=2, max_resets=1), plan_view=joined
    )
    assert result.failure is Outcome.MOTION_FAILED
    plans = [(it["plan"], it["result"]) for it in result.trace]
    assert plans[0] == (["(a)", "(b)"], "replanned")
    assert plans[1] == (["(a)", "(a)", "(b)"], "reset")
    assert plans[2][0] == ["(a)", "(b)"]  # the view, not the spliced plan


def test_a_definite_failure_ends_the_search_without_backtracking() -> None:
    class Definite(GridRefiner):
        def refine(self, action, candidate, state, index):  # type: ignore[no-untyped-def]
            if action.name == "b":
                self.calls.append((action.name, candidate.data))
                return StepFailure("b is refused", lambda: [("refused", "b")], definite=True)
            return super().refine(action, candidate, state, index)

    refiner = Definite(set())
    assert next(run(refiner, plan_of("a", "b"), Mode.ERROR_FREE), None) is None
    assert refiner.calls == [("a", 0), ("b", 0)]  # neither a=1, a=2 nor b=1 is tried
    refiner = Definite(set())
    partials = list(run(refiner, plan_of("a", "b"), Mode.PARTIAL))
    assert len(partials) == 1 and partials[0].facts == (("refused", "b"),)
    assert refiner.calls == [("a", 0), ("b", 0)]


class DefiniteAtB(GridRefiner):
    """Action b is refused (definitely) while the state lacks the fact that makes the planner avoid it."""

    def refine(self, action, candidate, state, index):  # type: ignore[no-untyped-def]
        self.calls.append((action.name, candidate.data))
        if action.name == "b":
            return StepFailure("b is refused", lambda: [("refused", "b")], definite=True)
        return StepSuccess((), state.bind(candidate.bindings))


def test_the_memoizing_refiner_keeps_a_failure_definite() -> None:
    from tampbench.interface.memo import MemoizingRefiner

    memo = MemoizingRefiner(DefiniteAtB(set()))
    plan = plan_of("b")
    candidate = next(memo.candidates(plan, 0, START, 0))
    for _ in range(2):  # computed, then from the cache
        result = memo.refine(plan[0], candidate, START, 0)
        assert isinstance(result, StepFailure) and result.definite


def test_after_a_definite_failure_the_loop_can_replan_the_whole_problem(tmp_path: Path) -> None:
    problem = Problem("p", _toy_domain(), {}, frozenset(), ())
    asked: list[frozenset] = []  # type: ignore[type-arg]

    def plan_task(task: Problem, limit: float) -> TaskPlanResult:
        asked.append(task.init)
        plan = plan_of("a", "b") if ("refused", "b") not in task.init else plan_of("c", "a")
        return TaskPlanResult(TaskStatus.SOLVED, plan, 0.0, 0, str(tmp_path))

    outcomes = {}
    for mode in ("continue", "restart"):
        asked.clear()
        result = interface_loop(
            problem,
            DefiniteAtB(set()),
            START,
            plan_task,
            InterfaceSettings(after_definite=mode),
            seed=0,
            deadline=time.perf_counter() + 10,
            task_time_limit_s=1,
        )
        assert result.failure is None and result.learned_facts == ["(refused b)"]
        outcomes[mode] = [a.name for a in result.plan]
    # continue: the refined prefix (a) stays and the new plan follows it; restart: the new plan alone
    assert outcomes == {"continue": ["a", "c", "a"], "restart": ["c", "a"]}


def test_partial_trajectories_that_teach_nothing_count_towards_max_traj_count(tmp_path: Path) -> None:
    """Failures without facts are partial trajectories too: MaxTrajCount of them reset the search
    instead of letting it run through its whole budget."""
    problem = Problem("p", _toy_domain(), {}, frozenset(), ())

    class Silent(GridRefiner):
        def refine(self, action, candidate, state, index):  # type: ignore[no-untyped-def]
            result = super().refine(action, candidate, state, index)
            return StepFailure(result.message) if isinstance(result, StepFailure) else result

    def plan_task(task: Problem, limit: float) -> TaskPlanResult:
        return TaskPlanResult(TaskStatus.SOLVED, plan_of("a", "b"), 0.0, 0, str(tmp_path))

    result = interface_loop(
        problem,
        Silent({("b", 0), ("b", 1), ("b", 2)}),
        START,
        plan_task,
        InterfaceSettings(max_traj_count=2, max_resets=0),
        seed=0,
        deadline=time.perf_counter() + 10,
        task_time_limit_s=1,
    )
    assert result.failure is Outcome.MOTION_FAILED and result.state_updates == 0
    assert [len(it["updates"]) for it in result.trace] == [2]
    assert all(u["facts"] == [] for u in result.trace[0]["updates"])


class Blocked(GridRefiner):
    """Plan: put x down (binds pdp_x), move (binds bp_t), pick t from bp_t. Every pick fails, saying
    it depends on `blockers`, unless x is in the way and its third put-down clears it."""

    def __init__(self, blockers: frozenset[str] | None) -> None:
        super().__init__(set())
        self.blockers = blockers
        self.x_in_the_way = blockers is None or "x" in blockers

    def candidates(self, plan, index, state, seed):  # type: ignore[no-untyped-def]
        action = plan[index]
        references = [a for a in action.args if "_" in a]  # bp_t, pdp_x: what the candidate binds
        for value in range(3):
            yield Candidate({action.name: value, **dict.fromkeys(references, value)}, value)

    def refine(self, action, candidate, state, index):  # type: ignore[no-untyped-def]
        self.calls.append((action.name, candidate.data))
        if action.name == "pick" and not (self.x_in_the_way and state.bindings.get("put") == 2):
            return StepFailure("pick: pregrasp pose in collision", depends_on=self.blockers)
        return StepSuccess((), state.bind(candidate.bindings))


PLAN = (
    GroundAction("put", ("x", "pdp_x")),
    GroundAction("move", ("bp_t",)),
    GroundAction("pick", ("t", "bp_t")),
)


def search_with(refiner: GridRefiner, backjumping: bool) -> list[Any]:
    return list(
        try_refine(
            refiner,
            PLAN,
            0,
            (),
            START,
            Mode.ERROR_FREE,
            seed=0,
            epoch=0,
            limits=SearchLimits(time.perf_counter() + 10, 100, backjumping),
            stats=SearchStats(),
        )
    )


def test_backjumping_skips_a_step_the_failures_do_not_depend_on() -> None:
    # the pick is blocked by b7, which no earlier step moves, from every base the move offers: no
    # put-down of x can help, and once the move's candidates are used up the search ends there
    jumping = Blocked(frozenset({"t", "b7"}))
    assert search_with(jumping, backjumping=True) == []
    assert jumping.calls.count(("put", 0)) == 1 and len(jumping.calls) == 1 + 3 + 9
    chronological = Blocked(frozenset({"t", "b7"}))
    assert search_with(chronological, backjumping=False) == []
    assert ("put", 2) in chronological.calls and len(chronological.calls) == 3 + 9 + 27


def test_backjumping_goes_back_to_a_step_the_failures_depend_on() -> None:
    # x is in the pick's way (or the failure cannot say what it depends on): the put-down is
    # tried again, and its third candidate clears the way
    for blockers in (frozenset({"t", "x"}), None):
        refiner = Blocked(blockers)
        (found,) = search_with(refiner, backjumping=True)
        assert isinstance(found, RefinementFound) and found.steps[0].candidate.data == 2


class EmptyAtB(GridRefiner):
    """Action b's pose generator gives nothing while a's candidate is 0 or 1; with `reason`, the
    refiner says why (`explain_empty`)."""

    def __init__(self, reason: bool) -> None:
        super().__init__(set())
        self.reason = reason

    def candidates(self, plan, index, state, seed):  # type: ignore[no-untyped-def]
        if plan[index].name == "b" and state.bindings.get("a") != 2:
            return iter(())
        return super().candidates(plan, index, state, seed)

    def explain_empty(self, plan, index, state):  # type: ignore[no-untyped-def]
        if not self.reason:
            return None
        return [("unfit", str(state.bindings["a"]))], "nothing for b"


def test_partial_mode_learns_from_an_empty_generator_the_refiner_explains() -> None:
    partials = list(run(EmptyAtB(reason=True), plan_of("a", "b", "c"), Mode.PARTIAL))
    facts = [p.facts for p in partials if isinstance(p, PartialRefinement)]
    assert facts == [(("unfit", "0"),), (("unfit", "1"),)]  # a=2 then refines the whole plan
    first = partials[0]
    assert isinstance(first, PartialRefinement) and first.fail_step == 1 and first.message == "nothing for b"
    assert [s.action.name for s in first.prefix] == ["a"] and first.end.bindings == {"a": 0}
    assert isinstance(partials[-1], RefinementFound)
    silent = list(run(EmptyAtB(reason=False), plan_of("a", "b", "c"), Mode.PARTIAL))
    assert len(silent) == 1 and isinstance(silent[0], RefinementFound)
    found = next(run(EmptyAtB(reason=True), plan_of("a", "b", "c"), Mode.ERROR_FREE))
    assert isinstance(found, RefinementFound)  # error-free mode only backtracks


def test_the_memoizing_refiner_forwards_the_reason_for_an_empty_generator() -> None:
    from tampbench.interface.memo import MemoizingRefiner

    plan = plan_of("a", "b")
    state = START.bind({"a": 1})
    assert MemoizingRefiner(EmptyAtB(reason=True)).explain_empty(plan, 1, state) == (
        [("unfit", "1")],
        "nothing for b",
    )
    assert MemoizingRefiner(GridRefiner(set())).explain_empty(plan, 1, state) is None
