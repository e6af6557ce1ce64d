"""A planner's Python started once: each call runs the planner's own script in a fork of it.

A planner written in Python (LAPKT's `lapkt_cmd.py`) spends about 0.13 s of a 0.35 s call starting
the interpreter and importing its modules, and a run calls it up to a few hundred times. The
prestarted interpreter imports them once; a call forks it, and the fork runs the same script on the
same PDDL files, in its own session, as a fresh process would: the output goes to the call's log,
temporary files to the call's scratch folder, the time limit kills the fork's whole group. The
interpreter is a child of the run's process (same resource limits), single-threaded, reads one
request a line on its stdin and ends when that closes: with its parent, or at `close()`.

A planner that is not a Python script (Fast Downward's driver starts its translator and search as
processes of their own) is exec'd from a fork of it all the same: forked from a 30 MB process, a
planner's peak memory is its own, where one forked from the run's process starts at the run's.
"""

from __future__ import annotations

import contextlib
import importlib
import json
import os
import runpy
import select
import signal
import subprocess
import sys
import tempfile
import traceback
import weakref
from pathlib import Path
from typing import Any, BinaryIO


class NotStarted(RuntimeError):
    """The interpreter could not take the call (it did not start, or ended before forking)."""


class PrestartedPython:
    """A Python process that has imported `preload`, running scripts (or commands) in forks of itself."""

    def __init__(self, preload: tuple[str, ...]) -> None:
        self.preload = preload
        self._process: subprocess.Popen[bytes] | None = None
        self._failed = ""  # why it could not start: said again at once, not retried on every call
        self.peak_rss_mb = 0.0  # the largest call's peak resident memory (with its own children)

    def run(
        self, script: str, args: list[str], cwd: Path, time_limit: float, tmpdir: Path
    ) -> tuple[int, str, bool]:
        """Run `python script args` in a fork of this interpreter, in `cwd`, like
        `base.run_in_process_group`: (code, output, timed_out). Raises `NotStarted` where the
        interpreter could not fork the call (run it cold then)."""
        return self._call({"script": script, "args": args}, cwd, time_limit, tmpdir)

    def run_command(
        self, argv: list[str], cwd: Path, time_limit: float, tmpdir: Path
    ) -> tuple[int, str, bool]:
        """Run any command the same way, forked from this small process and exec'd: its peak memory
        (`peak_rss_mb`) is its own, where a process started from the run's, hundreds of MB, starts
        its count at the run's peak."""
        return self._call({"argv": argv}, cwd, time_limit, tmpdir)

    def _call(
        self, what: dict[str, Any], cwd: Path, time_limit: float, tmpdir: Path
    ) -> tuple[int, str, bool]:
        if self._failed:
            raise NotStarted(self._failed)
        log = cwd / "planner.out"
        request = {**what, "cwd": str(cwd), "log": str(log), "tmpdir": str(tmpdir)}
        process = self._started()
        assert process.stdin is not None and process.stdout is not None
        try:
            process.stdin.write((json.dumps(request) + "\n").encode())
            process.stdin.flush()
            pid = int(_answer(process.stdout, None)["pid"])
        except (OSError, ValueError, KeyError, TypeError) as error:
            self.close()
            self._failed = f"{error} (preloading {', '.join(self.preload) or 'nothing'})"
            raise NotStarted(self._failed) from error
        try:
            ended = _answer(process.stdout, max(time_limit, 0.01))
            timed_out = ended is None
            if timed_out:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(pid, signal.SIGKILL)
                ended = _answer(process.stdout, None)
            code = int(ended["exit"]) if ended else -signal.SIGKILL
            if ended:
                self.peak_rss_mb = max(self.peak_rss_mb, float(ended["peak_kb"]) / 1024.0)
        except (OSError, ValueError, KeyError, TypeError):  # the interpreter died during the call
            self.close()
            code, timed_out = -signal.SIGKILL, False
        output = log.read_text(encoding="utf-8", errors="replace") if log.is_file() else ""
        with contextlib.suppress(OSError):
            log.unlink()
        return code, output, timed_out

    def close(self) -> None:
        """End the interpreter (its stdin closed) and reap it; a later call starts another."""
        process, self._process = self._process, None
        if process is not None:
            _end(process)

    def _started(self) -> subprocess.Popen[bytes]:
        if self._process is None or self._process.poll() is not None:
            self._process = subprocess.Popen(
                [sys.executable, "-m", __name__, *self.preload],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=subprocess.DEVNULL,
                bufsize=0,  # unbuffered: a line read never takes the next one with it (`select`)
            )
            weakref.finalize(self, _end, self._process)  # an owner that never closes it
        return self._process


