"""A small typed STRIPS model with negative and universally quantified literals, and universally
quantified conditional additions.

One description serves three jobs: rendering the PDDL files that planners read, applying a plan's
actions to a symbolic state (the interface layer's state update), and checking that a plan reaches its
goal. Atoms are tuples: ("obstructs", "b2", "gp_b1").
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from tampbench.features import Feature

Atom = tuple[str, ...]
State = frozenset[Atom]


@dataclass(frozen=True)
class Quantified:
    """`(forall (?v - type ...) (not atom))`: in a precondition it requires, in an effect it deletes."""

    variables: tuple[tuple[str, str], ...]
    atom: Atom


@dataclass(frozen=True)
class WhenAdd:
    """`(forall (?v - type ...) (when condition atom))` in an effect: adds each grounding of `atom`
    whose `condition` holds before the action (without variables, a plain `(when condition atom)`)."""

    variables: tuple[tuple[str, str], ...]
    condition: Atom
    atom: Atom


@dataclass(frozen=True)
class WhenDelete:
    """`(forall (?v - type ...) (when condition (not atom)))` in an effect: deletes each grounding
    of `atom` whose `condition` holds before the action (without variables, a plain `when`)."""

    variables: tuple[tuple[str, str], ...]
    condition: Atom
    atom: Atom


@dataclass(frozen=True)
class ActionSchema:
    name: str
    parameters: tuple[tuple[str, str], ...]
    pre: tuple[Atom, ...] = ()
    pre_not: tuple[Atom, ...] = ()
    pre_forall_not: tuple[Quantified, ...] = ()
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()
    delete_forall: tuple[Quantified, ...] = ()
    add_forall_when: tuple[WhenAdd, ...] = ()
    delete_forall_when: tuple[WhenDelete, ...] = ()
    cost: int | None = None


@dataclass(frozen=True)
class GroundAction:
    name: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"({' '.join((self.name, *self.args))})"


@dataclass(frozen=True)
class Domain:
    name: str
    types: tuple[str, ...]
    predicates: tuple[tuple[str, tuple[tuple[str, str], ...]], ...]
    actions: tuple[ActionSchema, ...]

    def action(self, name: str) -> ActionSchema:
        for schema in self.actions:
            if schema.name == name:
                return schema
        raise KeyError(name)

    @property
    def features(self) -> frozenset[Feature]:
        needed = {Feature.TYPING}
        for a in self.actions:
            if a.pre_not:
                needed.add(Feature.NEGATIVE_PRECONDITIONS)
            if a.pre_forall_not:
                needed |= {Feature.QUANTIFIED_PRECONDITIONS, Feature.NEGATIVE_PRECONDITIONS}
            if a.delete_forall:
                needed.add(Feature.UNIVERSAL_EFFECTS)
            if a.add_forall_when or a.delete_forall_when:
                needed |= {Feature.UNIVERSAL_EFFECTS, Feature.CONDITIONAL_EFFECTS}
            if a.cost is not None:
                needed.add(Feature.ACTION_COSTS)
        return frozenset(needed)


@dataclass(frozen=True)
class Problem:
    name: str
    domain: Domain
    objects: Mapping[str, str]  # object -> type
    init: State
    goal: tuple[Atom, ...]
    extra: dict[str, str] = field(default_factory=dict)

    def with_init(self, init: Iterable[Atom]) -> Problem:
        return Problem(self.name, self.domain, self.objects, frozenset(init), self.goal, self.extra)

    def objects_of(self, kind: str) -> list[str]:
        return [o for o, t in self.objects.items() if t == kind]


# rendering -----------------------------------------------------------------------------------
def _atom(atom: Atom) -> str:
    return f"({' '.join(atom)})"


def _vars(variables: Sequence[tuple[str, str]]) -> str:
    return " ".join(f"{v} - {t}" for v, t in variables)


def _conditional(variables: Sequence[tuple[str, str]], when: str) -> str:
    """A conditional effect, under `forall` over `variables` where it has any."""
    return f"(forall ({_vars(variables)}) {when})" if variables else when


def render_domain(domain: Domain) -> str:
    features = domain.features
    requirements = [":strips", ":typing"]
    if Feature.NEGATIVE_PRECONDITIONS in features:
        requirements.append(":negative-preconditions")
    if Feature.QUANTIFIED_PRECONDITIONS in features:
        requirements.append(":universal-preconditions")
    if Feature.UNIVERSAL_EFFECTS in features or Feature.CONDITIONAL_EFFECTS in features:
        requirements.append(":conditional-effects")
    if Feature.ACTION_COSTS in features:
        requirements.append(":action-costs")
    lines = [
        f"(define (domain {domain.name})",
        f"  (:requirements {' '.join(requirements)})",
        f"  (:types {' '.join(domain.types)})",
        "  (:predicates",
    ]
    for name, args in domain.predicates:
        lines.append(f"    ({' '.join([name, _vars(args)]).strip()})")
    lines.append("  )")
    if Feature.ACTION_COSTS in features:
        lines.append("  (:functions (total-cost) - number)")
    for a in domain.actions:
        pre = [_atom(x) for x in a.pre] + [f"(not {_atom(x)})" for x in a.pre_not]
        pre += [f"(forall ({_vars(q.variables)}) (not {_atom(q.atom)}))" for q in a.pre_forall_not]
        eff = [_atom(x) for x in a.add] + [f"(not {_atom(x)})" for x in a.delete]
        eff += [f"(forall ({_vars(q.variables)}) (not {_atom(q.atom)}))" for q in a.delete_forall]
        eff += [
            _conditional(w.variables, f"(when {_atom(w.condition)} {_atom(w.atom)})")
            for w in a.add_forall_when
        ]
        eff += [
            _conditional(w.variables, f"(when {_atom(w.condition)} (not {_atom(w.atom)}))")
            for w in a.delete_forall_when
        ]
        if a.cost is not None:
            eff.append(f"(increase (total-cost) {a.cost})")
        lines += [
            f"  (:action {a.name}",
            f"    :parameters ({_vars(a.parameters)})",
            "    :precondition (and",
            *[f"      {x}" for x in pre],
            "    )",
            "    :effect (and",
            *[f"      {x}" for x in eff],
            "    )",
            "  )",
        ]
    lines.append(")")
    return "\n".join(lines) + "\n"


def render_problem(problem: Problem) -> str:
    by_type: dict[str, list[str]] = {}
    for obj, kind in problem.objects.items():
        by_type.setdefault(kind, []).append(obj)
    costs = Feature.ACTION_COSTS in problem.domain.features
    lines = [
        f"(define (problem {problem.name})",
        f"  (:domain {problem.domain.name})",
        "  (:objects",
    ]
    lines += [f"    {' '.join(objs)} - {kind}" for kind, objs in by_type.items()]
    lines += ["  )", "  (:init"]
    lines += [f"    {_atom(a)}" for a in sorted(problem.init)]
    if costs:
        lines.append("    (= (total-cost) 0)")
    lines += ["  )", "  (:goal (and", *[f"    {_atom(g)}" for g in problem.goal], "  ))"]
    if costs:
        lines.append("  (:metric minimize (total-cost))")
    lines.append(")")
    return "\n".join(lines) + "\n"


# semantics -----------------------------------------------------------------------------------
def _bind(atom: Atom, binding: Mapping[str, str]) -> Atom:
    return tuple(binding.get(term, term) for term in atom)


def _bindings(
    variables: Sequence[tuple[str, str]], problem: Problem, binding: Mapping[str, str]
) -> Iterable[dict[str, str]]:
    pools = [problem.objects_of(kind) for _, kind in variables]
    for values in itertools.product(*pools):
        inner = dict(binding)
        inner.update({v: value for (v, _), value in zip(variables, values, strict=False)})
        yield inner


def _groundings(q: Quantified, problem: Problem, binding: Mapping[str, str]) -> Iterable[Atom]:
    for inner in _bindings(q.variables, problem, binding):
        yield _bind(q.atom, inner)


def binding_of(schema: ActionSchema, action: GroundAction) -> dict[str, str]:
    if len(schema.parameters) != len(action.args):
        raise ValueError(
            f"{action} has {len(action.args)} arguments, {schema.name} takes {len(schema.parameters)}"
        )
    return {v: a for (v, _), a in zip(schema.parameters, action.args, strict=False)}


def unmet_preconditions(problem: Problem, state: State, action: GroundAction) -> list[str]:
    """Why `action` is not applicable in `state` (empty when it is)."""
    schema = problem.domain.action(action.name)
    binding = binding_of(schema, action)
    problems = []
    for (_, kind), arg in zip(schema.parameters, action.args, strict=False):
        if problem.objects.get(arg) != kind:
            problems.append(f"{arg} is not a {kind}")
    problems += [f"needs {_atom(_bind(a, binding))}" for a in schema.pre if _bind(a, binding) not in state]
    problems += [
        f"needs not {_atom(_bind(a, binding))}" for a in schema.pre_not if _bind(a, binding) in state
    ]
    for q in schema.pre_forall_not:
        problems += [f"needs not {_atom(g)}" for g in _groundings(q, problem, binding) if g in state]
    return problems


def _when(
    effect: WhenAdd | WhenDelete, problem: Problem, state: State, binding: Mapping[str, str]
) -> Iterable[Atom]:
    """The groundings of a conditional effect's atom whose condition holds in `state`."""
    for inner in _bindings(effect.variables, problem, binding):
        if _bind(effect.condition, inner) in state:
            yield _bind(effect.atom, inner)


