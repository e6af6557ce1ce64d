"""Benchmark: the harness at 10^5 runs (check, resume, report, export, appending a row).

    python benchmarks/harness_scale.py [--instances 1000] [--planner-seeds 100]

The planners are not the point here, so the results are synthetic: a sweep of the cluttered table
(`--instances` instance seeds x `--planner-seeds` planner seeds) is checked by `tampbench check`;
then a results folder is filled with a made-up finished record for every one of its runs (real
run ids, the real config.json, result.json files and rows), and on it are timed, each in a process
of its own with its peak memory: the resume of the same sweep grown by one instance seed (until it
says what it will run, then stopped), `tampbench report`, and `tampbench export` in both formats.
Last, appending a record is timed on a folder of 1,000 rows and on the full one. Prints one row per
step with its bound from issue #26.
"""

from __future__ import annotations

import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from common import ROOT, benchmark_parser

BOUNDS = {  # seconds, MB: issue #26's targets
    "check": (5.0, 500),
    "resume": (10.0, None),
    "report": (60.0, 2048),
    "export lab": (60.0, None),
    "export ompl": (60.0, None),
}


def sweep_text(instances: int, planner_seeds: int) -> str:
    return (
        "sweep: scale\n"
        f"problems:\n  - file: {ROOT / 'problems' / 'cluttered_table.yaml'}\n"
        f"instance_seeds: [{', '.join(str(s) for s in range(instances))}]\n"
        f"planner_seeds: [{', '.join(str(s) for s in range(planner_seeds))}]\n"
        "limits: {time_s: 30}\n"
    )


