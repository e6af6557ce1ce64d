"""The pick-and-place task model: the paper's Fig. 2 actions (move, pick, putdown) over pose references.

Shared by the domains whose robot picks objects and puts them down on tables (the cluttered table
as it is, the drawer extends it).

Pose references are PDDL objects that stand for continuous values found later by pose generators:
`bp_<o>` a base pose for grasping object o, `gp_<o>` a grasping pose for o, `pdp_<o>` a put-down
pose for o on the table (the paper's `pdp_obj_S`), `bpd_<o>` a base pose for putting o down there,
`base_init` the robot's start. `(obstructs b gp_o)` (b obstructs the grasping pose for o) and
`(pdobstructs b pdp_o)` (b obstructs putting o down at pdp_o) start false and are learned from
motion-planning failures. The paper's Fig. 2 also names the object (`Obstructs(b, gp_o, o)`); a
reference names its object already, so the model drops that argument, as section III suggests for
arguments that add nothing: Fast Downward's translator then grounds 40 instead of 1,600 deletions
per pick at 40 objects, and takes half the time.
"""

from __future__ import annotations

from tampbench.manipulation.action_names import MOVE, PICK, PUTDOWN
from tampbench.manipulation.pose_references import (
    INIT_BASE,
    grasp_base_ref,
    grasp_ref,
    putdown_base_ref,
    putdown_ref,
)
from tampbench.taskplan.pddl import ActionSchema, Domain, Quantified

DOMAIN = Domain(
    name="cluttered-table",
    types=("obj", "gripper", "bpose", "gpose", "loc"),
    predicates=(
        ("robot-at", (("?p", "bpose"),)),
        ("empty", (("?g", "gripper"),)),
        ("in", (("?o", "obj"), ("?g", "gripper"))),
        ("holding", (("?o", "obj"),)),
        ("on-table", (("?o", "obj"),)),
        ("is-bpfg", (("?p", "bpose"), ("?o", "obj"))),
        ("is-gpfg", (("?q", "gpose"), ("?o", "obj"))),
        ("is-bpfpd", (("?p", "bpose"), ("?o", "obj"))),
        ("is-pdp", (("?l", "loc"), ("?o", "obj"))),
        ("obstructs", (("?b", "obj"), ("?q", "gpose"))),
        ("pdobstructs", (("?b", "obj"), ("?l", "loc"))),
    ),
    actions=(
        ActionSchema(
            name=MOVE,
            parameters=(("?from", "bpose"), ("?to", "bpose")),
            pre=(("robot-at", "?from"),),
            add=(("robot-at", "?to"),),
            delete=(("robot-at", "?from"),),
        ),
        ActionSchema(
            name=PICK,
            parameters=(("?o", "obj"), ("?g", "gripper"), ("?p", "bpose"), ("?q", "gpose")),
            pre=(
                ("empty", "?g"),
                ("robot-at", "?p"),
                ("on-table", "?o"),
                ("is-bpfg", "?p", "?o"),
                ("is-gpfg", "?q", "?o"),
            ),
            pre_forall_not=(Quantified((("?b", "obj"),), ("obstructs", "?b", "?q")),),
            add=(("in", "?o", "?g"), ("holding", "?o")),
            delete=(("empty", "?g"), ("on-table", "?o")),
            delete_forall=(
                Quantified((("?r", "gpose"),), ("obstructs", "?o", "?r")),
                Quantified((("?l", "loc"),), ("pdobstructs", "?o", "?l")),
            ),
        ),
        ActionSchema(
            name=PUTDOWN,
            parameters=(("?o", "obj"), ("?g", "gripper"), ("?p", "bpose"), ("?l", "loc")),
            pre=(
                ("in", "?o", "?g"),
                ("robot-at", "?p"),
                ("is-bpfpd", "?p", "?o"),
                ("is-pdp", "?l", "?o"),
            ),
            pre_forall_not=(Quantified((("?b", "obj"),), ("pdobstructs", "?b", "?l")),),
            add=(("empty", "?g"), ("on-table", "?o")),
            delete=(("in", "?o", "?g"), ("holding", "?o")),
        ),
    ),
)


def robot_and_object_references(
    arms: tuple[str, ...] | list[str], names: list[str]
) -> tuple[dict[str, str], set[tuple[str, ...]]]:
    """The PDDL objects and static facts every pick-and-place problem shares: the robot at
    `base_init`, its empty grippers, and per object its grasp, base and put-down references."""
    objects: dict[str, str] = {INIT_BASE: "bpose"}
    init: set[tuple[str, ...]] = {("robot-at", INIT_BASE)}
    for g in arms:
        objects[g] = "gripper"
        init.add(("empty", g))
    for name in names:
        objects[name] = "obj"
        objects[grasp_base_ref(name)] = "bpose"
        objects[grasp_ref(name)] = "gpose"
        init |= {("is-bpfg", grasp_base_ref(name), name), ("is-gpfg", grasp_ref(name), name)}
    for name in names:
        objects[putdown_ref(name)] = "loc"
        objects[putdown_base_ref(name)] = "bpose"
        init |= {("is-pdp", putdown_ref(name), name), ("is-bpfpd", putdown_base_ref(name), name)}
    return objects, init
