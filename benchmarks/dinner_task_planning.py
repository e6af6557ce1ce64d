"""Benchmark: cost-optimal task planning alone on the dinner-layout model (no geometry yet).

    python benchmarks/dinner_task_planning.py [--pairs 1,2,3,4] [--seeds 3] [--time-limit 120]

For each number of cup/bowl pairs and seed: random object names, random sides (OnLeft / OnRight)
for objects and settings, cups and bowls of random sizes within problems/dinner_layout.yaml's
ranges (for the stack heights of the model), four tray slots; one `fd-seq-opt-lmcut` call on the
initial state. Prints
the median planner time, plan cost, whether the tray is used, and how many runs finished in the
limit: where optimal task planning becomes the bottleneck of this domain.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np
from common import benchmark_parser


def main() -> int:
    parser = benchmark_parser(
        __doc__,
        "the defaults about 7 min here (2026-12-17, 2 cores): 3 pairs take about 5 s a call, "
        "and each 4-pair call uses its whole 120 s",
    )
    parser.add_argument(
        "--pairs", default="1,2,3,4", help="comma-separated numbers of cup/bowl pairs, one row each"
    )
    parser.add_argument("--seeds", type=int, default=3, help="random models per row")
    parser.add_argument("--time-limit", type=float, default=120.0, help="seconds per planner call")
    parser.add_argument("--slots", type=int, default=4, help="stacks the tray holds")
    args = parser.parse_args()

    from tampbench.domains.dinner_layout.model import ARMS, initial_problem
    from tampbench.domains.dinner_layout.spec import BOWL, CUP, Piece
    from tampbench.domains.dinner_layout.stack_height import height_facts
    from tampbench.taskplan.base import PlannerLimits, TaskStatus
    from tampbench.taskplan.pddl import plan_cost
    from tampbench.taskplan.registry import make_task_planner

    planner = make_task_planner("fd-seq-opt-lmcut")
    print(f"{'pairs':>5} {'solved':>7} {'median s':>9} {'max s':>8} {'cost':>6} {'tray':>5}")
    for pairs in (int(p) for p in args.pairs.split(",")):
        times, costs, trays, solved = [], [], [], 0
        for seed in range(args.seeds):
            rng = np.random.default_rng([seed, pairs])
            names = [f"o{int(v)}" for v in rng.choice(10_000, size=2 * pairs, replace=False)]
            side = {o: ARMS[int(rng.integers(2))] for o in names}
            setting = {o: ARMS[int(rng.integers(2))] for o in names}
            sizes = {CUP: ((0.056, 0.062), (0.08, 0.09)), BOWL: ((0.115, 0.125), (0.05, 0.06))}
            pieces = []
            for k, name in enumerate(names):
                kind = (CUP, BOWL)[k % 2]
                (d0, d1), (h0, h1) = sizes[kind]
                diameter, height = float(rng.uniform(d0, d1)), float(rng.uniform(h0, h1))
                pieces.append(Piece(name, kind, diameter, height, 0.0, 0.0, (0.0, 0.0), k // 2))
            problem = initial_problem(
                f"dinner-{pairs}-{seed}", names, side, setting, args.slots, heights=height_facts(pieces)
            )
            with tempfile.TemporaryDirectory() as folder:
                result = planner.solve(problem, Path(folder), PlannerLimits(time_s=args.time_limit))
            times.append(result.time_s)
            if result.status is TaskStatus.SOLVED and result.plan is not None:
                solved += 1
                costs.append(plan_cost(problem, result.plan))
                trays.append(any(a.name == "lift-tray" for a in result.plan))
        cost = f"{statistics.median(costs):6g}" if costs else "     -"
        tray = f"{sum(trays)}/{len(trays)}" if trays else "-"
        print(
            f"{pairs:>5} {solved:>3}/{args.seeds:<3} {statistics.median(times):>9.2f} {max(times):>8.2f} "
            f"{cost} {tray:>5}",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
