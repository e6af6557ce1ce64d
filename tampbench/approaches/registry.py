"""The approaches tampbench runs, by name (`interface-layer`, `no-feedback`, `error-free-only`).

Every approach is a function with the signature of `tampbench.interface.loop.interface_loop`: the
same problem, refiner, task planner, settings and limits in, a `LoopResult` out, so that each gets
the same limits, the same validation and the same outcome list.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from tampbench.registry import Registry

DEFAULT_APPROACH = "interface-layer"

APPROACHES: Registry[Any] = Registry("approach", plugins="tampbench.approaches")
APPROACHES.register(
    "interface-layer",
    "tampbench.interface.loop:interface_loop",
    "Srivastava et al. 2014, Alg. 1 + Alg. 2: failures become facts, the task planner replans",
)
APPROACHES.register(
    "no-feedback",
    "tampbench.approaches.no_feedback:no_feedback_loop",
    "one task plan, refined in error-free mode with reseeded generators until the time limit",
)
APPROACHES.register(
    "error-free-only",
    "tampbench.approaches.error_free_only:error_free_only_loop",
    "ablation: Alg. 1 without partial trajectories (a failed search resets and reseeds, no facts)",
)


def approach_function(name: str) -> Callable[..., Any]:
    """The loop function of approach `name` (an unknown name raises `UnknownNameError`)."""
    return APPROACHES.entry(name).load()  # type: ignore[no-any-return]
