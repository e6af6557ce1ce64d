"""What the dinner layout's refiner and its parts share: distances, and the data of its candidates."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from tampbench.interface.refinement import Candidate
from tampbench.manipulation.refinement_data import PickData, PutdownData
from tampbench.manipulation.state import ManipulationState
from tampbench.taskplan.pddl import Atom
from tampbench.world.collision import Attachment
from tampbench.world.robot import ArmConf
from tampbench.world.transforms import Pose

RIM_GRASP_DEPTH = 0.015  # and below a bowl's rim
RELEASE_LIFT = 0.08  # the hand rises this far after letting go
TRAY_LIFT = 0.06  # both hands raise the tray this much to carry it
STANCE_JITTER = (0.04, 0.03, 0.06)  # forward, lateral (m) and yaw (rad) around the nominal stance
HANDOFF_SPOT = (0.29, 0.0)  # where a handed-off piece is set down, from the stance
HANDOFF_JITTER = (0.02, 0.05)
SPOT_TOLERANCE = 0.03  # a tray spot is taken when a piece's axis stands this close to it
HEIGHT_TOLERANCE = 1e-6  # m: poses carried with the tray may drift this much
Placements = Callable[[str, str, ManipulationState, np.random.Generator], Iterator[Candidate]]  # obj, arm


@dataclass(frozen=True)
class Refusal:
    """A stacking the stackability module refuses, and the facts it answers with."""

    message: str
    facts: tuple[Atom, ...]


@dataclass(frozen=True)
class TrayData:
    lift: tuple[ArmConf, ArmConf]  # pregrasp, grasp and raised confs of the left and the right arm
    pre: tuple[ArmConf, ArmConf]
    grasp: tuple[ArmConf, ArmConf]
    carried: tuple[Attachment, ...]  # the tray and the pieces on it, held by the left hand
    # both arms' (14 joints) waypoints from the grasp up to `lift`, that one included: enough of
    # them that the hands keep their grip on the rim between them (`TwoHandMoves`)
    lift_path: tuple[tuple[float, ...], ...] = ()


@dataclass(frozen=True)
class TrayDownData:
    down: tuple[ArmConf, ArmConf]
    release: tuple[ArmConf, ArmConf]
    poses: dict[str, Pose]  # where the tray and its pieces come to rest
    down_path: tuple[tuple[float, ...], ...] = ()  # both arms' waypoints down to `down`, as `lift_path`


@dataclass(frozen=True)
class HandoffData:
    give: PutdownData
    take: PickData


@dataclass(frozen=True)
class CarryData:
    """A piece taken and set down again by one hand, in one action."""

    take: PickData
    put: PutdownData


def explain_nothing() -> list[Atom]:
    return []  # no obstruction facts in this domain
