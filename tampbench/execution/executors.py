"""Where runs execute: local worker threads (each run still in its own process) or a Dask cluster.

Every executor yields records as runs finish; the caller alone writes them to the results folder.
With Dask, each task runs `execute_in_process` on its worker, so the run gets its own process and
limits there too; the results folder must be reachable from the workers (one machine, or a shared
filesystem on a cluster).
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path
from typing import Any

from tampbench.errors import ConfigError, TampbenchError
from tampbench.execution.request import RunRequest
from tampbench.execution.runner import execute_in_process
from tampbench.results.record import RunRecord

SCHEDULER_ADDRESS = re.compile(r"(tcp|tls|ws|wss|ucx)://\[?[A-Za-z0-9_.:-]+\]?:(\d{1,5})")


def check_scheduler_address(address: str) -> str:
    """`address` if it names a Dask scheduler as PROTOCOL://HOST:PORT, else a ConfigError that
    says what is expected (checked before any run starts)."""
    match = SCHEDULER_ADDRESS.fullmatch(address.strip())
    if match is None or not 0 < int(match.group(2)) < 65536:
        raise ConfigError(
            f"--scheduler: expected a Dask scheduler address like tcp://HOST:8786 (protocol tcp, tls, ws, "
            f"wss or ucx, a host and a port), got {address[:100]!r}"
        )
    return address.strip()


def run_locally(requests: Sequence[RunRequest], folders: Sequence[Path], workers: int) -> Iterator[RunRecord]:
    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        futures = [
            pool.submit(execute_in_process, request, folder)
            for request, folder in zip(requests, folders, strict=True)
        ]
        for future in as_completed(futures):
            yield future.result()


def run_remote(request: dict[str, Any], folder: str) -> dict[str, Any]:
    """The Dask task: one run in a child process on the worker; returns its record as a mapping."""
    return execute_in_process(RunRequest.from_dict(request), Path(folder)).to_dict()


def run_on_dask(
    requests: Sequence[RunRequest], folders: Sequence[Path], *, scheduler: str | None, workers: int
) -> Iterator[RunRecord]:
    """Send runs to the Dask scheduler at `scheduler`, or to a LocalCluster of `workers` processes."""
    try:
        from distributed import Client, LocalCluster
        from distributed import as_completed as dask_completed
    except ImportError:
        raise TampbenchError(
            "the Dask executors need the `distributed` extra: pip install 'tampbench[distributed]'"
        ) from None
    cluster = None
    try:
        if scheduler:
            client = Client(scheduler, timeout="20s")
        else:
            cluster = LocalCluster(
                n_workers=max(1, workers), threads_per_worker=1, processes=True, dashboard_address=None
            )
            client = Client(cluster)
    except (OSError, ValueError) as error:
        raise TampbenchError(f"cannot reach the Dask scheduler {scheduler}: {error}") from None
    try:
        futures = [
            client.submit(run_remote, request.to_dict(), str(folder), key=f"run-{request.run_id}", pure=False)
            for request, folder in zip(requests, folders, strict=True)
        ]
        for future in dask_completed(futures):
            yield RunRecord.from_dict(future.result())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
