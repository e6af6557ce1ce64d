"""Benchmark: Dask workers killed at random moments during a sweep; no row may be lost or doubled.

    python benchmarks/worker_loss.py [--runs 24] [--kills 20] [--seed 0] [--workers 2]

Starts a local scheduler and `--workers` worker processes under a nanny (which restarts a killed
worker), runs a `--runs`-run sweep of the open table (fd-lama-first, one planner seed each) with
`--executor dask`, and `kill -9`s one worker process at each of `--kills` moments drawn (from
`--seed`) over the sweep's expected length. Prints the kills made, the exit code, the rows found
against the runs planned (lost, duplicated), the outcomes, and the wall time.
"""

from __future__ import annotations

import json
import random
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

from common import benchmark_parser

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # the tests' local Dask cluster

from tests.dask_processes import LocalDask  # noqa: E402


def main() -> int:
    parser = benchmark_parser(__doc__, "the defaults about 1.5 min here (2026-12-17, 2 cores)")
    parser.add_argument("--runs", type=int, default=24, help="runs in the sweep")
    parser.add_argument("--kills", type=int, default=20, help="worker processes killed during it")
    parser.add_argument("--seed", type=int, default=0, help="draws the moments of the kills")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (each one thread)")
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="tampbench-worker-loss-"))
    sweep = work / "loss.yaml"
    sweep.write_text(
        f"sweep: loss\nproblems:\n  - file: {ROOT / 'tests' / 'data' / 'open_table.yaml'}\n"
        f"task_planners: [fd-lama-first]\ninstance_seeds: [0]\nplanner_seeds: {list(range(args.runs))}\n"
        "limits: {time_s: 30}\n",
        encoding="utf-8",
    )
    (work / "logs").mkdir()
    cluster = LocalDask(work / "logs")
    cluster.start_scheduler()
    worker = cluster.start_worker(processes=args.workers)
    cluster.wait_for_workers(args.workers)
    expected_s = args.runs * 1.6 / args.workers  # about 1.6 s a run here
    rng = random.Random(args.seed)
    moments = sorted(rng.uniform(1.0, expected_s) for _ in range(args.kills))
    start = time.perf_counter()
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "tampbench",
            "sweep",
            str(sweep),
            "--executor",
            "dask",
            "--scheduler",
            cluster.address,
            "--output",
            str(work / "out"),
            "--no-progress",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    killed: list[float] = []

    def killer() -> None:
        for moment in moments:
            while time.perf_counter() - start < moment:
                if process.poll() is not None:
                    return
                time.sleep(0.02)
            try:
                cluster.kill_a_worker_process(worker)
                killed.append(time.perf_counter() - start)
            except Exception:  # noqa: BLE001 - a worker process between restarts: no kill this time
                continue

    thread = threading.Thread(target=killer, daemon=True)
    thread.start()
    out, err = process.communicate(timeout=1800)
    wall = time.perf_counter() - start
    thread.join(timeout=5)
    cluster.close()
    rows = [json.loads(line) for line in (work / "out" / "loss" / "runs.jsonl").read_text().splitlines()]
    ids = Counter(row["run_id"] for row in rows)
    print(f"kills made: {len(killed)} of {args.kills} (at {', '.join(f'{k:.1f}' for k in killed)} s)")
    print(f"exit code {process.returncode}; {out.strip().splitlines()[-1] if out.strip() else ''}")
    print(
        f"rows {len(rows)} for {args.runs} planned runs: {len(ids)} distinct, "
        f"lost {args.runs - len(ids)}, duplicated {sum(c - 1 for c in ids.values())}"
    )
    print(f"outcomes: {dict(Counter(row['outcome'] for row in rows))}")
    print(f"lost executions sent again: {out.count('no result (')}")
    print(f"wall time {wall:.1f} s; results in {work / 'out' / 'loss'}")
    if err.strip():
        print(f"stderr: {err.strip()[-300:]}")
    return 0 if len(ids) == args.runs == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