def _end(process: subprocess.Popen[bytes]) -> None:
    if process.returncode is not None:
        return
    with contextlib.suppress(OSError):
        if process.stdin is not None:
            process.stdin.close()
    try:
        process.wait(timeout=5.0)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()


def _answer(stream: BinaryIO, timeout: float | None) -> dict[str, Any] | None:
    """The interpreter's next line, or None when `timeout` passes first; EOF raises ValueError."""
    if timeout is not None and not select.select([stream], [], [], timeout)[0]:
        return None
    line = stream.readline()
    if not line:
        raise ValueError("the prestarted interpreter ended")
    answer: dict[str, Any] = json.loads(line)
    return answer


def _run_forked(request: dict[str, Any]) -> None:
    """In the fork: become the process a fresh `python script args` (or `argv`) would be, run, exit."""
    os.setsid()
    null = os.open(os.devnull, os.O_RDONLY)
    os.dup2(null, 0)
    log = os.open(request["log"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(log, 1)
    os.dup2(log, 2)
    sys.stdin = open(0, encoding="utf-8", closefd=False)  # noqa: SIM115 - the process's own streams
    sys.stdout = open(1, "w", encoding="utf-8", closefd=False)  # noqa: SIM115
    sys.stderr = open(2, "w", encoding="utf-8", closefd=False)  # noqa: SIM115
    os.chdir(request["cwd"])
    os.environ["TMPDIR"] = request["tmpdir"]
    tempfile.tempdir = None  # read TMPDIR again
    if "argv" in request:
        try:
            os.execvp(request["argv"][0], request["argv"])
        except OSError as error:  # as a shell says it: the command, why, exit code 127
            print(f"{request['argv'][0]}: {error}", flush=True)
            os._exit(127)
    sys.argv = [request["script"], *request["args"]]
    sys.path[0] = os.path.dirname(os.path.abspath(request["script"]))  # as `python script` puts it
    code = 0
    try:
        runpy.run_path(request["script"], run_name="__main__")
    except SystemExit as ended:
        code = ended.code if isinstance(ended.code, int) else (0 if ended.code is None else 1)
    except BaseException:  # noqa: BLE001 - the script's crash is its exit code and its log, as in a process
        traceback.print_exc()
        code = 1
    with contextlib.suppress(Exception):
        sys.stdout.flush()
        sys.stderr.flush()
    os._exit(code)


def main(preload: list[str]) -> None:
    """The interpreter: import `preload`, then one forked run per request line until stdin closes."""
    for module in preload:
        importlib.import_module(module)
    requests, answers = sys.stdin.buffer, sys.stdout.buffer
    while line := requests.readline():
        request = json.loads(line)
        pid = os.fork()
        if pid == 0:
            _run_forked(request)
        answers.write((json.dumps({"pid": pid}) + "\n").encode())
        answers.flush()
        _, status, usage = os.wait4(pid, 0)  # its peak: its own and its waited children's
        ended = {"exit": os.waitstatus_to_exitcode(status), "peak_kb": usage.ru_maxrss}
        answers.write((json.dumps(ended) + "\n").encode())
        answers.flush()


if __name__ == "__main__":
    main(sys.argv[1:])
