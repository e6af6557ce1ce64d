"""Resuming a results folder: the same tampbench version only (unless asked), new seeds noted."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench import __version__
from tampbench.cli.main import cli
from tests.paths import DATA

pytestmark = pytest.mark.slow


def test_resume_notes_new_seeds_and_refuses_another_version(tmp_path: Path) -> None:
    config = tmp_path / "open.yaml"
    config.write_text(f"experiment: open\nproblem: {DATA / 'open_table.yaml'}\ninstance_seeds: [0]\n")
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert result.exit_code == 0, result.output
    stored_path = tmp_path / "open" / "config.json"
    stored = json.loads(stored_path.read_text())
    assert stored["packages"]["tampbench"] == __version__ and stored["config"]["instance_seeds"] == [0]
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path), "--seeds", "1"])
    assert result.exit_code == 0, result.output
    stored = json.loads(stored_path.read_text())
    assert stored["config"]["instance_seeds"] == [0, 1] and len(stored["resumed"]) == 1
    (resumption,) = stored["resumed"]
    assert resumption["tampbench"] == __version__ and resumption["date"][:2] == "20"
    assert resumption["execution"] == {"executor": "sequential", "workers": 1}
    assert resumption["machine"]["host"] and resumption["machine"]["memory_mb"] > 100
    # a folder another version made is not resumed unless asked
    stored["packages"]["tampbench"] = "0.0.1"
    stored_path.write_text(json.dumps(stored))
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert (
        result.exit_code == 2
        and "tampbench 0.0.1" in result.output
        and "--resume-other-version" in result.output
    )
    result = CliRunner().invoke(
        cli, ["run", str(config), "--output", str(tmp_path), "--resume-other-version"]
    )
    assert result.exit_code == 0, result.output
    assert "(already done)" in result.output


def test_a_crashed_run_runs_again_on_resume(tmp_path: Path) -> None:
    config = tmp_path / "open.yaml"
    config.write_text(f"experiment: again\nproblem: {DATA / 'open_table.yaml'}\ninstance_seeds: [0]\n")
    assert CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)]).exit_code == 0
    (run,) = (tmp_path / "again" / "runs").iterdir()
    crashed = {**json.loads((run / "result.json").read_text()), "outcome": "crash", "solved": False}
    (run / "result.json").write_text(json.dumps(crashed))  # as if its process had died
    result = CliRunner().invoke(cli, ["run", str(config), "--output", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "ended `crash`: running it again" in result.output
    rows = [json.loads(line) for line in (tmp_path / "again" / "runs.jsonl").read_text().splitlines()]
    assert [r["outcome"] for r in rows] == ["solved"]  # one row, the new one
