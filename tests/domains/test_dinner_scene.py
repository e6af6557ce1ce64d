"""The dinner layout's spec, scene geometry and validator on real pybullet scenes (no planners)."""

from __future__ import annotations

import math

import pytest

from tampbench.config.problem import load_problem
from tampbench.contract.registry import make_domain
from tampbench.domains.dinner_layout.scene import TRAY, build_scene, tray_handles, tray_spots
from tampbench.domains.dinner_layout.spec import BOWL, CUP, Piece, reach
from tampbench.domains.dinner_layout.stack_height import nests, stacked_base
from tampbench.domains.dinner_layout.validation import goal_problem, let_go, take
from tampbench.world.robot import RobotConf
from tests.paths import ROOT

PROBLEM = ROOT / "problems" / "dinner_layout.yaml"


def instance(overrides: dict, seed: int = 0):  # type: ignore[no-untyped-def, type-arg]
    domain = make_domain("dinner-layout-v0")
    return domain.generate(load_problem(PROBLEM, overrides).spec, seed)


def test_instances_are_reproducible_with_random_names_and_pieces_within_reach() -> None:
    a, b = instance({"pairs": 3}, 4), instance({"pairs": 3}, 4)
    assert a == b and len(a.pieces) == 6
    assert {p.kind for p in a.pieces} == {CUP, BOWL}
    assert not any(p.name.startswith(("cup", "bowl")) for p in a.pieces)
    for p in a.pieces:
        assert reach((p.x, p.y), "left" if p.y > 0 else "right") <= 0.74
        assert abs(p.y) - p.radius >= a.tray.size[1] / 2 + 0.04  # clear of the tray
    named = instance({"pairs": 1, "random_names": False})
    assert [p.name for p in named.pieces] == ["cup1", "bowl1"]


def test_fixed_pieces_start_where_the_spec_says() -> None:
    fixed = instance({"pieces": {"fixed": [{"cup": [0.4, 0.4], "bowl": [0.45, -0.4]}]}})
    assert [(p.kind, p.x, p.y) for p in fixed.pieces] == [(CUP, 0.4, 0.4), (BOWL, 0.45, -0.4)]


def test_a_cup_nests_in_a_bowl_and_a_bowl_stands_on_a_bowl_rim() -> None:
    cup = Piece("c", CUP, 0.06, 0.09, 0, 0, (0, 0), 0)
    bowl = Piece("b", BOWL, 0.12, 0.05, 0, 0, (0, 0), 0)
    assert nests(cup, bowl) and not nests(bowl, bowl) and not nests(cup, cup)
    assert stacked_base(cup, bowl) < 0.01 and stacked_base(bowl, bowl) == pytest.approx(0.05)


def test_the_scene_is_collision_free_at_the_start_and_the_tray_has_its_spots_and_handles() -> None:
    inst = instance({"pairs": 2})
    scene = build_scene(inst)
    try:
        poses = scene.initial_object_poses()
        assert not scene.checker.colliding(RobotConf.tucked(inst.robot_start), stop_at_first=False)
        spots = tray_spots(inst.tray, poses[TRAY])
        assert len(spots) == 2 and math.dist(spots[0], spots[1]) > 0.12  # two bowls side by side
        left, right = tray_handles(inst.tray, poses[TRAY])
        assert left[0][1] > 0 > right[0][1] and left[0][0] < poses[TRAY][0][0]  # front rim, both sides
    finally:
        scene.close()


def test_the_validator_refuses_a_piece_taken_from_afar_or_let_go_in_the_air() -> None:
    inst = instance({"pairs": 1})
    scene = build_scene(inst)
    try:
        poses, held = scene.initial_object_poses(), {}
        cup = inst.pieces[0].name
        tucked = RobotConf.tucked(inst.robot_start)
        assert "from" in (take(scene, inst, tucked, "left", cup, poses, held) or "")
        assert "tray" in (take(scene, inst, tucked, "left", TRAY, poses, held) or "")
        assert not held
        # held by fiat 1 m above the table: letting go there is refused
        from tampbench.world.collision import Attachment
        from tampbench.world.transforms import invert, multiply

        scene.robot.set_conf(tucked)
        tool = scene.robot.tool_pose("left")
        held[cup] = Attachment(
            "left", cup, multiply(invert(tool), ((0.4, 0.4, tool[0][2] - 0.05), (0, 0, 0, 1)))
        )
        assert "resting on none" in (let_go(scene, inst, tucked, "left", cup, poses, held) or "")
        assert "still held" in (goal_problem(inst, poses, held) or "")
        del held[cup]
        assert "from its place setting" in (goal_problem(inst, poses, held) or "")
    finally:
        scene.close()


