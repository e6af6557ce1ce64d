"""OMPL's geometric planners (the `ompl` wheel's Python bindings) behind `MotionPlanner`."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from tampbench.motion.query import MotionQuery, MotionResult, MotionStatus, SpaceKind, Vector, wrap_yaw

OMPL_PLANNERS = (
    "RRTConnect",
    "RRT",
    "RRTstar",
    "InformedRRTstar",
    "SORRTstar",
    "BITstar",
    "AORRTC",
    "PRM",
    "PRMstar",
    "FMT",
    "BFMT",
    "KPIECE1",
    "BKPIECE1",
    "LBKPIECE1",
)
OPTIMIZING = {
    "RRTstar",
    "InformedRRTstar",
    "SORRTstar",
    "BITstar",
    "AORRTC",
    "PRMstar",
    "FMT",
    "BFMT",
}


MULTI_THREADED = {"PRM", "PRMstar"}  # a Python termination condition would deadlock them
# iterations of one call, where calibrated: on this project's machine RRTConnect's calls that found a
# path took at most 79 iterations and a failing one 86 in its former 1-s limit (2026-12-16)
DEFAULT_ITERATIONS = {"RRTConnect": 100}


def configure_ompl(seed: int | None) -> None:
    """Quiet OMPL's DEBUG-level default log and seed its process-global RNG (before any sample)."""
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_ERROR)
    if seed is not None:
        ou.RNG.setSeed(int(seed) + 1)  # OMPL treats seed 0 as "unseeded"


def ompl_version() -> str:
    from importlib import metadata

    try:
        return f"ompl {metadata.version('ompl')}"
    except metadata.PackageNotFoundError:
        return "unavailable"


@dataclass
class OmplPlanner:
    """One OMPL planner by class name; optimizing planners stop at their first solution.

    A call is bounded by work: `max_iterations` iterations of the planner's loop (each asks the
    termination condition once), so that its answer does not depend on the machine's load; the
    time limit is a backstop, and a call it ends says so (`MotionResult.stopped_by_time`).
    """

    name: str
    planner: str = "RRTConnect"
    simplify: bool = True
    max_iterations: int | None = None  # None: bounded by the time limit only

    def __post_init__(self) -> None:
        if self.max_iterations is not None and self.planner in MULTI_THREADED:
            raise ValueError(f"{self.planner} grows its roadmap in a second thread: bounded by time only")

    def plan(self, query: MotionQuery, time_limit_s: float) -> MotionResult:
        from ompl import base as ob
        from ompl import geometric as og

        start_time = time.perf_counter()
        if not query.is_valid(query.start):
            return MotionResult(MotionStatus.INVALID_START, None, time.perf_counter() - start_time)
        if not query.is_valid(query.goal):
            return MotionResult(MotionStatus.INVALID_GOAL, None, time.perf_counter() - start_time)
        dimension = len(query.start)
        if query.kind is SpaceKind.SE2:
            space = ob.SE2StateSpace()
            bounds = ob.RealVectorBounds(2)
            for i in range(2):
                bounds.setLow(i, query.lower[i])
                bounds.setHigh(i, query.upper[i])
        else:
            space = ob.RealVectorStateSpace(dimension)
            bounds = ob.RealVectorBounds(dimension)
            for i in range(dimension):
                bounds.setLow(i, query.lower[i])
                bounds.setHigh(i, query.upper[i])
        space.setBounds(bounds)
        setup = og.SimpleSetup(space)
        to_vector = _reader(query.kind, dimension)

        def valid(state: object) -> bool:
            return bool(query.is_valid(to_vector(state)))

        setup.setStateValidityChecker(valid)
        start = space.allocState()
        goal = space.allocState()
        _write(query.kind, start, query.start)
        _write(query.kind, goal, query.goal)
        setup.setStartAndGoalStates(start, goal)
        info = setup.getSpaceInformation()
        extent = space.getMaximumExtent()
        info.setStateValidityCheckingResolution(min(0.5, query.resolution / max(extent, 1e-9)))
        planner = getattr(og, self.planner)(info)
        setup.setPlanner(planner)
        if self.planner in OPTIMIZING:
            objective = ob.PathLengthOptimizationObjective(info)
            objective.setCostThreshold(ob.Cost(math.inf))
            setup.setOptimizationObjective(objective)
        iterations = [0]
        stopped_by_time = [False]
        if self.max_iterations is None:  # OMPL's own timed condition
            solved = setup.solve(time_limit_s)
            stopped_by_time[0] = not solved
        else:
            solve_start = time.perf_counter()

            def stop() -> bool:
                iterations[0] += 1
                if iterations[0] > self.max_iterations:  # type: ignore[operator]
                    return True
                if time.perf_counter() - solve_start >= time_limit_s:
                    stopped_by_time[0] = True
                    return True
                return False

            solved = setup.solve(ob.PlannerTerminationCondition(stop))
        if not solved or not setup.haveExactSolutionPath():
            return MotionResult(
                MotionStatus.FAILED,
                None,
                time.perf_counter() - start_time,
                iterations[0],
                stopped_by_time[0],
            )
        path = setup.getSolutionPath()
        if self.simplify:
            _shorten(info, path)
        states = tuple(to_vector(path.getState(i)) for i in range(path.getStateCount()))
        # the path's ends are exactly the query's (simplification keeps them)
        states = (tuple(query.start), *states[1:-1], tuple(query.goal))
        return MotionResult(
            MotionStatus.SOLVED, states, time.perf_counter() - start_time, iterations[0], stopped_by_time[0]
        )


def _shorten(info: object, path: object) -> None:
    """A bounded, load-independent simplification: random shortcuts between the path's vertices,
    close vertices merged, shortcuts again (each pass tries as many shortcuts as the path has
    states). OMPL's `simplifySolution` without a time budget loops until nothing improves, which
    cost about 0.65 s per base path with 20 objects; with a budget it depends on the machine's load.
    """
    from ompl import geometric as og

    simplifier = og.PathSimplifier(info)
    simplifier.reduceVertices(path)
    simplifier.collapseCloseVertices(path)
    simplifier.reduceVertices(path)


def _reader(kind: SpaceKind, dimension: int):  # type: ignore[no-untyped-def]
    if kind is SpaceKind.SE2:
        return lambda s: (float(s.getX()), float(s.getY()), float(s.getYaw()))
    return lambda s: tuple(float(s[i]) for i in range(dimension))


def _write(kind: SpaceKind, state: object, values: Vector) -> None:
    if kind is SpaceKind.SE2:
        state.setX(values[0])  # type: ignore[attr-defined]
        state.setY(values[1])  # type: ignore[attr-defined]
        # OMPL's SO(2) holds [-pi, pi): a yaw of exactly pi is out of its bounds, and a planner
        # skips such a start or goal as invalid, so the yaw is wrapped (pi becomes -pi)
        state.setYaw(wrap_yaw(values[2]))  # type: ignore[attr-defined]
    else:
        for i, v in enumerate(values):
            state[i] = v  # type: ignore[index]
