"""Goal poses taken at the start: an object whose footprint covers another object's goal pose
where it stands at the start is in the way of putting that object there, whatever pose the
generators draw (the goal pose is fixed, and so is the footprint of whoever stands on it).

The paper's loop learns `(pdobstructs b gl_o)` from the first put-down at `gl_o` that fails, and
forgets it at the next reset (a fact about sampled poses may not hold for the next ones). This one
holds for every sample until b moves (a pick deletes it, as it deletes every learned
`pdobstructs`), so the task model states it from the start: the first plans then clear a goal
pose before they fill it, instead of learning so again after every reset.
"""

from __future__ import annotations

import math

from tampbench.domains.tabletop.spec import Movable, TabletopInstance
from tampbench.manipulation.pose_references import goal_ref
from tampbench.taskplan.pddl import Atom

OVERLAP = 1e-3  # metres two footprints must reach into each other to count (touching does not)

Point = tuple[float, float]


def taken_goal_poses(instance: TabletopInstance) -> set[Atom]:
    """`(pdobstructs b gl_o)` for each object b whose footprint at the start meets the footprint
    of o at its goal pose, on the same surface."""
    facts: set[Atom] = set()
    for name, x, y, yaw in instance.goal.poses:
        me = instance.obj(name)
        beneath = instance.surface_beneath(name, x, y).name
        for other in instance.objects:
            if other.name == name or other.surface != beneath:
                continue
            if footprints_meet(me, (x, y), yaw, other, (other.x, other.y), other.yaw):
                facts.add(("pdobstructs", other.name, goal_ref(name)))
    return facts


def footprints_meet(a: Movable, at_a: Point, yaw_a: float, b: Movable, at_b: Point, yaw_b: float) -> bool:
    """Whether the footprints of `a` at (`at_a`, `yaw_a`) and `b` at (`at_b`, `yaw_b`) reach more
    than OVERLAP into each other (boxes as turned rectangles, cylinders as discs)."""
    if a.shape == "cylinder" and b.shape == "cylinder":
        return math.dist(at_a, at_b) < a.dims[0] + b.dims[0] - OVERLAP
    if a.shape == "cylinder":
        return _disc_meets_rectangle(at_a, a.dims[0], b, at_b, yaw_b)
    if b.shape == "cylinder":
        return _disc_meets_rectangle(at_b, b.dims[0], a, at_a, yaw_a)
    corners_a, corners_b = _corners(a, at_a, yaw_a), _corners(b, at_b, yaw_b)
    for yaw in (yaw_a, yaw_a + math.pi / 2, yaw_b, yaw_b + math.pi / 2):  # separating axes
        axis = (math.cos(yaw), math.sin(yaw))
        lo_a, hi_a = _extent(corners_a, axis)
        lo_b, hi_b = _extent(corners_b, axis)
        if min(hi_a, hi_b) - max(lo_a, lo_b) < OVERLAP:
            return False
    return True


def _corners(box: Movable, at: Point, yaw: float) -> list[Point]:
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy = box.dims[0], box.dims[1]
    return [
        (at[0] + c * u - s * v, at[1] + s * u + c * v)
        for u, v in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))
    ]


def _extent(corners: list[Point], axis: Point) -> tuple[float, float]:
    values = [x * axis[0] + y * axis[1] for x, y in corners]
    return min(values), max(values)


def _disc_meets_rectangle(center: Point, radius: float, box: Movable, at: Point, yaw: float) -> bool:
    dx, dy = center[0] - at[0], center[1] - at[1]
    c, s = math.cos(yaw), math.sin(yaw)
    u, v = c * dx + s * dy, -s * dx + c * dy  # the disc's centre in the box's frame
    nearest = (max(-box.dims[0], min(u, box.dims[0])), max(-box.dims[1], min(v, box.dims[1])))
    return math.dist((u, v), nearest) < radius - OVERLAP
