"""The pick-and-place model's action names (the paper's Fig. 2), shared by the model, the refiner
and the domains that build on them: one spelling, compared in one way."""

from __future__ import annotations

MOVE = "move"
PICK = "pick"
PUTDOWN = "putdown"
