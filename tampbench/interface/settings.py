"""The interface layer's settings: a run config's `interface:` section, read by the loop (Alg. 1),
by TryRefine's searches and by the pose generators (`RefinerSettings.from_interface`). One object
from the YAML file to the refiner."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class InterfaceSettings:
    max_traj_count: int = 5  # partial trajectories tried per plan before a reset (MaxTrajCount)
    max_refine_attempts: int = 60  # refine() calls per TryRefine invocation
    max_resets: int | None = None  # None: keep going until the time limit
    samples_per_reference: int = 4  # values a pose generator draws per reference
    # "fewest-collisions": pose generators yield the samples whose poses touch the fewest movables
    # first; "random": as drawn, like the paper's
    candidate_order: str = "fewest-collisions"
    # after a definite failure's facts: "continue" replans from the failed step, keeping the refined
    # prefix (Alg. 1); "restart" replans the whole problem with every definite fact learned so far
    # (they hold whatever the poses), so the plan's cost is optimal for all that is known
    after_definite: str = "continue"
    # "relevant": the task planner reads the objects that can matter (the domain's `task_view`);
    # "all": every object, as the domain's model states it
    task_objects: str = "relevant"
    # True: a task plan's runs of consecutive moves are refined as one move (the domain's `plan_view`)
    merge_moves: bool = True
    # True: when a step's candidates are used up, TryRefine backtracks to the latest earlier step
    # whose choice its failures depend on (backjumping; a failure that cannot say depends on every
    # earlier step); False: to the step just before, always (chronological backtracking)
    backjumping: bool = True
