"""`tampbench import pybullet-planning`: a pybullet-planning JSON problem as a `tabletop-v0` problem
file, or a one-line reason why not.

What is converted: the tables (and sinks, stoves) as surfaces, axis-aligned once turned (every
table of the published corpus is turned by a multiple of 90 degrees); the regions (their hulls are
rectangles); every other body as fixed boxes and cylinders; the movable boxes and cylinders
standing on a surface; the goals this domain has (an object, or any object of a class, on a region
or a surface; at a pose; holding an object or any object of a class; cleaned, cooked; the base back
at its start or at a pose). Every approximation made is
written at the top of the file and in its `approximations` list.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from collections.abc import Iterable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from tampbench.importers.problem_text import ImportedProblem, ImportedScene, num_list, problem_text
from tampbench.importers.scene_json import (
    Body,
    FormatError,
    Shape,
    axis_aligned,
    invert_quat,
    multiply_quat,
    quat_wxyz,
    read_body,
    rotate,
    yaw_of,
)

COMMIT = "d536384dca2c890bbbdb5c14f07a3b7580201d8a"  # of the corpus in ../shared/corpora (its README)
GRIPPER_LIMIT = 0.07  # metres: the widest face a side grasp closes on (the Panda's 8 cm less 1 cm)
# metres: sides wider than GRIPPER_LIMIT up to this are narrowed to it (an approximation each file
# states): the corpus's objects are up to 10.6 cm wide, held by the PR2 it was written for
NARROWED = 0.11
REST_TOLERANCE = 0.02  # metres between an object's bottom and the surface it stands on
FLOOR_TOP = 0.01  # metres: a box with its top below this, however thick, is the floor, not an obstacle
UNSUPPORTED_GOALS = {
    "goal_stackings": "a stacking goal",
}


@dataclass(frozen=True)
class Converted:
    name: str
    text: str  # the problem file
    approximations: tuple[str, ...]


@dataclass(frozen=True)
class Refused:
    name: str
    reason: str


class Refusal(Exception):
    """Why a file cannot be converted (one line)."""


def convert_file(path: Path, commit: str = COMMIT) -> Converted | Refused:
    """The problem file of one JSON problem, or why it is refused (never raises on bad input)."""
    name = path.stem
    try:
        raw = path.read_bytes()
        data = json.loads(raw)
        return Converted(name, *_convert(name, data, path.name, hashlib.sha256(raw).hexdigest(), commit))
    except OSError as error:
        return Refused(name, f"cannot read it: {error.strerror}")
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        return Refused(name, f"not JSON: {error}")
    except FormatError as error:
        return Refused(name, f"not a pybullet-planning problem: {error}")
    except Refusal as error:
        return Refused(name, str(error))


def _convert(name: str, data: Any, file: str, sha256: str, commit: str) -> tuple[str, tuple[str, ...]]:
    if not isinstance(data, dict) or not isinstance(data.get("task"), dict):
        raise FormatError("expected a mapping with `bodies`, `robots` and `task`")
    task = data["task"]
    bodies = data.get("bodies")
    if not isinstance(bodies, list):
        raise FormatError("`bodies`: expected a list")
    read = [read_body(body, i) for i, body in enumerate(bodies)]
    rename = _pddl_names([b.name for b in read])
    by_name = {rename[b.name]: replace(b, name=rename[b.name]) for b in read}
    task = _renamed_task(task, rename)
    movables = _names(task, "object_names")
    if task.get("floor_object_names"):
        raise Refusal(
            "objects to push along the floor (navigation among movable obstacles): not pick and place"
        )
    for key, what in UNSUPPORTED_GOALS.items():
        if task.get(key):
            raise Refusal(f"{what} (`{key}`): not supported by tabletop-v0 yet")
    goal_regions = task.get("goal_regions") or {}
    goal_poses = task.get("goal_poses") or {}
    if not isinstance(goal_poses, dict):
        raise FormatError("`task -> goal_poses`: expected a mapping of objects to poses")
    holding = _holding(task.get("goal_holding"), movables)
    config = task.get("goal_config")
    cleaned, cooked = _names(task, "goal_cleaned"), _names(task, "goal_cooked")
    if not goal_regions and not goal_poses and holding is None and config is None and not cleaned + cooked:
        raise Refusal("no goal")

    scene = ImportedScene()
    surface_names = _names(task, "table_names") + _names(task, "sink_names") + _names(task, "stove_names")
    for surface in surface_names:
        if surface not in by_name:
            raise FormatError(f"`task` names the surface `{surface}`, which is no body")
        scene.surfaces[surface] = _surface(by_name[surface])
    for obj in movables:
        if obj not in by_name:
            raise FormatError(f"`task -> object_names` names `{obj}`, which is no body")
    in_class = {o for c in goal_regions if c not in movables for o in members_of(c, movables)}
    named = set(goal_regions) | in_class | set(goal_poses) | set(holding[1] if holding else ())
    named |= set(cleaned + cooked)
    for body in by_name.values():
        if body.name not in movables:
            _obstacle(scene, body)
    for body in by_name.values():
        if body.name in movables:
            _movable(scene, body, body.name in named)
    robot = _robot(data.get("robots"))
    regions = _regions(task, scene)
    goals, class_goals = _goal_regions(goal_regions, regions, scene)
    poses = {obj: _goal_pose(obj, value, scene, by_name) for obj, value in goal_poses.items()}
    base_goal = _config(config, robot)
    if any(old != new for old, new in rename.items()):
        scene.approximations.append("names lowercased (and other characters made `_`) for PDDL")
    kinds = {s: "sink" for s in _names(task, "sink_names")} | {
        s: "stove" for s in _names(task, "stove_names")
    }
    problem = ImportedProblem(
        name,
        file,
        sha256,
        commit,
        robot,
        scene,
        kinds,
        regions,
        goals,
        class_goals,
        poses,
        cleaned,
        cooked,
        holding,
        base_goal,
    )
    return problem_text(problem), tuple(scene.approximations)


def class_of(name: str) -> str:
    """An object's class: its name up to its first digit (green2 -> green, blue1-1 -> blue)."""
    return re.sub(r"\d.*$", "", name)


