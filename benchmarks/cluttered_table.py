"""Benchmark: the interface layer on randomized cluttered tables of growing size.

    python benchmarks/cluttered_table.py [--sizes 5,10,20,40] [--seeds 10] [--time-limit 60]
                                         [--jobs 1] [--output benchmarks/results]

Each size x seed is one run in its own process (as `tampbench run` does), with the spec in
problems/cluttered_table.yaml and only the object count changed. Prints, per size: solved rate,
median and quartiles of wall time over all runs (unsolved runs count at their time), median state
updates of the solved runs, and peak memory. Runs already in the output folder are reused, so an
interrupted benchmark resumes.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from common import ROOT, quartiles, run_experiment


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", default="5,10,20,40")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--jobs", type=int, default=1, help="runs at once (1 for clean timings)")
    parser.add_argument("--task-planner", default="fd-lama-first")
    parser.add_argument("--motion-planner", default="ompl-rrtconnect")
    parser.add_argument("--target", default="random")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results")
    args = parser.parse_args()

    sizes = [int(s) for s in args.sizes.split(",")]
    print(
        f"cluttered table: sizes {sizes}, {args.seeds} seeds, {args.time_limit:g} s limit, "
        f"{args.task_planner} + {args.motion_planner}, target {args.target}, jobs {args.jobs}"
    )
    rows = []
    for size in sizes:
        name = f"cluttered-table-{size}-{args.task_planner}-{args.motion_planner}-{args.target}"
        config_text = (
            f"experiment: {name}\nproblem: {ROOT / 'problems' / 'cluttered_table.yaml'}\n"
            f"problem_overrides: {{objects: {{count: {size}}}, target: {args.target}}}\n"
            f"instance_seeds: {list(range(args.seeds))}\n"
            f"task_planner: {args.task_planner}\nmotion_planner: {args.motion_planner}\n"
            f"limits: {{time_s: {args.time_limit}}}\n"
        )

        def show(record, size=size):  # type: ignore[no-untyped-def]
            print(
                f"  {size:>3} objects seed {record.instance_seed:>2}: {record.outcome:<14} "
                f"{record.wall_time_s:6.1f} s  updates {record.state_updates}",
                flush=True,
            )

        records = run_experiment(config_text, args.output / f"{name}.yaml", args.jobs, show)
        solved = [r for r in records if r.solved]
        times = [r.wall_time_s if r.solved else max(r.wall_time_s, args.time_limit) for r in records]
        q1, median, q3 = quartiles(times)
        outcomes: dict[str, int] = {}
        for r in records:
            outcomes[r.outcome] = outcomes.get(r.outcome, 0) + 1
        rows.append(
            (
                size,
                len(solved),
                len(records),
                median,
                q1,
                q3,
                statistics.median([r.state_updates for r in solved]) if solved else 0.0,
                max(r.peak_rss_mb for r in records),
                ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items())),
            )
        )
    print()
    print(
        f"{'objects':>7} {'solved':>8} {'median s':>9} {'q1 s':>7} {'q3 s':>7} "
        f"{'updates':>8} {'peak MB':>8}  outcomes"
    )
    for size, ok, total, median, q1, q3, updates, peak, outcomes_text in rows:
        print(
            f"{size:>7} {ok:>3}/{total:<4} {median:>9.2f} {q1:>7.2f} {q3:>7.2f} "
            f"{updates:>8g} {peak:>8.0f}  {outcomes_text}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