def test_the_validator_notices_the_right_hand_slipping_on_the_carried_tray() -> None:
    from tampbench.domains.dinner_layout.validation import TrayWatch
    from tampbench.manipulation.replay import ReplayError
    from tampbench.world.transforms import invert, multiply

    inst = instance({"pairs": 1})
    scene = build_scene(inst)
    try:
        watch = TrayWatch()
        watch.scene = scene
        conf = RobotConf.tucked(inst.robot_start)
        scene.robot.set_conf(conf)
        watch.left_to_tray = ((0.3, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
        tray = multiply(scene.robot.tool_pose("left"), watch.left_to_tray)
        watch.right_on_tray = multiply(invert(tray), scene.robot.tool_pose("right"))
        watch.follow(conf, {})  # both hands where they took it: fine
        moved = conf.with_arm("right", (0.3, *conf.right[1:]))
        with pytest.raises(ReplayError, match="slips"):
            watch.follow(moved, {})
    finally:
        scene.close()


def test_hand_costs_come_from_the_geometry_and_far_reaches_only_where_the_other_hand_gets() -> None:
    from tampbench.domains.dinner_layout.problem import initial_problem

    inst = instance({"pieces": {"fixed": [{"cup": [0.3, 0.3], "bowl": [0.55, -0.55]}]}})
    cup, bowl = (p.name for p in inst.pieces)
    init = initial_problem(inst).init
    assert ("near", cup, "left") in init and ("far", cup, "right") in init  # the right hand reaches across
    assert ("near", bowl, "right") in init and ("far", bowl, "left") not in init  # too far for the left
    assert ("setting-near", bowl, "left") in init  # pair 0's setting is on the robot's left


def test_an_instance_travels_as_json_unchanged() -> None:
    import json

    from tampbench.domains.dinner_layout.spec import instance_from_dict

    inst = instance({"pieces": {"fixed": [{"cup": [0.4, 0.4], "bowl": [0.45, -0.4]}]}})
    assert instance_from_dict(json.loads(json.dumps(inst.to_dict()))) == inst
    random_one = instance({"pairs": [1, 3]}, 7)
    assert instance_from_dict(json.loads(json.dumps(random_one.to_dict()))) == random_one


def test_the_validator_refuses_a_stack_taller_than_the_tray_allows() -> None:
    from tampbench.manipulation.table import REST_GAP
    from tampbench.world.collision import Attachment
    from tampbench.world.transforms import invert, multiply

    inst = instance({"pairs": 3, "pieces": {"cup": {"diameter": [0.058, 0.06], "height": [0.089, 0.09]}}})
    scene = build_scene(inst)
    try:
        poses, held = scene.initial_object_poses(), {}
        a, b, c = (p for p in inst.pieces if p.kind == CUP)
        (tx, ty, tz), _ = poses[TRAY]
        underside = tz + inst.tray.floor + REST_GAP
        poses[a.name] = ((tx, ty, underside + a.height / 2), (0.0, 0.0, 0.0, 1.0))
        tucked = RobotConf.tucked(inst.robot_start)
        scene.robot.set_conf(tucked)
        tool = scene.robot.tool_pose("left")
        for top, below in ((b, a), (c, b)):
            underside += below.height + REST_GAP
            held[top.name] = Attachment(
                "left", top.name, multiply(invert(tool), ((tx, ty, underside + top.height / 2), (0, 0, 0, 1)))
            )
            problem = let_go(scene, inst, tucked, "left", top.name, poses, held)
            if top is b:
                assert problem is None  # two cups: 18 cm
            else:
                assert "tops a stack" in (problem or "") and "at most 0.25 m" in (problem or "")
    finally:
        scene.close()


@pytest.mark.parametrize("seed", [0, 1])
def test_a_tray_lift_keeps_the_right_hand_on_the_rim_as_the_validator_asks(seed: int) -> None:
    """The refiner's two-hand lift never lets the right hand slip on the rim by more than half
    of what the validator allows, between its waypoints too (joint-space lines curve the hands
    apart: 1.2 cm on seed 0 before the waypoints)."""
    import time

    import numpy as np

    from tampbench.domains.dinner_layout.refiner import DinnerRefiner
    from tampbench.domains.dinner_layout.validation import GRIP_SLIP
    from tampbench.interface.trajectory import BOTH
    from tampbench.manipulation.refinement_data import RefinerSettings
    from tampbench.motion.registry import MOTION_PLANNERS
    from tampbench.world.transforms import invert, multiply

    scene = build_scene(instance({"pairs": 2}, seed))
    try:
        refiner = DinnerRefiner(
            scene, MOTION_PLANNERS.make("ompl-rrtconnect"), RefinerSettings(), time.perf_counter() + 60
        )
        state = refiner.initial_state()
        lift = next(refiner._tray_lifts(state, np.random.default_rng(seed))).data
        conf = state.conf.with_arm("left", lift.grasp[0]).with_arm("right", lift.grasp[1])
        path = [np.array(conf.part(BOTH)), *(np.array(q) for q in lift.lift_path)]
        robot = scene.robot

        def grip(q: np.ndarray) -> tuple[float, ...]:
            robot.set_conf(conf.with_part(BOTH, tuple(q)))
            return multiply(invert(robot.tool_pose("left")), robot.tool_pose("right"))[0]

        start = grip(path[0])
        slips = [
            math.dist(grip(a + (b - a) * k / 50), start)
            for a, b in zip(path, path[1:], strict=False)
            for k in range(51)
        ]
        assert max(slips) <= GRIP_SLIP / 2 + 1e-4
    finally:
        scene.close()
