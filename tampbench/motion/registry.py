"""The motion planners tampbench knows, by name (`ompl-rrtconnect`, `ompl-bitstar`, ...)."""

from __future__ import annotations

from tampbench.motion.ompl_planner import DEFAULT_ITERATIONS, OMPL_PLANNERS
from tampbench.motion.query import MotionPlanner
from tampbench.registry import Registry

MOTION_PLANNERS: Registry[MotionPlanner] = Registry("motion planner", plugins="tampbench.motion_planners")
for _planner in OMPL_PLANNERS:
    MOTION_PLANNERS.register(
        f"ompl-{_planner.lower()}",
        "tampbench.motion.ompl_planner:OmplPlanner",
        f"OMPL {_planner}",
        planner=_planner,
        max_iterations=DEFAULT_ITERATIONS.get(_planner),
    )
