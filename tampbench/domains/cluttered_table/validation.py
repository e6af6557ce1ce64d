"""Independent validation of a cluttered-table solution: the shared replay
(`tampbench.manipulation.replay`) with the cluttered table's problem and scene; at the end the
target must be held."""

from __future__ import annotations

from collections.abc import Sequence

from tampbench.domains.cluttered_table.model import initial_problem
from tampbench.domains.cluttered_table.scene import build_scene
from tampbench.domains.cluttered_table.spec import ClutteredTableInstance
from tampbench.interface.trajectory import Segment
from tampbench.manipulation.replay import ValidationReport, holds
from tampbench.manipulation.replay import validate as validate_replay
from tampbench.motion.query import CHECK_RESOLUTION
from tampbench.taskplan.pddl import GroundAction


def validate(
    instance: ClutteredTableInstance,
    plan: Sequence[GroundAction],
    segments: Sequence[Segment],
    resolution: float = CHECK_RESOLUTION,
) -> ValidationReport:
    return validate_replay(
        instance,
        plan,
        segments,
        resolution,
        problem_of=initial_problem,
        scene_of=build_scene,
        goal_check=holds(instance.target),
    )
