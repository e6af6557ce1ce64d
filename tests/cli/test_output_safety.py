"""Nothing is written or deleted outside the results folder the user chose (issue: data loss).

Each test works in a scratch folder T with canary files beside and above the results folder
(`T/canary.txt`, `T/results/canary.txt`, another experiment's results in `T/results/other/`) and
checks that every crafted name is refused with exit 2 and a located message, and that every canary
is intact afterwards.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.errors import ConfigError
from tampbench.results.folder import MARKER, claim, inside, remove_results, results_folder
from tampbench.results.store import ResultStore

PROBLEM = "domain: cluttered-table-v0\nobjects: {count: 2}\ntarget: random\n"
LIMITS = "limits: {time_s: 30, task_planner_time_s: 10}\n"


class Scratch:
    def __init__(self, root: Path) -> None:
        self.root = root
        self.results = root / "results"
        self.other = self.results / "other"
        self.other.mkdir(parents=True)
        (self.other / MARKER).write_text("{}\n")
        (self.other / "runs.csv").write_text("other experiment\n")
        (root / "canary.txt").write_text("beside\n")
        (self.results / "canary.txt").write_text("inside the output folder\n")
        (root / "table.yaml").write_text(PROBLEM)

    def write(self, name: str, text: str) -> Path:
        path = self.root / name
        path.write_text(text)
        return path

    def snapshot(self) -> dict[str, str]:
        return {
            str(p.relative_to(self.root)): p.read_text()
            for p in sorted(self.root.rglob("*"))
            if p.is_file() and not p.is_symlink()
        }


@pytest.fixture
def scratch(tmp_path: Path) -> Scratch:
    return Scratch(tmp_path)


def refused(scratch: Scratch, args: list[str], *expected: str) -> str:
    before = scratch.snapshot()
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    for text in expected:
        assert text in result.output, result.output
    assert scratch.snapshot() == before
    return result.output


def test_experiment_dotdot_with_overwrite_deletes_nothing(scratch: Scratch) -> None:
    config = scratch.write("escape.yaml", f"experiment: '..'\nproblem: table.yaml\n{LIMITS}")
    refused(
        scratch,
        ["run", str(config), "--output", str(scratch.results), "--overwrite"],
        "escape.yaml: experiment: must be a plain name",
    )


def test_config_stem_dotdot_is_refused(scratch: Scratch) -> None:
    config = scratch.write("...yaml", f"problem: table.yaml\n{LIMITS}")
    refused(
        scratch,
        ["run", str(config), "--output", str(scratch.results), "--overwrite"],
        "...yaml: experiment: missing, and the file's name cannot stand in for it",
    )


def test_experiment_dot_with_overwrite_keeps_the_output_folder(scratch: Scratch) -> None:
    config = scratch.write("dot.yaml", f"experiment: '.'\nproblem: table.yaml\n{LIMITS}")
    refused(
        scratch,
        ["run", str(config), "--output", str(scratch.results), "--overwrite"],
        "dot.yaml: experiment: must be a plain name",
    )


@pytest.mark.parametrize("name", ["a/b", "/abs", "with space", "x" * 101, "nul\x00", "-dash", ""])
def test_other_unsafe_experiment_names(scratch: Scratch, name: str) -> None:
    config = scratch.write("bad.yaml", f"experiment: {json.dumps(name)}\nproblem: table.yaml\n{LIMITS}")
    refused(
        scratch,
        ["run", str(config), "--output", str(scratch.results), "--overwrite"],
        "bad.yaml: experiment: must be a plain name",
    )


def test_sweep_dotdot_is_refused(scratch: Scratch) -> None:
    sweep = scratch.write(
        "sweep.yaml", f"sweep: '..'\n{LIMITS}problems:\n  - file: table.yaml\ninstance_seeds: [0]\n"
    )
    refused(
        scratch,
        ["sweep", str(sweep), "--output", str(scratch.results), "--no-progress"],
        "sweep.yaml: sweep: must be a plain name",
    )


def test_sweep_file_stem_dotdot_is_refused(scratch: Scratch) -> None:
    sweep = scratch.write("...yaml", f"{LIMITS}problems:\n  - file: table.yaml\ninstance_seeds: [0]\n")
    refused(scratch, ["sweep", str(sweep), "--output", str(scratch.results)], "sweep: missing")


@pytest.mark.parametrize("name", ["../../../esc", "/tmp/esc", "a/b", ".."])
def test_problem_name_that_leads_out_is_refused(scratch: Scratch, name: str) -> None:
    scratch.write("table.yaml", f"name: {name!r}\n{PROBLEM}")
    config = scratch.write("exp.yaml", f"problem: table.yaml\n{LIMITS}")
    refused(
        scratch,
        ["run", str(config), "--output", str(scratch.results)],
        "table.yaml: name: must be a plain name",
    )
    refused(
        scratch,
        ["render", str(scratch.root / "table.yaml"), "--out", str(scratch.results / "pictures")],
        "table.yaml: name: must be a plain name",
    )


def test_problem_file_stem_that_is_no_name_is_refused(scratch: Scratch) -> None:
    scratch.write("...yaml", PROBLEM)
    config = scratch.write("exp.yaml", f"problem: ...yaml\n{LIMITS}")
    refused(scratch, ["run", str(config), "--output", str(scratch.results)], "name: missing")


@pytest.mark.parametrize("name", ["../x", "B1", "has space", "(b1)", "b\u00e9"])
def test_object_names_must_be_pddl_names(scratch: Scratch, name: str) -> None:
    scratch.write(
        "table.yaml",
        "domain: cluttered-table-v0\ntarget: b2\nobjects:\n  fixed:\n"
        f"    - {{name: {name!r}, x: 0.6, y: 0.0}}\n    - {{name: b2, x: 0.6, y: 0.2}}\n",
    )
    config = scratch.write("exp.yaml", f"problem: table.yaml\n{LIMITS}")
    refused(
        scratch,
        ["run", str(config), "--output", str(scratch.results)],
        "objects -> fixed[0] -> name: must be a PDDL name",
    )


def test_overwrite_refuses_a_folder_tampbench_did_not_make(scratch: Scratch) -> None:
    mine = scratch.results / "exp"
    mine.mkdir()
    (mine / "thesis.tex").write_text("years of work\n")
    config = scratch.write("exp.yaml", f"problem: table.yaml\n{LIMITS}")
    refused(
        scratch,
        ["run", str(config), "--output", str(scratch.results), "--overwrite"],
        "was not made by tampbench",
    )
    refused(scratch, ["run", str(config), "--output", str(scratch.results)], "was not made by tampbench")


def test_overwrite_never_follows_a_symlink(scratch: Scratch) -> None:
    elsewhere = scratch.root / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / MARKER).write_text("{}\n")
    (elsewhere / "precious.txt").write_text("keep\n")
    os.symlink(elsewhere, scratch.results / "exp")
    config = scratch.write("exp.yaml", f"problem: table.yaml\n{LIMITS}")
    refused(scratch, ["run", str(config), "--output", str(scratch.results), "--overwrite"], "symbolic link")
    assert (elsewhere / "precious.txt").read_text() == "keep\n"


def test_output_that_is_a_file_is_refused(scratch: Scratch) -> None:
    config = scratch.write("exp.yaml", f"problem: table.yaml\n{LIMITS}")
    refused(scratch, ["run", str(config), "--output", str(scratch.root / "canary.txt")], "is not a folder")


@pytest.mark.slow
def test_overwrite_of_a_real_experiment_removes_that_experiment_only(scratch: Scratch) -> None:
    config = scratch.write("exp.yaml", f"problem: table.yaml\ninstance_seeds: [0]\n{LIMITS}")
    args = ["run", str(config), "--output", str(scratch.results)]
    first = CliRunner().invoke(cli, args)
    assert first.exit_code == 0, first.output
    folder = scratch.results / "exp"
    assert (folder / MARKER).is_file() and (folder / "runs.csv").is_file()
    (folder / "stale.txt").write_text("from the first run\n")
    before = {k: v for k, v in scratch.snapshot().items() if not k.startswith("results/exp/")}
    second = CliRunner().invoke(cli, [*args, "--overwrite"])
    assert second.exit_code == 0, second.output
    assert not (folder / "stale.txt").exists()
    assert (folder / "runs.csv").read_text().count("\n") == 2  # header + the one fresh run
    after = {k: v for k, v in scratch.snapshot().items() if not k.startswith("results/exp/")}
    assert after == before


# the folder module itself ------------------------------------------------------------------
def test_inside_refuses_paths_that_lead_out(tmp_path: Path) -> None:
    assert inside(tmp_path, tmp_path / "a" / "b") == (tmp_path / "a" / "b").resolve()
    for path in (tmp_path / ".." / "x", Path("/etc/passwd"), tmp_path / "a" / ".." / ".." / "y"):
        with pytest.raises(ConfigError, match="outside"):
            inside(tmp_path, path)


def test_a_runs_symlink_out_of_the_folder_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "exp"
    claim(folder, "experiment")
    (tmp_path / "elsewhere").mkdir()
    os.symlink(tmp_path / "elsewhere", folder / "runs")
    with pytest.raises(ConfigError, match="outside"):
        ResultStore(folder).run_folder("table-s0-abc")


@pytest.mark.parametrize("run_id", ["..", "../x", "/abs", "a/b", "."])
def test_unsafe_run_ids_are_refused(tmp_path: Path, run_id: str) -> None:
    with pytest.raises(ConfigError, match="run id must be a plain name"):
        ResultStore(tmp_path).run_folder(run_id)


def test_remove_results_checks_place_and_marker(tmp_path: Path) -> None:
    output = tmp_path / "results"
    folder = results_folder(output, "exp")
    claim(folder, "experiment")
    nested = folder / "deeper"
    nested.mkdir()
    (nested / MARKER).write_text("{}\n")
    with pytest.raises(ConfigError, match="does not lie directly inside"):
        remove_results(nested, output)
    with pytest.raises(ConfigError, match="does not lie directly inside"):
        remove_results(output, output)
    (folder / "runs").mkdir()
    (folder / "runs.csv").write_text("x\n")
    remove_results(folder, output)
    # the results are gone; the folder, its marker and its lock file (which the caller holds) stay
    assert sorted(p.name for p in folder.iterdir()) == [MARKER] and output.is_dir()
    remove_results(folder, output)  # nothing there: nothing to do
    remove_results(output / "missing", output)