def members_of(kind: str, names: Iterable[str]) -> list[str]:
    """The names (sorted) whose class is `kind`."""
    return sorted(n for n in names if class_of(n) == kind)


def _pddl_names(names: list[str]) -> dict[str, str]:
    """Each body's name as a PDDL name (lowercase; other characters `_`), distinct."""
    rename = {}
    for name in names:
        new = re.sub(r"[^a-z0-9_-]", "_", name.lower())
        if not new[:1].isalpha():
            new = f"b{new}"
        rename[name] = new[:40]
    if len(set(rename.values())) != len(rename):
        raise Refusal("two bodies' names are the same once lowercased")
    return rename


def _renamed_task(task: dict[str, Any], rename: dict[str, str]) -> dict[str, Any]:
    """`task` with every body named as `rename` says (in lists, keys and values of goals)."""

    names = {
        r["name"]: re.sub(r"[^a-z0-9_-]", "_", r["name"].lower())
        for r in task.get("regions") or []
        if isinstance(r, dict) and isinstance(r.get("name"), str)
    }
    names.update(rename)

    def new(value: Any) -> Any:
        if isinstance(value, str):
            return names.get(value, value)
        if isinstance(value, list):
            return [new(v) for v in value]
        if isinstance(value, dict):
            return {new(k): new(v) for k, v in value.items()}
        return value

    renamed = {key: new(value) for key, value in task.items() if key != "regions"}
    regions = []
    for region in task.get("regions") or []:
        if isinstance(region, dict) and isinstance(region.get("name"), str):
            region = {**region, "name": re.sub(r"[^a-z0-9_-]", "_", region["name"].lower())}
        regions.append(region)
    renamed["regions"] = regions
    return renamed


