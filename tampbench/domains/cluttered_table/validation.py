"""Independent validation of a cluttered-table solution: the shared replay
(`tampbench.manipulation.replay`) with the cluttered table's problem and scene; at the end the
target must be held."""

from __future__ import annotations

from tampbench.domains.cluttered_table.model import initial_problem
from tampbench.domains.cluttered_table.scene import build_scene
from tampbench.manipulation.replay import target_validator

validate = target_validator(initial_problem, build_scene)
