"""Benchmark: at a published problem's start, which objects can be freed, and in what order?

    python benchmarks/start_blockers.py --files rearrangement_20 [--bases 12] [--grasps 6]
        [--objects block0-3,block0-4]

For every object (or those of `--objects`): `--bases` base poses for each arm from the refiner's
own base generator, `--grasps` grasps at each from its pick generator, and for each grasp the
movables in its way by the refiner's blocker search (the paper's GetMPErrors: the grasp, its
approach and lift, then a path from the tucked arm). Prints each object's smallest sets of
blockers, then a greedy order of removals and the objects that no order frees: two objects that
each stand in the way of every grasp drawn for the other (with `--objects`, the others count as
removable). A sampling-based answer, not a proof: a grasp the draws missed may exist.
"""

from __future__ import annotations

import argparse
import itertools
import math
from dataclasses import dataclass, replace

from common import ROOT

from tampbench.config.problem import load_problem
from tampbench.domains.tabletop import spec
from tampbench.domains.tabletop.refiner import make_refiner
from tampbench.domains.tabletop.scene import build_scene
from tampbench.manipulation.pose_references import grasp_base_ref, grasp_ref
from tampbench.manipulation.refinement_data import RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.motion.registry import MOTION_PLANNERS
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.collision import Attachment


@dataclass(frozen=True)
class Draws:
    bases: int  # base poses asked of each arm's generator, for each seed
    grasps: int  # grasps asked at each base
    seeds: int  # generator seeds


def blocker_sets(
    refiner: PickPlaceRefiner, start: ManipulationState, obj: str, draws: Draws
) -> tuple[set[frozenset[str]], int, int]:
    """The smallest sets of movables in the way of the grasps drawn for `obj` at the start, and
    how many bases and grasps were drawn (a generator yields `samples_per_reference` values, 4 by
    default, whatever is asked: more seeds draw more)."""
    found: set[frozenset[str]] = set()
    n_bases = n_grasps = 0
    for arm in refiner.scene.instance.arms:
        plan = [
            GroundAction("move", ("base_init", grasp_base_ref(obj))),
            GroundAction("pick", (obj, arm, grasp_base_ref(obj), grasp_ref(obj))),
        ]
        for seed in range(draws.seeds):  # a generator's seed, as a reset gives it a new one
            for base in itertools.islice(refiner.candidates(plan, 0, start, 7 + seed), draws.bases):
                n_bases += 1
                conf, bindings = start.conf.with_base(tuple(base.data)), {**start.bindings, **base.bindings}
                at = replace(start, conf=conf, bindings=bindings)
                for grasp in itertools.islice(refiner.candidates(plan, 1, at, 11 + seed), draws.grasps):
                    n_grasps += 1
                    data = grasp.data
                    held = Attachment(data.arm, obj, data.tool_to_object)
                    tucked = at.conf.arm(data.arm)
                    found.add(frozenset(refiner._pick_blockers(at, data, held, tucked) - {obj}))  # noqa: SLF001
    return {b for b in found if not any(c < b for c in found)}, n_bases, n_grasps


def greedy_order(sets: dict[str, set[frozenset[str]]], others: set[str]) -> tuple[list[str], list[str]]:
    """Objects freed one at a time (one with a blocker set already removed), and those left;
    `others`, the objects not probed, count as removable."""
    removed: list[str] = []
    while True:
        gone = set(removed) | others
        free = [o for o in sets if o not in removed and any(b <= gone for b in sets[o])]
        if not free:
            return removed, [o for o in sets if o not in removed]
        removed.append(free[0])


def main() -> None:
    raw = argparse.RawDescriptionHelpFormatter
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=raw)
    parser.add_argument("--files", required=True, help="comma-separated names of problems/published/ files")
    parser.add_argument("--bases", type=int, default=12, help="base poses drawn for each arm")
    parser.add_argument("--grasps", type=int, default=6, help="grasps drawn at each base")
    parser.add_argument("--seeds", type=int, default=1, help="generator seeds (a reset's new draws)")
    parser.add_argument("--objects", default="", help="only these objects (comma-separated)")
    args = parser.parse_args()
    for name in args.files.split(","):
        path = ROOT / "problems" / "published" / f"{name}.yaml"
        instance = spec.generate(load_problem(path).spec, 0)
        scene = build_scene(instance)
        try:
            planner = MOTION_PLANNERS.make("ompl-rrtconnect")
            refiner = make_refiner(scene, planner, RefinerSettings(), math.inf)
            start = refiner.initial_state()
            objects = args.objects.split(",") if args.objects else sorted(start.object_poses)
            sets = {}
            draws = Draws(args.bases, args.grasps, args.seeds)
            asked = f"up to {draws.bases} bases per arm and seed, {draws.grasps} grasps at each"
            print(f"{name}: {asked}, {draws.seeds} seeds")
            for obj in objects:
                sets[obj], n_bases, n_grasps = blocker_sets(refiner, start, obj, draws)
                shown = "; ".join(", ".join(sorted(b)) or "nothing" for b in sorted(sets[obj], key=sorted))
                drawn = f"({n_bases} bases, {n_grasps} grasps)"
                print(f"  {obj:12s} {drawn:24s} in the way: {shown or 'no grasp drawn'}", flush=True)
            order, stuck = greedy_order(sets, set(start.object_poses) - set(sets))
            print(f"  an order of removals: {', '.join(order) or '-'}")
            print(f"  no order frees: {', '.join(stuck) or '-'}")
        finally:
            scene.close()


if __name__ == "__main__":
    main()
