"""Read a config file of either kind: a run config (`problem:`) or a sweep file (`problems:`)."""

from __future__ import annotations

from pathlib import Path

from tampbench.config.experiment_config import ExperimentConfig
from tampbench.config.run_config import load_run_config
from tampbench.config.sweep_config import load_sweep
from tampbench.contract.reader import load_yaml


def is_sweep_file(data: object) -> bool:
    """A sweep file names `problems:` (a list), a run config one `problem:`."""
    return isinstance(data, dict) and "problems" in data and "problem" not in data


def load_config(path: Path, output: Path | None = None) -> ExperimentConfig:
    """The experiment grid of `path`, a run config or a sweep file."""
    if is_sweep_file(load_yaml(path)):
        return load_sweep(path, output)
    return load_run_config(path, output)
