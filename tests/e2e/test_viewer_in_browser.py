"""`tampbench view` as a user opens it: a solved and an unsolved run of each domain, run with the
real planners, written as HTML and opened in headless Chromium (Debian's `chromium` package, which
`.ci/run` installs; with a software WebGL). The page must load without a JavaScript error, draw
the scene (the canvas is not the background), move the robot along the timeline (the first and
the last frame differ), name every learned fact of the run, and show a recorded failure's robot.
The screenshots are kept beside the pages (their folder is printed with -s)."""

from __future__ import annotations

import html
import json
import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tests.e2e.browser import chromium as run_chromium
from tests.e2e.browser import needs_chromium
from tests.e2e.test_end_to_end import only_run
from tests.paths import ROOT

pytestmark = [pytest.mark.slow, needs_chromium]
FLAGS = [
    "--use-angle=swiftshader",  # WebGL in software: no GPU here
    "--enable-unsafe-swiftshader",
    "--window-size=1280,800",
    "--virtual-time-budget=8000",
]
SCENE = (0, 0, 860, 740)  # the 3D pane of a 1280 x 800 window (left of the 380 px side panel)
# each domain's problem, what solves it, and what leaves it unsolved: two refinement attempts per
# TryRefine call cannot refine a whole plan, so the run learns facts, replans and runs out of time
DOMAINS = {
    "cluttered": (ROOT / "tests" / "data" / "blocked_table.yaml", "", "fd-lama-first"),
    "drawer": (
        ROOT / "problems" / "drawer.yaml",
        "problem_overrides:\n  inner: {depth: 0.22, lateral: 0.0}\n  outer: {distance: 0.15, lateral: 0.0}\n",
        "fd-lama-first",
    ),
    "dinner": (
        ROOT / "problems" / "dinner_layout.yaml",
        "problem_overrides: {pairs: 1}\n",
        "fd-seq-opt-lmcut",
    ),
    "rearrangement": (ROOT / "problems" / "rearrangement.yaml", "", "lapkt-bfws"),
}
UNSOLVED = "interface: {max_refine_attempts: 2}\nlimits: {time_s: 6, task_planner_time_s: 5}\n"
SOLVED = "limits: {time_s: 90, task_planner_time_s: 30}\n"


@pytest.fixture(scope="module")
def pages(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[Path, Path]]:
    """Per domain and outcome ("cluttered-solved", ...): the run folder and its viewer page."""
    output = tmp_path_factory.mktemp("viewer")
    found: dict[str, tuple[Path, Path]] = {}
    for domain, (problem, overrides, planner) in DOMAINS.items():
        for outcome, limits in (("solved", SOLVED), ("unsolved", UNSOLVED)):
            name = f"{domain}-{outcome}"
            config = output / f"{name}.yaml"
            config.write_text(
                f"experiment: {name}\nproblem: {problem}\n{overrides}instance_seeds: [0]\n"
                f"task_planner: {planner}\nmotion_planner: ompl-rrtconnect\n{limits}"
            )
            result = CliRunner().invoke(cli, ["run", str(config), "--output", str(output)])
            assert result.exit_code == 0, result.output
            run = only_run(output / name)
            record = json.loads((run / "result.json").read_text())
            assert record["solved"] == (outcome == "solved"), (name, record["outcome"], record["reason"])
            page = output / "pages" / f"{name}.html"
            result = CliRunner().invoke(cli, ["view", str(run), "--out", str(page)])
            assert result.exit_code == 0, result.output
            found[name] = (run, page)
    print(f"viewer pages and screenshots: {output / 'pages'}")
    return found


def chromium(profile: Path, *args: str) -> str:
    return run_chromium(profile, FLAGS, *args)


def screenshot(profile: Path, page: Path, fragment: str, out: Path) -> np.ndarray:
    from PIL import Image

    chromium(profile, f"--screenshot={out}", f"{page.as_uri()}#{fragment}")
    left, top, right, bottom = SCENE
    return np.asarray(Image.open(out).convert("RGB"), dtype=np.int16)[top:bottom, left:right]


def loaded(profile: Path, page: Path, fragment: str = "") -> str:
    dom = chromium(profile, "--dump-dom", f"{page.as_uri()}#{fragment}")
    body = re.search(r"<body([^>]*)>", dom)
    assert body, "no page"
    attributes = dict(re.findall(r'([\w-]+)="([^"]*)"', body.group(1)))
    assert attributes.get("data-ready") == "1", f"{page.name} did not finish loading: {attributes}"
    assert attributes.get("data-errors") == "0", f"{page.name}: JavaScript errors"
    return html.unescape(dom)


@pytest.mark.parametrize("name", [f"{d}-{o}" for d in DOMAINS for o in ("solved", "unsolved")])
def test_the_viewer_loads_draws_plays_and_names_the_learned_facts(
    pages: dict[str, tuple[Path, Path]], name: str, tmp_path: Path
) -> None:
    run, page = pages[name]
    profile = tmp_path / "chromium-profile"
    dom = loaded(profile, page)
    trace = json.loads((run / "trace.json").read_text())
    for fact in trace["learned_facts"]:
        assert fact in dom, f"{name}: the trace panel does not name {fact}"
    first = screenshot(profile, page, "frame=0", page.with_suffix(".start.png"))
    background = np.median(first.reshape(-1, 3), axis=0)
    drawn = np.abs(first - background).sum(axis=2) > 60
    assert drawn.mean() > 0.02, f"{name}: the scene is blank"
    if name.endswith("-solved"):
        last = screenshot(profile, page, "frame=end", page.with_suffix(".end.png"))
        moved = np.abs(first - last).sum(axis=2) > 60
        assert moved.mean() > 0.002, f"{name}: the timeline does not move the robot"


def test_a_recorded_failure_shows_the_robot_where_it_failed(
    pages: dict[str, tuple[Path, Path]], tmp_path: Path
) -> None:
    run, page = pages["cluttered-solved"]
    trace = json.loads((run / "trace.json").read_text())
    updates = [u for it in trace["iterations"] for u in it.get("updates", [])]
    assert updates and all("geometry" in u for u in updates)  # every pick failure says where
    profile = tmp_path / "chromium-profile"
    dom = loaded(profile, page, "failure=0")
    assert "red: the robot at the" in dom and "orange: " in dom, "the failure is not shown"
    plain = screenshot(profile, page, "frame=0", page.with_suffix(".plain.png"))
    failure = screenshot(profile, page, "failure=0", page.with_suffix(".failure.png"))
    red = (failure[:, :, 0] - failure[:, :, 2] > 60) & ~(plain[:, :, 0] - plain[:, :, 2] > 60)
    assert red.mean() > 0.001, "no red robot at the failure"
