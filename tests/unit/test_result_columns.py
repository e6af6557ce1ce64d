"""Run records: the domains' result columns (`DomainSpec`) are in every row, typed, and RunRecord
names no domain; declarations name run-time parts that exist; the outcome travels as `Outcome`."""

from __future__ import annotations

import re

import pytest

from tampbench.contract.registry import DOMAINS, make_domain, result_columns
from tampbench.results.record import RunRecord
from tests.paths import ROOT

BASE = {
    "run_id": "r",
    "problem": "p",
    "domain": "dinner-layout-v0",
    "instance_seed": 0,
    "planner_seed": 0,
    "task_planner": "fd-seq-opt-lmcut",
    "motion_planner": "ompl-rrtconnect",
    "n_objects": 2,
    "outcome": "solved",
    "solved": True,
    "reason": "ok",
    "wall_time_s": 1.0,
    "task_plan_time_s": 0.5,
    "motion_plan_time_s": 0.2,
    "task_planner_calls": 1,
    "state_updates": 0,
    "resets": 0,
    "motion_planner_calls": 2,
    "ik_calls": 3,
    "collision_checks": 4,
    "plan_length": 5,
    "trajectory_length": 1.5,
    "validation_states": 6,
    "peak_rss_mb": 100.0,
    "planner_peak_rss_mb": 90.0,
    "time_limit_s": 60.0,
}


def test_every_domains_columns_are_in_every_row() -> None:
    declared = [c.name for name in DOMAINS for c in make_domain(name).result_columns]
    assert declared and sorted(declared) == sorted(c.name for c in result_columns())
    assert RunRecord.columns()[-len(declared) :] == [c.name for c in result_columns()]
    row = RunRecord(**BASE, domain_values={"plan_cost": 26, "used_tray": False}).to_dict()
    assert list(row) == RunRecord.columns()
    assert row["plan_cost"] == 26 and row["used_tray"] is False and row["objects_moved"] is None


def test_the_record_module_names_no_domain_column() -> None:
    source = (ROOT / "tampbench" / "results" / "record.py").read_text()
    assert not [c.name for c in result_columns() if re.search(rf"\b{c.name}\b", source)]


def test_domain_values_read_back_from_csv_text_and_as_attributes() -> None:
    record = RunRecord(**BASE, domain_values={"plan_cost": 26, "used_tray": True, "handoffs": 1})
    as_text = {k: "" if v is None else str(v) for k, v in record.to_dict().items()}
    again = RunRecord.from_dict(as_text)
    assert again == record
    assert again.plan_cost == 26 and again.used_tray is True and again.pull_distance_m is None
    with pytest.raises(AttributeError):
        _ = again.no_such_column


@pytest.mark.parametrize(
    ("values", "message"),
    [
        ({"tray_colour": "red"}, "no domain's result column"),
        ({"used_tray": 1}, "expects bool"),
        ({"handoffs": 1.5}, "expects int"),
        ({"pull_distance_m": -0.1}, "expects float"),
    ],
)
def test_a_record_refuses_undeclared_or_mistyped_domain_values(values: dict, message: str) -> None:  # type: ignore[type-arg]
    with pytest.raises(ValueError, match=message):
        RunRecord(**BASE, domain_values=values)


def test_every_declaration_names_run_time_parts_that_exist() -> None:
    import importlib

    for name in DOMAINS:
        domain = make_domain(name)
        assert domain.name == name
        for reference in (domain.scene, domain.refiner, domain.validator, domain.replay):
            if reference is None:
                continue
            module, _, attribute = reference.partition(":")
            assert callable(getattr(importlib.import_module(module), attribute)), (name, reference)


def test_the_outcome_travels_as_the_enum_and_is_stored_as_its_name() -> None:
    from tampbench.outcomes import Outcome

    record = RunRecord(**{**BASE, "outcome": "timeout", "solved": False})
    assert record.outcome is Outcome.TIMEOUT
    assert record.to_dict()["outcome"] == "timeout" and type(record.to_dict()["outcome"]) is str
    assert RunRecord.from_dict(record.to_dict()).outcome is Outcome.TIMEOUT
    assert f"{record.outcome:<8}|" == "timeout |" and record.outcome in {"timeout"}
    with pytest.raises(ValueError, match="unknown outcome"):
        RunRecord(**{**BASE, "outcome": "tired", "solved": False})
