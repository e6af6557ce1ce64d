"""An experiment's config.json: the resolved config with its provenance, written once."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tampbench.errors import ConfigError
from tampbench.results.folder import claim
from tampbench.results.metadata import package_versions, provenance
from tampbench.results.store import write_json


def planner_versions(task_planner: str) -> dict[str, str]:
    from tampbench.motion.ompl_planner import ompl_version
    from tampbench.taskplan.registry import make_task_planner

    planner = make_task_planner(task_planner)
    version = planner.version() if hasattr(planner, "version") else "unknown"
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


def prepare_experiment(
    folder: Path, run_config: Any, execution: dict[str, Any], allow_other_version: bool = False
) -> None:
    """Create the folder and its config.json, or check that an earlier one ran the same config
    (with the same tampbench version) and note the resumption and any new seeds in it.
    `execution`: how the runs are executed (executor, workers), recorded with the machine."""
    resolved = json.loads(json.dumps(run_config.resolved(), default=str))  # as it is stored
    claim(folder, "experiment")
    path = folder / "config.json"
    if path.is_file():
        try:
            stored = json.loads(path.read_text(encoding="utf-8"))
        except ValueError:
            stored = {}
        earlier = stored.get("config")
        comparable = {k: v for k, v in resolved.items() if k not in ("instance_seeds", "source")}
        before = {k: v for k, v in (earlier or {}).items() if k not in ("instance_seeds", "source")}
        if comparable != before:
            raise ConfigError(
                f"{folder} holds results of a different configuration; use --overwrite to "
                "replace them, or another experiment name / --output"
            )
        check_version(folder, stored, allow_other_version)
        _note_resume(path, stored, list(run_config.instance_seeds), execution)
        return
    _first_write(path, resolved, planner_versions(run_config.task_planner), execution)


def prepare_sweep(
    folder: Path, sweep: Any, execution: dict[str, Any], allow_other_version: bool = False
) -> None:
    """config.json of a sweep: the sweep file as read, its grid, and provenance (`execution`:
    executor, workers, scheduler)."""
    path = folder / "config.json"
    resolved = json.loads(
        json.dumps(
            {
                "sweep": sweep.name,
                "source": str(sweep.source),
                "file": sweep.raw,
                "variants": [
                    {
                        "problem": v.problem.name,
                        "variant": v.variant,
                        "spec": v.problem.spec.to_dict(),
                        "instance_seeds": list(v.instance_seeds),
                    }
                    for v in sweep.variants
                ],
                "task_planners": list(sweep.task_planners),
                "motion_planners": list(sweep.motion_planners),
                "planner_seeds": list(sweep.planner_seeds),
                "approaches": list(sweep.approaches),
                "limits": sweep.limits.__dict__,
                "interface": sweep.interface.__dict__,
            },
            default=str,
        )
    )
    claim(folder, "sweep")
    if path.is_file():  # a resumed or grown sweep: run ids already tell apart what differs
        try:
            stored = json.loads(path.read_text(encoding="utf-8"))
        except ValueError:
            stored = {}
        check_version(folder, stored, allow_other_version)
        if stored:
            _note_resume(path, stored, None, execution)
        return
    planners = {name: planner_versions(name)["task_planner"] for name in sweep.task_planners}
    _first_write(path, resolved, planners, execution)
