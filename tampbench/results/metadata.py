"""Provenance of an experiment: package and planner versions, git commit, machine."""

from __future__ import annotations

import os
import platform
import subprocess
import sys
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


def machine() -> dict[str, Any]:
    return {
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "processor": platform.machine(),
        "cpus": os.cpu_count(),
    }
