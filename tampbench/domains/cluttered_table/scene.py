"""Builds the pybullet scene of a cluttered-table instance: table, cylinders and the robot."""

from __future__ import annotations

from tampbench.domains.cluttered_table.spec import ClutteredTableInstance
from tampbench.manipulation.table import Scene, cylinders_on_table


def build_scene(instance: ClutteredTableInstance, margin: float = 0.004) -> Scene:
    return cylinders_on_table(instance, margin)
