"""Who stands on another object's goal pose at the start: the initial truth values the paper lets
a domain choose for obstruction atoms (section III: "default truth values are assumed for such
atoms in the initial state; domain-specific choices for these defaults" are allowed). An object
whose footprint overlaps o's goal pose is in the way of putting o down there, whatever grasp or
base a refinement takes: `(pdobstructs b gl_o)` holds from the start (picking b deletes it, as a
learned one), so no epoch has to learn it again after a reset."""

from __future__ import annotations

import math

from tampbench.domains.tabletop.spec import Movable, TabletopInstance

OVERLAP = 1e-3  # metres two footprints must overlap by along every axis to count (touching is not)


def _corners(o: Movable, x: float, y: float, yaw: float) -> list[tuple[float, float]]:
    """A box's footprint corners at (x, y, yaw)."""
    hx, hy = o.dims[0], o.dims[1]
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * u - s * v, y + s * u + c * v) for u, v in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))]


def _separated(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> bool:
    """Whether two rectangles have a separating axis among their edges' normals."""
    for poly in (a, b):
        for i in range(4):
            (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % 4]
            nx, ny = y2 - y1, x1 - x2
            norm = math.hypot(nx, ny)
            pa = [(px * nx + py * ny) / norm for px, py in a]
            pb = [(px * nx + py * ny) / norm for px, py in b]
            if max(pa) < min(pb) + OVERLAP or max(pb) < min(pa) + OVERLAP:
                return True
    return False


def _box_meets_circle(
    box: Movable, at: tuple[float, float, float], centre: tuple[float, float], r: float
) -> bool:
    """Whether a circle of radius `r` about `centre` reaches into `box` at (x, y, yaw) `at`."""
    dx, dy = centre[0] - at[0], centre[1] - at[1]
    c, s = math.cos(at[2]), math.sin(at[2])
    u, v = c * dx + s * dy, -s * dx + c * dy  # the centre in the box's frame
    nearest = (max(-box.dims[0], min(box.dims[0], u)), max(-box.dims[1], min(box.dims[1], v)))
    return math.dist((u, v), nearest) < r - OVERLAP


def footprints_overlap(
    a: Movable, at_a: tuple[float, float, float], b: Movable, at_b: tuple[float, float, float]
) -> bool:
    """Whether `a` at (x, y, yaw) `at_a` and `b` at `at_b` overlap on the table."""
    if a.shape == "cylinder" and b.shape == "cylinder":
        return math.dist(at_a[:2], at_b[:2]) < a.dims[0] + b.dims[0] - OVERLAP
    if a.shape == "cylinder":
        return _box_meets_circle(b, at_b, at_a[:2], a.dims[0])
    if b.shape == "cylinder":
        return _box_meets_circle(a, at_a, at_b[:2], b.dims[0])
    return not _separated(_corners(a, *at_a), _corners(b, *at_b))


def goal_pose_occupants(instance: TabletopInstance) -> list[tuple[str, str]]:
    """(b, o) for each object b that starts overlapping o's goal pose on its surface, b not o."""
    pairs = []
    for name, x, y, yaw in instance.goal.poses:
        target, surface = instance.obj(name), instance.surface_beneath(name, x, y).name
        for other in instance.objects:
            if other.name == name or other.surface != surface:
                continue
            if footprints_overlap(target, (x, y, yaw), other, (other.x, other.y, other.yaw)):
                pairs.append((other.name, name))
    return pairs
