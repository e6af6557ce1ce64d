"""Fast Downward, from the `up-fast-downward` wheel's bundled driver and search binary."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

from tampbench.errors import PlannerNotAvailableError
from tampbench.features import Feature
from tampbench.taskplan.base import Command, PlannerLimits, SubprocessPlanner, TaskPlanResult, TaskStatus
from tampbench.taskplan.fd_pattern import PATTERN_KEY
from tampbench.taskplan.pddl import Problem

# Fast Downward's documented exit codes (driver/returncodes.py).
EXIT_CODES: dict[int, tuple[TaskStatus, str]] = {
    0: (TaskStatus.SOLVED, "plan found"),
    1: (TaskStatus.SOLVED, "plan found, then out of memory"),
    2: (TaskStatus.SOLVED, "plan found, then out of time"),
    3: (TaskStatus.SOLVED, "plan found, then out of memory and time"),
    10: (TaskStatus.UNSOLVABLE, "the translator proved the task unsolvable"),
    11: (TaskStatus.UNSOLVABLE, "the search proved the task unsolvable"),
    12: (TaskStatus.GAVE_UP, "incomplete search found no plan"),
    20: (TaskStatus.MEMOUT, "translator out of memory"),
    21: (TaskStatus.TIMEOUT, "translator out of time"),
    22: (TaskStatus.MEMOUT, "search out of memory"),
    23: (TaskStatus.TIMEOUT, "search out of time"),
    24: (TaskStatus.MEMOUT, "search out of memory and time"),
    30: (TaskStatus.ERROR, "translator critical error"),
    31: (TaskStatus.ERROR, "translator input error"),
    32: (TaskStatus.ERROR, "search critical error"),
    33: (TaskStatus.ERROR, "search input error"),
    34: (TaskStatus.UNSUPPORTED, "the search configuration does not support a feature of the task"),
    35: (TaskStatus.ERROR, "driver critical error"),
    36: (TaskStatus.ERROR, "driver input error"),
    37: (TaskStatus.UNSUPPORTED, "the driver does not support the configuration"),
}

ALL_STRIPS_FEATURES = frozenset(
    {
        Feature.TYPING,
        Feature.NEGATIVE_PRECONDITIONS,
        Feature.QUANTIFIED_PRECONDITIONS,
        Feature.CONDITIONAL_EFFECTS,
        Feature.UNIVERSAL_EFFECTS,
        Feature.ACTION_COSTS,
        Feature.DERIVED_PREDICATES,
    }
)
# lmcut (like every admissible heuristic of FD but blind) refuses axioms; FD compiles negated
# quantified preconditions and derived predicates into axioms.
NO_AXIOM_FEATURES = ALL_STRIPS_FEATURES - {
    Feature.QUANTIFIED_PRECONDITIONS,
    Feature.DERIVED_PREDICATES,
}
# lmcut and ipdb refuse conditional effects as well (exit 34, "does not support conditional
# effects"); blind search takes them. Universal deletions are no conditional effects once grounded.
NO_AXIOM_NO_CONDITIONAL_FEATURES = NO_AXIOM_FEATURES - {Feature.CONDITIONAL_EFFECTS}


def driver_path() -> Path:
    """The `fast-downward.py` driver inside the installed up-fast-downward wheel (not imported)."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        raise PlannerNotAvailableError("Fast Downward is not installed: `pip install up-fast-downward`")
    path = Path(list(spec.submodule_search_locations)[0]) / "downward" / "fast-downward.py"
    if not path.is_file():
        raise PlannerNotAvailableError(f"Fast Downward's driver is missing: {path}")
    return path


@dataclass
class FastDownward(SubprocessPlanner):
    """One Fast Downward configuration: an `--alias`, or a `--search` string (with `--evaluator`s)."""

    alias: str | None = None
    search: str | None = None
    features: frozenset[Feature] = field(default_factory=lambda: ALL_STRIPS_FEATURES)

    def command(self, domain: Path, problem: Path, folder: Path, limits: PlannerLimits) -> Command:
        plan_file = folder / "sas_plan"
        argv = [
            sys.executable,
            str(driver_path()),
            "--plan-file",
            str(plan_file),
            "--search-memory-limit",
            f"{limits.memory_mb}M",
        ]
        if self.alias:
            argv += ["--alias", self.alias, str(domain), str(problem)]
        else:
            argv += [str(domain), str(problem), "--search", str(self.search)]
        return Command(argv, plan_file)

    def interpret(self, exit_code: int, output: str, plan_file: Path) -> tuple[TaskStatus, str]:
        status, message = EXIT_CODES.get(
            exit_code, (TaskStatus.UNEXPLAINED, f"unknown exit code {exit_code}")
        )
        if status is TaskStatus.SOLVED and not plan_file.is_file():
            return TaskStatus.UNEXPLAINED, f"exit code {exit_code} but no plan file"
        return status, message

    def version(self) -> str:
        try:
            result = subprocess.run(
                [sys.executable, str(driver_path()), "--version"],
                capture_output=True,
                text=True,
                timeout=30,
            )
        except (OSError, subprocess.SubprocessError, PlannerNotAvailableError):
            return "unavailable"
        return result.stdout.strip().splitlines()[0] if result.stdout.strip() else "unknown"


PATTERN_FILE = "pattern_predicates.txt"


@dataclass
class FastDownwardPattern(FastDownward):
    """Fast Downward with `pattern_search`, a search string with a `{pattern}` place, filled in
    after translation with the variables of the predicates a problem names in its `extra` under
    `fd_pattern.PATTERN_KEY`; `search` where the problem names none."""

    pattern_search: str = ""

    def solve(self, problem: Problem, folder: Path, limits: PlannerLimits) -> TaskPlanResult:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / PATTERN_FILE).write_text(problem.extra.get(PATTERN_KEY, ""), encoding="utf-8")
        return super().solve(problem, folder, limits)

    def command(self, domain: Path, problem: Path, folder: Path, limits: PlannerLimits) -> Command:
        predicates = (folder / PATTERN_FILE).read_text(encoding="utf-8").strip()
        if not predicates:
            return super().command(domain, problem, folder, limits)
        plan_file = folder / "sas_plan"
        argv = [sys.executable, "-m", "tampbench.taskplan.fd_pattern", str(driver_path()), predicates]
        argv += [self.pattern_search, str(self.search), str(domain), str(problem), str(plan_file)]
        return Command([*argv, f"{limits.memory_mb}M"], plan_file)
