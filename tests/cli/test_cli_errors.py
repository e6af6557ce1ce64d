"""Every user-facing configuration error: a located message, exit code 2, no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text)
    return path


@pytest.fixture
def problem(tmp_path: Path) -> Path:
    return write(tmp_path, "table.yaml", "domain: cluttered-table-v0\nobjects: {count: 3}\n")


def check(tmp_path: Path, config: str, *expected: str) -> str:
    path = write(tmp_path, "config.yaml", config)
    result = CliRunner().invoke(cli, ["check", str(path)])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    for text in expected:
        assert text in result.output
    return result.output


def test_missing_config_file(tmp_path: Path) -> None:
    result = CliRunner().invoke(cli, ["run", str(tmp_path / "nope.yaml")])
    assert result.exit_code == 2
    assert "nope.yaml: file not found" in result.output


def test_invalid_yaml(tmp_path: Path) -> None:
    check(tmp_path, "problem: [unclosed\n", "config.yaml: not valid YAML at line")


def test_unknown_key_with_suggestion(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\ntask_planer: fd-lama-first\n",
        "config.yaml: task_planer: unknown key (did you mean `task_planner`?)",
    )


def test_unknown_planner_with_suggestion(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\ntask_planner: fd-lama-frist\n",
        "task_planner: unknown task planner `fd-lama-frist` (did you mean `fd-lama-first`?)",
    )


def test_unknown_motion_planner(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\nmotion_planner: rrtconnect\n",
        "unknown motion planner `rrtconnect` (did you mean `ompl-rrtconnect`",
    )


def test_wrong_type(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\nlimits: {{time_s: soon}}\n",
        "limits -> time_s: expected a number, got a string ('soon')",
    )


def test_impossible_value(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\nlimits: {{time_s: -5}}\n",
        "limits -> time_s: must be > 0, got -5.0",
    )


def test_missing_problem_file(tmp_path: Path) -> None:
    check(tmp_path, "problem: missing.yaml\n", "problem: file not found")


def test_missing_required_key(tmp_path: Path) -> None:
    check(tmp_path, "experiment: x\n", "config.yaml: problem: missing (expected a string)")


def test_unsupported_planner_for_domain(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\ntask_planner: fd-seq-opt-lmcut\n",
        "planner `fd-seq-opt-lmcut` does not support: quantified preconditions "
        "(needed by domain `cluttered-table-v0`)",
    )
    check(
        tmp_path,
        f"problem: {problem.name}\ntask_planner: pyperplan-gbf-hff\n",
        "planner `pyperplan-gbf-hff` does not support: negative preconditions, quantified "
        "preconditions, universal effects",
    )


def test_unknown_domain(tmp_path: Path) -> None:
    write(tmp_path, "bad.yaml", "domain: cluttered-tabel-v0\n")
    check(
        tmp_path,
        "problem: bad.yaml\n",
        "bad.yaml: domain: unknown domain `cluttered-tabel-v0` (did you mean `cluttered-table-v0`?)",
    )


def test_problem_override_errors_name_both_files(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\nproblem_overrides: {{objects: {{count: -1}}}}\n",
        "table.yaml (with overrides from",
        "objects -> count: must be >= 1",
    )


def test_instance_that_cannot_be_generated(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\nproblem_overrides: {{objects: {{count: 400}}}}\n",
        "cannot fit",
    )


def test_bad_seeds_option(tmp_path: Path, problem: Path) -> None:
    path = write(tmp_path, "config.yaml", f"problem: {problem.name}\n")
    result = CliRunner().invoke(cli, ["run", str(path), "--seeds", "a,b"])
    assert result.exit_code == 2 and "--seeds: expected comma-separated integers" in result.output


def test_debug_shows_the_traceback(tmp_path: Path) -> None:
    result = CliRunner().invoke(cli, ["--debug", "check", str(tmp_path / "nope.yaml")])
    assert result.exit_code != 0 and result.exception is not None


@pytest.mark.parametrize(
    ("drawer", "expected"),
    [
        ("cabinet: {travel: 0.5}", "cabinet -> travel: must be less than the depth"),
        ("inner: {depth: [0.05, 0.9]}", "inner -> depth: must lie within"),
        ("outer: {distance: 2.0}", "outer -> distance: must lie within"),
        ("inner: {colour: red}", "inner -> colour"),
        ("goal: nowhere", "goal: expected `held` or a mapping"),
        ("goal: {region: {center: [5.0, 5.0], size: [0.2, 0.2]}}", "goal -> region: must be a box"),
    ],
)
def test_drawer_spec_errors_are_located(tmp_path: Path, drawer: str, expected: str) -> None:
    write(tmp_path, "drawer.yaml", f"domain: drawer-v0\n{drawer}\n")
    check(tmp_path, "experiment: x\nproblem: drawer.yaml\n", "drawer.yaml", expected)


@pytest.mark.parametrize(
    ("dinner", "expected"),
    [
        ("pairs: 5", "pairs: at most 4"),
        ("pairs: 0", "pairs: must be >= 1"),
        ("room_distance: 1.0", "room_distance: must leave at least 1 m"),
        ("pieces: {cup: {diameter: 0.08}}", "pieces -> cup -> diameter: cups are taken from above"),
        ("pieces: {fixed: [{cup: [0.4, 0.4]}]}", "pieces -> fixed -> 0 -> bowl: missing"),
        ("settings: [[0.34, 0.1]]", "settings -> 0: the bowl at lateral 0.1 would stand where the tray"),
        ("settings: [[0.34, 0.66]]", "settings -> 0: bowl or cup off the dining table"),
        ("tray: {slot: 2}", "tray -> slot"),
        ("pairs: 4\npieces: {lateral: [0.3, 0.32]}", "could not place 8 cups and bowls"),
    ],
)
def test_dinner_spec_errors_are_located(tmp_path: Path, dinner: str, expected: str) -> None:
    write(tmp_path, "dinner.yaml", f"domain: dinner-layout-v0\n{dinner}\n")
    where = "" if expected.startswith("could not place") else "dinner.yaml"  # generation names the problem
    check(tmp_path, "experiment: x\nproblem: dinner.yaml\n", where, expected)


def test_duplicate_keys_are_refused(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\nlimits: {{time_s: 5}}\nlimits: {{time_s: 50}}\n",
        "config.yaml: not valid YAML at line 3, column 1: the key `limits` appears twice",
    )


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf"])
def test_non_finite_numbers_are_refused(tmp_path: Path, problem: Path, value: str) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\nlimits: {{time_s: {value}}}\n",
        "limits -> time_s: expected finite",
    )
    write(tmp_path, "table.yaml", f"domain: cluttered-table-v0\ntable: {{center: [{value}, 0.0]}}\n")
    check(tmp_path, f"problem: {problem.name}\n", "table.yaml: table -> center: expected finite numbers")


def test_invalid_utf8_is_refused(tmp_path: Path) -> None:
    (tmp_path / "config.yaml").write_bytes(b"problem: \xff\xfe\n")
    result = CliRunner().invoke(cli, ["check", str(tmp_path / "config.yaml")])
    assert result.exit_code == 2 and "config.yaml: not UTF-8 text" in result.output


def test_repeated_seeds_are_refused(tmp_path: Path, problem: Path) -> None:
    check(
        tmp_path,
        f"problem: {problem.name}\ninstance_seeds: [0, 0]\n",
        "instance_seeds: seeds must be distinct",
    )


def test_zero_workers_are_refused(tmp_path: Path, problem: Path) -> None:
    sweep = write(tmp_path, "sweep.yaml", f"problems:\n  - file: {problem.name}\ninstance_seeds: [0]\n")
    result = CliRunner().invoke(cli, ["sweep", str(sweep), "--workers", "0", "--output", str(tmp_path / "r")])
    assert result.exit_code == 2 and "--workers must be >= 1, got 0" in result.output
    assert not (tmp_path / "r").exists()


def test_check_reads_a_sweep_file_without_running_it(tmp_path: Path, problem: Path) -> None:
    sweep = write(
        tmp_path,
        "sweep.yaml",
        f"problems:\n  - file: {problem.name}\n    parameters: {{objects.count: [2, 3]}}\n"
        "instance_seeds: [0, 1]\ntask_planners: [fd-lama-first, fd-ff-ehc]\n",
    )
    result = CliRunner().invoke(cli, ["check", str(sweep)])
    assert result.exit_code == 0, result.output
    assert "sweep.yaml: ok, a sweep of 2 problem variants, 8 runs" in result.output
    assert not (tmp_path / "results").exists()


def test_a_huge_grid_is_refused_before_anything_is_generated(tmp_path: Path, problem: Path) -> None:
    values = list(range(1, 120))
    sweep = write(
        tmp_path,
        "sweep.yaml",
        f"problems:\n  - file: {problem.name}\n    parameters: {{objects.count: {values}, "
        f"objects.height: {[0.12 + i / 10000 for i in range(100)]}}}\n",
    )
    for command in (["check", str(sweep)], ["sweep", str(sweep), "--output", str(tmp_path / "r")]):
        result = CliRunner().invoke(cli, command)
        assert result.exit_code == 2, result.output
        assert "problems[0] -> parameters: a grid of 11900 problem variants; at most 10000" in result.output


@pytest.mark.parametrize(
    ("request_text", "expected"),
    [
        (None, "not a run folder (no request.json)"),
        ("{not json", "cannot be read as JSON"),
        ('{"domain": "nope-v0", "instance": {}}', "unknown domain `nope-v0`"),
        ('{"domain": "cluttered-table-v0", "instance": {"x": 1}}', "is not one this version reads"),
    ],
)
def test_view_of_a_folder_it_cannot_read(tmp_path: Path, request_text: str | None, expected: str) -> None:
    run = tmp_path / "run"
    run.mkdir()
    if request_text is not None:
        (run / "request.json").write_text(request_text)
    result = CliRunner().invoke(cli, ["view", str(run), "--out", str(tmp_path / "out" / "view.html")])
    assert result.exit_code == 2 and expected in result.output, result.output
    assert "Traceback" not in result.output and not (tmp_path / "out").exists()
