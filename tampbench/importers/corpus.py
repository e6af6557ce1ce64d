"""Importing many files at once into one folder: each converted file written whole, never over a
file that the importer did not write."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from tampbench.contract.names import path_name_problem
from tampbench.errors import ConfigError
from tampbench.importers.problem_text import MARK
from tampbench.importers.pybullet_planning import Converted, Refused, convert_file
from tampbench.results.store import write_atomic


def import_files(
    paths: Iterable[Path], out: Path, commit: str
) -> list[tuple[Converted | Refused, Path | None]]:
    """Convert each file into `out/<name>.yaml`; each result with the file written (None if refused)."""
    if out.exists() and not out.is_dir():
        raise ConfigError(f"{out} is a file, not a folder to write problems into")
    results: list[tuple[Converted | Refused, Path | None]] = []
    seen: set[str] = set()
    for path in paths:
        result = convert_file(path, commit)
        name = result.name
        problem = path_name_problem(name)
        if isinstance(result, Converted) and problem:
            result = Refused(name, f"its name cannot be a file name: {problem}")
        if isinstance(result, Converted) and name in seen:
            result = Refused(name, "another file of the same name was converted in this call")
        target = out / f"{name}.yaml"
        if (
            isinstance(result, Converted)
            and target.exists()
            and MARK not in target.read_text(encoding="utf-8")[:600]
        ):
            result = Refused(name, f"{target} exists and was not written by this importer: left as it is")
        if isinstance(result, Refused):
            results.append((result, None))
            continue
        seen.add(name)
        out.mkdir(parents=True, exist_ok=True)
        write_atomic(target, result.text)
        results.append((result, target))
    return results