def _names(task: dict[str, Any], key: str) -> list[str]:
    value = task.get(key) or []
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise FormatError(f"`task -> {key}`: expected a list of names")
    return list(value)


def _holding(value: Any, movables: list[str]) -> tuple[str | None, list[str]] | None:
    """(None, [object]) or (class, its objects) of a `goal_holding`, or None for no such goal."""
    if value in (None, False, [], {}):
        return None
    names = value if isinstance(value, list) else [value]
    if len(names) != 1 or not isinstance(names[0], str):
        raise Refusal(f"`goal_holding` {value!r}: expected one object or class")
    wanted = names[0]
    if wanted in movables:
        return None, [wanted]
    members = members_of(wanted, movables)
    if not members:
        raise Refusal(f"`goal_holding` names `{wanted}`: no movable object and no class of them")
    return wanted, members


def _surface(body: Body) -> tuple[float, float, float, float, float]:
    """(centre x, y, size x, y, top height) of the highest box of a surface's body, axis-aligned."""
    boxes = [axis_aligned(s) for s in body.shapes if s.kind == "box"]
    if not boxes:
        raise Refusal(f"surface `{body.name}` has no box for a top")
    top = max(boxes, key=lambda s: s.top)
    if top.yaw is None:
        raise Refusal(f"surface `{body.name}` is tilted")
    return _top_of(top, body.name)


def _top_of(top: Shape, name: str = "") -> tuple[float, float, float, float, float]:
    """(centre x, y, size x, y, top height) of an upright box turned by a multiple of 90 degrees."""
    yaw = top.yaw or 0.0
    quarter = round(yaw / (math.pi / 2))
    if abs(yaw - quarter * math.pi / 2) > 1e-3:
        raise Refusal(f"surface `{name}` is turned by {math.degrees(yaw):.0f} deg: not supported yet")
    hx, hy = (top.dims[0], top.dims[1]) if quarter % 2 == 0 else (top.dims[1], top.dims[0])
    return (top.position[0], top.position[1], 2 * hx, 2 * hy, top.top)


def _movable(scene: ImportedScene, body: Body, named: bool) -> None:
    """A movable body as an object on a surface, or (too wide to grasp, named by no goal) as an obstacle."""
    if len(body.shapes) != 1 or body.shapes[0].kind not in ("box", "cylinder"):
        raise Refusal(f"movable `{body.name}` is not one box or cylinder")
    shape = body.shapes[0]
    if shape.yaw is None:
        raise Refusal(f"movable `{body.name}` does not stand upright")
    widths = [2 * d for d in shape.dims[:2]] if shape.kind == "box" else [2 * shape.dims[0]]
    if any(GRIPPER_LIMIT + 1e-6 < w <= NARROWED + 1e-6 for w in widths):
        shape = _narrowed(shape)
        was = " x ".join(f"{w * 100:.1f}" for w in widths)
        scene.approximations.append(
            f"`{body.name}` narrowed from {was} cm: each side of up to {NARROWED * 100:.1f} cm to "
            f"{GRIPPER_LIMIT * 100:.1f} cm, what the gripper closes on (the PR2's opens wider)"
        )
    if min(2 * d for d in shape.dims[:2]) > GRIPPER_LIMIT + 1e-6:
        width = 2 * min(shape.dims[:2])
        if named:
            raise Refusal(f"`{body.name}` is {width * 100:.1f} cm wide on every side: no gripper holds it")
        scene.approximations.append(
            f"`{body.name}` ({width * 100:.1f} cm on every side, in no goal) is fixed"
        )
        scene.obstacles[body.name] = [shape]
        return
    bottom = shape.position[2] - shape.half_height
    for surface, (cx, cy, sx, sy, top) in scene.surfaces.items():
        inside = abs(shape.position[0] - cx) <= sx / 2 and abs(shape.position[1] - cy) <= sy / 2
        if inside and abs(bottom - top) <= REST_TOLERANCE:
            scene.objects[body.name] = (shape, surface)
            return
    for other, shapes in scene.obstacles.items():
        for top in shapes:
            if top.kind == "box" and top.yaw is not None and abs(bottom - top.top) <= REST_TOLERANCE:
                cx, cy, sx, sy, height = _top_of(top)
                if abs(shape.position[0] - cx) <= sx / 2 and abs(shape.position[1] - cy) <= sy / 2:
                    scene.surfaces[other] = (cx, cy, sx, sy, height)
                    scene.approximations.append(f"`{other}` is a surface: `{body.name}` stands on it")
                    scene.objects[body.name] = (shape, other)
                    return
    raise Refusal(f"movable `{body.name}` stands on no surface (its bottom at {bottom:.3f} m)")


