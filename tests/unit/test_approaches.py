"""The approaches registry: the interface layer and its baselines, with fakes and end to end."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.approaches.registry import APPROACHES, approach_function
from tampbench.cli.main import cli
from tampbench.interface.settings import InterfaceSettings
from tampbench.outcomes import Outcome
from tampbench.results.record import RunRecord
from tampbench.taskplan.base import TaskPlanResult, TaskStatus
from tampbench.taskplan.pddl import Problem
from tests.paths import DATA
from tests.unit.test_tryrefine import START, GridRefiner, _toy_domain, plan_of


def _run_approach(name: str, bad: set[tuple[str, int]], tmp_path: Path, **settings: object):  # type: ignore[no-untyped-def]
    problem = Problem("p", _toy_domain(), {}, frozenset(), ())
    asked: list[frozenset] = []  # type: ignore[type-arg]

    def plan_task(task: Problem, limit: float) -> TaskPlanResult:
        asked.append(task.init)
        plan = plan_of("a", "b") if ("blocked", "x") not in task.init else plan_of("c")
        return TaskPlanResult(TaskStatus.SOLVED, plan, 0.0, 0, str(tmp_path))

    refiner = GridRefiner(bad)
    result = approach_function(name)(
        problem,
        refiner,
        START,
        plan_task,
        settings=InterfaceSettings(**settings),  # type: ignore[arg-type]
        seed=0,
        deadline=time.perf_counter() + 10,
        task_time_limit_s=1,
    )
    return result, asked


def test_the_three_approaches_are_registered() -> None:
    assert APPROACHES.names() == ["error-free-only", "interface-layer", "no-feedback"]
    output = CliRunner().invoke(cli, ["list"]).output
    assert "approaches:" in output and "no-feedback" in output


@pytest.mark.parametrize("name", ["no-feedback", "error-free-only"])
def test_baselines_learn_nothing_and_never_replan(name: str, tmp_path: Path) -> None:
    """Step b always fails: the interface layer replans around it, the baselines reseed until their
    reset budget is spent, asking the task planner once."""
    result, asked = _run_approach(name, {("b", 0), ("b", 1), ("b", 2)}, tmp_path, max_resets=3)
    assert result.failure is Outcome.MOTION_FAILED and result.resets == 4
    assert len(asked) == 1 and result.task_planner_calls == 1
    assert result.state_updates == 0 and result.learned_facts == []
    assert all("updates" not in it for it in result.trace)
    assert [it["epoch"] for it in result.trace] == [0, 1, 2, 3]


def test_the_interface_layer_replans_where_the_baselines_fail(tmp_path: Path) -> None:
    result, asked = _run_approach("interface-layer", {("b", 0), ("b", 1), ("b", 2)}, tmp_path, max_resets=3)
    assert result.failure is None and [a.name for a in result.plan] == ["a", "c"]
    assert len(asked) == 2


@pytest.mark.parametrize("name", ["interface-layer", "no-feedback", "error-free-only"])
def test_every_approach_refines_a_plan_that_works(name: str, tmp_path: Path) -> None:
    result, _ = _run_approach(name, {("b", 0)}, tmp_path)
    assert result.failure is None and [a.name for a in result.plan] == ["a", "b"]


def test_an_unknown_approach_is_a_located_error(tmp_path: Path) -> None:
    config = tmp_path / "run.yaml"
    config.write_text(f"problem: {DATA / 'open_table.yaml'}\napproach: no-feedbak\n")
    result = CliRunner().invoke(cli, ["check", str(config)])
    assert result.exit_code == 2
    assert "approach" in result.output and "did you mean `no-feedback`" in result.output
    assert "Traceback" not in result.output


@pytest.mark.slow
def test_sweep_over_approaches_on_the_blocked_table(tmp_path: Path) -> None:
    """The paper's claim in miniature, with the real planners: only the interface layer learns that
    b1's neighbours obstruct it; no-feedback refines the first plan (pick b1) until its budget ends."""
    sweep = tmp_path / "approaches.yaml"
    sweep.write_text(
        "sweep: approaches\n"
        f"problems: [{{file: {DATA / 'blocked_table.yaml'}}}]\n"
        "approaches: [interface-layer, no-feedback]\n"
        "instance_seeds: [0]\n"
        "limits: {time_s: 60}\n"
        "interface: {max_resets: 1}\n"
    )
    result = CliRunner().invoke(
        cli, ["sweep", str(sweep), "--output", str(tmp_path / "out"), "--workers", "2", "--no-progress"]
    )
    assert result.exit_code == 0, result.output
    runs = sorted((tmp_path / "out" / "approaches" / "runs").iterdir())
    records = {}
    for run in runs:
        record = RunRecord.from_dict(json.loads((run / "result.json").read_text()))
        assert f"-{record.approach}-" in record.run_id
        records[record.approach] = record
    assert set(records) == {"interface-layer", "no-feedback"}
    assert records["interface-layer"].solved and records["interface-layer"].state_updates >= 1
    baseline = records["no-feedback"]
    assert baseline.outcome == "motion-failed" and baseline.task_planner_calls == 1
    assert baseline.state_updates == 0 and baseline.resets == 2
    header = (tmp_path / "out" / "approaches" / "runs.csv").read_text().splitlines()[0]
    assert "approach" in header.split(",")