def apply(problem: Problem, state: State, action: GroundAction) -> State:
    """The successor state; raises ValueError when the action is not applicable."""
    unmet = unmet_preconditions(problem, state, action)
    if unmet:
        raise ValueError(f"{action} is not applicable: {'; '.join(unmet)}")
    schema = problem.domain.action(action.name)
    binding = binding_of(schema, action)
    removed = {_bind(a, binding) for a in schema.delete}
    for q in schema.delete_forall:
        removed.update(_groundings(q, problem, binding))
    for d in schema.delete_forall_when:
        removed.update(_when(d, problem, state, binding))
    added = {_bind(a, binding) for a in schema.add}
    for w in schema.add_forall_when:
        added.update(_when(w, problem, state, binding))
    return frozenset((state - removed) | added)


def simulate(problem: Problem, plan: Sequence[GroundAction], state: State | None = None) -> State:
    current = problem.init if state is None else state
    for action in plan:
        current = apply(problem, current, action)
    return current


def reaches_goal(problem: Problem, plan: Sequence[GroundAction]) -> bool:
    try:
        final = simulate(problem, plan)
    except ValueError:
        return False
    return all(g in final for g in problem.goal)


def plan_cost(problem: Problem, plan: Sequence[GroundAction]) -> int:
    return sum(problem.domain.action(a.name).cost or 1 for a in plan)


def parse_plan(text: str) -> list[GroundAction]:
    """Read a plan in the IPC format: one `(name arg ...)` per line, `;` comments."""
    actions = []
    for raw in text.splitlines():
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        if line[0].isdigit() and ":" in line:  # "0: (pick ...)" style
            line = line.split(":", 1)[1].strip()
        if "[" in line:  # durations in brackets
            line = line.split("[", 1)[0].strip()
        line = line.strip().strip("()").strip()
        parts = line.lower().split()
        if parts:
            actions.append(GroundAction(parts[0], tuple(parts[1:])))
    return actions
