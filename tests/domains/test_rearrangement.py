"""The rearrangement domain (non-monotonic: objects at their goals must leave and come back): its
instances, its model's conditional additions, its failure facts, and end to end with the real
planners."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.contract.reader import Section
from tampbench.domains.rearrangement import model, spec
from tampbench.domains.rearrangement.refiner import aisle
from tampbench.manipulation.failure_facts import goal_place_obstructions
from tampbench.manipulation.pose_references import goal_ref
from tampbench.manipulation.state import ManipulationState
from tampbench.taskplan.pddl import GroundAction, apply, render_domain
from tampbench.world.robot import RobotConf
from tests.paths import ROOT

PROBLEM = ROOT / "problems" / "rearrangement.yaml"


def spec_of(objects: dict[str, Any] | None = None, **rest: Any) -> spec.RearrangementSpec:
    return spec.read_spec(Section({"objects": objects or {}, **rest}, "test.yaml"), "test")


def test_blocked_red_objects_stand_in_front_of_green_goals_at_their_own() -> None:
    problem_spec = spec_of({"green": 3, "red": 3, "blocked": 2})
    for seed in range(5):
        instance = spec.generate(problem_spec, seed)
        spec.check_instance(instance)
        assert sorted(instance.staying) == ["r1", "r2", "r3"]
        assert sorted(instance.blockers()) == ["r1", "r2"]  # the third red one stands elsewhere
        for name in ("g1", "g2", "g3"):
            goal, start = instance.goal(name), instance.obj(name)
            assert not instance.at_goal(name, start.x, start.y)
            assert goal.x == pytest.approx(0.95 + 0.3 - 0.08)  # the back row
        assert spec.generate(problem_spec, seed) == instance  # a pure function of (spec, seed)


def test_a_fixed_layout_is_typed_in() -> None:
    fixed = [
        {"name": "cup", "start": [0.8, 0.2], "goal": [1.17, 0.0]},
        {"name": "box", "start": [1.06, 0.0]},  # no goal: it stays where it is
    ]
    instance = spec.generate(spec_of({"fixed": fixed}), 0)
    assert instance.object_names == ["cup", "box"]
    assert instance.staying == ("box",) and instance.blockers() == ("box",)
    problem = model.initial_problem(instance)
    assert ("at", "box", "gl_box") in problem.init and ("at", "cup", "gl_cup") not in problem.init
    assert set(problem.goal) == {("at", "cup", "gl_cup"), ("at", "box", "gl_box")}


def test_putting_an_object_back_at_its_goal_brings_back_what_it_obstructs_there() -> None:
    instance = spec.generate(spec_of({"green": 1, "red": 1, "blocked": 1}), 0)
    problem = model.initial_problem(instance)
    assert "(when (loc-obstructs ?l ?m) (pdobstructs ?o ?m))" in render_domain(problem.domain)
    learned = {("pdobstructs", "r1", "gl_g1"), ("loc-obstructs", "gl_r1", "gl_g1")}
    state = problem.init | learned | {("robot-at", "bp_r1")} - {("robot-at", "base_init")}
    state = apply(problem, frozenset(state), GroundAction("pick", ("r1", "left", "bp_r1", "gp_r1")))
    assert ("pdobstructs", "r1", "gl_g1") not in state  # it moved: the paper's delete
    assert ("at", "r1", "gl_r1") not in state
    state = apply(problem, state, GroundAction("move", ("bp_r1", "bgl_r1")))
    state = apply(problem, state, GroundAction("putdown", ("r1", "left", "bgl_r1", "gl_r1")))
    assert ("pdobstructs", "r1", "gl_g1") in state  # back at its goal, in the way again
    state = apply(problem, state, GroundAction("move", ("bgl_r1", "bp_r1")))
    state = apply(problem, state, GroundAction("pick", ("r1", "left", "bp_r1", "gp_r1")))
    state = apply(problem, state, GroundAction("move", ("bp_r1", "bpd_r1")))
    state = apply(problem, state, GroundAction("putdown", ("r1", "left", "bpd_r1", "pdp_r1")))
    assert ("pdobstructs", "r1", "gl_g1") not in state  # somewhere else it is not


def test_a_blocker_at_its_goal_teaches_a_fact_of_the_goal_places() -> None:
    instance = spec.generate(spec_of({"green": 1, "red": 1, "blocked": 1}), 0)
    goals = {g.name: goal_ref(g.name) for g in instance.goals}
    red = instance.obj("r1")

    def standing(state: ManipulationState, loc: str) -> list:  # type: ignore[type-arg]
        return goal_place_obstructions(
            goals, lambda b, pose: instance.at_goal(b, pose[0][0], pose[0][1]), state, {"r1"}, loc
        )

    at_goal = ManipulationState(
        RobotConf.tucked((0.0, 0.0, 0.0)), {"r1": ((red.x, red.y, 0.7), (0, 0, 0, 1))}
    )
    moved = ManipulationState(
        RobotConf.tucked((0.0, 0.0, 0.0)), {"r1": ((red.x - 0.2, red.y, 0.7), (0, 0, 0, 1))}
    )
    assert standing(at_goal, "gl_g1") == [("loc-obstructs", "gl_r1", "gl_g1")]
    assert standing(moved, "gl_g1") == []  # not at its goal
    assert standing(at_goal, "pdp_g1") == []  # a drawn location


def test_the_base_stays_in_the_aisle_in_front_of_the_table() -> None:
    instance = spec.generate(spec_of(), 0)
    lower, upper = aisle(instance)
    assert (
        upper[0] == pytest.approx(0.65) and lower[1] == pytest.approx(-0.6) and upper[1] == pytest.approx(0.6)
    )


def solved_run(tmp_path: Path, name: str, settings: str) -> tuple[dict[str, Any], list[str]]:
    """Run one experiment `name` of problems/rearrangement.yaml with the real planners (`settings`:
    the rest of its run config); its solved record and the facts it learned."""
    config = tmp_path / f"{name}.yaml"
    config.write_text(f"experiment: {name}\nproblem: {PROBLEM}\n{settings}", encoding="utf-8")
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert result.exit_code == 0, result.output
    (run,) = sorted((tmp_path / name / "runs").iterdir())
    record = json.loads((run / "result.json").read_text())
    assert record["solved"], record["reason"]
    return record, json.loads((run / "trace.json").read_text())["learned_facts"]


@pytest.mark.slow
def test_both_red_objects_leave_their_goals_and_come_back(tmp_path: Path) -> None:
    record, learned = solved_run(tmp_path, "nonmonotonic", "instance_seeds: [1]\nlimits: {time_s: 90}\n")
    assert record["returned"] == 2
    assert {"(loc-obstructs gl_r1 gl_g1)", "(loc-obstructs gl_r2 gl_g2)"} & set(learned)


def test_pictures_look_at_the_table_from_the_aisle(tmp_path: Path) -> None:
    from tampbench.domains.rearrangement.scene import FROM_THE_AISLE, build_scene
    from tampbench.report.render import snapshot

    scene = build_scene(spec.generate(spec_of(), 0))
    try:
        assert scene.camera_yaw == FROM_THE_AISLE
        front = snapshot(scene, 160, 120)
        behind = snapshot(scene, 160, 120, yaw=50.0)  # from behind the wall: the wall fills the view
        assert front.shape == (120, 160, 3) and (front != behind).any()
    finally:
        scene.close()


@pytest.mark.slow
def test_a_typed_in_layout_is_solved_and_its_blocker_comes_back(tmp_path: Path) -> None:
    record, learned = solved_run(
        tmp_path,
        "fixed",
        "problem_overrides:\n"
        "  objects:\n"
        "    fixed:\n"
        "      - {name: cup, start: [0.8, 0.25], goal: [1.17, 0.0], radius: 0.022, height: 0.13}\n"
        "      - {name: box, start: [1.06, 0.0], radius: 0.024, height: 0.15}\n"
        "instance_seeds: [0]\nlimits: {time_s: 90}\n",
    )
    assert record["returned"] == 1 and record["n_objects"] == 2
    assert "(loc-obstructs gl_box gl_cup)" in learned
