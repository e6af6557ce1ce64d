"""OMPL's planners through `MotionPlanner`, for real, on a small 2-D and an SE(2) query."""

from __future__ import annotations

import math

import pytest

from tampbench.motion.ompl_planner import OMPL_PLANNERS, configure_ompl
from tampbench.motion.query import (
    MotionQuery,
    MotionStatus,
    SpaceKind,
    first_invalid,
    interpolate,
)
from tampbench.motion.registry import MOTION_PLANNERS
from tests.paths import DATA


def wall(state: tuple[float, ...]) -> bool:
    """Free unless inside a wall at |x| < 0.1 that leaves a gap below y = -0.5."""
    return not (abs(state[0]) < 0.1 and state[1] > -0.5)


def query(kind: SpaceKind = SpaceKind.JOINTS) -> MotionQuery:
    if kind is SpaceKind.SE2:
        return MotionQuery(
            kind, (-1, -1, -3.15), (1, 1, 3.15), (-0.5, 0.5, 0.0), (0.5, 0.5, 3.0), wall, 0.005
        )
    return MotionQuery(kind, (-1, -1), (1, 1), (-0.5, 0.5), (0.5, 0.5), wall, 0.005)


@pytest.fixture(autouse=True, scope="module")
def quiet_ompl() -> None:
    configure_ompl(seed=1)


@pytest.mark.parametrize("planner", OMPL_PLANNERS)
def test_every_registered_ompl_planner_finds_a_valid_path(planner: str) -> None:
    motion = MOTION_PLANNERS.make(f"ompl-{planner.lower()}")
    result = motion.plan(query(), time_limit_s=5.0)
    assert result.status is MotionStatus.SOLVED, planner
    assert result.path is not None and result.path[0] == (-0.5, 0.5) and result.path[-1] == (0.5, 0.5)
    assert first_invalid(SpaceKind.JOINTS, result.path, wall, 0.01) is None or planner in {
        "BITstar",
        "AORRTC",
        "FMT",
        "BFMT",
    }  # these check edges their own way; callers re-check


def test_se2_query_and_yaw_wraps() -> None:
    configure_ompl(seed=1)  # OMPL's one RNG: what ran before in this process must not decide it
    result = MOTION_PLANNERS.make("ompl-rrtconnect").plan(query(SpaceKind.SE2), 5.0)
    assert result.status is MotionStatus.SOLVED and result.path is not None
    assert first_invalid(SpaceKind.SE2, result.path, wall, 0.005) is None
    steps = interpolate(SpaceKind.SE2, (0, 0, 3.0), (0, 0, -3.0), 0.1)
    assert len(steps) < 5  # the short way round through +-pi


def test_a_yaw_of_exactly_pi_is_a_goal_like_any_other() -> None:
    """OMPL's SO(2) holds [-pi, pi): a goal whose yaw is pi (a base facing -x, as atan2 gives it)
    was out of its bounds, and RRTConnect skipped it and failed every such query."""
    configure_ompl(seed=1)
    for yaw in (math.pi, -math.pi):
        q = MotionQuery(
            SpaceKind.SE2, (-1, -1, -math.pi), (1, 1, math.pi), (-0.5, 0.5, 0.0), (0.5, 0.5, yaw), wall, 0.005
        )
        result = MOTION_PLANNERS.make("ompl-rrtconnect").plan(q, 5.0)
        assert result.status is MotionStatus.SOLVED and result.path is not None, yaw
        assert result.path[-1] == (0.5, 0.5, yaw)


def test_invalid_start_and_unreachable_goal() -> None:
    planner = MOTION_PLANNERS.make("ompl-rrtconnect")
    blocked = MotionQuery(SpaceKind.JOINTS, (-1, -1), (1, 1), (0.0, 0.0), (0.5, 0.5), wall, 0.01)
    assert planner.plan(blocked, 1.0).status is MotionStatus.INVALID_START
    closed = MotionQuery(
        SpaceKind.JOINTS,
        (-1, -1),
        (1, 1),
        (-0.5, 0.5),
        (0.5, 0.5),
        lambda s: abs(s[0]) >= 0.1,
        0.01,
    )
    result = planner.plan(closed, 0.3)
    assert result.status is MotionStatus.FAILED and result.path is None


