"""Benchmark: non-monotonic rearrangement (Lagriffoul et al. 2018) on random instances.

    python benchmarks/rearrangement.py [--seeds 10] [--time-limit 60] [--green 2 --red 2 --blocked 2]

Each seed of problems/rearrangement.yaml (with the given numbers of objects) is one run in its own
process (as `tampbench run` does). Prints each run, the solved rate, median and quartiles of wall
time (unsolved runs count at their time limit), and, per run, how many red objects stand in front
of a green goal (`must return`: read off the instance) against how many the solution moved away
and brought back (`returned`). Runs already in the output folder are reused, so an interrupted
benchmark resumes.
"""

from __future__ import annotations

import functools
import json
import statistics
import sys
from pathlib import Path

from common import ROOT, add_run_options, announce_bound, benchmark_parser, quartiles, run_experiment


@functools.cache
def must_return(folder: Path, run_id: str) -> int:
    """How many objects of the run's instance stand at their goal in front of another's goal (read
    once per run: printed with the run, then counted in the summary)."""
    from tampbench.contract.registry import make_domain
    from tampbench.execution.request import RunRequest

    request = RunRequest.from_dict(json.loads((folder / run_id / "request.json").read_text("utf-8")))
    return len(make_domain(request.domain).instance_from_dict(request.instance).blockers())


def main() -> int:
    parser = benchmark_parser(
        __doc__, "the defaults about 4 min here (2026-12-17, 2 cores: median 20.5 s a run, two at a time)"
    )
    add_run_options(parser, seeds=10, task_planner="lapkt-bfws")
    parser.add_argument("--green", type=int, default=2, help="objects that travel to the back row")
    parser.add_argument("--red", type=int, default=2, help="objects that start at their goals")
    parser.add_argument("--blocked", type=int, default=2, help="red objects in front of a green goal")
    args = parser.parse_args()

    name = (
        f"rearrangement-g{args.green}r{args.red}b{args.blocked}-{args.task_planner}-{args.motion_planner}"
        f"-{args.time_limit:g}s"
    )
    print(
        f"rearrangement: {args.green} green, {args.red} red, {args.blocked} blocked; {args.seeds} seeds, "
        f"{args.time_limit:g} s limit, {args.task_planner} + {args.motion_planner}, jobs {args.jobs}"
    )
    announce_bound(args.seeds, args.time_limit, args.jobs)
    folder = args.output / name / "runs"

    def show(record) -> None:  # type: ignore[no-untyped-def]
        returned = "-" if record.returned is None else record.returned
        print(
            f"  seed {record.instance_seed:>2}: {record.outcome:<14} {record.wall_time_s:6.1f} s  "
            f"updates {record.state_updates:>2}  must return {must_return(folder, record.run_id)}  "
            f"returned {returned}",
            flush=True,
        )

    objects = f"{{green: {args.green}, red: {args.red}, blocked: {args.blocked}}}"
    config_text = (
        f"experiment: {name}\nproblem: {ROOT / 'problems' / 'rearrangement.yaml'}\n"
        f"problem_overrides: {{objects: {objects}}}\n"
        f"instance_seeds: {list(range(args.seeds))}\n"
        f"task_planner: {args.task_planner}\nmotion_planner: {args.motion_planner}\n"
        f"limits: {{time_s: {args.time_limit}}}\n"
    )
    records = run_experiment(config_text, args.output / f"{name}.yaml", args.jobs, show)
    hard = [r for r in records if must_return(folder, r.run_id) >= 2]
    solved = [r for r in records if r.solved]
    times = [r.wall_time_s if r.solved else max(r.wall_time_s, args.time_limit) for r in records]
    q1, median, q3 = quartiles(times)
    print()
    print(f"solved          {len(solved)}/{len(records)} ({100 * len(solved) / len(records):.0f}%)")
    if hard:
        won = sum(r.solved for r in hard)
        print(f"  of which      {won}/{len(hard)} where two or more objects must leave their goal and return")
    print(f"wall time       median {median:.2f} s (q1 {q1:.2f}, q3 {q3:.2f})")
    if solved:
        print(
            f"returned        median {statistics.median(r.returned for r in solved):g} objects a solved run"
        )
        print(f"state updates   median {statistics.median(r.state_updates for r in solved):g}")
        print(f"plan length     median {statistics.median(r.plan_length for r in solved):g} actions")
    print(f"peak memory     {max(r.peak_rss_mb for r in records):.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
