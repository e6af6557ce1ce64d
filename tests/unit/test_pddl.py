from __future__ import annotations

import pytest

from tampbench.domains.cluttered_table.model import DOMAIN, initial_problem
from tampbench.domains.cluttered_table.spec import generate
from tampbench.features import Feature
from tampbench.manipulation.table import Cylinder
from tampbench.taskplan.pddl import (
    ActionSchema,
    Domain,
    GroundAction,
    Problem,
    WhenAdd,
    WhenDelete,
    apply,
    parse_plan,
    reaches_goal,
    render_domain,
    render_problem,
    unmet_preconditions,
)
from tests.helpers import spec_from
from tests.paths import GOLDEN


def fixed_instance():  # type: ignore[no-untyped-def]
    spec = spec_from(
        {
            "objects": {"fixed": [{"name": "b1", "x": 0.8, "y": 0.0}, {"name": "b2", "x": 0.95, "y": 0.1}]},
            "target": "b1",
        }
    )
    return generate(spec, 0)


def test_domain_pddl_matches_golden_file() -> None:
    assert render_domain(DOMAIN) == (GOLDEN / "cluttered_table_domain.pddl").read_text()


def test_problem_pddl_matches_golden_file() -> None:
    problem = initial_problem(fixed_instance())
    assert render_problem(problem) == (GOLDEN / "cluttered_table_problem.pddl").read_text()


def test_domain_declares_the_features_of_fig_2() -> None:
    assert {
        Feature.QUANTIFIED_PRECONDITIONS,
        Feature.NEGATIVE_PRECONDITIONS,
        Feature.UNIVERSAL_EFFECTS,
    } <= DOMAIN.features
    assert Feature.ACTION_COSTS not in DOMAIN.features


def test_obstruction_blocks_pick_and_picking_the_blocker_clears_it() -> None:
    problem = initial_problem(fixed_instance())
    state = problem.init | {("obstructs", "b2", "gp_b1")}
    at_b1 = apply(problem, state, GroundAction("move", ("base_init", "bp_b1")))
    pick_b1 = GroundAction("pick", ("b1", "left", "bp_b1", "gp_b1"))
    assert unmet_preconditions(problem, at_b1, pick_b1) == ["needs not (obstructs b2 gp_b1)"]
    at_b2 = apply(problem, at_b1, GroundAction("move", ("bp_b1", "bp_b2")))
    holding_b2 = apply(problem, at_b2, GroundAction("pick", ("b2", "right", "bp_b2", "gp_b2")))
    assert ("obstructs", "b2", "gp_b1") not in holding_b2
    back = apply(problem, holding_b2, GroundAction("move", ("bp_b2", "bp_b1")))
    assert ("holding", "b1") in apply(problem, back, pick_b1)
    with pytest.raises(ValueError, match="not applicable"):
        apply(problem, back, GroundAction("pick", ("b1", "right", "bp_b1", "gp_b1")))


def test_reaches_goal_and_plan_parsing() -> None:
    problem = initial_problem(fixed_instance())
    plan = parse_plan("(move base_init bp_b1)\n(pick b1 left bp_b1 gp_b1)\n; cost = 2 (unit cost)\n")
    assert plan == [
        GroundAction("move", ("base_init", "bp_b1")),
        GroundAction("pick", ("b1", "left", "bp_b1", "gp_b1")),
    ]
    assert reaches_goal(problem, plan)
    assert not reaches_goal(problem, plan[:1])
    assert parse_plan("0: (MOVE base_init bp_b1) [1]") == [plan[0]]


def test_cylinder_names_are_pddl_objects() -> None:
    assert Cylinder("b1", 0, 0, 0.02, 0.1).name == "b1"


def test_a_conditional_delete_renders_and_applies_only_where_its_condition_holds() -> None:
    thing = (("?t", "thing"),)
    unmark = WhenDelete((("?u", "thing"),), ("linked", "?t", "?u"), ("marked", "?u"))
    domain = Domain(
        "toy",
        ("thing",),
        (("marked", thing), ("linked", (("?t", "thing"), ("?u", "thing")))),
        (ActionSchema("touch", thing, delete_forall_when=(unmark,)),),
    )
    assert Feature.CONDITIONAL_EFFECTS in domain.features
    text = render_domain(domain)
    assert "(forall (?u - thing) (when (linked ?t ?u) (not (marked ?u))))" in text
    init = frozenset({("marked", "a"), ("marked", "b"), ("linked", "a", "b")})
    problem = Problem("toy-1", domain, {"a": "thing", "b": "thing"}, init, ())
    after = apply(problem, init, GroundAction("touch", ("a",)))
    assert ("marked", "b") not in after and ("marked", "a") in after  # only what a is linked to


def test_a_conditional_effect_over_the_actions_own_arguments_renders_without_forall() -> None:
    thing = (("?t", "thing"),)
    domain = Domain(
        "toy",
        ("thing",),
        (("marked", thing), ("ready", thing)),
        (ActionSchema("touch", thing, add_forall_when=(WhenAdd((), ("ready", "?t"), ("marked", "?t")),)),),
    )
    text = render_domain(domain)
    assert "      (when (ready ?t) (marked ?t))" in text and "forall ()" not in text
    problem = Problem("toy-1", domain, {"a": "thing", "b": "thing"}, frozenset({("ready", "a")}), ())
    assert ("marked", "a") in apply(problem, problem.init, GroundAction("touch", ("a",)))
    assert ("marked", "b") not in apply(problem, problem.init, GroundAction("touch", ("b",)))
