"""Independent validation of a tabletop solution: the shared replay
(`tampbench.manipulation.replay`) with the tabletop's problem and scene; an object is let go only
upright, resting on a surface, whole; at the end every region goal's object stands inside its
region, the object (or one object of the class) to hold is held, and the base is where the goal
puts it."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from tampbench.domains.tabletop.model import initial_problem
from tampbench.domains.tabletop.scene import build_scene
from tampbench.domains.tabletop.spec import TabletopInstance
from tampbench.interface.trajectory import Segment
from tampbench.manipulation.approaches import approach_of
from tampbench.manipulation.replay import FINGER_HALF_HEIGHT, ValidationReport, cannot_take, tilt_of
from tampbench.manipulation.replay import validate as validate_replay
from tampbench.manipulation.table import REST_GAP
from tampbench.motion.query import CHECK_RESOLUTION
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import Pose, invert, multiply, upright_yaw

BASE_TOLERANCE = (0.01, 0.02)  # metres and radians: the base at its goal configuration
FACE_TOLERANCE = 0.05  # radians between a side grasp's approach and a box face's normal


def take(  # type: ignore[no-untyped-def]
    scene, instance: TabletopInstance, conf: RobotConf, arm: str, obj: str, poses, held
) -> str | None:
    """Take `obj` with `arm`'s gripper: the tool point inside the object, between its top and
    bottom, the fingers closing across a face narrow enough (a box's) or around it (a cylinder)."""
    busy = cannot_take(arm, obj, held)
    if busy:
        return busy
    scene.robot.set_conf(conf)
    tool = scene.robot.tool_pose(arm)
    o = instance.obj(obj)
    (x, y, z), _ = in_frame = multiply(invert(poses[obj]), tool)
    inside = (
        math.hypot(x, y) <= o.dims[0]
        if o.shape == "cylinder"
        else abs(x) <= o.dims[0] and abs(y) <= o.dims[1]
    )
    if not inside:
        return f"the {arm} gripper's tool point is not inside `{obj}`"
    if abs(z) > o.height / 2 - FINGER_HALF_HEIGHT:
        return f"the {arm} gripper's fingers are {abs(z) * 100:.1f} cm from `{obj}`'s middle"
    faces = o.grasp_faces()
    if faces:
        approach = approach_of(in_frame)  # the tool's z axis in the object's plane
        if min(abs(math.remainder(approach - f, math.tau)) for f in faces) > FACE_TOLERANCE:
            return f"the {arm} gripper does not close across a face of `{obj}` it can hold"
    held[obj] = Attachment(arm, obj, multiply(invert(tool), poses[obj]))
    return None


def let_go(  # type: ignore[no-untyped-def]
    scene, instance: TabletopInstance, conf: RobotConf, arm: str, obj: str, poses, held, kitchen=None
) -> str | None:
    """Let `obj` go from `arm`'s gripper: upright, its bottom on a surface it stands on whole (and,
    in `kitchen`, {object: set of "cleaned", "cooked"}, what that surface does to it)."""
    attachment = held.get(obj)
    if attachment is None or attachment.arm != arm:
        return f"the {arm} gripper does not hold `{obj}`"
    scene.robot.set_conf(conf)
    placed = multiply(scene.robot.tool_pose(arm), attachment.tool_to_object)
    o = instance.obj(obj)
    (x, y, z), _ = placed
    tilt = tilt_of(placed[1])
    if tilt > 0.05:
        return f"`{obj}` let go tilted by {tilt:.2f} rad"
    surface = instance.surface_holding(obj, x, y, upright_yaw(placed[1]))
    if surface is None:
        return f"`{obj}` let go at ({x:.2f}, {y:.2f}), not standing whole on a surface"
    bottom = z - o.height / 2
    if not (surface.height - 1e-4 <= bottom <= surface.height + REST_GAP + 0.01):
        return f"`{obj}` let go {100 * (bottom - surface.height):.1f} cm above `{surface.name}`"
    del held[obj]
    poses[obj] = placed
    if kitchen is not None:
        done = kitchen.setdefault(obj, set())
        if surface.kind == "sink":
            done.add("cleaned")
        elif surface.kind == "stove" and "cleaned" in done:
            done.add("cooked")
    return None


def goal_check(instance: TabletopInstance, kitchen: dict[str, set[str]] | None = None) -> Any:
    def inside(name: str, poses: dict[str, Pose]) -> bool:
        (x, y, _), q = poses[name]
        return instance.in_goal(name, x, y, upright_yaw(q))

    def check(poses: dict[str, Pose], held: dict[str, Attachment]) -> str | None:
        for what, names in (("cleaned", instance.goal.cleaned), ("cooked", instance.goal.cooked)):
            for name in names:
                if what not in (kitchen or {}).get(name, set()):
                    where = "a sink" if what == "cleaned" else "a stove after a sink"
                    return f"`{name}` is not {what}: never let go on {where}"
        for name, where in instance.goal.regions:
            if name in held:
                return f"`{name}` is held at the end, not in `{where}`"
            if not inside(name, poses):
                x, y, _ = poses[name][0]
                return f"`{name}` ends at ({x:.3f}, {y:.3f}), not inside `{where}`"
        for kind, where, members in instance.goal.class_regions:
            if not any(o not in held and inside(o, poses) for o in members):
                return f"no object of the class `{kind}` ends inside `{where}`"
        for name, x0, y0, _ in instance.goal.poses:
            if name in held:
                return f"`{name}` is held at the end, not at its goal pose"
            (x, y, _), q = poses[name]
            if not instance.at_goal_pose(name, x, y, upright_yaw(q)):
                away = math.hypot(x - x0, y - y0) * 100
                return f"`{name}` ends {away:.1f} cm from its goal pose (or turned away from it)"
        if instance.goal.holding and not set(instance.goal.holding) & set(held):
            what = instance.goal.holding_class or instance.goal.holding[0]
            return f"`{what}` is not held at the end"
        return None

    return check


def base_check(instance: TabletopInstance) -> Any:
    def check(conf: RobotConf) -> str | None:
        goal = instance.goal.config
        if goal is None:
            return None
        x, y, yaw = conf.base
        away = math.hypot(x - goal[0], y - goal[1])
        turn = abs(math.remainder(yaw - goal[2], math.tau))
        if away > BASE_TOLERANCE[0] or turn > BASE_TOLERANCE[1]:
            return f"the base ends {away * 100:.1f} cm and {turn:.2f} rad from its goal configuration"
        return None

    return check


def validate(
    instance: TabletopInstance,
    plan: Sequence[GroundAction],
    segments: Sequence[Segment],
    resolution: float = CHECK_RESOLUTION,
) -> ValidationReport:
    kitchen: dict[str, set[str]] = {}

    def released(scene, instance, conf, arm, obj, poses, held) -> str | None:  # type: ignore[no-untyped-def]
        return let_go(scene, instance, conf, arm, obj, poses, held, kitchen)

    return validate_replay(
        instance,
        plan,
        segments,
        resolution,
        problem_of=initial_problem,
        scene_of=build_scene,
        goal_check=goal_check(instance, kitchen),
        take=take,
        let_go=released,
        robot_check=base_check(instance),
    )
