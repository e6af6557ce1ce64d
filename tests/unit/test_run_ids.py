"""Run ids: the fast path (`RunIds`, the identity encoded once per planner setting) gives exactly
the id of the identity encoded in full, so that results folders of earlier versions resume."""

from __future__ import annotations

import hashlib
import random

from tampbench.config.problem import load_problem
from tampbench.config.settings import Limits
from tampbench.execution.request import RunIds, _identity, build_requests
from tampbench.interface.settings import InterfaceSettings
from tests.paths import ROOT


def full_id(
    problem: str, spec: dict, seed: int, planner_seed: int, tp: str, mp: str, limits, interface, approach
) -> str:  # type: ignore[no-untyped-def,type-arg]
    text = _identity(problem, spec, seed, planner_seed, tp, mp, limits, interface, approach)
    digest = hashlib.sha256(text.encode()).hexdigest()[:10]
    return f"{problem}-s{seed}-p{planner_seed}-{approach}-{tp}-{mp}-{digest}"


def test_fast_ids_are_the_full_identity_ids() -> None:
    problem = load_problem(ROOT / "problems" / "dinner_layout.yaml")
    spec = problem.spec.to_dict()
    rng = random.Random(0)
    for _ in range(50):
        limits = Limits(
            time_s=rng.choice([1.5, 30.0, 600.0]), motion_planner_iterations=rng.choice([None, 7])
        )
        interface = InterfaceSettings(max_traj_count=rng.randint(1, 9))
        tp, mp = rng.choice(["fd-lama-first", "lapkt-bfws"]), rng.choice(["ompl-rrtconnect", "ompl-prm"])
        approach = rng.choice(["interface-layer", "no-feedback"])
        seed, planner_seed = rng.randint(0, 10**6), rng.randint(0, 10**6)
        fast = RunIds(problem.name, spec, tp, mp, limits, interface, approach)(seed, planner_seed)
        assert fast == full_id(problem.name, spec, seed, planner_seed, tp, mp, limits, interface, approach)


def test_an_id_of_an_earlier_version_is_kept() -> None:
    """The id tampbench gave this run before the fast path (seed 0, planner seed 1, 30 s), with the
    search earlier versions made (no backjumping); the default search is another run."""
    problem = load_problem(ROOT / "problems" / "cluttered_table.yaml")
    limits = Limits(time_s=30.0)
    planners = (["fd-lama-first"], ["ompl-rrtconnect"])
    earlier = InterfaceSettings(backjumping=False)
    (request,) = build_requests(problem, "", [0], [1], *planners, limits, earlier)
    assert request.run_id == "cluttered-table-s0-p1-interface-layer-fd-lama-first-ompl-rrtconnect-49148df612"
    (today,) = build_requests(problem, "", [0], [1], *planners, limits, InterfaceSettings())
    assert today.run_id != request.run_id
