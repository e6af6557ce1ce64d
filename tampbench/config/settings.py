"""What run configs and sweep files share: limits, interface settings, seeds and planner names,
each value checked where it is read."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tampbench.config.problem import ProblemFile
from tampbench.contract.reader import Section, non_negative, one_of, positive
from tampbench.interface.settings import InterfaceSettings
from tampbench.motion.registry import MOTION_PLANNERS
from tampbench.taskplan.registry import check_support, make_task_planner


@dataclass(frozen=True)
class Limits:
    time_s: float = 60.0  # wall clock of one run (interface layer + validation excluded)
    memory_mb: int = 4096  # address-space limit of the run's process
    task_planner_time_s: float = 10.0  # one task-planner call
    # one motion-planner call's work, load-independent (None: the planner's own, see OmplPlanner)
    motion_planner_iterations: int | None = None
    motion_planner_time_s: float = 10.0  # one call's time limit: a backstop where iterations bound it
    grace_s: float = 60.0  # a run's process is killed after 1.5 x time_s + grace_s (validation, start-up)


def seed_list(value: Any) -> str | None:
    if (
        isinstance(value, list)
        and value
        and all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in value)
    ):
        return None if len(set(value)) == len(value) else f"seeds must be distinct, got {value!r}"
    return f"expected a non-empty list of non-negative integers, got {value!r}"


def check_name(registry: Any) -> Any:
    def check(value: str) -> str | None:
        return None if value in registry else registry.unknown_message(value)

    return check


WEEK_S = 7 * 24 * 3600.0  # the longest time limit accepted (a larger one is a typo, and overflows rlimits)
MAX_MEMORY_MB = 1 << 20  # 1 TB


def at_most_a_week(value: float) -> str | None:
    return None if value <= WEEK_S else f"must be at most a week ({WEEK_S:.0f} s), got {value}"


def seconds(value: float) -> str | None:
    """A positive time limit of at most a week."""
    return positive(value) or at_most_a_week(value)


def read_limits(section: Section) -> Limits:
    limits_s = section.section("limits", required=False)
    d = Limits()

    def megabytes(v: int) -> str | None:
        if v < 256:
            return f"must be >= 256, got {v}"
        return None if v <= MAX_MEMORY_MB else f"must be at most {MAX_MEMORY_MB} (1 TB), got {v}"

    limits = Limits(
        time_s=limits_s.take("time_s", float, d.time_s, seconds),
        memory_mb=limits_s.take("memory_mb", int, d.memory_mb, megabytes),
        task_planner_time_s=limits_s.take("task_planner_time_s", float, d.task_planner_time_s, seconds),
        motion_planner_iterations=limits_s.take(
            "motion_planner_iterations",
            int,
            d.motion_planner_iterations,
            lambda v: None if v >= 1 else f"must be >= 1, got {v}",
        ),
        motion_planner_time_s=limits_s.take("motion_planner_time_s", float, d.motion_planner_time_s, seconds),
        grace_s=limits_s.take("grace_s", float, d.grace_s, lambda v: non_negative(v) or at_most_a_week(v)),
    )
    limits_s.finish()
    if limits.task_planner_time_s > limits.time_s:
        raise limits_s.error("task_planner_time_s", "must not exceed limits -> time_s")
    return limits


def read_interface(section: Section) -> InterfaceSettings:
    interface_s = section.section("interface", required=False)
    d = InterfaceSettings()

    def at_least_one(v: int) -> str | None:
        return None if v >= 1 else f"must be >= 1, got {v}"

    interface = InterfaceSettings(
        max_traj_count=interface_s.take("max_traj_count", int, d.max_traj_count, at_least_one),
        max_refine_attempts=interface_s.take("max_refine_attempts", int, d.max_refine_attempts, at_least_one),
        max_resets=interface_s.take(
            "max_resets", int, d.max_resets, lambda v: None if v >= 0 else f"must be >= 0, got {v}"
        ),
        samples_per_reference=interface_s.take(
            "samples_per_reference", int, d.samples_per_reference, at_least_one
        ),
        candidate_order=interface_s.take(
            "candidate_order", str, d.candidate_order, one_of("fewest-collisions", "random")
        ),
        after_definite=interface_s.take(
            "after_definite", str, d.after_definite, one_of("continue", "restart")
        ),
        task_objects=interface_s.take("task_objects", str, d.task_objects, one_of("relevant", "all")),
        merge_moves=interface_s.take("merge_moves", bool, d.merge_moves),
        backjumping=interface_s.take("backjumping", bool, d.backjumping),
    )
    interface_s.finish()
    return interface


def check_iterations_fit(motion_planners: list[str], limits: Limits, section: Section) -> None:
    """`limits.motion_planner_iterations` bounds planners whose loop can be counted (the planner
    says which); PRM's cannot."""
    if limits.motion_planner_iterations is None:
        return
    for name in motion_planners:
        try:
            MOTION_PLANNERS.make(name, max_iterations=limits.motion_planner_iterations)
        except ValueError as error:
            raise section.error(
                "limits -> motion_planner_iterations",
                f"`{name}`: {error} (limits -> motion_planner_time_s); leave motion_planner_iterations out",
            ) from None


def check_planner_fits(task_planner: str, problem: ProblemFile, source: str, key: str) -> None:
    planner = make_task_planner(task_planner)
    check_support(
        task_planner, planner.features, problem.domain.name, problem.domain.features, source=source, key=key
    )
