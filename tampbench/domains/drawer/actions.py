"""The drawer's own action names, shared by its model, its refiner and its result columns."""

from __future__ import annotations

OPEN_DRAWER = "open-drawer"
PICK_FROM_DRAWER = "pick-from-drawer"
