"""The geometry of a pybullet-planning JSON problem (the OpenRAVE encodings of
caelan/pybullet-planning's `problems/json/`): its bodies' shapes in the world frame.

Quaternions in these files are {w, x, y, z}; a box's `extents` are half extents; a cylinder's
`height` is its full height; a `trimesh` names a file that is not shipped, so its body's `aabb`
(in the body's frame) stands in for the whole body. Pure Python: reading a file loads no pybullet.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

Quat = tuple[float, float, float, float]  # x, y, z, w (pybullet's order)
Vec3 = tuple[float, float, float]


class FormatError(ValueError):
    """The file is not a problem of this format (the message says where)."""


@dataclass(frozen=True)
class Shape:
    """One collision shape in the world frame: a box (half extents) or an upright-or-not cylinder
    (radius, full height)."""

    kind: str  # "box" | "cylinder"
    dims: tuple[float, ...]  # box: half extents (x, y, z); cylinder: (radius, height)
    position: Vec3
    quat: Quat  # x, y, z, w

    @property
    def yaw(self) -> float | None:
        """The rotation about the vertical, when the shape is turned about it only; else None."""
        up = rotate(self.quat, (0.0, 0.0, 1.0))
        if abs(abs(up[2]) - 1.0) > 1e-6:
            return None
        forward = rotate(self.quat, (1.0, 0.0, 0.0))  # upside down is the same shape: its x axis turns it
        return math.atan2(forward[1], forward[0])

    @property
    def top(self) -> float:
        return self.position[2] + self.half_height

    @property
    def half_height(self) -> float:
        return self.dims[2] if self.kind == "box" else self.dims[1] / 2


def axis_aligned(shape: Shape) -> Shape:
    """A box turned so that its axes lie along the world's (a quarter turn about x, say, as a
    mesh's frame has it) as the same box unturned, its extents permuted; any other shape as it is."""
    if shape.kind != "box":
        return shape
    extents = [0.0, 0.0, 0.0]
    for axis, half in enumerate(shape.dims):
        unit = [0.0, 0.0, 0.0]
        unit[axis] = 1.0
        turned = rotate(shape.quat, (unit[0], unit[1], unit[2]))
        along = max(range(3), key=lambda i: abs(turned[i]))
        if abs(abs(turned[along]) - 1.0) > 1e-6:
            return shape
        extents[along] = half
    return Shape("box", (extents[0], extents[1], extents[2]), shape.position, (0.0, 0.0, 0.0, 1.0))


@dataclass(frozen=True)
class Body:
    name: str
    shapes: tuple[Shape, ...]
    mesh_replaced: bool  # a trimesh's body, now its axis-aligned box
    spheres_dropped: int
    origin: tuple[Vec3, Quat] = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))  # the body's frame in the world


def quat_wxyz(data: Any, where: str) -> Quat:
    """A {w, x, y, z} mapping as (x, y, z, w), normalised."""
    try:
        w, x, y, z = (float(data[k]) for k in ("w", "x", "y", "z"))
    except (KeyError, TypeError, ValueError):
        raise FormatError(f"{where}: expected a quaternion {{w, x, y, z}}, got {data!r}") from None
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    if norm < 1e-9:
        raise FormatError(f"{where}: a zero quaternion")
    return (x / norm, y / norm, z / norm, w / norm)


def point(data: Any, where: str) -> Vec3:
    try:
        return (float(data["x"]), float(data["y"]), float(data["z"]))
    except (KeyError, TypeError, ValueError):
        raise FormatError(f"{where}: expected a point {{x, y, z}}, got {data!r}") from None


def multiply_quat(a: Quat, b: Quat) -> Quat:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def invert_quat(q: Quat) -> Quat:
    return (-q[0], -q[1], -q[2], q[3])


def rotate(q: Quat, v: Vec3) -> Vec3:
    x, y, z, w = q
    vx, vy, vz = v
    # v + 2 w (q x v) + 2 q x (q x v)
    cx, cy, cz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx
    ccx, ccy, ccz = y * cz - z * cy, z * cx - x * cz, x * cy - y * cx
    return (vx + 2 * (w * cx + ccx), vy + 2 * (w * cy + ccy), vz + 2 * (w * cz + ccz))


def yaw_of(q: Quat) -> float:
    x, y, z, w = q
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def read_body(data: Any, index: int) -> Body:
    """One entry of `bodies[]`, its shapes placed in the world."""
    where = f"bodies[{index}]"
    if not isinstance(data, dict) or not isinstance(data.get("name"), str):
        raise FormatError(f"{where}: expected a body with a `name`")
    where = f"body `{data['name']}`"
    origin, turn = (
        point(data.get("point"), f"{where} -> point"),
        quat_wxyz(data.get("quat"), f"{where} -> quat"),
    )
    links = data.get("links")
    if not isinstance(links, list) or not all(isinstance(link, list) for link in links):
        raise FormatError(f"{where} -> links: expected a list of lists of shapes")
    raw = [shape for link in links for shape in link]
    if any(isinstance(s, dict) and s.get("type") == "trimesh" for s in raw):
        return Body(data["name"], (_aabb_box(data, origin, turn, where),), True, 0, (origin, turn))
    shapes, dropped = [], 0
    for number, shape in enumerate(raw):
        at = f"{where} -> shape {number}"
        if not isinstance(shape, dict):
            raise FormatError(f"{at}: expected a mapping")
        local, local_turn = (
            point(shape.get("point"), f"{at} -> point"),
            quat_wxyz(shape.get("quat"), f"{at} -> quat"),
        )
        offset = rotate(turn, local)
        position = (origin[0] + offset[0], origin[1] + offset[1], origin[2] + offset[2])
        quat = multiply_quat(turn, local_turn)
        kind = shape.get("type")
        if kind == "box":
            dims = _numbers(shape.get("extents"), 3, f"{at} -> extents")
        elif kind == "cylinder":
            dims = (
                _number(shape.get("radius"), f"{at} -> radius"),
                _number(shape.get("height"), f"{at} -> height"),
            )
        elif kind == "sphere":
            radius = _number(shape.get("radius"), f"{at} -> radius")
            if radius <= 0:
                dropped += 1
                continue
            kind, dims = "box", (radius, radius, radius)  # its bounding cube
        else:
            raise FormatError(f"{at}: unknown shape type {kind!r}")
        if min(dims) <= 0:
            raise FormatError(f"{at}: sizes must be > 0, got {list(dims)}")
        shapes.append(Shape(kind, tuple(round(d, 6) for d in dims), position, quat))
    return Body(data["name"], tuple(shapes), False, dropped, (origin, turn))


def _aabb_box(data: dict[str, Any], origin: Vec3, turn: Quat, where: str) -> Shape:
    aabb = data.get("aabb")
    if not isinstance(aabb, dict):
        raise FormatError(f"{where}: a trimesh without an `aabb` to stand in for it")
    center = _numbers(aabb.get("center"), 3, f"{where} -> aabb -> center")
    extents = _numbers(aabb.get("extents"), 3, f"{where} -> aabb -> extents")
    offset = rotate(turn, center)
    position = (origin[0] + offset[0], origin[1] + offset[1], origin[2] + offset[2])
    return Shape("box", tuple(round(max(e, 0.001), 6) for e in extents), position, turn)


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise FormatError(f"{where}: expected a number, got {value!r}")
    return float(value)


def _numbers(value: Any, length: int, where: str) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) != length:
        raise FormatError(f"{where}: expected {length} numbers, got {value!r}")
    return tuple(_number(v, where) for v in value)
