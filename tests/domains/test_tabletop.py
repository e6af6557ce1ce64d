"""tabletop-v0's parts that need no planner: its model's goals, its validator's goal checks, grasp
faces of boxes, and located errors in its problem files."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from tampbench.config.problem import load_problem
from tampbench.domains.tabletop import model, spec
from tampbench.domains.tabletop.validation import base_check, goal_check
from tampbench.errors import ConfigError
from tampbench.taskplan.pddl import GroundAction, apply
from tampbench.world.robot import RobotConf
from tests.paths import ROOT

PUBLISHED = ROOT / "problems" / "published"


def instance(name: str) -> spec.TabletopInstance:
    problem = load_problem(PUBLISHED / f"{name}.yaml")
    return spec.generate(problem.spec, 0)


def test_boxes_are_grasped_across_faces_the_gripper_closes_on() -> None:
    box = spec.Movable("b", "box", (0.035, 0.025, 0.1), 0.0, 0.0, 0.0, "t")
    assert box.grasp_faces() == (0.0, math.pi, math.pi / 2, -math.pi / 2)  # 5 cm and 7 cm faces
    wide = spec.Movable("w", "box", (0.05, 0.025, 0.1), 0.0, 0.0, 0.0, "t")
    assert wide.grasp_faces() == (0.0, math.pi)  # across its 5 cm only: approach along its 10 cm side
    assert spec.Movable("c", "cylinder", (0.03, 0.1), 0.0, 0.0, 0.0, "t").grasp_faces() == ()


def test_region_goal_is_checked_at_the_end() -> None:
    inst = instance("simple")
    scene_poses = {o.name: ((o.x, o.y, 0.8), (0.0, 0.0, 0.0, 1.0)) for o in inst.objects}
    problem = goal_check(inst)(scene_poses, {})
    assert problem is not None and "not inside `blue_goal`" in problem  # blue_box starts outside it
    x_min, x_max, y_min, y_max = inst.goal_place("blue_box")  # type: ignore[misc]
    scene_poses["blue_box"] = (((x_min + x_max) / 2, (y_min + y_max) / 2, 0.8), (0.0, 0.0, 0.0, 1.0))
    assert goal_check(inst)(scene_poses, {}) is None


def test_base_goal_and_class_holding() -> None:
    inst = instance("exists_hold_obs_0")
    assert inst.goal.holding_class == "green" and set(inst.goal.holding) == {"green1", "green2"}
    assert base_check(inst)(RobotConf.tucked(inst.robot_start)) is None
    moved = (inst.robot_start[0] + 0.5, inst.robot_start[1], inst.robot_start[2])
    assert "from its goal configuration" in base_check(inst)(RobotConf.tucked(moved))
    poses = {o.name: ((o.x, o.y, 0.8), (0.0, 0.0, 0.0, 1.0)) for o in inst.objects}
    assert "`green` is not held" in goal_check(inst)(poses, {})


def test_class_held_goes_with_a_put_down() -> None:
    """Picking a member adds (class-held c); any put-down takes it away again (sound: true at the end
    only when a member was picked after the last put-down)."""
    inst = instance("exists_hold_obs_0")
    problem = model.initial_problem(inst)
    state = (problem.init - {("robot-at", "base_init")}) | {("robot-at", "bp_green1")}
    state = apply(problem, state, GroundAction("pick", ("green1", "left", "bp_green1", "gp_green1")))
    assert ("class-held", "green") in state
    state = (state - {("robot-at", "bp_green1")}) | {("robot-at", "bpd_green1")}
    state = apply(problem, state, GroundAction("putdown", ("green1", "left", "bpd_green1", "pdp_green1")))
    assert ("class-held", "green") not in state


def test_a_class_in_a_region_comes_with_a_member_and_goes_with_it() -> None:
    """Putting any blue box down at its goal place adds (class-in blue); picking it up again (or any
    other blue box) takes it away; the validator wants one blue box inside the region at the end."""
    inst = instance("exists_region_1")
    problem = model.initial_problem(inst)
    assert ("class-in", "blue") in problem.goal and ("class-in", "blue") not in problem.init
    o = "blue2-1"
    state = (problem.init - {("robot-at", "base_init")}) | {("robot-at", f"bp_{o}")}
    state = apply(problem, state, GroundAction("pick", (o, "left", f"bp_{o}", f"gp_{o}")))
    state = (state - {("robot-at", f"bp_{o}")}) | {("robot-at", f"bgl_{o}")}
    state = apply(problem, state, GroundAction("putdown", (o, "left", f"bgl_{o}", f"gl_{o}")))
    assert ("class-in", "blue") in state
    state = (state - {("robot-at", f"bgl_{o}")}) | {("robot-at", f"bp_{o}")}
    state = apply(problem, state, GroundAction("pick", (o, "left", f"bp_{o}", f"gp_{o}")))
    assert ("class-in", "blue") not in state
    poses = {b.name: ((b.x, b.y, 0.9), (0.0, 0.0, 0.0, 1.0)) for b in inst.objects}
    assert "no object of the class `blue` ends inside `blue_goal`" in goal_check(inst)(poses, {})
    x_min, x_max, y_min, y_max = inst.goal_place(o)  # type: ignore[misc]
    poses[o] = (((x_min + x_max) / 2, (y_min + y_max) / 2, 0.9), (0.0, 0.0, 0.0, 1.0))
    assert goal_check(inst)(poses, {}) is None
    assert "ends inside" in goal_check(inst)(poses, {o: None})  # type: ignore[dict-item, operator]


@pytest.mark.parametrize(
    ("edit", "key", "message"),
    [
        ({"objects": {"blue_box": {"box": [0.05, 0.05, 0.1]}}}, "objects -> blue_box -> box", "no face"),
        ({"regions": {"blue_goal": {"surface": "nowhere"}}}, "regions -> blue_goal -> surface", "no surface"),
        ({"goal": {"regions": {"ghost": "blue_goal"}}}, "goal -> regions", "`ghost` is no object"),
        ({"goal": {"config": "home"}}, "goal -> config", "expected `initial` or a base pose"),
        (
            {"goal": {"class_regions": {"blue": {"region": "nowhere", "objects": ["blue_box"]}}}},
            "goal -> class_regions",
            "no region or surface `nowhere`",
        ),
        ({"goal": {"class_regions": {"blue": "blue_goal"}}}, "goal -> class_regions -> blue", "a mapping"),
    ],
)
def test_bad_problem_files_are_located(tmp_path: Path, edit: dict, key: str, message: str) -> None:  # type: ignore[type-arg]
    with pytest.raises(ConfigError) as raised:
        load_problem(PUBLISHED / "simple.yaml", edit, "the test")
    assert raised.value.key == key and message in str(raised.value)


def test_cleaning_opens_the_stove_place_and_cooking_needs_it() -> None:
    inst = kitchen()
    problem = model.initial_problem(inst)
    cooked = inst.goal.cooked[0]
    state = (problem.init - {("robot-at", "base_init")}) | {("robot-at", f"bp_{cooked}")}
    state = apply(problem, state, GroundAction("pick", (cooked, "left", f"bp_{cooked}", f"gp_{cooked}")))
    state = (state - {("robot-at", f"bp_{cooked}")}) | {("robot-at", f"bck_{cooked}")}
    with pytest.raises(ValueError):  # not cleaned yet: its stove place is no place to put it
        apply(problem, state, GroundAction("putdown", (cooked, "left", f"bck_{cooked}", f"ck_{cooked}")))
    state = (state - {("robot-at", f"bck_{cooked}")}) | {("robot-at", f"bcl_{cooked}")}
    state = apply(problem, state, GroundAction("putdown", (cooked, "left", f"bcl_{cooked}", f"cl_{cooked}")))
    assert ("cleaned", cooked) in state and ("is-pdp", f"ck_{cooked}", cooked) in state
    state = (state - {("robot-at", f"bcl_{cooked}")}) | {("robot-at", f"bp_{cooked}")}
    state = apply(problem, state, GroundAction("pick", (cooked, "left", f"bp_{cooked}", f"gp_{cooked}")))
    state = (state - {("robot-at", f"bp_{cooked}")}) | {("robot-at", f"bck_{cooked}")}
    state = apply(problem, state, GroundAction("putdown", (cooked, "left", f"bck_{cooked}", f"ck_{cooked}")))
    assert ("cooked", cooked) in state


def test_the_validator_wants_a_sink_before_the_stove() -> None:
    inst = kitchen()
    poses = {
        o.name: ((o.x, o.y, 0.9), (0.0, 0.0, math.sin(o.yaw / 2), math.cos(o.yaw / 2))) for o in inst.objects
    }
    cleaned, cooked = inst.goal.cleaned[0], inst.goal.cooked[0]
    assert f"`{cleaned}` is not cleaned" in goal_check(inst, {})(poses, {})
    done = {cleaned: {"cleaned"}, cooked: {"cleaned"}}
    assert f"`{cooked}` is not cooked" in goal_check(inst, done)(poses, {})
    done[cooked].add("cooked")
    assert goal_check(inst, done)(poses, {}) is None  # every object starts at its goal pose


def kitchen() -> spec.TabletopInstance:
    return instance("sink_stove_2_0")


def test_a_long_box_fits_a_narrow_place_turned_along_it() -> None:
    """real_regrasp's 20 x 5 cm box on a 12.5 cm deep table: along y it stands whole, along x not."""
    box = spec.Movable("b", "box", (0.1, 0.025, 0.05), 0.0, 0.0, 0.0, "t")
    narrow = (-0.0625, 0.0625, -0.25, 0.25)
    assert box.fits(narrow, 0.0, 0.0, math.pi / 2) and not box.fits(narrow, 0.0, 0.0, 0.0)
    assert not box.fits(narrow, 0.0, 0.0, math.pi / 4)


