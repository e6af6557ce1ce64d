"""`tampbench run` end to end with the real planners: Fast Downward, OMPL and pybullet."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.domains.cluttered_table.spec import instance_from_dict
from tampbench.domains.cluttered_table.validation import validate
from tampbench.interface.trajectory import Segment
from tampbench.results.record import RunRecord
from tampbench.taskplan.pddl import parse_plan
from tests.paths import DATA

pytestmark = pytest.mark.slow


def run_config(config: Path, output: Path, *extra: str) -> str:
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(output), *extra])
    assert result.exit_code == 0, result.output
    return result.output


def only_run(folder: Path) -> Path:
    runs = sorted((folder / "runs").iterdir())
    assert len(runs) == 1
    return runs[0]


@pytest.fixture(scope="module")
def blocked(tmp_path_factory: pytest.TempPathFactory) -> Path:
    output = tmp_path_factory.mktemp("blocked")
    run_config(DATA / "blocked_run.yaml", output)
    return output / "blocked"


def test_blocked_target_is_solved_by_learning_an_obstruction(blocked: Path) -> None:
    run = only_run(blocked)
    record = RunRecord.from_dict(json.loads((run / "result.json").read_text()))
    assert record.outcome == "solved" and record.solved, record.reason
    assert record.state_updates >= 1 and record.task_planner_calls >= 2
    trace = json.loads((run / "trace.json").read_text())
    facts = [f for it in trace["iterations"] for u in it.get("updates", []) for f in u["facts"]]
    assert facts and all(f.startswith("(obstructs ") and f.endswith(" gp_b1)") for f in facts)
    instance = json.loads((run / "request.json").read_text())["instance"]
    ring = {
        o["name"]
        for o in instance["objects"]
        if o["name"] != "b1" and math.hypot(o["x"] - 1.05, o["y"]) < 0.1
    }
    named = {f.split()[1] for f in facts}
    assert named <= ring  # the learned blockers are the real neighbours of b1
    plan = parse_plan((run / "plan.txt").read_text())
    picks = [a.args[0] for a in plan if a.name == "pick"]
    assert picks[-1] == "b1" and set(picks[:-1]) & named
    assert record.objects_moved == len(set(picks) - {"b1"}) >= 1
    tried = [len(it["plan"]) for it in trace["iterations"]]
    assert record.max_plan_length == max(tried) >= record.plan_length > tried[0]  # more than move + pick
    # every task planner call left its PDDL files behind
    calls = sorted((run / "task").iterdir())
    assert len(calls) == record.task_planner_calls
    assert all((c / "domain.pddl").is_file() and (c / "problem.pddl").is_file() for c in calls)
    assert "(obstructs" in (calls[-1] / "problem.pddl").read_text()


def test_result_files_carry_metrics_and_provenance(blocked: Path) -> None:
    rows = list(csv.DictReader((blocked / "runs.csv").open()))
    assert len(rows) == 1
    required = [
        "run_id",
        "problem",
        "instance_seed",
        "planner_seed",
        "task_planner",
        "motion_planner",
        "n_objects",
        "outcome",
        "solved",
        "wall_time_s",
        "task_plan_time_s",
        "motion_plan_time_s",
        "task_planner_calls",
        "state_updates",
        "motion_planner_calls",
        "ik_calls",
        "collision_checks",
        "plan_length",
        "trajectory_length",
        "peak_rss_mb",
    ]
    assert all(column in rows[0] for column in required)
    assert float(rows[0]["peak_rss_mb"]) > 10 and int(rows[0]["collision_checks"]) > 100
    config = json.loads((blocked / "config.json").read_text())
    assert config["config"]["task_planner"] == "fd-lama-first"
    assert config["packages"]["pybullet"] and config["git_commit"]
    machine = config["machine"]
    assert machine["host"] and machine["cpu_model"] and machine["cpus"] >= 1 and machine["memory_mb"] > 100
    assert config["date"][:2] == "20" and config["execution"]["workers"] == 1
    assert "Fast Downward" in config["planners"]["task_planner"]
    assert len((blocked / "runs.jsonl").read_text().splitlines()) == 1


def test_validation_rejects_a_tampered_solution(blocked: Path) -> None:
    run = only_run(blocked)
    instance = instance_from_dict(json.loads((run / "request.json").read_text())["instance"])
    plan = parse_plan((run / "plan.txt").read_text())
    segments = [Segment.from_dict(s) for s in json.loads((run / "trajectory.json").read_text())["segments"]]
    assert validate(instance, plan, segments).valid
    assert "does not reach the goal" in validate(instance, plan[:-1], segments).reason
    # drive the base straight through the table
    through = Segment(0, "(move)", "drive", "base", ((0.15, 0.0, 0.0), (1.05, 0.0, 0.0)))
    report = validate(instance, plan, [through, *segments])
    assert not report.valid and "table" in report.reason
    # skip the grasp: the object is never taken
    no_grasp = [s for s in segments if s.attach != "b1"]
    assert not validate(instance, plan, no_grasp).valid


def test_unblocked_target_is_solved_without_state_update(tmp_path: Path) -> None:
    output = run_config(DATA / "open_run.yaml", tmp_path)
    assert "solved" in output and "replans   0" in output
    record = RunRecord.from_dict(json.loads((only_run(tmp_path / "open") / "result.json").read_text()))
    assert record.solved and record.state_updates == 0 and record.plan_length == 2


def test_one_config_repeats_an_instance_with_several_planner_seeds(tmp_path: Path) -> None:
    data = DATA
    config = tmp_path / "repeat.yaml"
    config.write_text(
        f"experiment: repeat\nproblem: {data / 'open_table.yaml'}\ninstance_seeds: [0]\n"
        "planner_seeds: [0, 3]\nlimits: {time_s: 60}\n",
        encoding="utf-8",
    )
    run_config(config, tmp_path)
    rows = list(csv.DictReader((tmp_path / "repeat" / "runs.csv").open()))
    assert sorted(r["planner_seed"] for r in rows) == ["0", "3"]
    assert all(r["solved"] == "True" and r["instance_seed"] == "0" for r in rows)
    # one seed written either way names the same run (so earlier results resume)
    single = tmp_path / "single.yaml"
    single.write_text(config.read_text().replace("planner_seeds: [0, 3]", "planner_seed: 3"))
    run_config(single, tmp_path / "again")
    (again,) = (tmp_path / "again" / "repeat" / "runs").iterdir()
    assert again.name in {p.name for p in (tmp_path / "repeat" / "runs").iterdir()}


def test_same_seed_twice_gives_the_same_instance_and_plan(tmp_path: Path) -> None:
    config = DATA / "blocked_run.yaml"
    run_config(config, tmp_path / "a")
    run_config(config, tmp_path / "b")
    first, second = only_run(tmp_path / "a" / "blocked"), only_run(tmp_path / "b" / "blocked")
    assert first.name == second.name  # the same run id
    for name in ("request.json", "plan.txt", "trajectory.json"):
        assert (first / name).read_text() == (second / name).read_text(), name


def test_running_again_skips_finished_runs(blocked: Path, tmp_path: Path) -> None:
    output = run_config(DATA / "blocked_run.yaml", blocked.parent)
    assert "(already done)" in output
    assert len((blocked / "runs.jsonl").read_text().splitlines()) == 1


def test_a_run_that_dies_is_recorded_and_the_others_go_on(tmp_path: Path, data_dir: Path) -> None:
    config = tmp_path / "starved.yaml"
    config.write_text(
        f"experiment: starved\nproblem: {data_dir / 'open_table.yaml'}\n"
        "limits: {time_s: 30, memory_mb: 256}\n"
    )
    output = run_config(config, tmp_path)
    record = RunRecord.from_dict(json.loads((only_run(tmp_path / "starved") / "result.json").read_text()))
    assert record.outcome in {"memout", "crash"} and not record.solved
    assert record.outcome in output


def solved_open_table(tmp_path: Path, data_dir: Path, name: str, overrides: str) -> Path:
    """The open table with `overrides` (YAML), run once: its run folder, checked solved."""
    config = tmp_path / f"{name}.yaml"
    config.write_text(
        f"experiment: {name}\nproblem: {data_dir / 'open_table.yaml'}\n"
        f"problem_overrides: {overrides}\nlimits: {{time_s: 60}}\n"
    )
    run_config(config, tmp_path)
    run = only_run(tmp_path / name)
    record = json.loads((run / "result.json").read_text())
    assert record["solved"], record["reason"]
    return run


def test_one_armed_robot_uses_only_that_arm(tmp_path: Path, data_dir: Path) -> None:
    run = solved_open_table(tmp_path, data_dir, "right", "{arms: [right]}")
    plan = parse_plan((run / "plan.txt").read_text())
    assert [a.args[1] for a in plan if a.name == "pick"] == ["right"]
    assert "left - gripper" not in (run / "task" / "call-001" / "problem.pddl").read_text()


def test_a_robot_that_starts_far_from_the_table_drives_to_it(tmp_path: Path, data_dir: Path) -> None:
    """1.85 m from the table's near edge (beyond the 1.6 m band where base poses are drawn): the
    base may go around its start too, so the run drives over and solves."""
    run = solved_open_table(tmp_path, data_dir, "far", "{robot_start: [-1.2, 0.0, 0.0]}")
    assert json.loads((run / "request.json").read_text())["instance"]["robot_start"] == [-1.2, 0.0, 0.0]


def test_a_table_0_8_m_high_lifts_the_torso(tmp_path: Path, data_dir: Path) -> None:
    run = solved_open_table(tmp_path, data_dir, "high", "{table: {height: 0.8}}")
    assert json.loads((run / "request.json").read_text())["instance"]["torso_height"] == pytest.approx(0.88)


def test_render_an_instance_and_a_solution(blocked: Path, tmp_path: Path, data_dir: Path) -> None:
    from PIL import Image

    result = CliRunner().invoke(cli, ["render", str(data_dir / "blocked_table.yaml"), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    with Image.open(tmp_path / "blocked-table-seed0.png") as image:
        assert image.size == (640, 480) and len(image.getcolors(1 << 24) or ()) > 50  # not a blank picture
    result = CliRunner().invoke(cli, ["render", str(only_run(blocked)), "--out", str(tmp_path / "run")])
    assert result.exit_code == 0, result.output
    frames = sorted((tmp_path / "run").glob("frame-*.png"))
    plan_length = len((only_run(blocked) / "plan.txt").read_text().splitlines())
    assert len(frames) == plan_length + 1  # the start, then the end of every action
    with Image.open(tmp_path / "run" / "solution.gif") as gif:
        assert gif.n_frames > 10


def test_a_tampbench_folder_in_the_working_directory_does_not_shadow_the_package(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Started from a clone's parent (which holds a `tampbench/` folder), runs still import the
    installed package: each run's process starts in its own run folder."""
    shadow = tmp_path / "tampbench"
    shadow.mkdir()
    (shadow / "__init__.py").write_text("raise ImportError('the working folder shadowed the package')\n")
    (tmp_path / "table.yaml").write_text("domain: cluttered-table-v0\nobjects: {count: 2}\n")
    (tmp_path / "exp.yaml").write_text("problem: table.yaml\ninstance_seeds: [0]\nlimits: {time_s: 30}\n")
    monkeypatch.chdir(tmp_path)
    output = run_config(Path("exp.yaml"), Path("results"))
    assert "solved" in output, output
    record = RunRecord.from_dict(json.loads(next(Path("results/exp/runs").glob("*/result.json")).read_text()))
    assert record.solved, record.reason