def enclosed(state: tuple[float, ...]) -> bool:
    """The goal (0.5, 0.5) stands inside a closed box: no path reaches it."""
    inside = abs(state[0] - 0.5) < 0.2 and abs(state[1] - 0.5) < 0.2
    return inside or not (abs(state[0] - 0.5) < 0.3 and abs(state[1] - 0.5) < 0.3)


@pytest.mark.parametrize("planner", ["RRTConnect", "BITstar", "KPIECE1"])
def test_a_call_is_bounded_by_iterations_whatever_the_load(planner: str) -> None:
    """With no path, the planner runs its iteration budget exactly, on an idle machine and beside
    CPU burners alike; only the time backstop would depend on the load, and it is not reached."""
    import subprocess
    import sys

    blocked = MotionQuery(SpaceKind.JOINTS, (-1, -1), (1, 1), (-0.5, 0.5), (0.5, 0.5), enclosed, 0.01)
    motion = MOTION_PLANNERS.make(f"ompl-{planner.lower()}", max_iterations=40)
    idle = motion.plan(blocked, time_limit_s=60.0)
    burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(3)]
    try:
        loaded = motion.plan(blocked, time_limit_s=60.0)
    finally:
        for burner in burners:
            burner.kill()
            burner.wait()
    for result in (idle, loaded):
        assert result.status is MotionStatus.FAILED and not result.stopped_by_time
    assert idle.iterations == loaded.iterations == 41  # the 41st question is answered "stop"
    backstop = motion.plan(blocked, time_limit_s=0.05)  # far too short for 40 iterations here? it says so
    assert backstop.status is MotionStatus.FAILED
    assert backstop.stopped_by_time == (backstop.iterations <= 40)


def test_prm_cannot_be_bounded_by_iterations(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from click.testing import CliRunner

    from tampbench.cli.main import cli

    with pytest.raises(ValueError, match="second thread"):
        MOTION_PLANNERS.make("ompl-prm", max_iterations=10)
    config = tmp_path / "prm.yaml"
    problem = DATA / "open_table.yaml"
    config.write_text(
        f"problem: {problem}\nmotion_planner: ompl-prm\nlimits: {{motion_planner_iterations: 50}}\n"
    )
    result = CliRunner().invoke(cli, ["check", str(config)])
    assert result.exit_code == 2 and "limits -> motion_planner_iterations" in result.output
    assert "Traceback" not in result.output


def test_bisection_order_checks_every_state_of_a_segment_once_end_first() -> None:
    from tampbench.motion.query import bisection_order

    for steps in range(1, 200):
        order = bisection_order(steps)
        assert sorted(order) == list(range(1, steps + 1)) and order[0] == steps


def test_first_invalid_answers_as_a_check_in_order_does() -> None:
    """The same segment index (or None) as checking every state in order, for paths whose states
    collide anywhere, with fewer checks when a segment collides in its middle."""
    import random

    from tampbench.motion.query import SpaceKind, first_invalid, interpolate

    rng = random.Random(0)
    for _ in range(300):
        path = [tuple(rng.uniform(-2, 2) for _ in range(2)) for _ in range(rng.randint(1, 4))]
        centre, radius = (rng.uniform(-2, 2), rng.uniform(-2, 2)), rng.uniform(0.0, 0.6)

        def valid(q: tuple[float, ...], centre=centre, radius=radius) -> bool:
            return (q[0] - centre[0]) ** 2 + (q[1] - centre[1]) ** 2 > radius**2

        expected = None if path and valid(path[0]) else 0
        if expected is None:
            for index, (a, b) in enumerate(zip(path, path[1:], strict=False)):
                if not all(valid(s) for s in interpolate(SpaceKind.JOINTS, a, b, 0.01)[1:]):
                    expected = index
                    break
        assert first_invalid(SpaceKind.JOINTS, path, valid, 0.01) == expected
    checks = []
    first_invalid(
        SpaceKind.JOINTS, [(0.0, 0.0), (1.0, 0.0)], lambda q: checks.append(q) or abs(q[0] - 0.5) > 0.01, 0.01
    )
    assert len(checks) <= 3  # the start, the end, then the middle, where it collides
