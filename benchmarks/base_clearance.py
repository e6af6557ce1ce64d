"""Benchmark: the planar tests of base poses on the published problems' scenes.

    python benchmarks/base_clearance.py [--files rearrangement_10,move_several_20] [--poses 20000]

For each scene (problems/published/, instance seed 0): the robot tucked at random base poses
inside the room's walls; how many poses the planar clearance test certifies free without asking
pybullet, its time per call against a full pybullet check, and the check that every certified pose
is one pybullet finds free (the test must never say free where pybullet finds a contact). Then the
base footprint (`world/base_footprint.py`, which refuses base-pose draws): how many of the checked
poses it refuses, how many of the poses pybullet finds in collision that is, its time per call,
and the check that every refused pose is one pybullet finds in collision. Run it on two commits to
compare them (docs/benchmarks.md quotes such a pair).
"""

from __future__ import annotations

import statistics
import time

import numpy as np
from common import ROOT, benchmark_parser

from tampbench.config.problem import load_problem
from tampbench.world.base_footprint import BaseFootprint
from tampbench.world.planar_clearance import PlanarClearance
from tampbench.world.robot import RobotConf

PUBLISHED = ROOT / "problems" / "published"


def main() -> None:
    parser = benchmark_parser(__doc__, "about 10 s a scene at the defaults here")
    parser.add_argument("--files", default="rearrangement_10,move_several_20,sink_stove_4_16,simple")
    parser.add_argument("--poses", type=int, default=20000, help="random base poses per scene")
    parser.add_argument("--checked", type=int, default=2000, help="of them, also checked by pybullet")
    args = parser.parse_args()
    print(f"{'scene':20s} {'certified':>12s} {'clear us':>9s} {'full us':>8s}  agreement")
    ratios, refusals = [], []
    for name in args.files.split(","):
        problem = load_problem(PUBLISHED / f"{name}.yaml")
        instance = problem.domain.generate(problem.spec, 0)
        scene = problem.domain.build_scene(instance)
        try:
            x_min, x_max, y_min, y_max = instance.room
            rng = np.random.default_rng(0)
            xs, ys = rng.uniform(x_min, x_max, args.poses), rng.uniform(y_min, y_max, args.poses)
            yaws = rng.uniform(-np.pi, np.pi, args.poses)
            bases = [(float(x), float(y), float(t)) for x, y, t in zip(xs, ys, yaws, strict=True)]
            conf = RobotConf.tucked(tuple(instance.robot_start))  # type: ignore[arg-type]
            clearance = PlanarClearance(scene.checker, conf)
            start = time.perf_counter()
            certified = [clearance.clear(base) for base in bases]
            clear_us = (time.perf_counter() - start) / len(bases) * 1e6
            start = time.perf_counter()
            free = [scene.checker.is_free(conf.with_base(base)) for base in bases[: args.checked]]
            full_us = (time.perf_counter() - start) / len(free) * 1e6
            wrong = sum(c and not f for c, f in zip(certified, free, strict=False))
            share = sum(certified) / len(bases)
            print(
                f"{name:20s} {sum(certified):6d} ({share:4.0%}) {clear_us:9.1f} {full_us:8.1f}  "
                f"{'every certified pose free' if wrong == 0 else f'{wrong} certified poses in collision'}"
            )
            ratios.append(clear_us / full_us)
            footprint = BaseFootprint(scene.world, scene.robot.geometry, skip=scene.world.movable_names())
            start = time.perf_counter()
            refused = [footprint.blocks(base) for base in bases[: args.checked]]
            refuse_us = (time.perf_counter() - start) / len(refused) * 1e6
            refusals.append((name, refused, free, refuse_us, full_us))
        finally:
            scene.close()
    print(f"median time of a clearance test / a full check: {statistics.median(ratios):.2f}")
    header = f"{'scene':20s} {'refused':>8s} {'of colliding':>13s} {'refuse us':>10s} {'full us':>8s}"
    print(f"\n{header}  agreement")
    for name, refused, free, refuse_us, full_us in refusals:
        wrong = sum(r and f for r, f in zip(refused, free, strict=True))
        print(
            f"{name:20s} {sum(refused):8d} {free.count(False):13d} {refuse_us:10.1f} {full_us:8.1f}  "
            f"{'every refused pose in collision' if wrong == 0 else f'{wrong} refused poses free'}"
        )
    refusal_ratio = statistics.median(r[3] / r[4] for r in refusals)
    print(f"median time of a refusal test / a full check: {refusal_ratio:.2f}")


if __name__ == "__main__":
    main()
