"""Benchmark: laying out a table for dinner (Srivastava et al. 2014, V.C) with 1 to 4 cup/bowl pairs.

    python benchmarks/dinner_layout.py [--pairs 1 2 3 4] [--seeds 10] [--time-limit 120] [--jobs 1]
        [--task-planner fd-seq-opt-lmcut] [--after-definite continue|restart] [--check-optimal]

Each (pairs, seed) is one run of problems/dinner_layout.yaml in its own process, cost-optimal task
planning with fd-seq-opt-lmcut. Prints per number of pairs: the solved rate, median and quartiles of
wall time (unsolved runs count at their time limit), how often the tray is used, the median plan
cost, state updates and task planner calls, and the task planner's share of the wall time, which
shows where optimal task planning becomes the bottleneck. Stored runs are reused (resumable).
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

from common import ROOT, announce_bound, benchmark_parser, quartiles, run_experiment


def optimal_cost_for_learned(run_folder: Path, task_planner: str) -> int | None:
    """The optimal plan cost from the initial state with every fact the run learned (outside the
    timed run): a solved plan is optimal for what was learned when its cost equals this."""
    import json
    import tempfile

    from tampbench.contract.registry import make_domain
    from tampbench.execution.request import RunRequest
    from tampbench.taskplan.base import PlannerLimits, TaskStatus
    from tampbench.taskplan.pddl import plan_cost
    from tampbench.taskplan.registry import make_task_planner

    request = RunRequest.from_dict(json.loads((run_folder / "request.json").read_text("utf-8")))
    learned = json.loads((run_folder / "trace.json").read_text("utf-8"))["learned_facts"]
    domain = make_domain(request.domain)
    problem = domain.initial_problem(domain.instance_from_dict(request.instance))
    facts = {tuple(fact.strip("()").split()) for fact in learned}
    task = problem.with_init(problem.init | facts)
    with tempfile.TemporaryDirectory() as scratch:
        limits = PlannerLimits(time_s=600, memory_mb=4096)
        answer = make_task_planner(task_planner).solve(task, Path(scratch), limits)
    if answer.status is not TaskStatus.SOLVED or answer.plan is None:
        return None
    return plan_cost(task, answer.plan)


def main() -> int:
    parser = benchmark_parser(
        __doc__,
        "the defaults about 25 min here (2026-12-17, 2 cores): 1-3 pairs take 3-12 s a run, "
        "and with fd-seq-opt-lmcut every 4-pair run uses its whole 120 s",
    )
    parser.add_argument(
        "--pairs", type=int, nargs="+", default=[1, 2, 3, 4], help="cup/bowl pairs, one row each"
    )
    parser.add_argument("--seeds", type=int, default=10, help="instance seeds 0..N-1 per row")
    parser.add_argument(
        "--time-limit", type=float, default=120.0, help="seconds per run (and per task-planner call)"
    )
    parser.add_argument("--jobs", type=int, default=1, help="runs at once (1 for clean timings)")
    parser.add_argument(
        "--task-planner", default="fd-seq-opt-lmcut", help="a cost-optimal one, see `tampbench list`"
    )
    parser.add_argument(
        "--after-definite",
        choices=["continue", "restart"],
        default="continue",
        help="replan from the refused step (Alg. 1) or the whole problem",
    )
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results", help="results root")
    parser.add_argument(
        "--check-optimal",
        action="store_true",
        help="after the runs, plan each solved run's problem once more from the initial "
        "state with all it learned, and count the plans whose cost is optimal for that",
    )
    args = parser.parse_args()
    print(
        f"dinner layout: pairs {args.pairs}, {args.seeds} seeds, {args.time_limit:g} s limit, "
        f"{args.task_planner} + ompl-rrtconnect, after definite failures: {args.after_definite}, "
        f"jobs {args.jobs}"
    )
    announce_bound(len(args.pairs) * args.seeds, args.time_limit, args.jobs)

    def show(record) -> None:  # type: ignore[no-untyped-def]
        print(
            f"  {record.n_objects // 2} pairs seed {record.instance_seed:>2}: {record.outcome:<14} "
            f"{record.wall_time_s:6.1f} s (task {record.task_plan_time_s:5.1f} s)  "
            f"updates {record.state_updates}  cost {record.plan_cost}  tray {record.used_tray}  "
            f"handoffs {record.handoffs}",
            flush=True,
        )

    rows = []
    for pairs in args.pairs:
        name = f"dinner-{pairs}-pairs-{args.task_planner}-{args.after_definite}"
        config_text = (
            f"experiment: {name}\nproblem: {ROOT / 'problems' / 'dinner_layout.yaml'}\n"
            f"problem_overrides: {{pairs: {pairs}}}\ninstance_seeds: {list(range(args.seeds))}\n"
            f"task_planner: {args.task_planner}\nmotion_planner: ompl-rrtconnect\n"
            f"limits: {{time_s: {args.time_limit}, task_planner_time_s: {args.time_limit}}}\n"
            "interface: {max_refine_attempts: 200, samples_per_reference: 3, "
            f"after_definite: {args.after_definite}}}\n"
        )
        rows.append((pairs, run_experiment(config_text, args.output / f"{name}.yaml", args.jobs, show), name))

    print()
    print(
        "pairs  solved   median s  (q1, q3)        tray   cost  first  updates  planner calls  task share"
        + ("  optimal" if args.check_optimal else "")
    )
    for pairs, records, name in rows:
        solved = [r for r in records if r.solved]
        times = [r.wall_time_s if r.solved else max(r.wall_time_s, args.time_limit) for r in records]
        q1, median, q3 = quartiles(times)
        share = sum(r.task_plan_time_s for r in records) / max(sum(r.wall_time_s for r in records), 1e-9)

        def med(values: list[float]) -> str:
            return f"{statistics.median(values):g}" if values else "-"

        tray = f"{sum(bool(r.used_tray) for r in solved)}/{len(solved)}"
        cost, updates = med([r.plan_cost for r in solved]), med([r.state_updates for r in solved])
        first = med([r.first_plan_cost for r in solved if r.first_plan_cost is not None])
        optimal = ""
        if args.check_optimal:
            best = [
                optimal_cost_for_learned(args.output / name / "runs" / r.run_id, args.task_planner)
                for r in solved
            ]
            optimal = f"  {sum(b == r.plan_cost for b, r in zip(best, solved, strict=True)):>3}/{len(solved)}"
        print(
            f"{pairs:>5}  {len(solved):>2}/{len(records):<3}  {median:8.2f}  ({q1:.2f}, {q3:.2f})"
            f"  {tray:>6}  {cost:>5}  {first:>5}  {updates:>7}"
            f"  {med([r.task_planner_calls for r in records]):>13}  {100 * share:9.0f}%{optimal}"
        )
    outcomes = sorted({(pairs, r.outcome) for pairs, records, _ in rows for r in records if not r.solved})
    for pairs, outcome in outcomes:
        count = sum(1 for p, records, _ in rows if p == pairs for r in records if r.outcome == outcome)
        print(f"  {pairs} pairs, {outcome}: {count}")
    print(f"peak memory {max(r.peak_rss_mb for _, records, _ in rows for r in records):.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
