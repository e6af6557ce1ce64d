"""Pose references (the paper's Sec. III): symbols of the task model that stand for poses.

The task planner sees only these names; the interface layer's pose generators instantiate them.
The manipulation domains share one naming: `base_init` (where the robot starts), `bp_<o>` (a base
pose from which o can be grasped), `gp_<o>` (a grasping pose for o), `pdp_<o>` (a put-down pose
for o) and `bpd_<o>` (a base pose from which o can be put down at `pdp_<o>`). Domains with goal
places add `gl_<o>` (o's goal location, a fixed pose bound from the start) and `bgl_<o>` (a base
pose from which o can be put down at `gl_<o>`); domains with sinks and stoves add `cl_<o>` (a place
on a sink, where o is cleaned), `ck_<o>` (a place on a stove, where o is cooked) and their base
poses `bcl_<o>`, `bck_<o>`.
"""

from __future__ import annotations

INIT_BASE = "base_init"
GRASP_BASE_PREFIX = "bp_"
GRASP_PREFIX = "gp_"
PUTDOWN_PREFIX = "pdp_"
PUTDOWN_BASE_PREFIX = "bpd_"
GOAL_PREFIX = "gl_"
GOAL_BASE_PREFIX = "bgl_"
CLEAN_PREFIX = "cl_"
CLEAN_BASE_PREFIX = "bcl_"
COOK_PREFIX = "ck_"
COOK_BASE_PREFIX = "bck_"
# each put-down base pose prefix with the prefix of the location it serves
PLACES = {
    PUTDOWN_BASE_PREFIX: PUTDOWN_PREFIX,
    GOAL_BASE_PREFIX: GOAL_PREFIX,
    CLEAN_BASE_PREFIX: CLEAN_PREFIX,
    COOK_BASE_PREFIX: COOK_PREFIX,
}
PREFIXES = (GRASP_BASE_PREFIX, GRASP_PREFIX, *PLACES, *PLACES.values())


def grasp_base_ref(obj: str) -> str:
    return f"{GRASP_BASE_PREFIX}{obj}"


def grasp_ref(obj: str) -> str:
    return f"{GRASP_PREFIX}{obj}"


def putdown_ref(obj: str) -> str:
    return f"{PUTDOWN_PREFIX}{obj}"


def putdown_base_ref(obj: str) -> str:
    return f"{PUTDOWN_BASE_PREFIX}{obj}"


def goal_ref(obj: str) -> str:
    return f"{GOAL_PREFIX}{obj}"


def goal_base_ref(obj: str) -> str:
    return f"{GOAL_BASE_PREFIX}{obj}"


def clean_ref(obj: str) -> str:
    return f"{CLEAN_PREFIX}{obj}"


def clean_base_ref(obj: str) -> str:
    return f"{CLEAN_BASE_PREFIX}{obj}"


def cook_ref(obj: str) -> str:
    return f"{COOK_PREFIX}{obj}"


def cook_base_ref(obj: str) -> str:
    return f"{COOK_BASE_PREFIX}{obj}"


def placement_location(base_ref: str) -> str | None:
    """The location a base-pose reference for putting down serves: `pdp_<o>` for `bpd_<o>`,
    `gl_<o>` for `bgl_<o>`, `cl_<o>` for `bcl_<o>`, `ck_<o>` for `bck_<o>`; None for others."""
    for base_prefix, prefix in PLACES.items():
        if base_ref.startswith(base_prefix):
            return f"{prefix}{base_ref[len(base_prefix) :]}"
    return None


def reference_subject(base_ref: str) -> tuple[str | None, str | None]:
    """What a base-pose reference is about: (o, None) for bp_<o>, (None, o) for the base poses of
    putting o down (bpd_<o>, bgl_<o>, bcl_<o>, bck_<o>)."""
    if base_ref.startswith(GRASP_BASE_PREFIX):
        return base_ref[len(GRASP_BASE_PREFIX) :], None
    for prefix in PLACES:
        if base_ref.startswith(prefix):
            return None, base_ref[len(prefix) :]
    return None, None


def reference_object(reference: str) -> str | None:
    """The object a pose reference is about (o for bp_<o>, gp_<o>, pdp_<o>, bpd_<o>, gl_<o>,
    bgl_<o>), else None."""
    for prefix in PREFIXES:
        if reference.startswith(prefix):
            return reference[len(prefix) :]
    return None
