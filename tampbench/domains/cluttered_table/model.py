"""The symbolic model of the cluttered table: the paper's Fig. 2 actions over pose references.

Pose references are PDDL objects that stand for continuous values found later by pose generators:
`bp_<o>` a base pose for grasping object o, `gp_<o>` a grasping pose for o, `loc<k>` a put-down
location on the table, `bpd_loc<k>` a base pose for putting down at that location, `base_init` the
robot's start. `Obstructs(b, gp_o, o)` and `PDObstructs(b, o, loc)` start false and are learned.
"""

from __future__ import annotations

from tampbench.domains.cluttered_table.spec import ClutteredTableInstance
from tampbench.taskplan.pddl import ActionSchema, Domain, Problem, Quantified

GRIPPERS = ("left", "right")
INIT_BASE = "base_init"


def grasp_base_ref(obj: str) -> str:
    return f"bp_{obj}"


def grasp_ref(obj: str) -> str:
    return f"gp_{obj}"


def location_ref(index: int) -> str:
    return f"loc{index}"


def putdown_base_ref(location: str) -> str:
    return f"bpd_{location}"


DOMAIN = Domain(
    name="cluttered-table",
    types=("obj", "gripper", "bpose", "gpose", "loc"),
    predicates=(
        ("robot-at", (("?p", "bpose"),)),
        ("empty", (("?g", "gripper"),)),
        ("in", (("?o", "obj"), ("?g", "gripper"))),
        ("holding", (("?o", "obj"),)),
        ("on-table", (("?o", "obj"),)),
        ("at", (("?o", "obj"), ("?l", "loc"))),
        ("is-bpfg", (("?p", "bpose"), ("?o", "obj"))),
        ("is-gpfg", (("?q", "gpose"), ("?o", "obj"))),
        ("is-bpfpd", (("?p", "bpose"), ("?l", "loc"))),
        ("is-pdl", (("?l", "loc"),)),
        ("loc-free", (("?l", "loc"),)),
        ("obstructs", (("?b", "obj"), ("?q", "gpose"), ("?o", "obj"))),
        ("pdobstructs", (("?b", "obj"), ("?o", "obj"), ("?l", "loc"))),
    ),
    actions=(
        ActionSchema(
            name="move",
            parameters=(("?from", "bpose"), ("?to", "bpose")),
            pre=(("robot-at", "?from"),),
            add=(("robot-at", "?to"),),
            delete=(("robot-at", "?from"),),
        ),
        ActionSchema(
            name="pick",
            parameters=(("?o", "obj"), ("?g", "gripper"), ("?p", "bpose"), ("?q", "gpose")),
            pre=(("empty", "?g"), ("robot-at", "?p"), ("on-table", "?o"),
                 ("is-bpfg", "?p", "?o"), ("is-gpfg", "?q", "?o")),
            pre_forall_not=(Quantified((("?b", "obj"),), ("obstructs", "?b", "?q", "?o")),),
            add=(("in", "?o", "?g"), ("holding", "?o")),
            delete=(("empty", "?g"), ("on-table", "?o")),
            delete_forall=(
                Quantified((("?x", "obj"), ("?r", "gpose")), ("obstructs", "?o", "?r", "?x")),
                Quantified((("?x", "obj"), ("?l", "loc")), ("pdobstructs", "?o", "?x", "?l")),
            ),
        ),
        ActionSchema(
            name="putdown",
            parameters=(("?o", "obj"), ("?g", "gripper"), ("?p", "bpose"), ("?l", "loc")),
            pre=(("in", "?o", "?g"), ("robot-at", "?p"), ("is-bpfpd", "?p", "?l"),
                 ("is-pdl", "?l"), ("loc-free", "?l")),
            pre_forall_not=(Quantified((("?b", "obj"),), ("pdobstructs", "?b", "?o", "?l")),),
            add=(("empty", "?g"), ("on-table", "?o"), ("at", "?o", "?l")),
            delete=(("in", "?o", "?g"), ("holding", "?o"), ("loc-free", "?l")),
        ),
    ),
)


def initial_problem(instance: ClutteredTableInstance) -> Problem:
    """The task-planning problem of an instance, with no obstruction learned yet."""
    objects: dict[str, str] = {}
    init: set[tuple[str, ...]] = {("robot-at", INIT_BASE)}
    objects[INIT_BASE] = "bpose"
    for g in GRIPPERS:
        objects[g] = "gripper"
        init.add(("empty", g))
    for name in instance.object_names:
        objects[name] = "obj"
        objects[grasp_base_ref(name)] = "bpose"
        objects[grasp_ref(name)] = "gpose"
        init |= {("on-table", name), ("is-bpfg", grasp_base_ref(name), name),
                 ("is-gpfg", grasp_ref(name), name)}
    for k in range(1, instance.putdown_locations + 1):
        loc = location_ref(k)
        objects[loc] = "loc"
        objects[putdown_base_ref(loc)] = "bpose"
        init |= {("is-pdl", loc), ("loc-free", loc), ("is-bpfpd", putdown_base_ref(loc), loc)}
    return Problem(name=f"{instance.problem}-seed{instance.seed}", domain=DOMAIN, objects=objects,
                   init=frozenset(init), goal=(("holding", instance.target),))
