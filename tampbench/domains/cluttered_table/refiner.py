"""The cluttered table's refiner: the shared pick-and-place refiner as it is (move, pick, putdown;
obstructions of grasps, put-downs and paths explained as `obstructs` / `pdobstructs` facts)."""

from __future__ import annotations

from tampbench.manipulation.refiner import PickPlaceRefiner, RefinerSettings

__all__ = ["ClutteredTableRefiner", "RefinerSettings"]


class ClutteredTableRefiner(PickPlaceRefiner):
    """Refines the cluttered table's plans (see `PickPlaceRefiner`)."""
