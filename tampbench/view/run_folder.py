"""Reading one run's folder back into what made it: its domain and instance (`request.json`) and
its validated trajectory (`trajectory.json`). Shared by `tampbench view`, `tampbench render` and
the report's instance pictures (docs/run-folder.md)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tampbench.errors import TampbenchError


def read_json(path: Path, default: Any = None) -> Any:
    """A JSON file's content, `default` when there is no such file."""
    if not path.is_file():
        return default
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        raise TampbenchError(f"{path}: cannot be read as JSON ({error})") from None


def read_request(run_folder: Path) -> tuple[Any, Any]:
    """The run's domain and instance, as its `request.json` names them."""
    from tampbench.contract.registry import make_domain

    request = read_json(run_folder / "request.json")
    if not isinstance(request, dict) or "domain" not in request:
        raise TampbenchError(f"{run_folder}: not a run folder (no request.json)")
    domain = make_domain(request["domain"])
    try:
        return domain, domain.instance_from_dict(request["instance"])
    except (KeyError, TypeError, ValueError, AttributeError) as error:
        raise _unreadable(run_folder, error) from None


def read_segments(run_folder: Path) -> list[Any]:
    """The segments of the run's validated trajectory ([] without `trajectory.json`)."""
    from tampbench.interface.trajectory import Segment

    trajectory = read_json(run_folder / "trajectory.json", {}) or {}
    try:
        return [Segment.from_dict(s) for s in trajectory.get("segments", [])]
    except (KeyError, TypeError, ValueError, AttributeError) as error:
        raise _unreadable(run_folder, error) from None


def _unreadable(run_folder: Path, error: Exception) -> TampbenchError:
    return TampbenchError(
        f"{run_folder}: its request.json or trajectory.json is not one this version reads "
        f"({type(error).__name__}: {error})"
    )
