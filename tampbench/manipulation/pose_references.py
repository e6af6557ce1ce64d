"""Pose references (the paper's Sec. III): symbols of the task model that stand for poses.

The task planner sees only these names; the interface layer's pose generators instantiate them.
The manipulation domains share one naming: `base_init` (where the robot starts), `bp_<o>` (a base
pose from which o can be grasped), `gp_<o>` (a grasping pose for o), `pdp_<o>` (a put-down pose
for o) and `bpd_<o>` (a base pose from which o can be put down at `pdp_<o>`). Domains with goal
places add `gl_<o>` (o's goal location, a fixed pose bound from the start) and `bgl_<o>` (a base
pose from which o can be put down at `gl_<o>`).
"""

from __future__ import annotations

INIT_BASE = "base_init"
GRASP_BASE_PREFIX = "bp_"
GRASP_PREFIX = "gp_"
PUTDOWN_PREFIX = "pdp_"
PUTDOWN_BASE_PREFIX = "bpd_"
GOAL_PREFIX = "gl_"
GOAL_BASE_PREFIX = "bgl_"
PREFIXES = (
    GRASP_BASE_PREFIX,
    GRASP_PREFIX,
    PUTDOWN_PREFIX,
    PUTDOWN_BASE_PREFIX,
    GOAL_PREFIX,
    GOAL_BASE_PREFIX,
)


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


def placement_location(base_ref: str) -> str | None:
    """The location a base-pose reference for putting down serves: `pdp_<o>` for `bpd_<o>`,
    `gl_<o>` for `bgl_<o>`; None for other references."""
    if base_ref.startswith(PUTDOWN_BASE_PREFIX):
        return putdown_ref(base_ref[len(PUTDOWN_BASE_PREFIX) :])
    if base_ref.startswith(GOAL_BASE_PREFIX):
        return goal_ref(base_ref[len(GOAL_BASE_PREFIX) :])
    return None


def reference_subject(base_ref: str) -> tuple[str | None, str | None]:
    """What a base-pose reference is about: (o, None) for bp_<o>, (None, o) for bpd_<o> and bgl_<o>."""
    if base_ref.startswith(GRASP_BASE_PREFIX):
        return base_ref[len(GRASP_BASE_PREFIX) :], None
    for prefix in (PUTDOWN_BASE_PREFIX, GOAL_BASE_PREFIX):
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
