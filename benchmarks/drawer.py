"""Benchmark: the object in a drawer (Srivastava et al. 2014, V.A) on random instances.

    python benchmarks/drawer.py [--seeds 20] [--time-limit 60] [--jobs 1] [--output benchmarks/results]

Each seed of problems/drawer.yaml is one run in its own process (as `tampbench run` does). Prints
the solved rate, median and quartiles of wall time (unsolved runs count at their time limit), and
how often the outer object was moved against how often it blocked: an instance is *blocking* when
the drawer, opened just far enough to take the inner object from above, runs into the outer object
(measured on the instance's own geometry, independently of the planner). Runs already in the
output folder are reused, so an interrupted benchmark resumes.
"""

from __future__ import annotations

import json
import math
import statistics
import sys

from common import ROOT, add_run_options, announce_bound, benchmark_parser, quartiles, run_experiment


def blocking(request) -> tuple[bool, float]:  # type: ignore[no-untyped-def]
    """Whether the outer object stands in the way of the shortest useful opening, and that opening."""
    from tampbench.contract.registry import make_domain
    from tampbench.domains.drawer.refiner import DrawerRefiner
    from tampbench.domains.drawer.spec import OUTER
    from tampbench.manipulation.refinement_data import RefinerSettings

    domain = make_domain(request.domain)
    scene = domain.build_scene(domain.instance_from_dict(request.instance))
    try:
        refiner = DrawerRefiner(scene, None, RefinerSettings(), deadline=math.inf)
        pull = min(refiner.shortest_useful_pull(refiner.initial_state()), scene.cabinet.spec.travel)
        scene.cabinet.set_pull(pull)
        return bool(scene.cabinet.drawer_contacts(scene.world.bodies[OUTER].body_id)), pull
    finally:
        scene.close()


def main() -> int:
    parser = benchmark_parser(
        __doc__, "the defaults about 2 min here (2026-12-14, 2 cores: median 2.2 s a run, every run solved)"
    )
    add_run_options(parser, seeds=20)
    args = parser.parse_args()

    from tampbench.execution.request import RunRequest

    name = f"drawer-{args.task_planner}-{args.motion_planner}"
    print(
        f"drawer: {args.seeds} seeds, {args.time_limit:g} s limit, {args.task_planner} + "
        f"{args.motion_planner}, jobs {args.jobs}"
    )
    announce_bound(args.seeds, args.time_limit, args.jobs)

    def show(record) -> None:  # type: ignore[no-untyped-def]
        pull = "-" if record.pull_distance_m is None else f"{record.pull_distance_m:.2f} m"
        print(
            f"  seed {record.instance_seed:>2}: {record.outcome:<14} {record.wall_time_s:6.1f} s  "
            f"updates {record.state_updates}  pull {pull}  outer moved {record.outer_moved}",
            flush=True,
        )

    config_text = (
        f"experiment: {name}\nproblem: {ROOT / 'problems' / 'drawer.yaml'}\n"
        f"instance_seeds: {list(range(args.seeds))}\n"
        f"task_planner: {args.task_planner}\nmotion_planner: {args.motion_planner}\n"
        f"limits: {{time_s: {args.time_limit}}}\n"
    )
    records = run_experiment(config_text, args.output / f"{name}.yaml", args.jobs, show)
    folder = args.output / name / "runs"
    blocked = {}
    for record in records:
        request_file = folder / record.run_id / "request.json"
        request = RunRequest.from_dict(json.loads(request_file.read_text("utf-8")))
        blocked[record.run_id] = blocking(request)

    solved = [r for r in records if r.solved]
    times = [r.wall_time_s if r.solved else max(r.wall_time_s, args.time_limit) for r in records]
    q1, median, q3 = quartiles(times)
    n_blocked = sum(b for b, _ in blocked.values())
    moved = [r for r in solved if r.outer_moved]
    moved_when_blocked = sum(1 for r in moved if blocked[r.run_id][0])
    partial = [r for r in solved if not r.outer_moved and blocked[r.run_id][0] is False]
    print()
    print(f"solved          {len(solved)}/{len(records)} ({100 * len(solved) / len(records):.0f}%)")
    print(f"wall time       median {median:.2f} s (q1 {q1:.2f}, q3 {q3:.2f})")
    print(f"blocking        {n_blocked}/{len(records)} instances")
    print(f"outer moved     {len(moved)}/{len(solved)} solved runs ({moved_when_blocked} of them blocking)")
    print(f"not moved       {len(solved) - len(moved)} solved runs, {len(partial)} on non-blocking instances")
    if solved:
        print(f"pull distance   median {statistics.median(r.pull_distance_m for r in solved):.2f} m")
        print(f"state updates   median {statistics.median(r.state_updates for r in solved):g}")
    print(f"peak memory     {max(r.peak_rss_mb for r in records):.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
