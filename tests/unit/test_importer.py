"""`tampbench import pybullet-planning` on source files kept as test data
(tests/data/pybullet_planning/, with their provenance): converted files read back as tabletop-v0
problems, refusals with their reasons, nothing written over a file the importer did not write."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.config.problem import load_problem
from tampbench.importers.corpus import import_files
from tampbench.importers.pybullet_planning import COMMIT, Converted, Refused, convert_file
from tests.paths import ROOT

DATA = ROOT / "tests" / "data" / "pybullet_planning"
PUBLISHED = ROOT / "problems" / "published"


def test_a_converted_file_reads_back_as_its_scene(tmp_path: Path) -> None:
    result = convert_file(DATA / "simple.json")
    assert isinstance(result, Converted)
    path = tmp_path / "simple.yaml"
    path.write_text(result.text, encoding="utf-8")
    problem = load_problem(path)
    spec = problem.spec
    assert problem.domain.name == "tabletop-v0"
    assert {s.name for s in spec.surfaces} == {"table1", "table2"}
    # table1 stands turned by 90 degrees: its 1.5 m side runs along y
    table1 = next(s for s in spec.surfaces if s.name == "table1")
    assert table1.size == pytest.approx((0.61, 1.503), abs=1e-3)
    assert table1.height == pytest.approx(0.768, abs=1e-3)
    blue = next(o for o in spec.objects if o.name == "blue_box")
    source = json.loads((DATA / "simple.json").read_text())
    body = next(b for b in source["bodies"] if b["name"] == "blue_box")
    q = body["quat"]  # {w, x, y, z}: the yaw of the box as the file has it
    assert blue.yaw == pytest.approx(math.atan2(2 * q["w"] * q["z"], 1 - 2 * q["z"] ** 2), abs=1e-4)
    assert blue.shape == "box" and blue.dims == pytest.approx((0.035, 0.025, 0.1))
    assert spec.goal.regions == (("blue_box", "blue_goal"),)
    assert spec.source["commit"] == COMMIT and spec.source["path"] == "problems/json/simple.json"
    assert any("floor slab" in a for a in spec.approximations)


def test_a_thick_floor_slab_is_left_out_like_a_thin_one(tmp_path: Path) -> None:
    # move.json's `floor` is a 10 cm slab whose top is the floor (z = 0): not an obstacle (kept,
    # it stood under every base pose and no base motion was ever certified clear of the scene)
    result = convert_file(DATA / "move.json")
    assert isinstance(result, Converted)
    path = tmp_path / "move.yaml"
    path.write_text(result.text, encoding="utf-8")
    spec = load_problem(path).spec
    assert "floor" not in {o.name for o in spec.obstacles}
    assert "`floor`: its floor slab left out (the robot stands on z = 0)" in spec.approximations
    assert {o.name for o in spec.obstacles} >= {s.name for s in spec.surfaces}


def test_a_holding_goal_of_a_class_names_its_objects() -> None:
    result = convert_file(DATA / "exists_hold_obs_0.json")
    assert isinstance(result, Converted)
    assert "holding: {class: green, objects: [green1, green2]}" in result.text
    assert "config: initial" in result.text
    assert any("is a surface" in a for a in result.approximations)  # green2 stands on table2


def test_a_region_goal_of_a_class_names_its_objects(tmp_path: Path) -> None:
    result = convert_file(DATA / "exists_region_1.json")
    assert isinstance(result, Converted)
    path = tmp_path / "exists_region_1.yaml"
    path.write_text(result.text, encoding="utf-8")
    goal = load_problem(path).spec.goal
    members = ("blue1-1", "blue2-1", "blue3-1", "blue4-1")
    assert goal.class_regions == (("blue", "blue_goal", members),) and goal.regions == ()
    assert goal.region_of("blue3-1") == "blue_goal"


@pytest.mark.parametrize(
    ("name", "reason"),
    [
        ("simple_namo", "objects to push along the floor"),
        ("stacking", "a stacking goal (`goal_stackings`): not supported by tabletop-v0 yet"),
    ],
)
def test_refusals_say_why(name: str, reason: str) -> None:
    result = convert_file(DATA / f"{name}.json")
    assert isinstance(result, Refused) and reason in result.reason


def test_an_object_too_wide_for_the_gripper_is_narrowed_and_says_so(tmp_path: Path) -> None:
    result = convert_file(DATA / "move.json")
    assert isinstance(result, Converted)
    assert any("`objb` narrowed from 10.0 x 10.0 cm" in a for a in result.approximations)
    path = tmp_path / "move.yaml"
    path.write_text(result.text, encoding="utf-8")
    objb = next(o for o in load_problem(path).spec.objects if o.name == "objb")
    assert [2 * d for d in objb.dims[:2]] == pytest.approx([0.07, 0.07])


def test_bad_files_are_refused_not_raised(tmp_path: Path) -> None:
    (tmp_path / "notjson.json").write_text("{", encoding="utf-8")
    (tmp_path / "notask.json").write_text('{"bodies": []}', encoding="utf-8")
    body = json.loads((DATA / "simple.json").read_text())
    body["bodies"][3]["quat"] = {"w": 0, "x": 0, "y": 0, "z": 0}
    (tmp_path / "zeroquat.json").write_text(json.dumps(body), encoding="utf-8")
    reasons = {p.stem: convert_file(p) for p in sorted(tmp_path.glob("*.json"))}
    assert all(isinstance(r, Refused) for r in reasons.values())
    assert reasons["notjson"].reason.startswith("not JSON")  # type: ignore[union-attr]
    assert "expected a mapping with `bodies`" in reasons["notask"].reason  # type: ignore[union-attr]
    assert "a zero quaternion" in reasons["zeroquat"].reason  # type: ignore[union-attr]


def test_the_shipped_problems_are_what_the_importer_writes() -> None:
    for name in ("simple", "exists_hold_obs_0", "exists_region_1"):
        result = convert_file(DATA / f"{name}.json")
        assert isinstance(result, Converted)
        assert result.text == (PUBLISHED / f"{name}.yaml").read_text(encoding="utf-8"), name


def test_a_file_not_written_by_the_importer_is_left_alone(tmp_path: Path) -> None:
    mine = tmp_path / "simple.yaml"
    mine.write_text("# my own notes\n", encoding="utf-8")
    results = import_files([DATA / "simple.json", DATA / "stacking.json"], tmp_path, COMMIT)
    assert mine.read_text(encoding="utf-8") == "# my own notes\n"
    assert [type(r).__name__ for r, _ in results] == ["Refused", "Refused"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["simple.yaml"]


def test_the_command_writes_or_refuses_every_file_and_exits_0(tmp_path: Path) -> None:
    out = tmp_path / "published"
    files = [str(DATA / f"{n}.json") for n in ("simple", "simple_namo", "stacking")]
    result = CliRunner().invoke(cli, ["import", "pybullet-planning", *files, "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "1 converted, 2 refused, of 3 files" in result.output
    assert "refused  simple_namo: objects to push along the floor" in result.output
    assert sorted(p.name for p in out.iterdir()) == ["simple.yaml"]
    again = CliRunner().invoke(cli, ["import", "pybullet-planning", files[0], "--out", str(out)])
    assert again.exit_code == 0 and "1 converted" in again.output  # its own file, written again


def test_an_out_that_is_a_file_is_a_located_error(tmp_path: Path) -> None:
    out = tmp_path / "afile"
    out.write_text("x", encoding="utf-8")
    source = str(DATA / "simple.json")
    result = CliRunner().invoke(cli, ["import", "pybullet-planning", source, "--out", str(out)])
    assert result.exit_code == 2 and "is a file" in result.output
