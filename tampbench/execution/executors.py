"""Where runs execute: local worker threads (each run still in its own process) or a Dask cluster.

Every executor yields records as runs finish; the caller alone writes them to the results folder.
With Dask, each task runs `execute_in_process` on its worker, so the run gets its own process and
limits there too; the results folder must be reachable from the workers (one machine, or a shared
filesystem on a cluster).
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path
from typing import Any

from tampbench.errors import RunsIncompleteError, TampbenchError
from tampbench.execution.completion import Executor, LostRun
from tampbench.execution.request import RunRequest
from tampbench.execution.runner import execute_in_process
from tampbench.results.record import RunRecord
from tampbench.results.store import is_storage_error


def run_locally(
    requests: Sequence[RunRequest], folders: Sequence[Path], workers: int
) -> Iterator[RunRecord | LostRun]:
    """Each run in its own process, `workers` at once; a run whose execution raised is lost (a
    results folder that cannot be written stops everything: no retry mends it)."""
    pool = ThreadPoolExecutor(max_workers=max(1, workers))
    try:
        futures = {
            pool.submit(execute_in_process, request, folder): request.run_id
            for request, folder in zip(requests, folders, strict=True)
        }
        for future in as_completed(futures):
            error = future.exception()
            if error is None:
                yield future.result()
            elif is_storage_error(error):
                raise error
            else:
                yield LostRun(futures[future], f"{type(error).__name__}: {error}")
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def run_remote(request: dict[str, Any], folder: str) -> dict[str, Any]:
    """The Dask task: one run in a child process on the worker; returns its record as a mapping."""
    return execute_in_process(RunRequest.from_dict(request), Path(folder)).to_dict()


def run_on_dask(
    requests: Sequence[RunRequest],
    folders: Sequence[Path],
    *,
    scheduler: str | None,
    workers: int,
    security: Any = None,
) -> Iterator[RunRecord | LostRun]:
    """Send runs to the Dask scheduler at `scheduler` (with `security`, Dask's TLS credentials), or
    to a LocalCluster of `workers` processes.

    Each result is released as soon as it arrives, so that a worker lost afterwards does not make
    the scheduler compute the run again; a task that fails (a worker lost too often) is a
    `LostRun`, and a scheduler lost mid-sweep stops the sweep (RunsIncompleteError)."""
    try:
        from distributed import Client, LocalCluster
        from distributed import as_completed as dask_completed
    except ImportError:
        raise TampbenchError(
            "the Dask executors need the `distributed` extra: pip install 'tampbench[distributed]'"
        ) from None
    cluster = None
    quiet = _quiet_client_logs()
    try:
        if scheduler:
            client = Client(scheduler, timeout="20s", security=security)
        else:
            cluster = LocalCluster(
                n_workers=max(1, workers), threads_per_worker=1, processes=True, dashboard_address=None
            )
            client = Client(cluster)
    except (OSError, ValueError, TypeError) as error:  # TypeError: tls:// without credentials
        quiet.close()
        raise TampbenchError(f"cannot reach the Dask scheduler {scheduler}: {error}") from None
    except BaseException:
        quiet.close()
        raise
    try:
        futures = {}
        for request, folder in zip(requests, folders, strict=True):
            key = f"run-{request.run_id}"
            futures[client.submit(run_remote, request.to_dict(), str(folder), key=key, pure=False)] = (
                request.run_id
            )
        for future in dask_completed(list(futures)):
            data, error = None, None
            try:
                if future.status == "finished":
                    data = future.result()
                elif future.status == "error":
                    error = future.exception()
            except Exception as fetch_error:  # noqa: BLE001 - the result was lost on its way here
                error = fetch_error
            future.release()  # a worker lost from now on makes the scheduler compute nothing again
            if data is not None:
                yield RunRecord.from_dict(data)
            elif error is not None and is_storage_error(error):
                raise error
            else:
                yield _lost_on_dask(client, scheduler, futures[future], error)
    except RunsIncompleteError:
        # the client's event-loop thread may still log the dead connection after close(): the
        # loggers stay quiet for the rest of this process, which ends the sweep anyway
        quiet.pop_all()
        raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
        quiet.close()


def _quiet_client_logs() -> contextlib.ExitStack:
    """Dask's client logs a traceback when its scheduler goes away; tampbench says it in one line
    instead. Returns what restores the loggers' levels when closed."""
    stack = contextlib.ExitStack()
    for name in (
        "distributed",
        "distributed.client",
        "distributed.comm",
        "distributed.core",
        "distributed.batched",
    ):
        logger = logging.getLogger(name)
        stack.callback(logger.setLevel, logger.level)
        logger.setLevel(logging.CRITICAL)
    return stack


def _lost_on_dask(client: Any, scheduler: str | None, run_id: str, error: BaseException | None) -> LostRun:
    """A run that came back without a record; a scheduler that went away ends the sweep instead."""
    if client.status != "running":  # reconnecting or closed: the scheduler went away
        raise RunsIncompleteError(f"lost the connection to the Dask scheduler {scheduler or '(local)'}")
    reason = f"{type(error).__name__}: {error}" if error is not None else "the task was cancelled"
    return LostRun(run_id, reason)


def local_executor(workers: int) -> Executor:
    """Local processes, `workers` at once, as an `Executor` of the experiment spine."""
    return lambda requests, folders: run_locally(requests, folders, workers)


def dask_executor(scheduler: str | None, workers: int, security: Any = None) -> Executor:
    """The Dask scheduler at `scheduler` (None: a LocalCluster of `workers` processes)."""
    return lambda requests, folders: run_on_dask(
        requests, folders, scheduler=scheduler, workers=workers, security=security
    )