def test_quiet_says_only_the_summary_and_verbose_adds_each_runs_reason(blocked: Path, tmp_path: Path) -> None:
    config = DATA / "blocked_run.yaml"
    quiet = CliRunner().invoke(cli, ["-q", "run", str(config), "--output", str(blocked.parent)])
    assert quiet.exit_code == 0, quiet.output
    assert "(already done)" not in quiet.output and "[1/1]" not in quiet.output
    assert "results:" in quiet.output and "solved rate" in quiet.output
    open_config = DATA / "open_run.yaml"
    verbose = CliRunner().invoke(cli, ["-v", "run", str(open_config), "--output", str(tmp_path)])
    assert verbose.exit_code == 0, verbose.output
    assert "every state collision-free and the goal reached;" in verbose.output
    assert str(tmp_path) in verbose.output.split("[1/1]")[1]  # the run's folder


def test_run_json_prints_only_the_rows(blocked: Path) -> None:
    config = DATA / "blocked_run.yaml"
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(blocked.parent), "--json"])
    assert result.exit_code == 0, result.output
    rows = json.loads(result.output)  # nothing else on standard output
    assert [row["outcome"] for row in rows] == ["solved"] and rows[0]["state_updates"] >= 1


def test_view_writes_one_page_and_opens_an_older_folder_too(blocked: Path, tmp_path: Path) -> None:
    run = only_run(blocked)
    page = tmp_path / "view.html"
    result = CliRunner().invoke(cli, ["view", str(run), "--out", str(page)])
    assert result.exit_code == 0, result.output
    text = page.read_text(encoding="utf-8")
    assert "MeshCat" in text and "<script src" not in text and "http" not in text.split("tampbench-data")[0]
    data = json.loads(text.split("type='application/json'>")[1].split("</script>")[0])
    assert data["run"]["solved"] and data["frame_count"] > 10 and data["moving"]
    assert data["learned_facts"] and len(data["failures"]) >= 1  # the pick failure, with where it happened
    older = tmp_path / "older"
    older.mkdir()
    (older / "request.json").write_text((run / "request.json").read_text())  # no trace, no trajectory
    result = CliRunner().invoke(cli, ["view", str(older)])
    assert result.exit_code == 0, result.output
    data = json.loads(
        (older / "view.html").read_text().split("type='application/json'>")[1].split("</script>")[0]
    )
    assert data["frame_count"] == 1 and data["iterations"] == [] and data["run"]["outcome"] == "no result"
    result = CliRunner().invoke(cli, ["view", str(tmp_path / "older" / "..")])
    assert result.exit_code == 2 and "not a run folder (no request.json)" in result.output


def test_the_report_links_its_runs_to_their_viewers(blocked: Path, tmp_path: Path) -> None:
    out = tmp_path / "report"
    result = CliRunner().invoke(
        cli, ["report", str(blocked), "--out", str(out), "--no-plots", "--no-thumbnails"]
    )
    assert result.exit_code == 0, result.output
    run = only_run(blocked)
    assert (out / "views" / f"{run.name}.html").is_file()
    assert f"href='views/{run.name}.html'" in (out / "runs.html").read_text()
    assert "(runs.html)" in (out / "report.md").read_text()
