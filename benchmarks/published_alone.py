"""Benchmark: can this robot move each object of a published problem at all? Each object alone.

    python benchmarks/published_alone.py --files blocks_row,move_regrasp [--time-limit 30] [--jobs 1]

The corpus was written for a PR2, whose gripper is narrow; tampbench's robot has two Panda hands,
20 cm across the fingers. For every chosen file this writes, for each goal object and each object
standing within `--near` of one (those likely in its way), a problem of that object alone among the
fixed obstacles, with its own goal (its region, pose, sink or stove; else: held), and runs it once.
An object that cannot be moved even alone makes every plan through it impossible for this robot:
the script prints, per file, the objects that failed alone and why (a sampling-based answer, not a
proof: `--time-limit` bounds it). Derived problems go under `--output`, never into problems/.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from pathlib import Path
from typing import Any

import yaml
from common import ROOT, announce_bound, benchmark_parser, run_experiment

PUBLISHED = ROOT / "problems" / "published"


def goal_objects(goal: dict[str, Any]) -> set[str]:
    """The objects a problem's goal names (regions, classes, poses, holding, cleaned, cooked)."""
    names = set(goal.get("regions") or {}) | set(goal.get("poses") or {})
    names |= {o for c in (goal.get("class_regions") or {}).values() for o in c["objects"]}
    holding = goal.get("holding")
    names |= set(holding["objects"]) if isinstance(holding, dict) else {holding} if holding else set()
    return names | set(goal.get("cleaned") or ()) | set(goal.get("cooked") or ())


def alone(data: dict[str, Any], obj: str) -> dict[str, Any]:
    """The problem of `obj` alone among the fixed obstacles, with its own goal (else: held)."""
    goal = data["goal"]
    own: dict[str, Any] = {}
    for key in ("regions", "poses"):
        if obj in (goal.get(key) or {}):
            own[key] = {obj: goal[key][obj]}
    for c in (goal.get("class_regions") or {}).values():
        if obj in c["objects"]:
            own["regions"] = {obj: c["region"]}
    for key in ("cleaned", "cooked"):
        if obj in (goal.get(key) or ()):
            own[key] = [obj]
    if "cooked" in own:
        own["cleaned"] = [obj]  # to cook it, clean it first
    if not own:
        own["holding"] = obj
    return {**data, "name": f"alone-{obj}", "objects": {obj: data["objects"][obj]}, "goal": own}


def chosen_objects(data: dict[str, Any], near: float) -> list[str]:
    """The goal objects and every object within `near` (m) of one."""
    objects = data.get("objects") or {}
    wanted = goal_objects(data["goal"]) & set(objects)
    at = {name: o["at"] for name, o in objects.items()}
    close = {
        name
        for name in objects
        for w in wanted
        if name not in wanted and math.dist(at[name][:2], at[w][:2]) <= near
    }
    return sorted(wanted) + sorted(close)


def commonest_failure(trace: Path) -> str:
    """The failure a run met most often (from its trace), or its empty generators' action."""
    if not trace.is_file():
        return "no trace"
    iterations = json.loads(trace.read_text(encoding="utf-8"))["iterations"]
    causes = Counter(u["cause"] for it in iterations for u in it.get("updates", []))
    empty = Counter(
        it["plan"][int(step)].split()[0].strip("(")
        for it in iterations
        for step in (it.get("empty_generators") or {})
        if int(step) < len(it["plan"])
    )
    if causes:
        cause, n = causes.most_common(1)[0]
        return f"{cause} x{n}"
    return f"no sample for {empty.most_common(1)[0][0]}" if empty else "no failure recorded"


def main() -> None:
    parser = benchmark_parser(__doc__, "blocks_row and move_regrasp at 30 s: about 2 min here")
    parser.add_argument("--files", required=True, help="comma-separated file names of problems/published")
    parser.add_argument("--near", type=float, default=0.25, help="metres: neighbours of a goal object")
    parser.add_argument("--time-limit", type=float, default=30.0, help="seconds per run")
    parser.add_argument("--jobs", type=int, default=1, help="runs at once")
    parser.add_argument("--task-planner", default="fd-lama-first", help="see `tampbench list`")
    parser.add_argument("--label", default="published-alone", help="the experiment's name")
    parser.add_argument("--output", type=Path, default=ROOT / "benchmarks" / "results", help="results root")
    args = parser.parse_args()
    folder = args.output / args.label
    problems = folder / "problems"
    problems.mkdir(parents=True, exist_ok=True)
    runs: list[tuple[str, str, Path]] = []
    for stem in [f for f in args.files.split(",") if f]:
        data = yaml.safe_load((PUBLISHED / f"{stem}.yaml").read_text(encoding="utf-8"))
        for obj in chosen_objects(data, args.near):
            path = problems / f"{stem}--{obj}.yaml"
            path.write_text(yaml.safe_dump(alone(data, obj), sort_keys=False), encoding="utf-8")
            runs.append((stem, obj, path))
    announce_bound(len(runs), args.time_limit, args.jobs)
    lines = [f"sweep: {args.label}", "problems:"] + [f"  - file: {p}" for *_, p in runs]
    lines += [
        f"task_planners: [{args.task_planner}]",
        "motion_planners: [ompl-rrtconnect]",
        "instance_seeds: [0]",
        "planner_seeds: [0]",
        f"limits: {{time_s: {args.time_limit}, task_planner_time_s: 10, motion_planner_iterations: 100, "
        "motion_planner_time_s: 10.0}",
    ]
    records = run_experiment(
        "\n".join(lines) + "\n", folder / "sweep.yaml", args.jobs, lambda r: None, sweep=True
    )
    stored = folder / args.label / "runs"
    print(f"\n{'file':24} {'objects':>7} {'moved alone':>11}  failed alone (outcome: its commonest failure)")
    for stem in dict.fromkeys(s for s, *_ in runs):
        mine = [(obj, r) for (s, obj, _), r in zip(runs, records, strict=True) if s == stem]
        failed = [
            f"{obj} ({r.outcome}: {commonest_failure(stored / r.run_id / 'trace.json')})"
            for obj, r in mine
            if not r.solved
        ]
        print(f"{stem:24} {len(mine):7d} {len(mine) - len(failed):11d}  {'; '.join(failed)}")


if __name__ == "__main__":
    main()
