"""A scene of the published corpus (problems/published/) and a pick-and-place refiner on it, for the
tests that probe its pose generators there."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import numpy as np

from tampbench.config.problem import load_problem
from tampbench.domains.tabletop import spec
from tampbench.domains.tabletop.refiner import make_refiner
from tampbench.domains.tabletop.scene import TabletopScene, build_scene
from tampbench.manipulation.pose_references import putdown_ref
from tampbench.manipulation.putdown_locations import Segment
from tampbench.manipulation.refinement_data import RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.motion.registry import MOTION_PLANNERS
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import Pose
from tests.paths import ROOT


@contextmanager
def published_scene(name: str) -> Iterator[TabletopScene]:
    """The scene of `problems/published/<name>.yaml` (instance seed 0), closed afterwards."""
    instance = spec.generate(load_problem(ROOT / "problems" / "published" / f"{name}.yaml").spec, 0)
    scene = build_scene(instance)
    try:
        yield scene
    finally:
        scene.close()


@contextmanager
def published_refiner(name: str) -> Iterator[PickPlaceRefiner]:
    """The refiner of `published_scene(name)` (default settings, no deadline)."""
    with published_scene(name) as scene:
        yield make_refiner(scene, MOTION_PLANNERS.make("ompl-rrtconnect"), RefinerSettings(), math.inf)


def places_drawn(
    refiner: PickPlaceRefiner, held: str, draws: int = 10, keep_clear: Sequence[Segment] = ()
) -> tuple[dict[str, Pose], list[tuple[float, float] | None]]:
    """`held` in the hand, the robot tucked beside the table at (-0.6, 0, yaw 0), the others
    where they start: the other objects' poses, and `draws` put-down locations for `held`
    (`_sample_location`, one generator seeded 0; `keep_clear`: the approaches of picks to come)."""
    poses = {name: pose for name, pose in refiner.initial_state().object_poses.items() if name != held}
    state = ManipulationState(RobotConf.tucked((-0.6, 0.0, 0.0)), poses)
    rng = np.random.default_rng(0)
    loc = putdown_ref(held)
    return poses, [refiner._sample_location(state, held, rng, keep_clear, loc=loc) for _ in range(draws)]


def least_gap(
    refiner: PickPlaceRefiner, held: str, spot: tuple[float, float], poses: dict[str, Pose]
) -> float:
    """The least distance between `held`'s circle at `spot` and the circles of the objects at `poses`."""
    me = refiner.scene.instance.obj(held).radius
    return min(
        math.hypot(spot[0] - pose[0][0], spot[1] - pose[0][1]) - me - refiner.scene.instance.obj(name).radius
        for name, pose in poses.items()
    )
