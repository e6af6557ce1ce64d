"""Benchmark: the reachable floor (`world/reachable_floor.py`) on the published problems' scenes.

    python benchmarks/reachable_floor.py [--files organize,panel] [--poses 2000] [--planned 30]

For each scene (problems/published/, instance seed 0): how long the floor takes to build; of random
tucked base poses inside the room that pybullet finds free, how many it refuses (no base path from
the start can end there) and how many it ranks last (behind a passage barely wider than the base).
Then base paths from the start, planned by `ompl-rrtconnect` as refinement plans them (its default
100 iterations), to up to `--planned` poses of each kind: how many it finds. A refused pose with a
path found would be a refusal that is wrong (the script says so); the poses behind a narrow should
show why they go last.
"""

from __future__ import annotations

import time

import numpy as np
from common import ROOT, benchmark_parser

from tampbench.config.problem import load_problem
from tampbench.domains.tabletop.refiner import room_bounds
from tampbench.motion.ompl_planner import DEFAULT_ITERATIONS, OmplPlanner, configure_ompl
from tampbench.motion.query import MotionQuery, MotionStatus, SpaceKind
from tampbench.world.base_footprint import BaseFootprint
from tampbench.world.reachable_floor import ReachableFloor
from tampbench.world.robot import RobotConf

PUBLISHED = ROOT / "problems" / "published"


def main() -> None:
    parser = benchmark_parser(__doc__, "about 1 min for the default files here")
    parser.add_argument("--files", default="organize,panel,disconnected,move_several_28,two_tables_1")
    parser.add_argument("--poses", type=int, default=2000, help="random base poses per scene")
    parser.add_argument("--planned", type=int, default=30, help="base paths planned per kind of pose")
    args = parser.parse_args()
    configure_ompl(0)
    planner = OmplPlanner("rrtconnect", max_iterations=DEFAULT_ITERATIONS["RRTConnect"])
    print(f"{'scene':18s} {'build ms':>8s} {'free':>6s} {'refused':>8s} {'narrow':>7s}   paths found to")
    for name in args.files.split(","):
        print(measure(name, args.poses, args.planned, planner))


def measure(name: str, poses: int, planned: int, planner: OmplPlanner) -> str:
    """One scene's line of the table."""
    problem = load_problem(PUBLISHED / f"{name}.yaml")
    instance = problem.domain.generate(problem.spec, 0)
    scene = problem.domain.build_scene(instance)
    try:
        movables = scene.world.movable_names()
        start_s = time.perf_counter()
        footprint = BaseFootprint(scene.world, scene.robot.geometry, skip=movables)
        lower, upper = room_bounds(instance)
        start = tuple(instance.robot_start)
        floor = ReachableFloor(footprint.prisms, scene.robot.geometry, start, lower, upper)
        build_ms = (time.perf_counter() - start_s) * 1e3
        scene.checker.set_scene(scene.initial_object_poses())

        def free(base: tuple[float, ...]) -> bool:
            return bool(scene.checker.is_free(RobotConf.tucked(tuple(base)), movables))  # type: ignore[arg-type]

        rng = np.random.default_rng(0)
        kinds: dict[str, list[tuple[float, float, float]]] = {"open": [], "narrow": [], "refused": []}
        for _ in range(poses):
            x, y = rng.uniform(lower[:2], upper[:2])
            base = (float(x), float(y), float(rng.uniform(-np.pi, np.pi)))
            if free(base):
                narrow = "narrow" if floor.behind_a_narrow(base) else "open"
                kinds["refused" if not floor.reaches(base) else narrow].append(base)
        found = {}
        for kind, bases in kinds.items():
            goals = bases[:planned]
            queries = [MotionQuery(SpaceKind.SE2, lower, upper, start, g, free, 0.02) for g in goals]
            solved = sum(planner.plan(q, 10.0).status is MotionStatus.SOLVED for q in queries)
            found[kind] = (solved, len(goals))
        total = sum(len(b) for b in kinds.values())
        counts = f"{total:6d} {len(kinds['refused']):8d} {len(kinds['narrow']):7d}"
        paths = ", ".join(f"{n}/{of} {kind}" for kind, (n, of) in found.items())
        wrong = "  A REFUSED POSE WAS REACHED" if found["refused"][0] else ""
        return f"{name:18s} {build_ms:8.1f} {counts}   {paths}{wrong}"
    finally:
        scene.close()


if __name__ == "__main__":
    main()
