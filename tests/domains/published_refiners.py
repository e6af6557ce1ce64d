"""A pick-and-place refiner on one scene of the published corpus (problems/published/), for the
tests that probe its pose generators there."""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager

from tampbench.config.problem import load_problem
from tampbench.domains.tabletop import spec
from tampbench.domains.tabletop.refiner import make_refiner
from tampbench.domains.tabletop.scene import build_scene
from tampbench.manipulation.refinement_data import RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.motion.registry import MOTION_PLANNERS
from tests.paths import ROOT


@contextmanager
def published_refiner(name: str) -> Iterator[PickPlaceRefiner]:
    """The refiner of `problems/published/<name>.yaml` (instance seed 0, default settings, no
    deadline), its scene closed afterwards."""
    instance = spec.generate(load_problem(ROOT / "problems" / "published" / f"{name}.yaml").spec, 0)
    scene = build_scene(instance)
    try:
        yield make_refiner(scene, MOTION_PLANNERS.make("ompl-rrtconnect"), RefinerSettings(), math.inf)
    finally:
        scene.close()
