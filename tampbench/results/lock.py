"""One tampbench process per results folder: an exclusive `flock` on a file inside it.

The kernel releases the lock when the holder exits, however it exits (`kill -9` included), so a
lock is never stale; a second `tampbench run` or `sweep` on the same folder is refused with the
holder's pid instead of running every run a second time beside the first.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
from collections.abc import Iterator
from pathlib import Path

from tampbench.errors import ConfigError

LOCK = ".tampbench-lock"


@contextlib.contextmanager
def folder_lock(folder: Path) -> Iterator[None]:
    """Hold the lock of the (existing) results folder `folder` for the duration of the block."""
    path = folder / LOCK
    try:
        descriptor = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
    except OSError as error:  # a read-only filesystem, a full disk, no permission
        raise ConfigError(f"cannot write into {folder}: {error.strerror or error}") from None
    try:
        try:
            fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(descriptor, 32, 0).decode("ascii", "replace").strip() or "unknown"
            raise ConfigError(
                f"{folder} is in use by another tampbench process (pid {holder}); wait for it to "
                "finish, or choose another experiment name or --output"
            ) from None
        os.ftruncate(descriptor, 0)
        os.pwrite(descriptor, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        os.close(descriptor)  # releases the lock
