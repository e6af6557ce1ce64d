"""What commands print: `--json` on `list` and `check` (for scripts), and no pybullet banner."""

from __future__ import annotations

import json
from pathlib import Path

from click.testing import CliRunner

from tampbench.cli.main import cli
from tests.paths import ROOT


def test_list_json_names_everything_the_text_lists() -> None:
    result = CliRunner().invoke(cli, ["list", "--json"])
    assert result.exit_code == 0, result.output
    document = json.loads(result.output)
    names = {kind: [entry["name"] for entry in entries] for kind, entries in document.items()}
    assert "cluttered-table-v0" in names["domains"] and "fd-lama-first" in names["task_planners"]
    assert "ompl-rrtconnect" in names["motion_planners"] and "no-feedback" in names["approaches"]
    lama = next(e for e in document["task_planners"] if e["name"] == "fd-lama-first")
    assert {"quantified preconditions", "universal effects"} <= set(lama["features"])
    text = CliRunner().invoke(cli, ["list"]).output
    assert all(name in text for entries in names.values() for name in entries)


def test_check_json_lists_the_runs_of_a_run_config_and_of_a_sweep() -> None:
    run = CliRunner().invoke(cli, ["check", str(ROOT / "configs" / "quickstart.yaml"), "--json"])
    assert run.exit_code == 0, run.output
    document = json.loads(run.output)
    assert document["kind"] == "run" and document["variants"] is None and len(document["runs"]) == 5
    assert all(r["objects"] == 20 and r["target"] for r in document["runs"])
    sweep = CliRunner().invoke(cli, ["check", str(ROOT / "configs" / "sweep-small.yaml"), "--json"])
    assert sweep.exit_code == 0, sweep.output
    swept = json.loads(sweep.output)
    assert swept["kind"] == "sweep" and swept["variants"] >= 1 and len(swept["runs"]) >= swept["variants"]


def test_commands_print_no_pybullet_banner(tmp_path: Path) -> None:
    """A real process (the banner is written by pybullet's C code to the process's stderr)."""
    import subprocess
    import sys

    drawer = ROOT / "configs" / "drawer.yaml"
    command = [sys.executable, "-m", "tampbench", "check", str(drawer)]
    done = subprocess.run(command, capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "pybullet build time" not in done.stdout + done.stderr
