"""Benchmark (geometry only, no planner): how many pieces the dinner tray can carry at once.

    python benchmarks/dinner_tray_capacity.py [--pairs 3 4 5 6] [--seeds 10]

For each random instance of problems/dinner_layout.yaml: the most pieces that stand on the tray at
once, in its `slots` stacks within the 25 cm height limit of the task model (`stack_height`, 5 mm
steps rounded up), with every stacking allowed (what the first task-planner call may assume) and
with the stackability module's rules. Where fewer pieces fit than travel, every plan needs a second
trip between the rooms (two more moves): the cost-optimal planner has to prove that no plan with
fewer trips exists, which needs the counted tray load and `fd-seq-opt-ipdb-pattern`
(`tray_load`, docs/benchmarks.md).
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING

from common import ROOT, benchmark_parser

if TYPE_CHECKING:
    from tampbench.domains.dinner_layout.spec import Piece


def main() -> int:
    parser = benchmark_parser(__doc__, "the defaults take a few seconds (no planner)")
    parser.add_argument("--pairs", type=int, nargs="+", default=[3, 4, 5, 6], help="cup/bowl pairs")
    parser.add_argument("--seeds", type=int, default=10, help="instance seeds 0..N-1 per row")
    args = parser.parse_args()

    from tampbench.config.problem import load_problem
    from tampbench.domains.dinner_layout.stack_height import most_on_tray
    from tampbench.domains.dinner_layout.stackability import refusal_reason

    def module(top: Piece, bottom: Piece) -> bool:
        return refusal_reason(top, bottom) is None

    print("most pieces on the tray at once, over the seeds (min-max):")
    print("pairs  pieces  slots  every stacking  module's rules  need a 2nd trip")
    for pairs in args.pairs:
        problem = load_problem(ROOT / "problems" / "dinner_layout.yaml", {"pairs": pairs})
        first, ruled = [], []
        slots = 0
        for seed in range(args.seeds):
            instance = problem.domain.generate(problem.spec, seed)
            slots = instance.tray.slots
            first.append(most_on_tray(instance.pieces, slots))  # every stacking allowed
            ruled.append(most_on_tray(instance.pieces, slots, module))
        pieces = 2 * pairs
        print(
            f"{pairs:5d}  {pieces:6d}  {slots:5d}  {f'{min(first)}-{max(first)}':>14s}"
            f"  {f'{min(ruled)}-{max(ruled)}':>14s}  {f'{sum(r < pieces for r in ruled)}/{args.seeds}':>15s}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
