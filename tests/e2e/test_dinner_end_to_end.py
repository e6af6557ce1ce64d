"""The dinner layout end to end with the real planners (Fast Downward's seq-opt-lmcut, OMPL,
pybullet): the behaviours the paper's section V.C describes, on seeded instances of
problems/dinner_layout.yaml."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.domains.dinner_layout.spec import BOWL, CUP
from tampbench.taskplan.pddl import parse_plan
from tests.paths import ROOT

pytestmark = pytest.mark.slow

PROBLEM = ROOT / "problems" / "dinner_layout.yaml"


def solve(
    tmp_path: Path, name: str, seed: int, overrides: str, planner: str = "fd-seq-opt-lmcut"
) -> tuple[dict, dict, list, dict]:  # type: ignore[type-arg]
    config = tmp_path / f"{name}.yaml"
    config.write_text(
        f"experiment: {name}\nproblem: {PROBLEM}\nproblem_overrides: {overrides}\n"
        f"instance_seeds: [{seed}]\ntask_planner: {planner}\n"
        "limits: {time_s: 120, task_planner_time_s: 60}\n"
        "interface: {max_refine_attempts: 200, samples_per_reference: 3}\n"
    )
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert result.exit_code == 0, result.output
    (run,) = sorted((tmp_path / name / "runs").iterdir())
    record = json.loads((run / "result.json").read_text())
    assert record["solved"], record["reason"]
    trace = json.loads((run / "trace.json").read_text())
    request = json.loads((run / "request.json").read_text())
    kinds = {p["name"]: p["kind"] for p in request["instance"]["pieces"]}
    return record, trace, parse_plan((run / "plan.txt").read_text()), kinds


def test_one_pair_is_carried_by_hand(tmp_path: Path) -> None:
    record, _, plan, _ = solve(tmp_path, "one", 0, "{pairs: 1}")
    assert not record["used_tray"] and not any("tray" in a.name for a in plan)
    assert [a.name for a in plan].count("move") == 1
    assert 24 <= record["plan_cost"] < 30  # a move, two picks, two places; any plan with the tray costs 30+
    assert record["first_plan_cost"] == record["plan_cost"]  # nothing refused: the first plan it is
    # seed 0: the cup's setting is on the other side from where it starts: passed over, not reached across
    assert record["handoffs"] == 1 and "handoff" in [a.name for a in plan]
    (run,) = sorted((tmp_path / "one" / "runs").iterdir())
    result = CliRunner().invoke(cli, ["render", str(run), "--out", str(tmp_path / "frames"), "--no-gif"])
    assert result.exit_code == 0, result.output  # the replay with the dinner layout's own grip checks
    assert len(list((tmp_path / "frames").glob("frame-*.png"))) == len(plan) + 1


def test_three_pairs_go_on_the_tray(tmp_path: Path) -> None:
    # LM-cut, the paper's planner: about 4 s of task planning on this instance (43 s before the
    # tray's actions carried a piece the whole way)
    record, _, plan, _ = solve(tmp_path, "three", 3, "{pairs: 3}")
    names = [a.name for a in plan]
    assert record["used_tray"] and "lift-tray" in names and "set-tray-down" in names
    at_settings = ("place-near", "place-far", "serve-from-tray", "serve-from-stack")
    assert sum(names.count(name) for name in at_settings) == 6  # each piece set at its place once
    assert "serve-from-tray" in names
    assert 0 < record["first_plan_cost"] <= record["plan_cost"]  # optimal first, refusals only add


def test_a_bowl_on_a_cup_is_refused_and_becomes_a_fact(tmp_path: Path) -> None:
    # one stack on the tray and expensive moves: the four pieces go in one stack; the first plan
    # (seed 0) puts a bowl on a cup, which the stackability module refuses
    record, trace, plan, kinds = solve(tmp_path, "stack", 0, "{pairs: 2, tray: {slots: 1}, move_cost: 100}")
    first = trace["iterations"][0]["plan"]
    refused = [
        u for i in trace["iterations"] for u in i.get("updates", []) if "cannot stand on" in u["cause"]
    ]
    assert refused and any(f.startswith("(unstackable") for u in refused for f in u["facts"])
    assert any(
        a.startswith("(stack-on-tray") and kinds[a.split()[1]] == BOWL and kinds[a.split()[2]] == CUP
        for a in first
    )
    final_stacks = [(kinds[a.args[0]], kinds[a.args[1]]) for a in plan if a.name == "stack-on-tray"]
    assert (BOWL, CUP) not in final_stacks  # (it may carry everything by hand from where it stood)
    assert record["state_updates"] >= 1


def test_a_cup_on_the_right_is_taken_with_the_right_hand(tmp_path: Path) -> None:
    # seed 2: the cup stands on the robot's right, the bowl on its left, their setting on the right
    _, _, plan, kinds = solve(tmp_path, "right", 2, "{pairs: 1, settings: [[0.34, -0.36]]}")
    cup = next(name for name, kind in kinds.items() if kind == CUP)
    (pick,) = [a for a in plan if a.name.startswith("pick") and a.args[0] == cup]
    assert pick.name == "pick-near" and pick.args[1] == "right"