def _narrowed(shape: Shape) -> Shape:
    """A box or cylinder narrowed to GRIPPER_LIMIT across each side from there up to NARROWED (so
    that the side grasps of the file's PR2 are grasps here too); wider sides are left as they are."""
    half, most = GRIPPER_LIMIT / 2, NARROWED / 2 + 1e-9
    if shape.kind == "cylinder":
        return replace(shape, dims=(half, shape.dims[1]))
    x, y, z = shape.dims
    return replace(shape, dims=(half if half < x <= most else x, half if half < y <= most else y, z))


def _obstacle(scene: ImportedScene, body: Body) -> None:
    shapes = []
    for shape in body.shapes:
        if shape.kind == "box" and shape.top <= FLOOR_TOP:
            scene.approximations.append(f"`{body.name}`: its floor slab left out (the robot stands on z = 0)")
            continue
        shapes.append(shape)
    shapes = [axis_aligned(s) for s in shapes]
    if body.mesh_replaced:
        scene.approximations.append(
            f"`{body.name}`: a mesh that is not shipped, replaced by its bounding box"
        )
    if body.spheres_dropped:
        scene.approximations.append(f"`{body.name}`: {body.spheres_dropped} sphere(s) of radius 0 left out")
    if shapes:
        scene.obstacles[body.name] = shapes


def _robot(robots: Any) -> tuple[float, float, float]:
    if not isinstance(robots, list) or len(robots) != 1 or not isinstance(robots[0], dict):
        raise FormatError("`robots`: expected one robot")
    robot = robots[0]
    point = robot.get("point")
    if not isinstance(point, dict):
        raise FormatError("`robots[0] -> point`: expected a point {x, y, z}")
    return (float(point["x"]), float(point["y"]), yaw_of(quat_wxyz(robot.get("quat"), "robots[0] -> quat")))


def _regions(
    task: dict[str, Any], scene: ImportedScene
) -> dict[str, tuple[str, tuple[float, float, float, float]]]:
    """Each region as (its surface, x_min, x_max, y_min, y_max); the hulls are rectangles."""
    regions = {}
    for number, region in enumerate(task.get("regions") or []):
        where = f"`task -> regions[{number}]`"
        if not isinstance(region, dict) or not isinstance(region.get("name"), str):
            raise FormatError(f"{where}: expected a region with a `name`")
        hull = region.get("hull")
        if not isinstance(hull, list) or len(hull) < 3:
            raise FormatError(f"{where} -> hull: expected a list of points")
        offset = region.get("point") or {"x": 0, "y": 0, "z": 0}
        xs = [float(p[0]) + float(offset["x"]) for p in hull]
        ys = [float(p[1]) + float(offset["y"]) for p in hull]
        box = (min(xs), max(xs), min(ys), max(ys))
        if not all(
            (abs(x - box[0]) < 1e-6 or abs(x - box[1]) < 1e-6)
            and (abs(y - box[2]) < 1e-6 or abs(y - box[3]) < 1e-6)
            for x, y in zip(xs, ys, strict=True)
        ):
            raise Refusal(f"region `{region['name']}` is not a rectangle")
        mid = ((box[0] + box[1]) / 2, (box[2] + box[3]) / 2)
        under = [
            s
            for s, (cx, cy, sx, sy, _) in scene.surfaces.items()
            if abs(mid[0] - cx) <= sx / 2 and abs(mid[1] - cy) <= sy / 2
        ]
        if not under:
            raise Refusal(f"region `{region['name']}` lies on no surface")
        regions[region["name"]] = (under[0], box)
    return regions


