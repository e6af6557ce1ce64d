"""Every registered domain passes the shared domain checker (`tampbench.execution.domain_checker`) on a
small problem of its own, with the real planners."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from tampbench.contract.registry import DOMAINS
from tampbench.execution.domain_checker import check_domain, check_instances
from tests.paths import ROOT

SMALL: dict[str, tuple[Path, dict[str, Any]]] = {  # a small problem per domain: file, overrides
    "cluttered-table-v0": (ROOT / "problems" / "cluttered_table.yaml", {"objects": {"count": 4}}),
    "drawer-v0": (ROOT / "problems" / "drawer.yaml", {}),
    "dinner-layout-v0": (ROOT / "problems" / "dinner_layout.yaml", {"pairs": 1}),
    "tabletop-v0": (ROOT / "problems" / "published" / "simple.yaml", {}),
    "rearrangement-v0": (
        ROOT / "problems" / "rearrangement.yaml",
        {"objects": {"green": 1, "red": 1, "blocked": 1}},
    ),
}


def test_every_registered_domain_has_a_small_problem_to_check() -> None:
    assert set(SMALL) == set(DOMAINS.names())


@pytest.mark.slow
@pytest.mark.parametrize("domain", sorted(SMALL))
def test_domain_passes_the_checker(domain: str, tmp_path: Path) -> None:
    problem_file, overrides = SMALL[domain]
    assert check_domain(problem_file, [0, 1, 2], tmp_path, overrides) == []


def test_the_checker_sees_an_instance_that_is_no_pure_function_of_its_seed(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from tampbench.domains.cluttered_table import domain as table_domain

    calls = iter(range(1000))
    real = table_domain.spec.generate

    def impure(spec: Any, seed: int) -> Any:
        return real(spec, seed + next(calls))  # a hidden global state, as a bug would have

    monkeypatch.setattr(table_domain.spec, "generate", impure)
    problem_file, overrides = SMALL["cluttered-table-v0"]
    found = check_instances(problem_file, [0], overrides)
    assert found and "differ" in found[0]
