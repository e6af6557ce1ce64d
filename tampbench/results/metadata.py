"""Provenance of an experiment: package and planner versions, git commit, date, machine, workers."""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path
from typing import Any

PACKAGES = (
    "tampbench",
    "numpy",
    "pybullet",
    "ompl",
    "up-fast-downward",
    "lapkt",
    "pyperplan",
    "clingo",
    "PyYAML",
    "click",
    "psutil",
)


def package_versions() -> dict[str, str]:
    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def git_commit(start: Path | None = None) -> str:
    """The commit of the checkout tampbench runs from (or the working directory's), if any."""
    candidates = [Path(__file__).resolve().parents[2], start or Path.cwd()]
    for folder in candidates:
        try:
            result = subprocess.run(
                ["git", "rev-parse", "HEAD"], cwd=folder, capture_output=True, text=True, timeout=10
            )
        except (OSError, subprocess.SubprocessError):
            continue
        if result.returncode == 0:
            commit = result.stdout.strip()
            dirty = subprocess.run(
                ["git", "status", "--porcelain", "--untracked-files=no"],
                cwd=folder,
                capture_output=True,
                text=True,
                timeout=10,
            )
            return commit + ("-dirty" if dirty.stdout.strip() else "")
    return "unknown"


def cpu_model() -> str:
    """The CPU's model name as the kernel reports it (Linux), else the platform's processor string."""
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8", errors="replace").splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine() -> dict[str, Any]:
    """Where the results come from: host, CPU, memory, operating system and Python."""
    import psutil

    return {
        "host": platform.node(),
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "processor": platform.machine(),
        "cpu_model": cpu_model(),
        "cpus": os.cpu_count(),
        "memory_mb": round(psutil.virtual_memory().total / 2**20),
    }


def provenance(execution: dict[str, Any]) -> dict[str, Any]:
    """What config.json records of one start of `run` or `sweep`: version, commit, date, machine,
    and how the runs were executed (`execution`: executor, workers, scheduler)."""
    from tampbench import __version__

    return {
        "tampbench": __version__,
        "git_commit": git_commit(),
        "date": time.strftime("%Y-%m-%d %H:%M:%S %z"),
        "machine": machine(),
        "execution": execution,
    }
