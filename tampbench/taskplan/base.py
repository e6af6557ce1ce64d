"""The task-planner interface and the shared machinery for planners run as subprocesses.

A concrete planner says which PDDL features it supports, how to build its command line and how to read
its answer; this module writes the PDDL files, runs the command in its own process group with a time
limit, and maps what came back to a `TaskStatus` (after unified-planning's `PDDLPlanner`).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Protocol

from tampbench.features import Feature
from tampbench.taskplan.pddl import GroundAction, Problem, parse_plan, render_domain, render_problem
from tampbench.taskplan.prestarted import NotStarted, PrestartedPython


class TaskStatus(str, Enum):
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    GAVE_UP = "gave-up"  # an incomplete search found nothing
    TIMEOUT = "timeout"
    MEMOUT = "memout"
    UNSUPPORTED = "unsupported"
    ERROR = "error"
    UNEXPLAINED = "unexplained"


@dataclass(frozen=True)
class TaskPlanResult:
    status: TaskStatus
    plan: tuple[GroundAction, ...] | None
    time_s: float
    exit_code: int | None
    folder: str
    message: str = ""

    def __post_init__(self) -> None:
        if (self.status is TaskStatus.SOLVED) != (self.plan is not None):
            raise ValueError("a task plan result has a plan exactly when it is solved")


@dataclass(frozen=True)
class PlannerLimits:
    time_s: float = 30.0
    memory_mb: int = 4096


class TaskPlanner(Protocol):
    name: str
    features: frozenset[Feature]

    def solve(self, problem: Problem, folder: Path, limits: PlannerLimits) -> TaskPlanResult: ...


@dataclass
class Command:
    argv: list[str]
    plan_file: Path
    # a command `python script ...` whose script may run in a prestarted Python that imported these
    preload: tuple[str, ...] = ()


@dataclass
class SubprocessPlanner:
    """A planner run as a command on PDDL files written to `folder`."""

    name: str
    features: frozenset[Feature] = field(default_factory=frozenset)
    _prestarted: PrestartedPython | None = field(default=None, init=False, repr=False, compare=False)
    _peak_rss_mb: float | None = field(default=0.0, init=False, repr=False, compare=False)

    def command(self, domain: Path, problem: Path, folder: Path, limits: PlannerLimits) -> Command:
        raise NotImplementedError

    def interpret(self, exit_code: int, output: str, plan_file: Path) -> tuple[TaskStatus, str]:
        raise NotImplementedError

    def version(self) -> str:
        return "unknown"

    def solve(self, problem: Problem, folder: Path, limits: PlannerLimits) -> TaskPlanResult:
        folder.mkdir(parents=True, exist_ok=True)
        domain_file = folder / "domain.pddl"
        problem_file = folder / "problem.pddl"
        domain_file.write_text(render_domain(problem.domain), encoding="utf-8")
        problem_file.write_text(render_problem(problem), encoding="utf-8")
        command = self.command(domain_file, problem_file, folder, limits)
        (folder / "command.txt").write_text(" ".join(command.argv) + "\n", encoding="utf-8")
        start = time.perf_counter()
        exit_code, output, timed_out = self._run(command, folder, limits.time_s)
        elapsed = time.perf_counter() - start
        (folder / "planner.log").write_text(output, encoding="utf-8")
        if timed_out:
            return TaskPlanResult(
                TaskStatus.TIMEOUT,
                None,
                elapsed,
                None,
                str(folder),
                f"killed after {limits.time_s:.1f} s",
            )
        status, message = self.interpret(exit_code, output, command.plan_file)
        plan = None
        if status is TaskStatus.SOLVED:
            plan = tuple(parse_plan(command.plan_file.read_text(encoding="utf-8")))
            write_plan(folder, plan)
        return TaskPlanResult(status, plan, elapsed, exit_code, str(folder), message)

    def _run(self, command: Command, folder: Path, time_limit: float) -> tuple[int, str, bool]:
        """From the planner's prestarted Python: its script in a fork of it where the command allows
        it (`Command.preload`), else the command exec'd from a fork; cold where it cannot start."""
        argv = command.argv
        if self._prestarted is None:
            self._prestarted = PrestartedPython(command.preload)
        try:
            with scratch_folder(folder) as scratch:
                if command.preload and len(argv) >= 2 and argv[0] == sys.executable:
                    return self._prestarted.run(argv[1], argv[2:], folder, time_limit, scratch)
                return self._prestarted.run_command(argv, folder, time_limit, scratch)
        except NotStarted:
            self._peak_rss_mb = None  # a cold call's peak is not its own: unknown
        finally:
            if self._peak_rss_mb is not None:
                self._peak_rss_mb = max(self._peak_rss_mb, self._prestarted.peak_rss_mb)
        return run_in_process_group(argv, folder, time_limit)

    def peak_rss_mb(self) -> float | None:
        """The peak resident memory of the largest call so far; None where some call ran cold."""
        return self._peak_rss_mb

    def close(self) -> None:
        """End the prestarted Python, if one was started (a later call starts another)."""
        if self._prestarted is not None:
            self._prestarted.close()
            self._prestarted = None


def write_plan(folder: Path, plan: tuple[GroundAction, ...]) -> None:
    """A call's plan, one action a line, in `folder`/plan.txt."""
    (folder / "plan.txt").write_text("\n".join(map(str, plan)) + "\n", encoding="utf-8")


def planner_version(planner: TaskPlanner) -> str:
    """What a planner says of its version ("unknown" for one that says nothing, a plugin's)."""
    version = getattr(planner, "version", None)
    return str(version()) if callable(version) else "unknown"


SCRATCH = "tmp"  # a call's folder for the planner's temporary files, removed when the call ends


@contextlib.contextmanager
def scratch_folder(cwd: Path) -> Iterator[Path]:
    """`cwd`/tmp, the planner's TMPDIR for one call (resolved), removed when the call ends: Tarski,
    LAPKT's grounder, leaves gringo's stderr in the temporary folder whenever gringo warns, and
    nothing may be written outside the folder the user chose."""
    scratch = cwd / SCRATCH
    scratch.mkdir(parents=True, exist_ok=True)
    try:
        yield scratch.resolve()
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def planner_peak_rss_mb(planner: TaskPlanner) -> float | None:
    """The largest call's peak memory where the planner measured it (None: it did not)."""
    peak = getattr(planner, "peak_rss_mb", None)
    return peak() if callable(peak) else None


def close_planner(planner: TaskPlanner) -> None:
    """End what a planner holds open (its prestarted Python); a no-op for one that holds nothing."""
    close = getattr(planner, "close", None)
    if callable(close):
        close()


def run_in_process_group(argv: list[str], cwd: Path, time_limit: float) -> tuple[int, str, bool]:
    """Run `argv` in a new session; on timeout kill the whole group. Returns (code, output, timed_out).
    Its temporary files go to the call's `scratch_folder`."""
    with scratch_folder(cwd) as scratch:
        process = subprocess.Popen(
            argv,
            cwd=cwd,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            start_new_session=True,
            text=True,
            errors="replace",
            env={**os.environ, "TMPDIR": str(scratch)},
        )
        try:
            output, _ = process.communicate(timeout=max(time_limit, 0.01))
            return process.returncode, output, False
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            output, _ = process.communicate()
            return -signal.SIGKILL, output or "", True
