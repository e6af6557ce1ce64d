"""Where results may be written, and which folders `--overwrite` may delete.

A results folder is `<output>/<name>`, with `name` a plain name (see `tampbench.contract.names`).
When tampbench creates one it leaves its marker file in it; `--overwrite` deletes only a folder
that holds that marker, lies strictly inside the output folder and is not a symbolic link, and
every path a run writes is checked to lie inside its folder. So nothing outside the folder the
user chose is ever written or deleted.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from tampbench.contract.names import path_name_problem
from tampbench.errors import ConfigError
from tampbench.results.lock import LOCK

MARKER = ".tampbench-results"


def inside(folder: Path, path: Path) -> Path:
    """`path`, resolved, after checking that it lies inside `folder` (resolved); else an error."""
    base = folder.resolve()
    target = path.resolve()
    if target != base and base not in target.parents:
        raise ConfigError(f"refusing to write {path}: it lies outside {base}")
    return target


def results_folder(output: Path, name: str, *, source: str | None = None, key: str | None = None) -> Path:
    """The folder `<output>/<name>`, refused when `name` is not plain or `output` is no folder."""
    problem = path_name_problem(name)
    if problem:
        raise ConfigError(problem, source=source, key=key)
    try:
        root = output.resolve()
        if root.exists() and not root.is_dir():
            raise ConfigError(f"--output: {output} exists and is not a folder")
    except (OSError, RuntimeError) as error:  # a name too long, a loop of symbolic links
        reason = getattr(error, "strerror", None) or error
        raise ConfigError(f"--output: {output} cannot be a folder: {reason}") from None
    return root / name  # `claim` and `remove_results` refuse it if it is a symbolic link


def _has_marker(folder: Path) -> bool:
    marker = folder / MARKER
    return marker.is_file() and not marker.is_symlink()


def claim(folder: Path, kind: str) -> None:
    """Create `folder` with tampbench's marker, or check that an existing one is tampbench's; a
    path that cannot be a folder (below a file, read-only, too long, on a full disk) is refused."""
    try:
        _claim(folder, kind)
    except OSError as error:
        raise ConfigError(f"cannot create the results folder {folder}: {error.strerror or error}") from None


def _claim(folder: Path, kind: str) -> None:
    if folder.is_symlink():
        raise ConfigError(f"{folder} is a symbolic link; tampbench writes results only into real folders")
    if folder.exists():
        if not folder.is_dir():
            raise ConfigError(f"{folder} exists and is not a folder")
        if _has_marker(folder):
            return
        if any(folder.iterdir()):
            raise ConfigError(
                f"{folder} exists and was not made by tampbench (it has no {MARKER} file); "
                "choose another experiment name or --output"
            )
    folder.mkdir(parents=True, exist_ok=True)
    (folder / MARKER).write_text(json.dumps({"kind": kind}) + "\n", encoding="utf-8")


def remove_results(folder: Path, output: Path) -> None:
    """Delete the results in `folder` (for `--overwrite`), after every safety check: everything
    but its marker and its lock file (`tampbench.results.lock`), which the caller may hold."""
    if folder.is_symlink():
        raise ConfigError(f"--overwrite: {folder} is a symbolic link; not deleting it")
    if not folder.exists():
        return
    root = output.resolve()
    target = folder.resolve()
    if target.parent != root:
        raise ConfigError(f"--overwrite: {folder} does not lie directly inside {root}; not deleting it")
    if not folder.is_dir():
        raise ConfigError(f"--overwrite: {folder} is not a folder; not deleting it")
    if not _has_marker(folder):
        raise ConfigError(
            f"--overwrite: {folder} was not made by tampbench (it has no {MARKER} file); not deleting it"
        )
    for entry in folder.iterdir():
        if entry.name in (MARKER, LOCK):
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry)
        else:
            entry.unlink()
