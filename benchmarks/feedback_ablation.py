"""Benchmark: does failure feedback matter? The three approaches on the same instances, one run.

    python benchmarks/feedback_ablation.py [--sizes 10,20,40] [--seeds 10] [--drawer-seeds 20]
                                           [--time-limit 60] [--jobs 1] [--output benchmarks/results]

The paper's claim (Srivastava et al. 2014, Sec. I and V) is that facts from failed refinements,
and replanning with them, are what make off-the-shelf task and motion planners work together.
This runs `interface-layer`, `no-feedback` and `error-free-only` (see `tampbench list`) on
cluttered tables of each size with the target at the centre, and on the drawer instances whose
outer object blocks the drawer (found on the instance's geometry, before any run), every run in its
own process with the same limits. Prints, per scenario and approach: solved, median wall time
(unsolved runs at the limit) and median motion-planner calls on the instances every approach
solved; then the ratios no-feedback / interface-layer of those calls and interface-layer /
no-feedback of the solved counts. Runs already in the output folder are reused (resumable).
"""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

from common import ROOT, announce_bound, benchmark_parser, quartiles, run_experiment
from drawer import blocking

APPROACHES = ("interface-layer", "no-feedback", "error-free-only")


def blocking_drawer_seeds(seeds: int) -> list[int]:
    """The drawer seeds among 0..seeds-1 whose outer object blocks the drawer."""
    from tampbench.config.problem import load_problem
    from tampbench.config.settings import Limits
    from tampbench.execution.request import build_requests
    from tampbench.interface.settings import InterfaceSettings

    problem = load_problem(ROOT / "problems" / "drawer.yaml", {})
    requests = build_requests(
        problem,
        "",
        list(range(seeds)),
        [0],
        ["fd-lama-first"],
        ["ompl-rrtconnect"],
        Limits(),
        InterfaceSettings(),
    )
    return [r.instance_seed for r in requests if blocking(r)[0]]


def main() -> int:
    parser = benchmark_parser(
        __doc__,
        "the defaults (3 sizes x 10 seeds and the blocking drawers, 3 approaches) about 60 min here "
        "(2026-12-16, 2 cores): no-feedback and error-free-only time out on most large tables",
    )
    parser.add_argument(
        "--sizes", default="10,20,40", help="cluttered-table object counts (target at the centre)"
    )
    parser.add_argument("--seeds", type=int, default=10, help="instance seeds 0..N-1 per table size")
    parser.add_argument(
        "--drawer-seeds", type=int, default=20, help="drawer seeds 0..N-1 to pick blocking ones from"
    )
    parser.add_argument("--time-limit", type=float, default=60.0, help="seconds per run")
    parser.add_argument("--jobs", type=int, default=1, help="runs at once (1 for clean timings)")
    parser.add_argument("--approaches", default=",".join(APPROACHES), help="comma-separated")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results", help="results root")
    args = parser.parse_args()
    approaches = args.approaches.split(",")

    scenarios: list[tuple[str, str, str, list[int]]] = []  # (label, problem file, overrides, seeds)
    for size in [int(s) for s in args.sizes.split(",") if s]:
        overrides = json.dumps({"objects": {"count": size}, "target": "center"})
        scenarios.append((f"table-{size}-center", "cluttered_table.yaml", overrides, list(range(args.seeds))))
    if args.drawer_seeds:
        seeds = blocking_drawer_seeds(args.drawer_seeds)
        print(f"drawer: seeds {seeds} of 0..{args.drawer_seeds - 1} block the drawer")
        if seeds:
            scenarios.append(("drawer-blocking", "drawer.yaml", "{}", seeds))

    announce_bound(sum(len(s[3]) for s in scenarios) * len(approaches), args.time_limit, args.jobs)
    summary = []
    for label, problem, overrides, seeds in scenarios:
        by_approach = {}
        for approach in approaches:
            name = f"ablation-{label}-{approach}"
            config_text = (
                f"experiment: {name}\nproblem: {ROOT / 'problems' / problem}\n"
                f"problem_overrides: {overrides}\ninstance_seeds: {seeds}\napproach: {approach}\n"
                f"limits: {{time_s: {args.time_limit}}}\n"
            )

            def show(record, approach=approach, label=label):  # type: ignore[no-untyped-def]
                print(
                    f"  {label} {approach:<16} seed {record.instance_seed:>2}: {record.outcome:<14} "
                    f"{record.wall_time_s:6.1f} s  motion calls {record.motion_planner_calls:>5}  "
                    f"updates {record.state_updates:>3}",
                    flush=True,
                )

            by_approach[approach] = run_experiment(config_text, args.output / f"{name}.yaml", args.jobs, show)
        common = set.intersection(*({r.instance_seed for r in rs if r.solved} for rs in by_approach.values()))
        for approach, records in by_approach.items():
            times = [r.wall_time_s if r.solved else max(r.wall_time_s, args.time_limit) for r in records]
            calls = [r.motion_planner_calls for r in records if r.solved and r.instance_seed in common]
            summary.append(
                (
                    label,
                    approach,
                    sum(r.solved for r in records),
                    len(records),
                    quartiles(times)[1],
                    statistics.median(calls) if calls else float("nan"),
                    len(common),
                    statistics.median(r.motion_planner_calls for r in records),
                    statistics.median(r.collision_checks for r in records),
                    statistics.median(r.task_planner_calls for r in records),
                )
            )
    print()
    print(
        f"{'scenario':<20} {'approach':<16} {'solved':>8} {'median s':>9} {'motion calls':>13} {'common':>7}"
        f" {'calls (all)':>12} {'checks (all)':>13} {'task calls':>11}"
    )
    for label, approach, solved, total, median, calls, common, all_calls, checks, task in summary:
        print(
            f"{label:<20} {approach:<16} {solved:>3}/{total:<4} {median:>9.2f} {calls:>13g} {common:>7}"
            f" {all_calls:>12g} {checks:>13g} {task:>11g}"
        )
    print("(motion calls: median over the instances every approach solved; `(all)`: over every run)")
    print()
    print(
        "ratios per scenario: motion calls no-feedback / interface-layer (commonly solved instances), "
        "solved interface-layer / no-feedback"
    )
    rows = {(row[0], row[1]): (row[2], row[5]) for row in summary}
    for label, *_ in scenarios:
        ours, theirs = rows.get((label, "interface-layer")), rows.get((label, "no-feedback"))
        if ours and theirs:
            call_ratio = theirs[1] / ours[1] if ours[1] and ours[1] == ours[1] else float("nan")
            solved_ratio = ours[0] / theirs[0] if theirs[0] else float("inf")
            print(
                f"  {label:<20} calls x{call_ratio:.2f}   "
                f"solved x{solved_ratio:.2f} ({ours[0]} vs {theirs[0]})"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
