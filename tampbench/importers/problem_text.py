"""The text of an imported problem file: a commented header with the source, its licence and
every approximation, then the scene and the goal as `tabletop-v0` reads them."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from typing import Any

from tampbench.importers.scene_json import Shape

REPOSITORY = "caelan/pybullet-planning"
FOLDER = "problems/json"
LICENCE = "MIT (Copyright (c) 2019 Caelan Garrett)"
MARK = "by `tampbench import pybullet-planning`"  # in the header of every file written


@dataclass
class ImportedScene:
    """What the converter has found so far: surfaces, obstacles, objects, approximations."""

    surfaces: dict[str, tuple[float, float, float, float, float]] = field(default_factory=dict)
    obstacles: dict[str, list[Shape]] = field(default_factory=dict)
    objects: dict[str, tuple[Shape, str]] = field(default_factory=dict)  # its shape, its surface
    approximations: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class ImportedProblem:
    """Everything a converted file says."""

    name: str
    file: str
    sha256: str
    commit: str
    robot: tuple[float, float, float]
    scene: ImportedScene
    kinds: dict[str, str]  # surface -> sink | stove
    regions: dict[str, tuple[str, tuple[float, float, float, float]]]
    goals: dict[str, str]  # object -> region or surface
    class_goals: dict[str, tuple[str, list[str]]]  # class -> (region or surface, its objects)
    poses: dict[str, tuple[tuple[float, float, float], str]]  # object -> (x, y, yaw), a comment
    cleaned: list[str]
    cooked: list[str]
    holding: tuple[str | None, list[str]] | None
    base_goal: str | None


def family_of(name: str) -> str:
    """A file's family: its name without the sizes at its end (distract_4 -> distract)."""
    return re.sub(r"(_\d+)+$", "", name) or name


def problem_text(problem: ImportedProblem) -> str:
    """The problem file: a commented header (source, licence, approximations), then the scene."""
    p, scene = problem, problem.scene
    name, file, commit, sha256, robot = p.name, p.file, p.commit, p.sha256, p.robot
    kinds, regions, goals, poses = p.kinds, p.regions, p.goals, p.poses
    cleaned, cooked, holding, base_goal = p.cleaned, p.cooked, p.holding, p.base_goal
    header = [
        f"# {name}: converted from {REPOSITORY}, {FOLDER}/{file} (commit {commit[:7]}; {LICENCE})",
        f"# {MARK}. The robot is tampbench's (a holonomic base with two",
        "# Panda arms, side grasps) standing where the file's PR2 stands.",
    ]
    if scene.approximations:
        header.append("# Approximations:")
        header += [f"#   - {a}" for a in scene.approximations]
    family = family_of(name)
    lines = [*header, "domain: tabletop-v0"]
    lines.append(
        f"name: {family}  # the family's name: a report plots its files against their number of objects"
    )
    lines.append("source:")
    lines += [
        f"  repository: {REPOSITORY}",
        f"  path: {FOLDER}/{file}",
        f"  commit: {commit}",
        f"  licence: {LICENCE}",
        f"  sha256: {sha256}",
    ]
    lines.append("approximations:" + ("" if scene.approximations else " []"))
    lines += [f"  - {json.dumps(a)}" for a in scene.approximations]
    lines.append(f"robot_start: {num_list(robot)}  # base x, y, yaw (m, m, rad)")
    lines.append(
        "surfaces:"
        + ("  # table tops: centre x, y, sides along x and y, top height (m)" if scene.surfaces else " {}")
    )
    for surface, (cx, cy, sx, sy, top) in scene.surfaces.items():
        kind = f", kind: {kinds[surface]}" if surface in kinds else ""
        size = f"center: {num_list((cx, cy))}, size: {num_list((sx, sy))}, height: {_num(top)}{kind}"
        lines.append(f"  {surface}: {{{size}}}")
    lines.append("regions:" + ("  # on a surface: x_min, x_max, y_min, y_max (m)" if regions else " {}"))
    for region, (surface, box) in regions.items():
        lines.append(f"  {region}: {{surface: {surface}, box: {num_list(box)}}}")
    lines.append(
        "obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]"
    )
    for body, shapes in scene.obstacles.items():
        lines.append(f"  {body}:")
        for kind in ("box", "cylinder"):
            rows = [_shape_row(s) for s in shapes if s.kind == kind]
            if rows:
                lines.append(f"    {kind}es:" if kind == "box" else f"    {kind}s:")
                lines += [f"      - {row}" for row in rows]
    lines.append(
        "objects:"
        + (
            "  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]"
            if scene.objects
            else " {}"
        )
    )
    for obj, (shape, surface) in scene.objects.items():
        dims = num_list(shape.dims)
        at = num_list((shape.position[0], shape.position[1], shape.yaw or 0.0))
        lines.append(f"  {obj}: {{{shape.kind}: {dims}, at: {at}, surface: {surface}}}")
    lines.append("goal:")
    lines.append("  regions:" + (" {}" if not goals else ""))
    lines += [f"    {obj}: {where}" for obj, where in goals.items()]
    if p.class_goals:
        lines.append("  class_regions:  # any one object of the class in the region")
        lines += [
            f"    {kind}: {{region: {where}, objects: {num_list(members)}}}"
            for kind, (where, members) in p.class_goals.items()
        ]
    if poses:
        lines.append("  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)")
        lines += [f"    {obj}: {num_list(pose)}{note}" for obj, (pose, note) in poses.items()]
    if cleaned:
        lines.append(f"  cleaned: {num_list(cleaned)}  # put down on a sink")
    if cooked:
        lines.append(f"  cooked: {num_list(cooked)}  # put down on a stove once cleaned")
    if holding is not None:
        kind, members = holding
        if kind is None:
            lines.append(f"  holding: {members[0]}")
        else:
            lines.append(f"  holding: {{class: {kind}, objects: {num_list(members)}}}  # any one of them")
    if base_goal is not None:
        lines.append(f"  config: {base_goal}")
    lines.append(
        "seeds: [0]  # the scene is fixed: every seed gives the same one"
        " (a run's planner seed seeds the pose generators)"
    )
    return "\n".join(lines) + "\n"


def _shape_row(shape: Shape) -> str:
    yaw = shape.yaw
    tail: tuple[float, ...] = (yaw,) if yaw is not None else shape.quat
    return num_list((*shape.dims, *shape.position, *tail))


def _num(value: float) -> str:
    text = f"{value:.5f}".rstrip("0").rstrip(".")
    return "0.0" if text in ("-0", "0") else text


def num_list(values: Any) -> str:
    """Numbers (and names) as a YAML flow list, numbers to 5 decimals."""
    return "[" + ", ".join(_num(float(v)) if not isinstance(v, str) else v for v in values) + "]"
