"""The tabletop's refiner: the shared pick-and-place refiner over the whole room (the base goes
anywhere inside the walls), boxes grasped across their faces only, each goal place drawn in its
goal region (or fixed at its goal pose, at the yaws the object may stand at there), sink and stove
places drawn on a sink and a stove, put-downs to clear the way on the surface the object stands
on, and the base goal bound from the start."""

from __future__ import annotations

import math
from collections.abc import Sequence

from tampbench.domains.tabletop.model import BASE_GOAL
from tampbench.domains.tabletop.spec import Box, TabletopInstance
from tampbench.manipulation.failure_facts import goal_place_obstructions, putdown_obstructions
from tampbench.manipulation.pose_references import clean_ref, cook_ref, goal_ref
from tampbench.manipulation.refinement_data import RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import REST_GAP, Scene
from tampbench.motion.query import MotionPlanner, Vector
from tampbench.taskplan.pddl import Atom
from tampbench.world.transforms import Pose

__all__ = ["RefinerSettings", "make_refiner"]

EDGE = 0.02  # metres an object's footprint keeps from its surface's edge


def make_refiner(
    scene: Scene, motion_planner: MotionPlanner, settings: RefinerSettings, deadline: float
) -> PickPlaceRefiner:
    instance: TabletopInstance = scene.instance

    def grasp_yaws(state: ManipulationState, obj: str) -> Sequence[float]:
        faces = instance.obj(obj).grasp_faces()
        quat = state.object_poses[obj][1]
        yaw = 2 * math.atan2(quat[2], quat[3])  # upright: a turn about z only
        return tuple(math.remainder(yaw + face, math.tau) for face in faces)

    def location_box(obj: str) -> Box:
        o = instance.obj(obj)
        x_min, x_max, y_min, y_max = instance.surface(o.surface).box
        margin = o.radius + EDGE
        return (x_min + margin, x_max - margin, y_min + margin, y_max - margin)

    boxes = {goal_ref(name): instance.goal_box(name) for name, _ in instance.goal.regions}
    boxes |= {clean_ref(name): instance.kitchen_box(name, "sink") for name in instance.to_clean}
    boxes |= {cook_ref(name): instance.kitchen_box(name, "stove") for name in instance.goal.cooked}
    starts = {
        goal_ref(name): (instance.obj(name).x, instance.obj(name).y)
        for name, _ in instance.goal.regions
        if instance.starts_in_goal(name)
    }
    fixed = {goal_ref(name): (x, y) for name, x, y, _ in instance.goal.poses}
    refs = {name: goal_ref(name) for name, *_ in instance.goal.poses}

    def placement_yaws(obj: str, loc: str) -> Sequence[float]:
        return instance.goal_yaws(obj) if refs.get(obj) == loc else ()

    def at_goal(obj: str, pose: Pose) -> bool:
        (x, y, _), q = pose
        return instance.at_goal_pose(obj, x, y, 2 * math.atan2(q[2], q[3]))

    def putdown_facts(state: ManipulationState, blockers: set[str], loc: str) -> list[Atom]:
        standing = goal_place_obstructions(refs, at_goal, state, blockers, loc)
        return putdown_obstructions(state, blockers, loc) + standing

    bindings: dict[str, object] = {**starts}
    if instance.goal.config is not None and tuple(instance.goal.config) != tuple(instance.robot_start):
        bindings[BASE_GOAL] = tuple(instance.goal.config)
    goal_objects = (
        frozenset(name for name, _ in instance.goal.regions)
        | frozenset(p[0] for p in instance.goal.poses)
        | frozenset(instance.goal.holding)
    )

    def resting_point(obj: str, xy: tuple[float, float]) -> tuple[float, float, float]:
        o = instance.obj(obj)
        surface = instance.surface_under(xy[0], xy[1], 0.0) or instance.surface(o.surface)
        return (xy[0], xy[1], surface.height + o.height / 2 + REST_GAP)

    return PickPlaceRefiner(
        scene,
        motion_planner,
        settings,
        deadline,
        goal_objects=goal_objects,
        base_bounds=room_bounds(instance),
        location_box=location_box,
        location_boxes={ref: box for ref, box in boxes.items() if box is not None},
        fixed_locations=fixed,
        reserved=tuple(fixed.values()),
        putdown_facts=putdown_facts,
        grasp_yaws=grasp_yaws,
        placement_yaws=placement_yaws,
        resting_point=resting_point,
        initial_bindings=bindings,
    )


def room_bounds(instance: TabletopInstance) -> tuple[Vector, Vector]:
    x_min, x_max, y_min, y_max = instance.room
    return (x_min, y_min, -math.pi), (x_max, y_max, math.pi)
