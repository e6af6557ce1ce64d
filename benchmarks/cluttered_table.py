"""Benchmark: the interface layer on randomized cluttered tables of growing size.

    python benchmarks/cluttered_table.py [--sizes 5,10,20,40] [--seeds 10] [--time-limit 60]
                                         [--target random] [--problem cluttered_table]
                                         [--jobs 1] [--output benchmarks/results]

Each size x seed is one run in its own process (as `tampbench run` does), with the spec in
problems/<problem>.yaml and only the object count (and the target rule, with --target) changed;
`--sizes spec` keeps the spec's own count. Prints, per size: solved rate, median and quartiles of
wall time over all runs (unsolved runs count at their time), median state updates and objects moved
of the solved runs, the longest plan tried, and peak memory. Runs already in the output folder are
reused, so an interrupted benchmark resumes. About 10 minutes per row of 10 seeds at 60 s when
most runs time out, far less when they solve.

    python benchmarks/cluttered_table.py --problem cluttered_table_dense --sizes spec
    python benchmarks/cluttered_table.py --problem cluttered_table_dense60 --sizes spec --time-limit 120
"""

from __future__ import annotations

import json
import statistics
import sys

from common import ROOT, add_run_options, announce_bound, benchmark_parser, quartiles, run_experiment


def main() -> int:
    parser = benchmark_parser(
        __doc__,
        "the defaults (4 sizes x 10 seeds, random targets) about 3 min here (most runs solve in 2-5 s); "
        "the dense 40-object row about 7 min, the dense 60 one at 120 s about 15 min (2026-12-16, 2 cores)",
    )
    parser.add_argument("--sizes", default="5,10,20,40", help="object counts, or `spec` for the spec's own")
    add_run_options(parser, seeds=10, per=" per size")
    parser.add_argument("--target", default=None, help="random | center | farthest (default: the spec's)")
    parser.add_argument("--problem", default="cluttered_table", help="a problem file's stem in problems/")
    parser.add_argument(
        "--interface",
        default="",
        help="extra `interface:` settings as YAML, e.g. '{candidate_order: random}' (for A/B runs)",
    )
    parser.add_argument("--label", default="", help="added to the experiment names (for A/B runs)")
    args = parser.parse_args()

    sizes: list[int | None] = [None] if args.sizes == "spec" else [int(s) for s in args.sizes.split(",")]
    print(
        f"{args.problem}: sizes {args.sizes}, {args.seeds} seeds, {args.time_limit:g} s limit, "
        f"{args.task_planner} + {args.motion_planner}, target {args.target or 'as specified'}, "
        f"jobs {args.jobs}"
    )
    announce_bound(len(sizes) * args.seeds, args.time_limit, args.jobs)
    rows = []
    for size in sizes:
        overrides = {}
        if size is not None:
            overrides["objects"] = {"count": size}
        if args.target:
            overrides["target"] = args.target
        name = (
            f"{args.problem}-{size or 'spec'}-{args.task_planner}-{args.motion_planner}-"
            f"{args.target or 'spec'}{'-' + args.label if args.label else ''}"
        )
        config_text = (
            f"experiment: {name}\nproblem: {ROOT / 'problems' / (args.problem + '.yaml')}\n"
            f"problem_overrides: {json.dumps(overrides)}\n"
            f"instance_seeds: {list(range(args.seeds))}\n"
            + (f"interface: {args.interface}\n" if args.interface else "")
            + f"task_planner: {args.task_planner}\nmotion_planner: {args.motion_planner}\n"
            f"limits: {{time_s: {args.time_limit}}}\n"
        )

        def show(record):  # type: ignore[no-untyped-def]
            print(
                f"  {record.n_objects:>3} objects seed {record.instance_seed:>2}: {record.outcome:<14} "
                f"{record.wall_time_s:6.1f} s  updates {record.state_updates:>3}  "
                f"moved {record.objects_moved if record.objects_moved is not None else '-':>2}  "
                f"longest plan {record.max_plan_length}",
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
                records[0].n_objects if records else size,
                len(solved),
                len(records),
                median,
                q1,
                q3,
                statistics.median([r.state_updates for r in solved]) if solved else 0.0,
                statistics.median([r.objects_moved or 0 for r in solved]) if solved else 0.0,
                max(r.max_plan_length for r in records),
                max(r.peak_rss_mb for r in records),
                ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items())),
            )
        )
    print()
    print(
        f"{'objects':>7} {'solved':>8} {'median s':>9} {'q1 s':>7} {'q3 s':>7} "
        f"{'updates':>8} {'moved':>6} {'longest':>8} {'peak MB':>8}  outcomes"
    )
    for size, ok, total, median, q1, q3, updates, moved, longest, peak, outcomes_text in rows:
        print(
            f"{size:>7} {ok:>3}/{total:<4} {median:>9.2f} {q1:>7.2f} {q3:>7.2f} "
            f"{updates:>8g} {moved:>6g} {longest:>8} {peak:>8.0f}  {outcomes_text}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
