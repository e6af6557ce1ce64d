"""Plugins by entry points: the example plugin package (`examples/tampbench-example-plugin`),
installed into a folder of this test, is listed, checked and run by the real `tampbench` with the
real planners; a plugin that cannot be imported or that takes a built-in name is named, not a
traceback."""

from __future__ import annotations

import csv
import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.paths import ROOT

PLUGIN = ROOT / "examples" / "tampbench-example-plugin"


def tampbench(site: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """`tampbench ARGS` in a new process that sees the packages installed in `site`."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run(
        [sys.executable, "-m", "tampbench", *args], capture_output=True, text=True, env=env, timeout=300
    )


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("plugin-site")
    source = tmp_path_factory.mktemp("plugin-source") / PLUGIN.name
    shutil.copytree(PLUGIN, source, ignore=shutil.ignore_patterns("build", "*.egg-info"))  # builds there
    command = [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(folder)]
    if importlib.util.find_spec("setuptools") is not None:
        command.append("--no-build-isolation")  # no download of the build backend
    subprocess.run([*command, str(source)], check=True, capture_output=True, timeout=300)
    return folder


def fake_distribution(site: Path, name: str, entry_points: str) -> None:
    """A distribution in `site` that declares `entry_points` and nothing else."""
    info = site / f"{name}-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.1\n", encoding="utf-8")
    (info / "entry_points.txt").write_text(entry_points, encoding="utf-8")


@pytest.mark.slow
def test_the_example_plugin_is_listed_checked_and_run(site: Path, tmp_path: Path) -> None:
    listed = tampbench(site, "list", "--json")
    assert listed.returncode == 0, listed.stderr
    document = json.loads(listed.stdout)
    domains = {d["name"]: d["summary"] for d in document["domains"]}
    planners = {p["name"]: p["summary"] for p in document["task_planners"]}
    assert "plugin of tampbench-example-plugin" in domains["example-row-v0"]
    assert "lazy greedy" in planners["example-fd-lazy-greedy"]
    assert "cluttered-table-v0" in domains and "fd-lama-first" in planners  # the built-ins stay

    config = PLUGIN / "configs" / "row.yaml"
    checked = tampbench(site, "check", str(config), "--json")
    assert checked.returncode == 0, checked.stderr
    runs = json.loads(checked.stdout)["runs"]
    assert [r["domain"] for r in runs] == ["example-row-v0"] and runs[0]["objects"] == 3

    ran = tampbench(site, "run", str(config), "-o", str(tmp_path))
    assert ran.returncode == 0, ran.stdout + ran.stderr
    with (tmp_path / "example-row" / "runs.csv").open(newline="", encoding="utf-8") as handle:
        (row,) = csv.DictReader(handle)
    assert row["outcome"] == "solved" and row["task_planner"] == "example-fd-lazy-greedy"
    assert row["domain"] == "example-row-v0"


def test_a_plugin_that_cannot_be_imported_is_named(tmp_path: Path) -> None:
    fake_distribution(tmp_path, "broken-plugin", "[tampbench.task_planners]\nbroken = no_such_module:make\n")
    listed = tampbench(tmp_path, "list")
    assert listed.returncode == 0, listed.stderr
    line = next(line for line in listed.stdout.splitlines() if line.strip().startswith("broken"))
    assert "broken-plugin" in line and "cannot be loaded" in line and "no_such_module" in line
    config = tmp_path / "run.yaml"
    config.write_text(
        f"problem: {ROOT / 'problems' / 'cluttered_table.yaml'}\ntask_planner: broken\n", encoding="utf-8"
    )
    checked = tampbench(tmp_path, "check", str(config))
    assert checked.returncode == 2 and "Traceback" not in checked.stderr, checked.stderr
    assert "broken-plugin" in checked.stderr and "cannot be loaded" in checked.stderr


def test_a_plugin_cannot_take_a_built_in_name(tmp_path: Path) -> None:
    fake_distribution(
        tmp_path, "greedy-plugin", "[tampbench.domains]\ncluttered-table-v0 = somewhere:DOMAIN\n"
    )
    listed = tampbench(tmp_path, "list", "--json")
    assert listed.returncode == 0, listed.stderr
    assert "greedy-plugin is ignored" in listed.stderr
    summary = {d["name"]: d["summary"] for d in json.loads(listed.stdout)["domains"]}["cluttered-table-v0"]
    assert "plugin" not in summary
