"""The refiner's blocker search (the paper's GetMPErrors): a failed motion planned again with the
movables ignored, and the movables its path runs into are what the failure is blamed on."""

from __future__ import annotations

from collections.abc import Sequence

from tampbench.manipulation.motions import Motions
from tampbench.manipulation.refinement_data import PickData, PutdownData
from tampbench.manipulation.state import ManipulationState
from tampbench.motion.query import (
    SpaceKind,
    Vector,
    interpolate,
)
from tampbench.world.collision import Attachment
from tampbench.world.robot import ArmConf, RobotConf


class BlockerSearch(Motions):
    """What a failed motion is blamed on."""

    def blockers_along(
        self,
        state: ManipulationState,
        held: Sequence[Attachment],
        conf: RobotConf,
        arm: str,
        start: ArmConf,
        goal: ArmConf,
        plan_around: bool,
        leg: Sequence[ArmConf] | None = None,
    ) -> set[str]:
        """Movables that a motion collides with when it is planned with every movable ignored
        (`plan_around` False: the straight `leg`, by default the joint-space line)."""
        self.load(state, held)
        carried = {h.obj for h in held}
        ignore = self.movables - carried
        path: tuple[Vector, ...] | None = tuple(leg) if leg is not None else (start, goal)
        if plan_around:
            lower, upper = self.arm_bounds(arm)
            path = self.plan_motion(
                SpaceKind.JOINTS, lower, upper, start, goal, self.arm_valid(conf, arm, ignore)
            ).path
        if path is None:
            return set()
        blockers = self.path_hits(conf, arm, path, resolution=self.settings.resolution)
        return (blockers & self.movables) - carried

    def path_hits(
        self,
        conf: RobotConf,
        arm: str,
        path: Sequence[Vector],
        ignore: frozenset[str] = frozenset(),
        resolution: float | None = None,
    ) -> set[str]:
        """Everything an arm path runs into (scene as loaded), checked at `resolution`
        (default: the re-check resolution)."""
        step = self.settings.check_resolution if resolution is None else resolution
        hits: set[str] = set()
        for a, b in zip(path, path[1:], strict=False):
            for q in interpolate(SpaceKind.JOINTS, a, b, step):
                hits |= self.scene.checker.colliding(conf.with_arm(arm, q), ignore, stop_at_first=False)
        return hits

    def _transit_blockers(
        self,
        state: ManipulationState,
        held: Sequence[Attachment],
        conf: RobotConf,
        arm: str,
        start: ArmConf,
        goal: ArmConf,
        known: set[str],
    ) -> set[str]:
        """What else a planned (transit) motion must have removed, given that `known` goes anyway:
        nothing if a path exists around every other movable, else the movables along a path that
        ignores them all. So a failure teaches only obstructions no path could avoid, where it can."""
        self.load(state, held)
        carried = {h.obj for h in held}
        lower, upper = self.arm_bounds(arm)
        around = self.arm_valid(conf, arm, frozenset(known - carried))
        if self.plan_motion(SpaceKind.JOINTS, lower, upper, start, goal, around).path is not None:
            return set()
        return self.blockers_along(state, held, conf, arm, start, goal, True)

    def _pick_blockers(
        self, state: ManipulationState, data: PickData, held: Attachment, tucked: ArmConf
    ) -> set[str]:
        """Movables in the way of a pick: those the fixed approach and lift run into, then those
        no path between the tucked arm and the approach can avoid."""
        conf, arm = state.conf, data.arm
        with_object = (*state.held, held)
        approach, lift = data.leg_paths()
        blockers = self.blockers_along(
            state, state.held, conf, arm, data.q_pre, data.q_grasp, False, approach
        )
        blockers |= self.blockers_along(
            state, with_object, conf, arm, data.q_grasp, data.q_raise, False, lift
        )
        blockers |= self._transit_blockers(state, state.held, conf, arm, tucked, data.q_pre, blockers)
        blockers |= self._transit_blockers(state, with_object, conf, arm, data.q_raise, tucked, blockers)
        return blockers

    def _putdown_blockers(
        self, state: ManipulationState, after: ManipulationState, data: PutdownData, tucked: ArmConf
    ) -> set[str]:
        """Movables in the way of a put-down, in the same order as for a pick."""
        conf, arm = state.conf, data.arm
        descent, retreat = data.leg_paths()
        blockers = self.blockers_along(
            state, state.held, conf, arm, data.q_above, data.q_place, False, descent
        )
        blockers |= self.blockers_along(
            after, after.held, conf, arm, data.q_place, data.q_retreat, False, retreat
        )
        blockers |= self._transit_blockers(state, state.held, conf, arm, tucked, data.q_above, blockers)
        blockers |= self._transit_blockers(after, after.held, conf, arm, data.q_retreat, tucked, blockers)
        return blockers
