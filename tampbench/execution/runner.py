"""Start one run's process, enforce its wall-clock limit, and turn how it ended into a record."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from tampbench.contract.registry import result_columns
from tampbench.execution.request import RunRequest
from tampbench.outcomes import Outcome
from tampbench.results.record import RunRecord, measured_metrics
from tampbench.results.store import new_attempt, publish, write_json


def hard_limit_s(request: RunRequest) -> float:
    """When the run's process is killed: validation and start-up come on top of its time limit."""
    return request.limits.time_s * 1.5 + request.limits.grace_s


def execute_in_process(request: RunRequest, folder: Path) -> RunRecord:
    """Run `request` in a child process (its own session) and return its record.

    The child runs in a new attempt folder, published as the run's `folder` when it ends
    (`results.store.publish`): an execution that finds the run already published by another one
    (a recomputed Dask task) leaves that folder as it is and returns its record. The child's
    working directory is its folder, so that a `tampbench/` folder in the user's working
    directory cannot shadow the package on its import path (`python -m` puts the working
    directory first)."""
    folder = folder.resolve()  # resolved: the real folder, checked to lie inside the results folder
    attempt = new_attempt(folder)
    outcome_file = attempt / "outcome.json"
    write_json(attempt / "request.json", request.to_dict())
    start = time.perf_counter()
    with (attempt / "run.log").open("w", encoding="utf-8") as log:
        process = subprocess.Popen(
            [sys.executable, "-m", "tampbench.execution.child", str(attempt)],
            stdout=log,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            start_new_session=True,
            cwd=attempt,
            env={**os.environ, "PYTHONUNBUFFERED": "1"},
        )
        timed_out, peak_mb = _wait(process, hard_limit_s(request))
    elapsed = time.perf_counter() - start
    data: dict[str, Any] = {}
    if outcome_file.is_file():
        try:
            data = json.loads(outcome_file.read_text(encoding="utf-8"))
        except ValueError:
            data = {}
    if not data:
        outcome = _death_outcome(process.returncode, timed_out, attempt, peak_mb, request.limits.memory_mb)
        data = {
            "outcome": outcome.value,
            "reason": _death_reason(process.returncode, timed_out, attempt, peak_mb),
            "wall_time_s": elapsed,
        }
    return publish(attempt, folder, _record(request, data, elapsed))


def _wait(process: subprocess.Popen[bytes], limit_s: float) -> tuple[bool, float]:
    """Wait for the run's process (killing its group at `limit_s`); returns whether it was killed
    so, and its peak resident memory in MB (from the kernel's accounting of the reaped child)."""
    deadline = time.monotonic() + limit_s
    timed_out = False
    while True:
        pid, status, usage = os.wait4(process.pid, os.WNOHANG)
        if pid == process.pid:
            process.returncode = os.waitstatus_to_exitcode(status)
            return timed_out, usage.ru_maxrss / 1024.0
        if time.monotonic() >= deadline and not timed_out:
            timed_out = True
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
        time.sleep(0.05)


def _log_tail(folder: Path, lines: int = 200) -> str:
    try:
        return "\n".join(
            (folder / "run.log").read_text(encoding="utf-8", errors="replace").splitlines()[-lines:]
        )
    except OSError:
        return ""


# what Python, C++ (OMPL, Fast Downward) and Bullet print when an allocation fails
OUT_OF_MEMORY = ("MemoryError", "std::bad_alloc", "out-of-memory")
MEMOUT_SHARE = 0.8  # a run killed by SIGKILL is a memout when its peak memory reached this share of its limit


def _death_outcome(code: int | None, timed_out: bool, folder: Path, peak_mb: float, limit_mb: int) -> Outcome:
    """Why a run's process died without writing its outcome: its time limit, its memory (an
    allocation failure in its log, or the kernel's SIGKILL near the memory limit), or a crash."""
    if timed_out or code == -signal.SIGXCPU:
        return Outcome.TIMEOUT
    tail = _log_tail(folder)
    if any(sign in tail for sign in OUT_OF_MEMORY):
        return Outcome.MEMOUT
    if code == -signal.SIGKILL and peak_mb >= MEMOUT_SHARE * limit_mb:
        return Outcome.MEMOUT
    return Outcome.CRASH


def _death_reason(code: int | None, timed_out: bool, folder: Path, peak_mb: float) -> str:
    if timed_out:
        return "killed at the hard wall-clock limit"
    if code == -signal.SIGXCPU:
        return "stopped at its CPU-time limit"
    if code is not None and code < 0:
        return f"the run's process died of signal {signal.Signals(-code).name} (peak memory {peak_mb:.0f} MB)"
    last = [line for line in _log_tail(folder, 20).splitlines() if line.strip()]
    return f"the run's process exited with code {code}" + (f": {last[-1][:200]}" if last else "")


def _record(request: RunRequest, data: dict[str, Any], elapsed: float) -> RunRecord:
    metrics = {name: data.get(name, zero) for name, zero in measured_metrics().items()}
    known = {o.value for o in Outcome}
    outcome = Outcome(data["outcome"]) if data.get("outcome") in known else Outcome.UNEXPLAINED
    return RunRecord(
        run_id=request.run_id,
        problem=request.problem,
        domain=request.domain,
        instance_seed=request.instance_seed,
        planner_seed=request.planner_seed,
        task_planner=request.task_planner,
        motion_planner=request.motion_planner,
        n_objects=int(data.get("n_objects", len(request.instance.get("objects", ())))),
        outcome=outcome,
        solved=outcome is Outcome.SOLVED,
        reason=str(data.get("reason", "")),
        time_limit_s=request.limits.time_s,
        variant=request.variant,
        approach=request.approach,
        process_wall_s=elapsed,
        **metrics,
        first_plan_cost=data.get("first_plan_cost"),
        # a domain's `solution_metrics`: its result columns
        domain_values={c.name: data[c.name] for c in result_columns() if data.get(c.name) is not None},
    )
