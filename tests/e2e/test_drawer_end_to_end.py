"""The drawer domain end to end with the real planners (Fast Downward, OMPL, pybullet): the three
behaviours of the paper's section V.A on fixed instances (every range of the spec a single value)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.taskplan.pddl import parse_plan
from tests.paths import ROOT

pytestmark = pytest.mark.slow

PROBLEM = ROOT / "problems" / "drawer.yaml"


def solve(
    tmp_path: Path, name: str, inner_depth: float, outer_distance: float, outer_lateral: float
) -> tuple[dict, dict, list]:  # type: ignore[type-arg]
    config = tmp_path / f"{name}.yaml"
    config.write_text(
        f"experiment: {name}\nproblem: {PROBLEM}\n"
        f"problem_overrides:\n  inner: {{depth: {inner_depth}, lateral: 0.0}}\n"
        f"  outer: {{distance: {outer_distance}, lateral: {outer_lateral}}}\n"
        "instance_seeds: [0]\nlimits: {time_s: 60}\n"
    )
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert result.exit_code == 0, result.output
    (run,) = sorted((tmp_path / name / "runs").iterdir())
    record = json.loads((run / "result.json").read_text())
    assert record["solved"], record["reason"]
    trace = json.loads((run / "trace.json").read_text())
    return record, trace, parse_plan((run / "plan.txt").read_text())


def test_outer_object_far_away_the_drawer_is_pulled_and_the_object_never_touched(tmp_path: Path) -> None:
    record, trace, plan = solve(tmp_path, "far", inner_depth=0.15, outer_distance=0.3, outer_lateral=0.55)
    assert record["state_updates"] == 0 and not trace["learned_facts"]
    assert not record["outer_moved"] and all("outer" not in a.args for a in plan)
    assert [a.name for a in plan].count("open-drawer") == 1
    assert 0.0 < record["pull_distance_m"] <= 0.36
    (run,) = sorted((tmp_path / "far" / "runs").iterdir())
    result = CliRunner().invoke(cli, ["render", str(run), "--out", str(tmp_path / "frames"), "--no-gif"])
    assert result.exit_code == 0, result.output  # the replay moves the drawer with the hand
    assert len(list((tmp_path / "frames").glob("frame-*.png"))) == len(plan) + 1


def test_blocking_outer_object_and_deep_inner_object_the_outer_one_is_moved_first(tmp_path: Path) -> None:
    record, trace, plan = solve(tmp_path, "deep", inner_depth=0.22, outer_distance=0.15, outer_lateral=0.0)
    assert "(drawer-blocked outer pull_open)" in trace["learned_facts"]
    assert record["outer_moved"] and record["state_updates"] >= 1
    names = [a.name for a in plan]
    assert names.index("putdown") < names.index("open-drawer") < names.index("pick-from-drawer")
    assert record["pull_distance_m"] > 0.15  # further than the outer object stood: it had to go


def test_blocking_outer_object_but_inner_object_near_the_front_a_partial_opening(tmp_path: Path) -> None:
    # the outer object stands 0.30 m out, beside the handle: the drawer's front panel reaches it at
    # 0.27 m; the inner object is out far enough to be taken from above from about 0.19 m
    record, trace, plan = solve(tmp_path, "shallow", inner_depth=0.04, outer_distance=0.30, outer_lateral=0.2)
    assert not record["outer_moved"] and all("outer" not in a.args for a in plan)
    assert 0.15 <= record["pull_distance_m"] < 0.27


def test_goal_region_the_inner_object_is_put_down_inside_it(tmp_path: Path) -> None:
    region = "{region: {center: [0.8, -0.45], size: [0.2, 0.2]}}"
    config = tmp_path / "goal.yaml"
    config.write_text(
        f"experiment: goal\nproblem: {PROBLEM}\n"
        f"problem_overrides:\n  goal: {region}\n  inner: {{depth: 0.1, lateral: 0.0}}\n"
        "  outer: {distance: 0.3, lateral: 0.55}\n"
        "instance_seeds: [0]\nlimits: {time_s: 60}\n"
    )
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert result.exit_code == 0, result.output
    (run,) = sorted((tmp_path / "goal" / "runs").iterdir())
    record = json.loads((run / "result.json").read_text())
    assert record["solved"], record["reason"]
    plan = parse_plan((run / "plan.txt").read_text())
    assert plan[-1].name == "putdown" and plan[-1].args[0] == "inner"