def timed(command: list[str], until: str | None = None) -> tuple[float, float, int]:
    """Seconds, peak MB and exit code of `tampbench COMMAND` in its own process; with `until`, the
    process is stopped as soon as a line of its output contains that text."""
    start = time.perf_counter()
    process = subprocess.Popen(
        [sys.executable, "-m", "tampbench", *command],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    assert process.stdout is not None
    seconds = None
    for line in process.stdout:
        if until is not None and until in line:
            seconds = time.perf_counter() - start
            process.terminate()
            break
    _, status, usage = os.wait4(process.pid, 0)
    process.returncode = os.waitstatus_to_exitcode(status)
    elapsed = seconds if seconds is not None else time.perf_counter() - start
    return elapsed, usage.ru_maxrss / 1024.0, process.returncode


def synthetic_record(request: Any, rng: random.Random) -> dict[str, Any]:
    """A finished run's row of made-up but valid numbers."""
    solved = rng.random() < 0.8
    wall = rng.uniform(0.5, 30.0)
    return {
        "run_id": request.run_id,
        "problem": request.problem,
        "domain": request.domain,
        "instance_seed": request.instance_seed,
        "planner_seed": request.planner_seed,
        "task_planner": request.task_planner,
        "motion_planner": request.motion_planner,
        "n_objects": len(request.instance["objects"]),
        "outcome": "solved" if solved else "timeout",
        "solved": solved,
        "reason": "goal reached, validated" if solved else "time limit reached",
        "wall_time_s": wall,
        "task_plan_time_s": wall * 0.2,
        "motion_plan_time_s": wall * 0.5,
        "task_planner_calls": rng.randint(1, 6),
        "state_updates": rng.randint(0, 5),
        "resets": 0,
        "motion_planner_calls": rng.randint(5, 60),
        "ik_calls": rng.randint(10, 400),
        "collision_checks": rng.randint(1000, 90000),
        "plan_length": rng.randint(2, 12) if solved else 0,
        "trajectory_length": rng.uniform(1, 20) if solved else 0.0,
        "validation_states": rng.randint(100, 3000) if solved else 0,
        "peak_rss_mb": rng.uniform(150, 300),
        "planner_peak_rss_mb": rng.uniform(20, 80),
        "time_limit_s": 30.0,
        "variant": request.variant,
        "approach": request.approach,
        "process_wall_s": wall + 1.5,
        "ik_time_s": wall * 0.1,
        "first_plan_cost": 4,
    }


def fill(folder: Path, sweep: Path) -> int:
    """The results folder of `sweep` with a synthetic finished record for every run."""
    from tampbench.config.sweep_config import load_sweep
    from tampbench.execution.request import requests_of
    from tampbench.results.folder import claim
    from tampbench.results.provenance import write_provenance
    from tampbench.results.record import RunRecord
    from tampbench.results.store import ResultStore

    config = load_sweep(sweep)
    claim(folder, "sweep")
    write_provenance(folder, config, {"executor": "synthetic", "workers": 0})
    rng = random.Random(0)
    requests = requests_of(config)
    for request in requests:
        row = RunRecord.from_dict(synthetic_record(request, rng)).to_dict()
        run = folder / "runs" / request.run_id
        run.mkdir(parents=True)
        (run / "result.json").write_text(json.dumps(row), encoding="utf-8")
    ResultStore(folder).reconcile()
    return len(requests)


def append_time(folder: Path, appends: int) -> float:
    """Microseconds per `ResultStore.record` of a new run into `folder` (median of `appends`)."""
    from tampbench.results.record import RunRecord
    from tampbench.results.store import ResultStore

    store = ResultStore(folder)
    template = store.records()[0].to_dict()
    times = []
    for number in range(appends):
        record = RunRecord.from_dict({**template, "run_id": f"appended-{number}"})
        start = time.perf_counter()
        store.record(record)
        times.append(time.perf_counter() - start)
    times.sort()
    return times[len(times) // 2] * 1e6


def main() -> int:
    if sys.argv[1:2] == ["--fill"]:
        print(fill(Path(sys.argv[2]), Path(sys.argv[3])))
        return 0
    parser = benchmark_parser(__doc__, "the defaults (10^5 runs) about 10 min here (2026-12-17, 2 cores)")
    parser.add_argument("--instances", type=int, default=1000, help="instance seeds of the sweep")
    parser.add_argument("--planner-seeds", type=int, default=100, help="planner seeds of the sweep")
    parser.add_argument("--keep", action="store_true", help="keep the work folder (its path is printed)")
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="tampbench-scale-"))
    rows: list[tuple[str, float, float | None, str]] = []
    try:
        sweep = work / "scale.yaml"
        sweep.write_text(sweep_text(args.instances, args.planner_seeds), encoding="utf-8")
        seconds, mb, code = timed(["check", str(sweep)])
        assert code == 0, "tampbench check failed"
        rows.append(("check", seconds, mb, f"{args.instances * args.planner_seeds} runs"))

        start = time.perf_counter()
        runs = fill(work / "results" / "scale", sweep)
        print(
            f"filled a folder with {runs} synthetic records in {time.perf_counter() - start:.0f} s",
            flush=True,
        )

        grown = work / "grown.yaml"
        grown.write_text(sweep_text(args.instances + 1, args.planner_seeds), encoding="utf-8")
        until = f"{runs} already done"
        seconds, mb, _ = timed(["sweep", str(grown), "-o", str(work / "results"), "--no-progress"], until)
        rows.append(("resume", seconds, mb, f"until it says `{until}`"))

        folder = work / "results" / "scale"
        seconds, mb, code = timed(["report", str(folder), "-o", str(work / "report"), "--no-thumbnails"])
        assert code == 0, "tampbench report failed"
        rows.append(("report", seconds, mb, "tables and plots"))
        for kind in ("lab", "ompl"):
            seconds, mb, code = timed(["export", str(folder), "--format", kind, "-o", str(work / kind)])
            assert code == 0, f"tampbench export --format {kind} failed"
            rows.append((f"export {kind}", seconds, mb, ""))

        small = work / "small"
        shutil.copytree(folder, small, ignore=shutil.ignore_patterns("runs"))
        lines = (small / "runs.jsonl").read_text(encoding="utf-8").splitlines()[:1000]
        (small / "runs.jsonl").write_text("\n".join(lines) + "\n", encoding="utf-8")
        small_us, full_us = append_time(small, 200), append_time(folder, 200)
        rows.append(("append at 1,000 rows", small_us / 1e6, None, f"{small_us:.0f} us"))
        rows.append((f"append at {runs:,} rows", full_us / 1e6, None, f"{full_us:.0f} us"))
    finally:
        if args.keep:
            print(f"work folder: {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)
    print(f"\n{'step':<24} {'seconds':>9} {'peak MB':>8}  {'bound':<14} note")
    for name, seconds, mb, note in rows:
        bound_s, bound_mb = BOUNDS.get(name, (None, None))
        bound = "" if bound_s is None else f"<= {bound_s:g} s" + (f", {bound_mb} MB" if bound_mb else "")
        ok = (
            ""
            if bound_s is None
            else ("  ok" if seconds <= bound_s and (not bound_mb or (mb or 0) <= bound_mb) else "  OVER")
        )
        memory = "" if mb is None else f"{mb:8.0f}"
        print(f"{name:<24} {seconds:9.2f} {memory:>8}  {bound:<14} {note}{ok}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
