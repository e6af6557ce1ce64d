"""Benchmark: sweep throughput with 1 and 2 local workers, and the harness's overhead per run.

    python benchmarks/sweep_scaling.py [--seeds 8] [--objects 5]

Runs the same grid (the cluttered table, fixed size, `--seeds` instances x lama-first) twice in one
process, first on 1 worker then on 2, each into a fresh folder. Prints runs/minute for each, their
ratio, and the overhead per run: the sweep's wall time minus the runs' process lifetimes (1 worker),
plus the part of each run's process spent outside planning (start-up, scene building, validation).
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from common import benchmark_parser

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = benchmark_parser(
        __doc__, "the defaults about 1 min here (2026-12-14, 2 cores: 38 runs a minute on 1 worker)"
    )
    parser.add_argument("--seeds", type=int, default=8, help="instances in the grid (each one run)")
    parser.add_argument("--objects", type=int, default=5, help="objects on each table")
    args = parser.parse_args()
    from tampbench.results.store import ResultStore

    work = Path(tempfile.mkdtemp(prefix="tampbench-scaling-"))
    sweep = work / "scaling.yaml"
    sweep.write_text(
        f"sweep: scaling\nproblems:\n  - file: {ROOT / 'problems' / 'cluttered_table.yaml'}\n"
        f"    overrides: {{objects: {{count: {args.objects}}}}}\n"
        f"instance_seeds: {list(range(args.seeds))}\ntask_planners: [fd-lama-first]\n"
        "limits: {time_s: 60}\n",
        encoding="utf-8",
    )
    results = {}
    for workers in (1, 2):
        output = work / f"w{workers}"
        start = time.perf_counter()
        subprocess.run(
            [
                sys.executable,
                "-m",
                "tampbench",
                "sweep",
                str(sweep),
                "--output",
                str(output),
                "--workers",
                str(workers),
                "--no-progress",
            ],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        elapsed = time.perf_counter() - start
        records = ResultStore(output / "scaling").finished_records()
        results[workers] = (elapsed, records)
        print(
            f"{workers} worker(s): {len(records)} runs in {elapsed:.1f} s = "
            f"{60 * len(records) / elapsed:.1f} runs/min, solved {sum(r.solved for r in records)}"
        )
    (t1, r1), (t2, _) = results[1], results[2]
    print(f"throughput ratio 2 vs 1 workers: {t1 / t2:.2f}x")
    overhead = (t1 - sum(r.process_wall_s for r in r1)) / len(r1)
    outside = statistics.median(r.process_wall_s - r.wall_time_s for r in r1)
    print(f"harness overhead per run (sweep process, 1 worker): {overhead:.3f} s")
    print(f"median time in a run's process outside planning (start-up, scene, validation): {outside:.2f} s")
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
