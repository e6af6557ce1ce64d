"""The task planners tampbench knows, by name."""

from __future__ import annotations

from tampbench.errors import UnsupportedError
from tampbench.features import Feature, describe
from tampbench.registry import Registry
from tampbench.taskplan.base import TaskPlanner

TASK_PLANNERS: Registry[TaskPlanner] = Registry("task planner", plugins="tampbench.task_planners")
_FD = "tampbench.taskplan.fast_downward:FastDownward"
_NO_AXIOMS = "tampbench.taskplan.fast_downward:NO_AXIOM_FEATURES"
_NO_AXIOMS_NO_CONDITIONALS = "tampbench.taskplan.fast_downward:NO_AXIOM_NO_CONDITIONAL_FEATURES"
_IPDB = "ipdb(pdb_max_size=200000, collection_max_size=2000000, num_samples=300)"
_IPDB_SEARCH = f"astar({_IPDB})"

TASK_PLANNERS.register("fd-lama-first", _FD, "Fast Downward LAMA, first plan", alias="lama-first")
TASK_PLANNERS.register(
    "fd-ff-ehc",
    _FD,
    "Fast Downward enforced hill climbing with FF (FF-style search)",
    search="let(h, ff(), ehc(h, preferred=[h]))",
)
TASK_PLANNERS.register(
    "fd-seq-opt-lmcut",
    _FD,
    "Fast Downward A* + LM-cut (cost-optimal)",
    search="astar(lmcut())",
    features_from=_NO_AXIOMS_NO_CONDITIONALS,
)
TASK_PLANNERS.register(
    "fd-seq-opt-ipdb",
    _FD,
    "Fast Downward A* + iPDB pattern databases (cost-optimal; sizes and samples bounded, no time "
    "limit: reproducible)",
    search=_IPDB_SEARCH,
    features_from=_NO_AXIOMS_NO_CONDITIONALS,
)
TASK_PLANNERS.register(
    "fd-seq-opt-ipdb-pattern",
    "tampbench.taskplan.fast_downward:FastDownwardPattern",
    "Fast Downward A* + the larger of iPDB and a pattern database over the predicates the problem "
    "names (`extra: pattern_predicates`; cost-optimal; plain fd-seq-opt-ipdb where it names none)",
    search=_IPDB_SEARCH,
    pattern_search=f"astar(max([{_IPDB}, pdb(pattern=manual_pattern([{{pattern}}]))]))",
    features_from=_NO_AXIOMS_NO_CONDITIONALS,
)
TASK_PLANNERS.register(
    "fd-seq-opt-blind",
    _FD,
    "Fast Downward A* without a heuristic (cost-optimal; a baseline for small state spaces)",
    search="astar(blind())",
    features_from=_NO_AXIOMS,
)
TASK_PLANNERS.register("lapkt-bfws", "tampbench.taskplan.lapkt:Lapkt", "LAPKT dual BFWS", planner="BFWS")
TASK_PLANNERS.register(
    "lapkt-1-bfws",
    "tampbench.taskplan.lapkt:Lapkt",
    "LAPKT 1-BFWS alone (dual BFWS's first, incomplete stage: gives up where it finds no plan)",
    planner="BFWS",
    search_type="1-BFWS",
    complete=False,
)
TASK_PLANNERS.register(
    "bfws-then-lama",
    "tampbench.taskplan.portfolio:portfolio",
    "LAPKT 1-BFWS, then Fast Downward LAMA (first plan) where 1-BFWS gives up (dual BFWS with "
    "LAMA for its complete stage)",
    members=("lapkt-1-bfws", "fd-lama-first"),
)
TASK_PLANNERS.register(
    "pyperplan-gbf-hff",
    "tampbench.taskplan.pyperplan_planner:Pyperplan",
    "pyperplan greedy best-first with hFF",
    search="gbf",
    heuristic="hff",
)


def make_task_planner(name: str) -> TaskPlanner:
    entry = TASK_PLANNERS.entry(name)
    kwargs = dict(entry.kwargs)
    features_from = kwargs.pop("features_from", None)
    if features_from:
        module, _, attribute = features_from.partition(":")
        import importlib

        kwargs["features"] = getattr(importlib.import_module(module), attribute)
    return entry.load()(name=name, **kwargs)  # type: ignore[no-any-return]


def check_support(
    planner_name: str,
    planner_features: frozenset[Feature],
    domain_name: str,
    needed: frozenset[Feature],
    *,
    source: str | None = None,
    key: str | None = None,
) -> None:
    """Refuse a (domain, planner) pair whose features do not fit, naming what is missing."""
    missing = needed - planner_features
    if missing:
        raise UnsupportedError(
            f"planner `{planner_name}` does not support: {describe(missing)} "
            f"(needed by domain `{domain_name}`)",
            source=source,
            key=key,
        )
