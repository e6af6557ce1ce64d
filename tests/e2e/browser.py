"""Headless Chromium for the tests that open a page as a user would (Debian's `chromium` package,
which `.ci/run` installs when it can; the tests are skipped, saying why, without it)."""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Sequence
from pathlib import Path

import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None, reason="needs Debian's chromium (apt-get install -y chromium; .ci/run installs it)"
)
# what Chromium needs here: no sandbox as root, and no attempts to reach the network
HEADLESS = [
    "--headless",
    "--no-sandbox",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def chromium(profile: Path, flags: Sequence[str], *args: str) -> str:
    """Chromium's standard output for `args`, with its profile in `profile`."""
    command = [str(CHROMIUM), *HEADLESS, *flags, f"--user-data-dir={profile}", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=120, check=True).stdout
