"""Benchmark: the published pybullet-planning corpus (problems/published/, tabletop-v0), per family.

    python benchmarks/published.py [--families distract,move_several] [--time-limit 120] [--jobs 1]
        [--task-planners bfws-then-lama,lapkt-bfws]

Runs every converted problem of the chosen families once (instance seed 0, planner seed 0; each run
in its own process, as `tampbench sweep` does) and prints each run, then one row per family:
files, solved, median time (an unsolved run counts at its limit), median objects picked up and
state updates (replans) of the solved runs; for the families with a size in their file names
(distract_N, move_several_N, ...) the largest N solved; and the ten problems PDDLStream was run on
(issue #25). With several task planners, one sweep runs each on every file (an A/B on the same
runs), a table per planner, and the files only one of them solved. Runs already in the output
folder are reused, so an interrupted benchmark resumes.
"""

from __future__ import annotations

import re
import statistics
from pathlib import Path
from typing import Any

import yaml
from common import ROOT, announce_bound, benchmark_parser, run_experiment

from tampbench.importers.problem_text import family_of as family

PUBLISHED = ROOT / "problems" / "published"
TEN = (  # the ten problems PDDLStream was run on in issue #25 (it solved the first four)
    "blocked",
    "simple",
    "distract_4",
    "move_several_4",
    "rearrangement_4",
    "two_tables_1",
    "separate_2",
    "sink_stove_2_0",
    "nonmonotonic_4_1",
    "dantam",
)
SIZED = ("distract", "move_several", "rearrangement", "sink_stove", "two_tables", "separate")


def size(name: str) -> int | None:
    """The last number of a sized file name (distract_16 -> 16, sink_stove_4_12 -> 12), or None."""
    numbers = re.findall(r"_(\d+)", name[len(family(name)) :])
    return int(numbers[-1]) if numbers else None


def main() -> None:
    parser = benchmark_parser(
        __doc__, "100 runs at 120 s: about 45 min at --jobs 2 here, 70 at --jobs 1 (two planners: twice that)"
    )
    parser.add_argument("--families", default="", help="comma-separated families (default: all)")
    parser.add_argument("--files", default="", help="comma-separated file names (default: all)")
    parser.add_argument("--time-limit", type=float, default=120.0, help="seconds per run")
    parser.add_argument("--jobs", type=int, default=1, help="runs at once (1 for clean timings)")
    parser.add_argument(
        "--task-planners",
        default="bfws-then-lama",
        help="comma-separated: an A/B in one sweep (configs/published.yaml runs bfws-then-lama too)",
    )
    parser.add_argument("--motion-planner", default="ompl-rrtconnect", help="see `tampbench list`")
    parser.add_argument("--label", default="published", help="the experiment's name (an A/B's side)")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results", help="results root")
    args = parser.parse_args()
    wanted = {f for f in args.families.split(",") if f}
    files = {f for f in args.files.split(",") if f}
    paths = [
        p
        for p in sorted(PUBLISHED.glob("*.yaml"))
        if (not wanted or family(p.stem) in wanted) and (not files or p.stem in files)
    ]
    by_key: dict[tuple[str, int], list[str]] = {}  # (problem name, movable objects) -> file names
    for path in paths:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        by_key.setdefault((data["name"], len(data.get("objects") or {})), []).append(path.stem)
    planners = [p for p in args.task_planners.split(",") if p]
    announce_bound(len(paths) * len(planners), args.time_limit, args.jobs)
    lines = [f"sweep: {args.label}", "problems:"] + [f"  - file: {p}" for p in paths]
    lines += [
        f"task_planners: [{', '.join(planners)}]",
        f"motion_planners: [{args.motion_planner}]",
        "instance_seeds: [0]",
        "planner_seeds: [0]",
        # a task-planner call never longer than the run (a short smoke run: --time-limit 5)
        f"limits: {{time_s: {args.time_limit}, task_planner_time_s: {min(20.0, args.time_limit)}, "
        f"motion_planner_iterations: 100, motion_planner_time_s: {min(10.0, args.time_limit)}}}",
    ]

    def show(record) -> None:  # type: ignore[no-untyped-def]
        # while running, two files of a family with as many objects (sink_stove_2_16, _2_20) look alike
        names = "|".join(by_key.get((record.problem, record.n_objects), [record.problem]))
        print(
            f"{names:28} {record.task_planner:14} {record.n_objects:3d} objects  {record.outcome:20} "
            f"{record.wall_time_s:6.1f} s  updates {record.state_updates:3d}",
            flush=True,
        )

    folder = args.output / args.label
    records = run_experiment("\n".join(lines) + "\n", folder / "sweep.yaml", args.jobs, show, sweep=True)
    solved_by = {}
    for planner in planners:  # each planner's runs come in the config's order of the files
        mine = [r for r in records if r.task_planner == planner]
        print(f"\n{planner}")
        solved_by[planner] = summarize(dict(zip([p.stem for p in paths], mine, strict=True)), args.time_limit)
    if len(planners) > 1:
        best = max(planners, key=lambda p: len(solved_by[p]))
        for planner in planners:
            only = sorted(solved_by[planner] - set().union(*(solved_by[q] for q in planners if q != planner)))
            print(f"solved by {planner} alone ({len(only)}): {', '.join(only)}")
        print(f"most solved: {best}")


def summarize(by_file: dict[str, Any], time_limit: float) -> set[str]:
    """Print one row per family, the total, the unsolved and the ten problems; the files solved."""
    rows: dict[str, list[tuple[str, Any]]] = {}
    for name, record in by_file.items():
        rows.setdefault(family(name), []).append((name, record))
    print(f"{'family':24} files solved  median s  picked  updates  largest N solved")
    for name, group in sorted(rows.items()):
        solved = [(n, r) for n, r in group if r.solved]
        times = [r.wall_time_s if r.solved else time_limit for _, r in group]
        picked = statistics.median(getattr(r, "objects_picked", 0) for _, r in solved) if solved else 0
        updates = statistics.median(r.state_updates for _, r in solved) if solved else 0
        sizes = [size(n) for n, _ in solved]
        largest = max((s for s in sizes if s is not None), default=None) if name in SIZED else None
        print(
            f"{name:24} {len(group):5d} {len(solved):6d} {statistics.median(times):9.1f} {picked:7.1f} "
            f"{updates:8.1f}  {'' if largest is None else largest}"
        )
    solved_files = {n for n, r in by_file.items() if r.solved}
    total = len(solved_files)
    print(f"{'all':24} {len(by_file):5d} {total:6d}  ({100 * total / max(len(by_file), 1):.0f}%)")
    unsolved = sorted(set(by_file) - solved_files)
    print(f"unsolved ({len(unsolved)}): {', '.join(unsolved)}")
    ten = [n for n in by_file if n in TEN]
    if ten:
        names = ", ".join(sorted(n for n in ten if n in solved_files))
        print(f"the ten problems of issue #25: {len(set(ten) & solved_files)}/{len(ten)} solved ({names})")
    return solved_files


if __name__ == "__main__":
    main()
