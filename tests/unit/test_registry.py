from __future__ import annotations

import pytest

from tampbench.errors import UnknownNameError
from tampbench.motion.registry import MOTION_PLANNERS
from tampbench.registry import Registry
from tampbench.taskplan.registry import TASK_PLANNERS


def test_registry_is_an_instance_and_suggests_close_names() -> None:
    registry: Registry[object] = Registry("widget")
    registry.register("cluttered-table-v0", "builtins:dict")
    assert "cluttered-table-v0" in registry
    with pytest.raises(UnknownNameError, match=r"did you mean `cluttered-table-v0`"):
        registry.entry("cluttered-tabel-v0")


def test_registering_twice_is_refused() -> None:
    registry: Registry[object] = Registry("widget")
    registry.register("a", "builtins:dict")
    with pytest.raises(ValueError, match="already registered"):
        registry.register("a", "builtins:dict")


def test_known_planners() -> None:
    assert {
        "fd-lama-first",
        "fd-ff-ehc",
        "fd-seq-opt-lmcut",
        "lapkt-bfws",
        "pyperplan-gbf-hff",
    } <= set(TASK_PLANNERS)
    assert "ompl-rrtconnect" in MOTION_PLANNERS and "ompl-bitstar" in MOTION_PLANNERS
