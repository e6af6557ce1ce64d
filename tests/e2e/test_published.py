"""The published corpus end to end: a pybullet-planning file imported, checked and run with the
real planners (Fast Downward, OMPL, pybullet) in tabletop-v0, and the result validated."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.results.record import RunRecord
from tests.paths import ROOT

pytestmark = pytest.mark.slow

DATA = ROOT / "tests" / "data" / "pybullet_planning"


def imported_and_run(tmp_path: Path, name: str) -> tuple[RunRecord, dict]:  # type: ignore[type-arg]
    problems = tmp_path / "problems"
    result = CliRunner().invoke(
        cli, ["import", "pybullet-planning", str(DATA / f"{name}.json"), "--out", str(problems)]
    )
    assert result.exit_code == 0 and "1 converted" in result.output, result.output
    config = tmp_path / "run.yaml"
    config.write_text(
        f"experiment: {name}\nproblem: problems/{name}.yaml\ninstance_seeds: [0]\nplanner_seed: 0\n"
        "task_planner: fd-lama-first\nmotion_planner: ompl-rrtconnect\n"
        "limits: {time_s: 120, task_planner_time_s: 20, motion_planner_iterations: 100,"
        " motion_planner_time_s: 10.0}\n",
        encoding="utf-8",
    )
    checked = CliRunner().invoke(cli, ["check", str(config)])
    assert checked.exit_code == 0, checked.output
    ran = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path / "out")])
    assert ran.exit_code == 0, ran.output
    (run,) = sorted((tmp_path / "out" / name / "runs").iterdir())
    record = RunRecord.from_dict(json.loads((run / "result.json").read_text()))
    return record, json.loads((run / "trace.json").read_text())


def test_blocked_is_solved_by_learning_what_surrounds_the_box(tmp_path: Path) -> None:
    record, trace = imported_and_run(tmp_path, "blocked")
    assert record.outcome == "solved" and record.solved, record.reason
    assert record.domain == "tabletop-v0" and record.n_objects == 5
    facts = [f for it in trace["iterations"] for u in it.get("updates", []) for f in u["facts"]]
    # the green box stands among four red ones: a failure names some of them as obstructions
    assert record.state_updates >= 1 and any(f.startswith("(obstructs red_box") for f in facts), facts


def test_holding_any_green_object_and_the_base_back_at_its_start(tmp_path: Path) -> None:
    record, _ = imported_and_run(tmp_path, "exists_hold_obs_0")
    assert record.outcome == "solved" and record.solved, record.reason
    assert record.objects_picked >= 1  # type: ignore[attr-defined]


def test_goal_poses_are_reached_with_their_yaws(tmp_path: Path) -> None:
    record, _ = imported_and_run(tmp_path, "dantam_3")
    assert record.outcome == "solved" and record.solved, record.reason
    assert record.objects_picked >= 1  # type: ignore[attr-defined]


def test_a_kitchen_cleans_at_the_sink_and_cooks_at_the_stove(tmp_path: Path) -> None:
    record, _ = imported_and_run(tmp_path, "sink_stove_2_0")
    assert record.outcome == "solved" and record.solved, record.reason
    # both go to the sink (the one to cook is cleaned first), one to the stove, both back
    assert record.objects_picked == 2  # type: ignore[attr-defined]
    assert record.plan_length >= 16


def test_any_object_of_a_class_in_a_region(tmp_path: Path) -> None:
    """exists_region_1: one of four blue boxes on four tables into a 12 x 15 cm region."""
    record, trace = imported_and_run(tmp_path, "exists_region_1")
    assert record.outcome == "solved" and record.solved, record.reason
    assert record.objects_picked == 1  # type: ignore[attr-defined]
    last = [a for a in trace["iterations"][-1]["plan"] if a.startswith("(putdown")][-1]
    assert last.split()[1].startswith("blue") and last.rstrip(")").endswith(f"gl_{last.split()[1]}")


def run_scene(tmp_path: Path, name: str, data: dict) -> tuple[RunRecord, dict]:  # type: ignore[type-arg]
    """A scene edited from a published one, run once (fd-lama-first, 60 s)."""
    (tmp_path / "problems").mkdir()
    (tmp_path / "problems" / f"{name}.yaml").write_text(yaml.safe_dump(data), encoding="utf-8")
    config = tmp_path / "run.yaml"
    config.write_text(
        f"experiment: {name}\nproblem: problems/{name}.yaml\ninstance_seeds: [0]\nplanner_seed: 0\n"
        "task_planner: fd-lama-first\nmotion_planner: ompl-rrtconnect\nlimits: {time_s: 60}\n",
        encoding="utf-8",
    )
    ran = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path / "out")])
    assert ran.exit_code == 0, ran.output
    (run,) = sorted((tmp_path / "out" / name / "runs").iterdir())
    record = RunRecord.from_dict(json.loads((run / "result.json").read_text()))
    return record, json.loads((run / "trace.json").read_text())


def test_a_goal_that_holds_from_the_start_is_solved_by_the_empty_plan(tmp_path: Path) -> None:
    """simple.yaml with blue_box's goal its own start: the task planner's empty plan, replayed and
    checked, is a solution (a run once ended `no result` here)."""
    data = yaml.safe_load((ROOT / "problems" / "published" / "simple.yaml").read_text(encoding="utf-8"))
    data["goal"] = {"poses": {"blue_box": data["objects"]["blue_box"]["at"]}}
    record, _ = run_scene(tmp_path, "still", data)
    assert record.solved and record.plan_length == 0 and record.objects_picked == 0  # type: ignore[attr-defined]


def test_a_goal_region_taken_by_another_object_teaches_what_stands_there(tmp_path: Path) -> None:
    """simple.yaml with blue_box's goal a 10 cm region where green_box stands: the put-down there
    fails on green_box and says so, `(pdobstructs green_box gl_blue_box)`, and the next plan moves
    it out of the way first (the region's generator once came back empty, teaching nothing)."""
    data = yaml.safe_load((ROOT / "problems" / "published" / "simple.yaml").read_text(encoding="utf-8"))
    x, y, _ = data["objects"]["green_box"]["at"]
    data["regions"] = {"taken": {"surface": "table1", "box": [x - 0.05, x + 0.05, y - 0.05, y + 0.05]}}
    data["objects"]["blue_box"]["at"] = [1.7, 0.45, 0.0]  # clear of green_box: its pick is free
    data["goal"] = {"regions": {"blue_box": "taken"}}
    record, trace = run_scene(tmp_path, "taken", data)
    assert record.outcome == "solved" and record.solved, record.reason
    facts = [f for it in trace["iterations"] for u in it.get("updates", []) for f in u["facts"]]
    assert "(pdobstructs green_box gl_blue_box)" in facts, facts
    assert record.objects_picked == 2  # type: ignore[attr-defined]


def test_two_blocks_in_a_bay_between_walls_trade_places(tmp_path: Path) -> None:
    """invert.yaml: obja stands at the back of a 31 cm bay between two walls, objb in front of it,
    and their goals are each other's halves. The 20 cm hand fits the bay along its axis only, so
    objb's place at the back is drawn there, among what stands there (`hand_room`); the put-down
    fails on obja; once obja stands at its goal in front, the put-down fails on it again and that
    is learnt of obja's goal place (`loc-obstructs`), so the plan puts objb at the back first."""
    data = yaml.safe_load((ROOT / "problems" / "published" / "invert.yaml").read_text(encoding="utf-8"))
    record, trace = run_scene(tmp_path, "invert", data)
    assert record.outcome == "solved" and record.solved, record.reason
    facts = [f for it in trace["iterations"] for u in it.get("updates", []) for f in u["facts"]]
    assert "(pdobstructs obja gl_objb)" in facts and "(loc-obstructs gl_obja gl_objb)" in facts, facts


def test_a_box_held_the_wrong_way_for_its_slot_is_put_down_and_taken_again(tmp_path: Path) -> None:
    """move_regrasp.yaml: green can be taken from its bay only across its 7 cm, and must end turned
    a right angle in a 20 cm slot, where only a grasp across its 3 cm fits the hand. The base-pose
    generator for the slot comes back empty and says why, `(grasp-unfit green gl_green)`, and the
    next plan puts green down elsewhere and picks it again (before: out of time, every reset
    replanning the same plan)."""
    data = yaml.safe_load((ROOT / "problems" / "published" / "move_regrasp.yaml").read_text(encoding="utf-8"))
    record, trace = run_scene(tmp_path, "regrasp", data)
    assert record.outcome == "solved" and record.solved, record.reason
    facts = [f for it in trace["iterations"] for u in it.get("updates", []) for f in u["facts"]]
    assert "(grasp-unfit green gl_green)" in facts, facts
    picks = [a for a in trace["iterations"][-1]["plan"] if a.startswith("(pick green")]
    assert len(picks) >= 2, trace["iterations"][-1]["plan"]
