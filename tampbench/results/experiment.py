"""An experiment's config.json: the resolved config with its provenance, written once."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tampbench.errors import ConfigError
from tampbench.results.folder import claim
from tampbench.results.metadata import git_commit, machine, package_versions
from tampbench.results.store import write_json


def planner_versions(task_planner: str) -> dict[str, str]:
    from tampbench.motion.ompl_planner import ompl_version
    from tampbench.taskplan.registry import make_task_planner

    planner = make_task_planner(task_planner)
    version = planner.version() if hasattr(planner, "version") else "unknown"
    return {"task_planner": f"{task_planner}: {version}", "motion_planner": ompl_version()}


def prepare_experiment(folder: Path, run_config: Any) -> None:
    """Create the folder and its config.json, or check that an earlier one ran the same config."""
    resolved = json.loads(json.dumps(run_config.resolved(), default=str))  # as it is stored
    claim(folder, "experiment")
    path = folder / "config.json"
    if path.is_file():
        try:
            earlier = json.loads(path.read_text(encoding="utf-8")).get("config")
        except ValueError:
            earlier = None
        comparable = {k: v for k, v in resolved.items() if k not in ("instance_seeds", "source")}
        before = {k: v for k, v in (earlier or {}).items() if k not in ("instance_seeds", "source")}
        if comparable != before:
            raise ConfigError(
                f"{folder} holds results of a different configuration; use --overwrite to "
                "replace them, or another experiment name / --output"
            )
        return
    write_json(
        path,
        {
            "config": resolved,
            "packages": package_versions(),
            "planners": planner_versions(run_config.task_planner),
            "git_commit": git_commit(),
            "machine": machine(),
        },
    )


def prepare_sweep(folder: Path, sweep: Any) -> None:
    """config.json of a sweep: the sweep file as read, its grid, and provenance."""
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
    if path.is_file():
        return  # a resumed or grown sweep: run ids already tell apart what differs
    write_json(
        path,
        {
            "config": resolved,
            "packages": package_versions(),
            "planners": {name: planner_versions(name)["task_planner"] for name in sweep.task_planners},
            "git_commit": git_commit(),
            "machine": machine(),
        },
    )