def test_a_surface_standing_on_another_holds_the_points_of_its_top() -> None:
    """easy_dinner: the microwave (a stove, top at 1.075 m) stands on the kitchen table (0.748 m),
    listed after it, and plate1 (0.725 m) on table1 (0.7 m). A put-down there rests on the higher
    top; resting on the table beneath put the held object 33 cm into the microwave."""
    inst = instance("easy_dinner")
    assert inst.surface_at(0.5, 1.77).name == "microwave"  # type: ignore[union-attr]
    assert inst.surface_beneath("green1", 1.75, -0.45).name == "plate1"
    assert inst.surface_at(1.75, 0.2).name == "table1"  # type: ignore[union-attr]
    assert inst.surface_at(0.0, 0.0) is None


def test_the_ways_of_the_hand_to_an_object_run_to_the_edges_of_the_table_it_stands_on() -> None:
    """nonmonotonic_4_3: two tables in a 5 m room. The ways a put-down location keeps out of (the
    hand's to what is still to be picked) run from the object to its own table's edges, not the
    room's walls; a point on no table has none."""
    from tampbench.domains.tabletop.domain import DOMAIN
    from tampbench.domains.tabletop.refiner import make_refiner
    from tampbench.manipulation.approaches import expected_approaches
    from tampbench.manipulation.refinement_data import RefinerSettings
    from tampbench.motion.registry import MOTION_PLANNERS

    scene = DOMAIN.build_scene(instance("nonmonotonic_4_3"))
    try:
        settings = RefinerSettings()
        refiner = make_refiner(scene, MOTION_PLANNERS.make("ompl-rrtconnect"), settings, math.inf)
        blue1 = (1.55, -0.1875)  # table1: x 1.445..2.055, y -0.7515..0.7515
        assert refiner.approach_surface(blue1).name == "table1"
        assert refiner.approach_surface((0.0, -1.75)).name == "table2"
        assert refiner.approach_surface((0.0, 0.0)) is None  # the robot's start: the floor
        ways = expected_approaches(blue1, refiner.approach_surface(blue1), settings.base_radius[1])
        ends = {(round(x, 4), round(y, 4)) for _, (x, y) in ways}
        assert ends == {(1.445, -0.1875), (2.055, -0.1875), (1.55, -0.7515)}  # y +0.75 is 0.94 m off
    finally:
        scene.close()
