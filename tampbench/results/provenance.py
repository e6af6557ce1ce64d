"""An experiment's config.json: the resolved grid with its provenance, written in one place."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tampbench.config.experiment_config import ExperimentConfig
from tampbench.errors import ConfigError
from tampbench.results.folder import claim
from tampbench.results.metadata import package_versions, provenance
from tampbench.results.store import write_json


def planner_versions(task_planner: str) -> dict[str, str]:
    from tampbench.motion.ompl_planner import ompl_version
    from tampbench.taskplan.base import planner_version
    from tampbench.taskplan.registry import make_task_planner

    version = planner_version(make_task_planner(task_planner))
    return {"task_planner": f"{task_planner}: {version}", "motion_planner": ompl_version()}


def check_version(folder: Path, stored: dict[str, Any], allow_other_version: bool) -> None:
    """Refuse to add runs to a folder another tampbench version made (its results would mix)."""
    from tampbench import __version__

    made_by = stored.get("packages", {}).get("tampbench")
    if made_by and made_by != __version__ and not allow_other_version:
        raise ConfigError(
            f"{folder} holds results of tampbench {made_by}, and this is tampbench {__version__}: "
            "resuming would mix the results of two versions; use --overwrite, another --output, or "
            "--resume-other-version"
        )


def _note_resume(
    path: Path, stored: dict[str, Any], seeds: list[int] | None, execution: dict[str, Any]
) -> None:
    """Record in config.json who resumed the folder (version, commit, date, machine, workers), and
    the instance seeds it now holds."""
    if seeds is not None:
        before = stored.get("config", {}).get("instance_seeds", [])
        stored["config"]["instance_seeds"] = sorted(set(before) | set(seeds))
    stored.setdefault("resumed", []).append(provenance(execution))
    write_json(path, stored)


def _first_write(
    path: Path, resolved: dict[str, Any], planners: dict[str, str], execution: dict[str, Any]
) -> None:
    """config.json of a new folder: the resolved config, package and planner versions, and where,
    when and how it ran."""
    origin = provenance(execution)
    del origin["tampbench"]  # among the packages
    write_json(path, {"config": resolved, "packages": package_versions(), "planners": planners, **origin})


def _read(path: Path) -> dict[str, Any]:
    try:
        stored = json.loads(path.read_text(encoding="utf-8"))
    except ValueError:
        return {}
    return stored if isinstance(stored, dict) else {}


def write_provenance(
    folder: Path, config: ExperimentConfig, execution: dict[str, Any], allow_other_version: bool = False
) -> None:
    """Create the folder's config.json (the resolved grid, package and planner versions, where,
    when and how it runs), or note a resumption in it after checking that the folder holds results
    of the same tampbench version; and, for a run config, of the same config (a sweep may grow: its
    run ids tell apart what differs). `execution`: executor, workers, scheduler."""
    resolved = config.resolved()
    claim(folder, config.key)
    path = folder / "config.json"
    if not path.is_file():
        if config.kind == "run":
            planners = planner_versions(config.task_planners[0])
        else:
            planners = {name: planner_versions(name)["task_planner"] for name in config.task_planners}
        _first_write(path, resolved, planners, execution)
        return
    stored = _read(path)
    if config.kind == "run":
        _check_same_config(folder, resolved, stored.get("config") or {})
    check_version(folder, stored, allow_other_version)
    if stored:
        seeds = list(config.instance_seeds) if config.kind == "run" else None
        _note_resume(path, stored, seeds, execution)


def _check_same_config(folder: Path, resolved: dict[str, Any], earlier: dict[str, Any]) -> None:
    def comparable(data: dict[str, Any]) -> dict[str, Any]:
        return {k: v for k, v in data.items() if k not in ("instance_seeds", "source")}

    if comparable(resolved) != comparable(earlier):
        raise ConfigError(
            f"{folder} holds results of a different configuration; use --overwrite to "
            "replace them, or another experiment name / --output"
        )
