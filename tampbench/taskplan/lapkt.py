"""LAPKT's BFWS planners, from the `lapkt` wheel's `lapkt_cmd.py` (grounding with Tarski + clingo)."""

from __future__ import annotations

import shutil
import sys
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

from tampbench.errors import PlannerNotAvailableError
from tampbench.features import Feature
from tampbench.taskplan.base import Command, PlannerLimits, SubprocessPlanner, TaskStatus

# LAPKT ignores action costs, so a domain that needs them is refused.
LAPKT_FEATURES = frozenset(
    {
        Feature.TYPING,
        Feature.NEGATIVE_PRECONDITIONS,
        Feature.QUANTIFIED_PRECONDITIONS,
        Feature.UNIVERSAL_EFFECTS,
        Feature.CONDITIONAL_EFFECTS,
    }
)


# what `lapkt_cmd.py` imports: a prestarted Python imports them once (`taskplan.prestarted`)
LAPKT_MODULES = ("lapkt.parseargs", "lapkt.load_planner", "lapkt.pddl.tarski")


def lapkt_command() -> str:
    found = shutil.which("lapkt_cmd.py", path=str(Path(sys.executable).parent))
    if found is None:
        found = shutil.which("lapkt_cmd.py")
    if found is None:
        raise PlannerNotAvailableError("LAPKT is not installed: `pip install lapkt clingo`")
    return found


@dataclass
class Lapkt(SubprocessPlanner):
    planner: str = "BFWS"
    search_type: str | None = None
    # DUAL-BFWS (the default) ends with a complete search; 1-BFWS alone is incomplete: NOTFOUND
    # then means it gave up, not that there is no plan
    complete: bool = True
    features: frozenset[Feature] = field(default_factory=lambda: LAPKT_FEATURES)

    def command(self, domain: Path, problem: Path, folder: Path, limits: PlannerLimits) -> Command:
        plan_file = folder / "plan.ipc"
        argv = [
            sys.executable,
            lapkt_command(),
            self.planner,
            "-d",
            str(domain),
            "-p",
            str(problem),
            "--plan_file",
            str(plan_file),
        ]
        if self.search_type:
            argv += ["--search_type", self.search_type]
        return Command(argv, plan_file, preload=LAPKT_MODULES)

    def interpret(self, exit_code: int, output: str, plan_file: Path) -> tuple[TaskStatus, str]:
        if "ReachabilityLPUnsolvable" in output:
            return TaskStatus.UNSOLVABLE, "grounding proved the goal unreachable"
        if exit_code == 0 and "PLANNER_EXIT_CODE: SUCCESS" in output:
            last_search = output.rsplit("Plan found with cost:", 1)
            if len(last_search) == 2 and last_search[1].split()[0] == "NOTFOUND":
                if not self.complete:
                    return TaskStatus.GAVE_UP, "incomplete search found no plan"
                # DUAL-BFWS ends with a complete best-first search: NOTFOUND means exhausted
                return TaskStatus.UNSOLVABLE, "search exhausted without a plan"
            if plan_file.is_file():
                return TaskStatus.SOLVED, "plan found"
        if exit_code == 0 and "PLANNER_EXIT_CODE:" in output:
            code = output.split("PLANNER_EXIT_CODE:", 1)[1].split()[0]
            if "UNSOLVABLE" in code.upper() or "FAIL" in code.upper():
                return TaskStatus.UNSOLVABLE, f"LAPKT: {code}"
            return TaskStatus.UNEXPLAINED, f"LAPKT: {code}"
        if exit_code < 0:
            return TaskStatus.ERROR, f"killed by signal {-exit_code}"
        return TaskStatus.UNEXPLAINED, f"exit code {exit_code}"

    def version(self) -> str:
        try:
            return f"lapkt {metadata.version('lapkt')}"
        except metadata.PackageNotFoundError:
            return "unavailable"
