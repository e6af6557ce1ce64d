"""Benchmark: the dense cluttered table as a family of problems, one row per member, the worst named.

    python benchmarks/clutter_families.py [--family configs/sweep-dense-family.yaml] [--members a,b]
                                          [--seeds 10] [--time-limit 60] [--jobs 1]
                                          [--interface '{...}'] [--overrides '{...}'] [--label name]

The family is a sweep file whose `problems` entries each name a member (`overrides: {name: ...}`):
every member runs on instance seeds 0..N-1, each run in its own process (as `tampbench run` does).
Prints, per member: solved, median / q1 / q3 of wall time over all runs (unsolved at their time),
median state updates and objects moved of the solved runs, median IK time and its share of the run,
median collision checks, peak MB; then the worst member (fewest solved, then slowest) and how long
the benchmark took. `--interface` (interface settings), `--overrides` (problem keys, merged into
every member's) and `--label` run a variant beside the stored one, on the same seeds, for A/B
comparisons. Runs already stored are reused, so an interrupted benchmark resumes.
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import yaml
from common import ROOT, add_run_options, announce_bound, benchmark_parser, quartiles, run_experiment


def members(family: Path) -> list[tuple[str, Path, dict[str, Any]]]:
    """(name, problem file, overrides) of each member of a family sweep file."""
    data = yaml.safe_load(family.read_text(encoding="utf-8"))
    found = []
    for entry in data["problems"]:
        overrides = dict(entry.get("overrides") or {})
        found.append((str(overrides["name"]), (family.parent / entry["file"]).resolve(), overrides))
    return found


def row(name: str, records: list[Any], limit: float) -> dict[str, Any]:
    solved = [r for r in records if r.solved]
    q1, median, q3 = quartiles([r.wall_time_s if r.solved else max(r.wall_time_s, limit) for r in records])

    def mid(values: list[float]) -> float:
        return statistics.median(values) if values else 0.0

    return {
        "member": name,
        "solved": len(solved),
        "runs": len(records),
        "median": median,
        "q1": q1,
        "q3": q3,
        "updates": mid([r.state_updates for r in solved]),
        "moved": mid([r.objects_moved or 0 for r in solved]),
        "ik_s": mid([r.ik_time_s for r in records]),
        "ik_share": mid([r.ik_time_s / r.wall_time_s for r in records if r.wall_time_s > 0]),
        "ik_calls": mid([r.ik_calls for r in records]),
        "checks": mid([r.collision_checks for r in records]),
        "peak_mb": max(r.peak_rss_mb for r in records),
        "outcomes": ", ".join(f"{k} {v}" for k, v in sorted(_counts(records).items())),
    }


def _counts(records: list[Any]) -> dict[str, int]:
    counts: dict[str, int] = {}
    for record in records:
        counts[str(record.outcome)] = counts.get(str(record.outcome), 0) + 1
    return counts


def main() -> int:
    parser = benchmark_parser(
        __doc__, "the 8 members x 10 seeds at 60 s about 25 min here with --jobs 2 (2026-12-17, 2 cores)"
    )
    parser.add_argument("--family", type=Path, default=ROOT / "configs" / "sweep-dense-family.yaml")
    parser.add_argument("--members", default="", help="comma-separated member names (default: all)")
    add_run_options(parser, seeds=10, per=" per member")
    parser.add_argument("--interface", default="", help="extra `interface:` settings as YAML (A/B runs)")
    parser.add_argument(
        "--overrides",
        default="",
        help="problem overrides as YAML for every member, e.g. '{torso: auto}' (A/B runs)",
    )
    parser.add_argument("--label", default="", help="added to the experiment names (A/B runs)")
    args = parser.parse_args()
    chosen = [m for m in members(args.family) if not args.members or m[0] in args.members.split(",")]
    print(
        f"{args.family.name}: {len(chosen)} members, {args.seeds} seeds, {args.time_limit:g} s limit, "
        f"{args.task_planner} + {args.motion_planner}, jobs {args.jobs}"
        + (f", interface {args.interface}" if args.interface else "")
        + (f", overrides {args.overrides}" if args.overrides else "")
    )
    announce_bound(len(chosen) * args.seeds, args.time_limit, args.jobs)
    start = time.perf_counter()
    rows = []
    extra = yaml.safe_load(args.overrides) if args.overrides else {}
    for name, problem, overrides in chosen:
        overrides = {**overrides, **extra}
        experiment = f"family-{name}-{args.task_planner}{'-' + args.label if args.label else ''}"
        config_text = (
            f"experiment: {experiment}\nproblem: {problem}\nproblem_overrides: {json.dumps(overrides)}\n"
            f"instance_seeds: {list(range(args.seeds))}\n"
            + (f"interface: {args.interface}\n" if args.interface else "")
            + f"task_planner: {args.task_planner}\nmotion_planner: {args.motion_planner}\n"
            f"limits: {{time_s: {args.time_limit}, task_planner_time_s: 10}}\n"
        )

        def show(record: Any, name: str = name) -> None:
            print(
                f"  {name} seed {record.instance_seed:>2}: {record.outcome:<14} {record.wall_time_s:6.1f} s  "
                f"updates {record.state_updates:>3}  ik {record.ik_time_s:5.1f} s  "
                f"checks {record.collision_checks:>7}",
                flush=True,
            )

        records = run_experiment(config_text, args.output / f"{experiment}.yaml", args.jobs, show)
        rows.append(row(name, records, args.time_limit))
    print()
    print(
        f"{'member':<28} {'solved':>7} {'median':>7} {'q1':>6} {'q3':>6} {'updates':>7} {'moved':>5} "
        f"{'IK s':>5} {'IK %':>5} {'IK calls':>8} {'checks':>8} {'peak MB':>7}  outcomes"
    )
    for r in rows:
        print(
            f"{r['member']:<28} {r['solved']:>3}/{r['runs']:<3} {r['median']:>7.1f} {r['q1']:>6.1f} "
            f"{r['q3']:>6.1f} {r['updates']:>7g} {r['moved']:>5g} {r['ik_s']:>5.1f} "
            f"{100 * r['ik_share']:>5.0f} {r['ik_calls']:>8g} {r['checks']:>8g} {r['peak_mb']:>7.0f}  "
            f"{r['outcomes']}"
        )
    worst = min(rows, key=lambda r: (r["solved"] / max(r["runs"], 1), -r["median"]))
    print(
        f"\nworst member: {worst['member']} ({worst['solved']}/{worst['runs']}, "
        f"median {worst['median']:.1f} s)"
    )
    print(f"benchmark took {(time.perf_counter() - start) / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
