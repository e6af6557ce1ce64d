"""The dinner layout's action names, shared by its PDDL model, its refiner, its tray bookkeeping
and its result columns (one spelling, compared in one way)."""

from __future__ import annotations

MOVE = "move"
MOVE_WITH_TRAY = "move-with-tray"
HANDOFF = "handoff"
PICK = "pick"  # in two variants: the hand on the object's side (near) or reaching across (far)
PLACE = "place"
NEAR, FAR = "near", "far"
PICK_NEAR, PICK_FAR = f"{PICK}-{NEAR}", f"{PICK}-{FAR}"
PLACE_NEAR, PLACE_FAR = f"{PLACE}-{NEAR}", f"{PLACE}-{FAR}"
PUT_ON_TRAY = "put-on-tray"
STACK_ON_TRAY = "stack-on-tray"
SERVE_FROM_TRAY = "serve-from-tray"
SERVE_FROM_STACK = "serve-from-stack"
LIFT_TRAY = "lift-tray"
SET_TRAY_DOWN = "set-tray-down"

MOVES = (MOVE, MOVE_WITH_TRAY)
PICKS = (PICK_NEAR, PICK_FAR)
PLACES = (PLACE_NEAR, PLACE_FAR)
ONTO_TRAY = (PUT_ON_TRAY, STACK_ON_TRAY)
OFF_TRAY = (SERVE_FROM_TRAY, SERVE_FROM_STACK)
