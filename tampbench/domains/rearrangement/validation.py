"""Independent validation of a rearrangement solution: the shared replay
(`tampbench.manipulation.replay`) with the rearrangement's problem and scene; at the end no object
is held and every one stands within the goal tolerance of its goal."""

from __future__ import annotations

import math
from collections.abc import Sequence

from tampbench.domains.rearrangement.model import initial_problem
from tampbench.domains.rearrangement.scene import build_scene
from tampbench.domains.rearrangement.spec import RearrangementInstance
from tampbench.interface.trajectory import Segment
from tampbench.manipulation.replay import ValidationReport
from tampbench.manipulation.replay import validate as validate_replay
from tampbench.motion.query import CHECK_RESOLUTION
from tampbench.taskplan.pddl import GroundAction


def validate(
    instance: RearrangementInstance,
    plan: Sequence[GroundAction],
    segments: Sequence[Segment],
    resolution: float = CHECK_RESOLUTION,
) -> ValidationReport:
    def all_at_goals(poses: dict, held: dict) -> str | None:  # type: ignore[type-arg]
        if held:
            return f"`{sorted(held)[0]}` is still held at the end"
        for o in instance.objects:
            (x, y, _), _ = poses[o.name]
            if not instance.at_goal(o.name, x, y):
                goal = instance.goal(o.name)
                away = math.hypot(x - goal.x, y - goal.y)
                tolerance = instance.goal_tolerance * 100
                return f"`{o.name}` ends {away * 100:.1f} cm from its goal (tolerance {tolerance:.1f} cm)"
        return None

    return validate_replay(
        instance,
        plan,
        segments,
        resolution,
        problem_of=initial_problem,
        scene_of=build_scene,
        goal_check=all_at_goals,
    )
