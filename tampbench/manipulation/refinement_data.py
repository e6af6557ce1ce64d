"""What the pick-and-place refiner's parts share: its settings, the data of a pick and a put-down
candidate, its counters, and the IK seeds of reaching arms."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from tampbench.manipulation.state import ManipulationState
from tampbench.motion.query import (
    CHECK_RESOLUTION,
)
from tampbench.taskplan.pddl import Atom, GroundAction
from tampbench.world.robot import ArmConf
from tampbench.world.transforms import Pose

# IK seeds that reach forward at table height (the arm's own frame); random seeds follow them.
# IK seeds for grasps from above (the arm's own frame): Panda's "ready" pose and a longer reach
TOP_SEEDS: tuple[ArmConf, ...] = (
    (0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785),
    (0.0, 0.3, 0.0, -1.8, 0.0, 2.1, 0.785),
)
REACH_SEEDS: tuple[ArmConf, ...] = (
    (0.0, 0.4, 0.0, -1.9, 0.0, 2.3, 0.785),
    (0.0, -0.2, 0.0, -2.4, 0.0, 2.2, 0.785),
    (0.5, 0.4, 0.0, -1.9, 0.0, 2.3, 0.785),
    (-0.5, 0.4, 0.0, -1.9, 0.0, 2.3, 0.785),
    (0.0, 0.6, 0.0, -1.2, 0.0, 1.8, 0.785),
)


@dataclass(frozen=True)
class RefinerSettings:
    samples_per_reference: int = 4  # candidates a pose generator yields before it is exhausted
    raw_samples: int = 40  # raw samples it may draw to find them
    base_samples: int = 150  # raw base poses a base-pose generator may draw (most collide: cheap)
    motion_time_s: float = 1.0  # time limit of one motion-planner call
    resolution: float = 0.01  # step (rad or m) between states the motion planner checks
    check_resolution: float = CHECK_RESOLUTION  # step at which every accepted path is re-checked
    base_radius: tuple[float, float] = (0.30, 0.70)  # arm-base distance from the object
    putdown_radius: float = 0.9  # put-down locations lie within this distance of the robot
    putdown_clearance: float = 0.05  # free gap between a put-down location and other objects
    approach_spread: float = 0.8  # radians either side of the arm-to-object direction
    # "fewest-collisions": draw `pool_factor` x samples_per_reference candidates and yield them in
    # order of how many movables their key poses touch; "random": yield them as drawn.
    candidate_order: str = "fewest-collisions"
    pool_factor: int = 3

    @staticmethod
    def from_interface(interface: Any, motion_time_s: float) -> RefinerSettings:
        """The pose generators' settings of a run config's `interface:` section (`InterfaceSettings`)."""
        return RefinerSettings(
            samples_per_reference=interface.samples_per_reference,
            candidate_order=interface.candidate_order,
            motion_time_s=motion_time_s,
        )


def refiner_settings(interface: Any, motion_time_s: float) -> RefinerSettings:
    """The pick-and-place domains' `DomainSpec.refiner_settings`."""
    return RefinerSettings.from_interface(interface, motion_time_s)


@dataclass(frozen=True)
class PickData:
    arm: str
    q_pre: ArmConf
    q_grasp: ArmConf
    q_raise: ArmConf
    tool_to_object: Pose
    # the approach (q_pre to q_grasp) and the lift (q_grasp to q_raise) as waypoints along the
    # tool's straight line (`straight_legs.py`); None: the joint-space line between the ends
    legs: tuple[tuple[ArmConf, ...], tuple[ArmConf, ...]] | None = None

    def leg_paths(self) -> tuple[tuple[ArmConf, ...], tuple[ArmConf, ...]]:
        return self.legs or ((self.q_pre, self.q_grasp), (self.q_grasp, self.q_raise))


@dataclass(frozen=True)
class PutdownData:
    arm: str
    q_above: ArmConf
    q_place: ArmConf
    q_retreat: ArmConf
    object_pose: Pose
    # the descent (q_above to q_place) and the retreat (q_place to q_retreat), as `PickData.legs`
    legs: tuple[tuple[ArmConf, ...], tuple[ArmConf, ...]] | None = None

    def leg_paths(self) -> tuple[tuple[ArmConf, ...], tuple[ArmConf, ...]]:
        return self.legs or ((self.q_above, self.q_place), (self.q_place, self.q_retreat))


@dataclass
class RefinerCounters:
    motion_planner_calls: int = 0
    motion_time_s: float = 0.0


PutdownFacts = Callable[[ManipulationState, set[str], str], list[Atom]]
PickFacts = Callable[[GroundAction, set[str], ManipulationState, "PickData"], list[Atom]]
Point = tuple[float, float, float]
Box = tuple[float, float, float, float]
