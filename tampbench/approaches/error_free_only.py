"""The `error-free-only` ablation: the paper's Alg. 1 with its partial-trajectory mode switched off.

Every iteration runs TryRefine in error-free mode only; when it fails, nothing is learned: the loop
resets (clears facts, reseeds the generators) and asks the task planner for a plan of the initial
state again. It isolates what the failure facts contribute, everything else being Alg. 1's.
"""

from __future__ import annotations

from typing import Any

from tampbench.interface.loop import LoopResult, interface_loop
from tampbench.interface.settings import InterfaceSettings


def error_free_only_loop(*args: Any, settings: InterfaceSettings, **kwargs: Any) -> LoopResult:
    """`interface_loop` with its partial trajectories off (same arguments otherwise)."""
    return interface_loop(*args, settings=settings, partial_trajectories=False, **kwargs)
