"""A real Dask cluster on the loopback, as separate processes that a test can kill: one
`dask scheduler` and `dask worker` processes, started from this virtual environment."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import psutil

DASK = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
WORKER = [sys.executable, "-m", "distributed.cli.dask_worker"]


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


class LocalDask:
    """A scheduler on 127.0.0.1 and the worker processes started on it; `close` ends them all."""

    def __init__(self, folder: Path, tls: list[str] | None = None) -> None:
        self.folder = folder
        self.tls = tls or []
        self.protocol = "tls" if tls else "tcp"
        self.port = free_port()
        self.address = f"{self.protocol}://127.0.0.1:{self.port}"
        self.scheduler: subprocess.Popen[bytes] | None = None
        self.workers: list[subprocess.Popen[bytes]] = []

    def start_scheduler(self) -> None:
        log = (self.folder / f"scheduler-{len(self.workers)}.log").open("wb")
        self.scheduler = subprocess.Popen(
            [
                *DASK,
                "--host",
                "127.0.0.1",
                "--port",
                str(self.port),
                "--no-dashboard",
                "--protocol",
                self.protocol,
                *self.tls,
            ],
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        self._wait_for_port()

    def start_worker(self, processes: int = 1, nanny: bool = True) -> subprocess.Popen[bytes]:
        log = (self.folder / f"worker-{len(self.workers)}.log").open("wb")
        worker = subprocess.Popen(
            [
                *WORKER,
                self.address,
                "--nworkers",
                str(processes),
                "--nthreads",
                "1",
                "--no-dashboard",
                "--host",
                "127.0.0.1",
                *([] if nanny else ["--no-nanny"]),
                *self.tls,
            ],
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        self.workers.append(worker)
        return worker

    def _wait_for_port(self, timeout: float = 30.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", self.port), 0.5):
                return
            time.sleep(0.2)
        raise RuntimeError(f"the Dask scheduler did not listen on port {self.port} within {timeout} s")

    def wait_for_workers(self, count: int, timeout: float = 60.0) -> None:
        """Until `count` worker processes have joined (they log their registration)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            joined = sum(
                log.read_text(errors="replace").count("Registered to:")
                for log in self.folder.glob("worker-*.log")
            )
            if joined >= count:
                return
            ended = [w for w in self.workers if w.poll() is not None]
            if ended:
                raise RuntimeError(f"a Dask worker exited with {ended[0].returncode}: see {self.folder}")
            time.sleep(0.2)
        raise RuntimeError(f"fewer than {count} Dask workers joined within {timeout} s")

    def kill_scheduler(self) -> None:
        if self.scheduler is not None:
            _kill_group(self.scheduler)

    def kill_a_worker_process(self, worker: subprocess.Popen[bytes]) -> int:
        """`kill -9` of one worker process of `worker` (not its nanny): returns the killed pid."""
        nanny = psutil.Process(worker.pid)
        for child in nanny.children(recursive=False):
            if "resource_tracker" in " ".join(child.cmdline()):
                continue
            child.send_signal(signal.SIGKILL)
            return child.pid
        worker.send_signal(signal.SIGKILL)  # no nanny: the worker is the process itself
        return worker.pid

    def close(self) -> None:
        for process in [*self.workers, *([self.scheduler] if self.scheduler else [])]:
            _kill_group(process)


def _kill_group(process: subprocess.Popen[bytes]) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(process.pid, signal.SIGKILL)
    with contextlib.suppress(subprocess.TimeoutExpired):
        process.wait(timeout=10)