def _goal_regions(
    goals: Any, regions: dict[str, Any], scene: ImportedScene
) -> tuple[dict[str, str], dict[str, tuple[str, list[str]]]]:
    """The objects' goal regions, and the classes' ({class: (region, its objects)}: any of them)."""
    if not isinstance(goals, dict):
        raise FormatError("`task -> goal_regions`: expected a mapping of objects to regions")
    own, classes = {}, {}
    for obj, where in goals.items():
        if where not in regions and where not in scene.surfaces:
            raise Refusal(f"`goal_regions` puts `{obj}` on `{where}`, which is no region or surface")
        members = members_of(obj, scene.objects)
        if obj in scene.objects:
            own[obj] = where
        elif members:
            classes[obj] = (where, members)
        else:
            raise Refusal(f"`goal_regions` names `{obj}`, which is no movable object and no class of them")
    return own, classes


def _goal_pose(
    obj: str, value: Any, scene: ImportedScene, bodies: dict[str, Body]
) -> tuple[tuple[float, float, float], str]:
    """An object's goal pose as (x, y, yaw) of its centre, standing on a surface, and a comment:
    `initial` is where it starts, another object's name that object's place."""
    if obj not in scene.objects:
        raise Refusal(f"`goal_poses` names `{obj}`, which is no movable object")
    shape, _ = scene.objects[obj]
    if value == "initial":
        return (shape.position[0], shape.position[1], shape.yaw or 0.0), "  # where it starts"
    if isinstance(value, str):
        if value not in scene.objects:
            raise Refusal(f"`goal_poses` puts `{obj}` at the place of `{value}`, which is no movable object")
        other, _ = scene.objects[value]
        return (other.position[0], other.position[1], other.yaw or 0.0), f"  # where `{value}` starts"
    if not (isinstance(value, list) and len(value) == 7 and all(isinstance(v, (int, float)) for v in value)):
        raise FormatError(
            f"`task -> goal_poses -> {obj}`: expected [qw, qx, qy, qz, x, y, z], `initial` or a name"
        )
    qw, qx, qy, qz, x, y, z = (float(v) for v in value)
    turn = quat_wxyz({"w": qw, "x": qx, "y": qy, "z": qz}, f"`goal_poses -> {obj}`")
    body = bodies[obj]
    # the goal poses the body's frame; its shape stands at an offset from it
    (p0, q0), shape = body.origin, body.shapes[0]
    local = rotate(
        invert_quat(q0), (shape.position[0] - p0[0], shape.position[1] - p0[1], shape.position[2] - p0[2])
    )
    offset = rotate(turn, local)
    centre = (x + offset[0], y + offset[1], z + offset[2])
    placed = Shape(
        shape.kind, shape.dims, centre, multiply_quat(turn, multiply_quat(invert_quat(q0), shape.quat))
    )
    if placed.yaw is None:
        raise Refusal(f"the goal pose of `{obj}` does not stand it upright")
    bottom = centre[2] - placed.half_height
    if not any(
        abs(centre[0] - cx) <= sx / 2
        and abs(centre[1] - cy) <= sy / 2
        and abs(bottom - top) <= REST_TOLERANCE
        for cx, cy, sx, sy, top in scene.surfaces.values()
    ):
        raise Refusal(f"the goal pose of `{obj}` stands on no surface (its bottom at {bottom:.3f} m)")
    return (centre[0], centre[1], placed.yaw), ""


def _config(value: Any, robot: tuple[float, float, float]) -> str | None:
    if value is None:
        return None
    if value == "initial":
        return "initial  # the base back where it started"
    if isinstance(value, list) and len(value) == 3 and all(isinstance(v, (int, float)) for v in value):
        return f"{num_list(value)}  # base x, y, yaw"
    raise Refusal(f"`goal_config` {value!r}: expected `initial` or a base pose [x, y, yaw]")
