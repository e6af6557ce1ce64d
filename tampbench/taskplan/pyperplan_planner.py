"""pyperplan (STRIPS with typing only), run as its command-line program."""

from __future__ import annotations

import shutil
import sys
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

from tampbench.errors import PlannerNotAvailableError
from tampbench.features import Feature
from tampbench.taskplan.base import Command, PlannerLimits, SubprocessPlanner, TaskStatus


@dataclass
class Pyperplan(SubprocessPlanner):
    search: str = "gbf"
    heuristic: str = "hff"
    features: frozenset[Feature] = field(default_factory=lambda: frozenset({Feature.TYPING}))

    def command(self, domain: Path, problem: Path, folder: Path, limits: PlannerLimits) -> Command:
        program = shutil.which("pyperplan", path=str(Path(sys.executable).parent)) or shutil.which(
            "pyperplan"
        )
        if program is None:
            raise PlannerNotAvailableError("pyperplan is not installed: `pip install pyperplan`")
        argv = [program, "-s", self.search, "-H", self.heuristic, str(domain), str(problem)]
        return Command(argv, Path(str(problem) + ".soln"))

    def interpret(self, exit_code: int, output: str, plan_file: Path) -> tuple[TaskStatus, str]:
        if exit_code == 0 and plan_file.is_file():
            return TaskStatus.SOLVED, "plan found"
        if exit_code == 0 and "No solution could be found" in output:
            return TaskStatus.UNSOLVABLE, "search exhausted"
        return TaskStatus.UNEXPLAINED, f"exit code {exit_code}"

    def version(self) -> str:
        try:
            return f"pyperplan {metadata.version('pyperplan')}"
        except metadata.PackageNotFoundError:
            return "unavailable"
