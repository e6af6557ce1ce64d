"""Every config the project ships loads, and every run it names can be generated."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from tampbench.cli.main import cli
from tampbench.config.sweep_config import load_sweep
from tests.paths import ROOT

CONFIGS = ROOT / "configs"


@pytest.mark.parametrize(
    "path", sorted(p for p in CONFIGS.glob("*.yaml") if not p.name.startswith("sweep")), ids=lambda p: p.name
)
def test_run_config_checks(path: Path) -> None:
    result = CliRunner().invoke(cli, ["check", str(path)])
    assert result.exit_code == 0, result.output
    assert ": ok," in result.output


@pytest.mark.parametrize("path", sorted(CONFIGS.glob("sweep*.yaml")), ids=lambda p: p.name)
def test_sweep_config_loads(path: Path, tmp_path: Path) -> None:
    sweep = load_sweep(path, tmp_path)
    assert sweep.variants
    for variant in sweep.variants:  # every instance of the grid can be generated
        for seed in variant.instance_seeds:
            assert variant.problem.domain.generate(variant.problem.spec, seed) is not None
