"""The dinner layout's relative positions OnLeft / OnRight (section V.C), which the conditional
hand costs use: the `near` / `far` facts of `model.initial_problem` come from `side_of`."""

from __future__ import annotations

import math


def side_of(base: tuple[float, float, float], point: tuple[float, float]) -> str:
    """ "left" or "right": the side of the robot at `base` (x, y, yaw) that `point` lies on."""
    x, y, yaw = base
    dx, dy = point[0] - x, point[1] - y
    lateral = -math.sin(yaw) * dx + math.cos(yaw) * dy  # the point's y in the robot's frame
    return "left" if lateral >= 0.0 else "right"
