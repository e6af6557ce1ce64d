"""Who starts on another object's goal pose: the initial `pdobstructs` defaults of the tabletop."""

from __future__ import annotations

import math

from tampbench.config.problem import load_problem
from tampbench.domains.tabletop import spec
from tampbench.domains.tabletop.goal_occupants import footprints_overlap, goal_pose_occupants
from tampbench.domains.tabletop.model import initial_problem
from tampbench.domains.tabletop.spec import Movable
from tests.paths import ROOT


def _box(hx: float, hy: float) -> Movable:
    return Movable("b", "box", (hx, hy, 0.05), 0.0, 0.0, 0.0, "table")


def test_footprints_overlap_only_where_they_cross() -> None:
    long, cube = _box(0.1, 0.02), _box(0.035, 0.035)
    assert footprints_overlap(long, (0.0, 0.0, 0.0), cube, (0.12, 0.0, 0.0))  # 1.5 cm into its end
    assert not footprints_overlap(long, (0.0, 0.0, 0.0), cube, (0.135, 0.0, 0.0))  # touching
    assert not footprints_overlap(long, (0.0, 0.0, math.pi / 2), cube, (0.12, 0.0, 0.0))  # turned away
    can = Movable("c", "cylinder", (0.03, 0.1), 0.0, 0.0, 0.0, "table")
    assert footprints_overlap(can, (0.05, 0.05, 0.0), cube, (0.0, 0.0, 0.0))  # 7.1 cm apart, reaching
    assert not footprints_overlap(can, (0.06, 0.06, 0.0), cube, (0.0, 0.0, 0.0))  # the cube's corner clear


def test_dantam_starts_with_each_goal_cell_but_one_taken() -> None:
    instance = spec.generate(load_problem(ROOT / "problems" / "published" / "dantam.yaml").spec, 0)
    occupants = sorted(goal_pose_occupants(instance))
    # the 8-puzzle: block2-1's goal cell is the free one, block2-0 starts at its own
    assert occupants == [
        ("block0-0", "block1-2"),
        ("block0-1", "block1-0"),
        ("block0-2", "block0-1"),
        ("block1-0", "block0-0"),
        ("block1-1", "block0-2"),
        ("block2-1", "block1-1"),
    ]
    init = initial_problem(instance).init
    assert ("pdobstructs", "block2-1", "gl_block1-1") in init
    assert not any(a[0] == "pdobstructs" and a[2] == "gl_block2-1" for a in init)
