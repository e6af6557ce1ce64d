"""The report as a user opens it: headless Chromium (Debian's `chromium` package, which `.ci/run`
installs) at 1280 px, on a folder that mixes problems of one size, a sweep over the number of
objects and two combinations. The page must fit the window (wide tables scroll inside their own
box), every image must load, and each "vs." plot must have a series for every combination (the
layout the plots are drawn from). A screenshot is kept beside the report (printed with -s)."""

from __future__ import annotations

import html
import json
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.report.aggregate import aggregate
from tampbench.report.plot_layout import layout
from tests.e2e.browser import chromium as run_chromium
from tests.e2e.browser import needs_chromium
from tests.unit.test_report import MIXED, record, store_of

pytestmark = [pytest.mark.slow, needs_chromium]
WIDTH = 1280
FLAGS = ["--disable-gpu", f"--window-size={WIDTH},1000", "--virtual-time-budget=10000"]
MEASURE = (
    "<script>window.addEventListener('load', () => {"
    "document.body.setAttribute('data-measure', JSON.stringify({"
    "scroll: document.documentElement.scrollWidth, width: window.innerWidth,"
    "images: [...document.images].map(i => [i.getAttribute('src'), i.naturalWidth])}));});</script>"
)
RECORDS = [
    *MIXED,
    *(record(s, "lapkt-bfws", 10, "solved", 1.5 + s, problem="dense", variant="") for s in range(3)),
]


def chromium(tmp_path: Path, *args: str) -> str:
    return run_chromium(tmp_path / "chromium-profile", FLAGS, *args)


def test_the_report_fits_the_window_and_every_plot_loads(tmp_path: Path) -> None:
    folder = store_of(tmp_path / "mixed", RECORDS)
    out = tmp_path / "report"
    result = CliRunner().invoke(cli, ["report", str(folder), "--out", str(out), "--no-thumbnails"])
    assert result.exit_code == 0, result.output
    page = (out / "report.html").read_text(encoding="utf-8")
    measured = out / "measured.html"
    measured.write_text(page.replace("</body>", f"{MEASURE}</body>"), encoding="utf-8")
    dom = chromium(tmp_path, "--dump-dom", measured.as_uri())
    found = re.search(r'data-measure="([^"]*)"', dom)
    assert found, "the page did not finish loading"
    measure = json.loads(html.unescape(found.group(1)))
    assert measure["width"] == WIDTH and measure["scroll"] <= WIDTH, measure
    images = dict(measure["images"])
    assert len(images) == (out / "report.md").read_text(encoding="utf-8").count("![")
    assert all(width > 0 for width in images.values()), images
    chromium(tmp_path, f"--screenshot={out / 'report.png'}", (out / "report.html").as_uri())
    print(f"screenshot: {out / 'report.png'}")

    rows = aggregate(RECORDS)
    points = layout(rows).points
    assert set(points["combo"]) == set(rows["combo"])  # every combination is drawn
    assert points.groupby("combo")["label"].nunique().min() >= 1
    assert points["label"].nunique() >= rows["combo"].nunique()
