"""Load pybullet without its "pybullet build time" banner on standard error (commands print only
their own output; a run's process keeps the banner in its `run.log`)."""

from __future__ import annotations

import ctypes
import os
import sys


def load_pybullet_quietly() -> None:
    """Import pybullet once with the process's standard error sent to /dev/null meanwhile (the
    banner is printed there by its C code, past Python's `sys.stderr`)."""
    if "pybullet" in sys.modules:
        return
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):  # no real file (a test runner's capture)
        import pybullet  # noqa: F401

        return
    sys.stderr.flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        import pybullet  # noqa: F401

        ctypes.CDLL(None).fflush(None)  # the C library's buffers, before the terminal comes back
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)
