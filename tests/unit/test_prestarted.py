"""The prestarted Python: a planner's script run in a fork of it behaves as in a fresh process."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from tampbench.taskplan.base import Command, PlannerLimits, TaskStatus, run_in_process_group
from tampbench.taskplan.lapkt import Lapkt
from tampbench.taskplan.prestarted import NotStarted, PrestartedPython
from tampbench.taskplan.registry import make_task_planner
from tests.unit.test_task_planners import problem_with

SCRIPT = """
import os, sys, tempfile, time
print("argv", sys.argv[1:], "cwd", os.getcwd(), "tmp", tempfile.gettempdir(), flush=True)
print("path", sys.path[0], flush=True)
print("to stderr", file=sys.stderr, flush=True)
if sys.argv[1] == "sleep":
    time.sleep(30)
sys.exit(int(sys.argv[2]))
"""


@pytest.fixture
def script(tmp_path: Path) -> Path:
    path = tmp_path / "script.py"
    path.write_text(SCRIPT, encoding="utf-8")
    return path


def test_a_script_sees_its_arguments_folder_and_temporary_folder(script: Path, tmp_path: Path) -> None:
    python = PrestartedPython(("json",))
    call, scratch = tmp_path / "call", tmp_path / "call" / "tmp"
    scratch.mkdir(parents=True)
    try:
        code, output, timed_out = python.run(str(script), ["exit", "3"], call, 30.0, scratch)
        assert (code, timed_out) == (3, False)
        assert f"argv ['exit', '3'] cwd {call} tmp {scratch}" in output
        assert "to stderr" in output
        assert f"path {script.parent}" in output  # the script's folder first, as `python script`
        assert python.run(str(script), ["exit", "0"], call, 30.0, scratch)[0] == 0  # the same process again
    finally:
        python.close()


def test_the_time_limit_kills_the_fork_and_the_next_call_runs(script: Path, tmp_path: Path) -> None:
    python = PrestartedPython(())
    try:
        code, output, timed_out = python.run(str(script), ["sleep", "0"], tmp_path, 0.5, tmp_path)
        assert timed_out and code < 0 and "argv ['sleep', '0']" in output
        assert python.run(str(script), ["exit", "5"], tmp_path, 30.0, tmp_path)[:1] == (5,)
    finally:
        python.close()


def test_an_interpreter_that_cannot_start_is_said_so(script: Path, tmp_path: Path) -> None:
    python = PrestartedPython(("tampbench_no_such_module",))
    for _ in range(2):  # the second time at once, from what the first found
        with pytest.raises(NotStarted, match="preloading tampbench_no_such_module"):
            python.run(str(script), ["exit", "0"], tmp_path, 30.0, tmp_path)


def test_a_planner_whose_interpreter_cannot_start_runs_cold(tmp_path: Path) -> None:
    class Unloadable(Lapkt):
        def command(self, domain: Path, problem: Path, folder: Path, limits: PlannerLimits) -> Command:
            argv = super().command(domain, problem, folder, limits)
            return Command(argv.argv, argv.plan_file, preload=("tampbench_no_such_module",))

    planner = Unloadable(name="lapkt-unloadable", search_type="1-BFWS", complete=False)
    result = planner.solve(problem_with(True), tmp_path, PlannerLimits(time_s=60))
    assert result.status is TaskStatus.SOLVED, result.message
    planner.close()


def test_lapkt_prestarted_finds_the_plan_a_fresh_process_finds(tmp_path: Path) -> None:
    planner = make_task_planner("lapkt-1-bfws")
    try:
        plans = []
        for call in ("first", "second"):
            result = planner.solve(problem_with(True), tmp_path / call, PlannerLimits(time_s=60))
            assert result.status is TaskStatus.SOLVED, result.message
            plans.append(result.plan)
        assert planner._prestarted is not None  # noqa: SLF001 - the calls did run prestarted
    finally:
        planner.close()
    assert planner._prestarted is None  # noqa: SLF001
    command = (tmp_path / "first" / "command.txt").read_text(encoding="utf-8").split()
    cold = tmp_path / "cold"
    cold.mkdir()
    argv = [sys.executable, command[1], *(a.replace("/first/", "/cold/") for a in command[2:])]
    for name in ("domain.pddl", "problem.pddl"):
        (cold / name).write_bytes((tmp_path / "first" / name).read_bytes())
    code, output, _ = run_in_process_group(argv, cold, 60.0)
    assert code == 0, output
    assert (cold / "plan.ipc").read_text() == (tmp_path / "first" / "plan.ipc").read_text()
    assert plans[0] == plans[1]


def test_a_command_is_execd_from_a_fork(tmp_path: Path) -> None:
    python = PrestartedPython(())
    try:
        argv = [sys.executable, "-c", "import os, sys; print('in', os.getcwd()); sys.exit(4)"]
        assert python.run_command(argv, tmp_path, 30.0, tmp_path) == (4, f"in {tmp_path}\n", False)
        code, output, _ = python.run_command(["tampbench-no-such-command"], tmp_path, 30.0, tmp_path)
        assert code == 127 and "tampbench-no-such-command" in output
    finally:
        python.close()


MEASURE_PEAK = """
import resource, sys
from pathlib import Path
from tampbench.taskplan.base import run_in_process_group
from tampbench.taskplan.prestarted import PrestartedPython
ballast = bytearray(300 * 2**20)
ballast[::4096] = b"x" * len(ballast[::4096])  # 300 MB resident in this process, like a run's
folder = Path(sys.argv[1])
python = PrestartedPython(())
python.run_command([sys.executable, "-c", "pass"], folder, 30.0, folder)
python.close()
run_in_process_group([sys.executable, "-c", "pass"], folder, 30.0)
print(round(python.peak_rss_mb), resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss // 1024)
"""


def test_a_command_from_the_prestarted_python_has_its_own_peak_memory(tmp_path: Path) -> None:
    answer = run_in_process_group([sys.executable, "-c", MEASURE_PEAK, str(tmp_path)], tmp_path, 60.0)
    assert answer[0] == 0, answer[1]
    own, counted_from_the_parent = map(int, answer[1].split()[-2:])
    assert 0 < own < 150 < 300 <= counted_from_the_parent, (own, counted_from_the_parent)
