"""The tabletop's refiner: the shared pick-and-place refiner over the whole room (the base goes
anywhere inside the walls), boxes grasped across their faces only, each goal place drawn in its
goal region (or fixed at its goal pose, at the yaws the object may stand at there), sink and stove
places drawn on a sink and a stove, put-downs to clear the way on the surface the object stands
on, and the base goal bound from the start."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from tampbench.domains.tabletop.model import BASE_GOAL
from tampbench.domains.tabletop.spec import Box, TabletopInstance
from tampbench.manipulation.approaches import approach_of
from tampbench.manipulation.failure_facts import (
    goal_place_grasp_obstructions,
    goal_place_obstructions,
    grasp_obstructions,
    putdown_obstructions,
)
from tampbench.manipulation.pose_references import clean_ref, cook_ref, goal_ref, reference_object
from tampbench.manipulation.refinement_data import Point, RefinerSettings
from tampbench.manipulation.refiner import PickPlaceRefiner
from tampbench.manipulation.scene_toolkit import side_reach
from tampbench.manipulation.state import ManipulationState
from tampbench.manipulation.table import REST_GAP, Scene
from tampbench.motion.query import MotionPlanner, Vector
from tampbench.taskplan.pddl import Atom, GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.transforms import Pose, invert, multiply, upright_yaw, yaw_quat

__all__ = ["RefinerSettings", "make_refiner"]

EDGE = 0.02  # metres an object's footprint keeps from its surface's edge
# metres of an object the closed fingers take in from its face: the Panda's palm stands about 4 cm
# behind the tool point (measured against its collision meshes), less a centimetre
GRASP_DEPTH = 0.03
# shallower grasps, deepest first, where a fixed body stands where the palm would be at GRASP_DEPTH
# (blocks_row: a block in a bay whose walls reach the table's edge 2.75 cm in front of it). The
# fingertips reach 1 cm past the tool point: at 0 their pads still close on 1 cm of the faces
SHALLOW_DEPTHS = (0.015, 0.005, 0.0)
# the face of the Panda's palm (20 cm across) behind the tool point along the approach, and its
# upper front edge above the approach axis, which a grasp tilted down by `pitch` brings forward
# by PALM_RISE sin(pitch): metres, measured with probe spheres and against a wall (blocks_row)
PALM_BEHIND = 0.038
PALM_RISE = 0.010
PALM_HALF_WIDTH = 0.102  # metres either side of the approach (its collision mesh, measured)
# a side grasp this low above the surface (metres, the tool point) tilts down by LOW_PITCH rad: the
# wrist (the Panda's links 6 and 7) passes higher (measured: 12 x 4 x 8 cm blocks, reached from
# 0 of 50 base poses horizontally, 63 of 66 at 0.3 rad, none at 0.5 rad: the palm then meets the top)
LOW_GRASP = 0.06
LOW_PITCH = 0.3
# base-pose draws per proposal until one lies inside the walls: around an object near a wall most
# draws do not (sink_stove_4_4: 2 of 2,850 draws around blue0's and green0's goals, 25 cm from a
# wall, gave a base; 1,787 lay outside the room). A draw outside costs arithmetic only.
WALL_REDRAWS = 40


def make_refiner(
    scene: Scene, motion_planner: MotionPlanner, settings: RefinerSettings, deadline: float
) -> PickPlaceRefiner:
    instance: TabletopInstance = scene.instance

    def grasp_yaws(state: ManipulationState, obj: str) -> Sequence[float]:
        faces = instance.obj(obj).grasp_faces()
        yaw = upright_yaw(state.object_poses[obj][1])
        return tuple(math.remainder(yaw + face, math.tau) for face in faces)

    def palm_clear(point: Point, approach: float, back: float, pitch: float) -> bool:
        """The palm of a grasp whose tool point stands `back` behind an object's middle `point`
        along `approach`, tilted down by `pitch`, meets no fixed body (`hand_room`'s strip from
        the palm's face, as wide as the palm, with the collision margin)."""
        margin = scene.checker.margin
        palm = PALM_BEHIND * math.cos(pitch) - PALM_RISE * math.sin(pitch) - margin
        return not refiner.hand_room.blocked(point, back + palm, approach, PALM_HALF_WIDTH + margin)

    def goal_sides(obj: str, turn: float) -> list[tuple[Point, float]]:
        """Where a grasp `turn` from the object's yaw comes at it on its goal pose, one (middle,
        approach) per yaw it may stand at there; none without a fixed goal yaw."""
        if obj not in refs:
            return []
        middle = resting_point(obj, fixed[refs[obj]])
        return [(middle, yaw + turn) for yaw in instance.goal_yaws(obj)]

    def grasp_setback(state: ManipulationState, obj: str, approach: float) -> float:
        """A box deeper than GRASP_DEPTH along `approach` is held GRASP_DEPTH in from its face, or,
        where the palm would meet a fixed body there, at the deepest of SHALLOW_DEPTHS that keeps
        it clear; of those, the deepest that keeps it clear on the box's goal pose too, if any
        does (the same grasp puts it down there: move_regrasp's slot between two walls)."""
        pose, me = state.object_poses[obj], instance.obj(obj)
        yaw = upright_yaw(pose[1])
        half = me.depth(approach - yaw)
        nominal = max(0.0, half - GRASP_DEPTH)
        if me.shape != "box":  # a cylinder's faces narrow to nothing at its front
            return nominal
        pitch = grasp_pitch(state, obj)
        backs = [max(0.0, half - depth) for depth in (GRASP_DEPTH, *SHALLOW_DEPTHS)]
        here = [back for back in backs if palm_clear(pose[0], approach, back, pitch)]
        sides = goal_sides(obj, approach - yaw)
        there = [back for back in here if any(palm_clear(p, a, back, pitch) for p, a in sides)]
        return (there or here or [nominal])[0]

    def grasp_unfit(state: ManipulationState, held: Attachment, loc: str) -> bool:
        """Held as it is, the box's palm meets a fixed body at every yaw its fixed place `loc`
        allows (a grasp from a side walled in there, or too deep for a slot)."""
        if instance.obj(held.obj).shape != "box" or not instance.goal_yaws(held.obj):
            return False
        tool = invert(held.tool_to_object)  # the tool in the box's frame
        (tx, ty, _), (qx, qy, _, _) = tool
        turn = approach_of(tool)
        back = -(tx * math.cos(turn) + ty * math.sin(turn))
        pitch = math.asin(max(-1.0, min(1.0, 2 * (qx * qx + qy * qy) - 1)))  # the z axis's tilt down
        middle = resting_point(held.obj, fixed[loc])
        return not any(palm_clear(middle, yaw + turn, back, pitch) for yaw in instance.goal_yaws(held.obj))

    def grasp_pitch(state: ManipulationState, obj: str) -> float:
        (x, y, z), _ = state.object_poses[obj]
        return LOW_PITCH if z - instance.surface_beneath(obj, x, y).height < LOW_GRASP else 0.0

    def reach_tool(focus: Point, approach: float, obj: str | None, state: ManipulationState) -> Pose:
        """The nominal grasp of a base pose: the side grasp facing the arm, or, of a box, across
        the face nearest that direction."""
        if obj is None:
            return side_reach(focus, approach, obj, state)
        faces = grasp_yaws(state, obj) or (approach,)
        face = min(faces, key=lambda f: abs(math.remainder(f - approach, math.tau)))
        return refiner.side_tool(state, obj, focus, face, 0.0)

    def place_reach(focus: Point, approach: float, obj: str, state: ManipulationState) -> Pose:
        """The nominal put-down of a base pose: the held object at `focus`, turned so that the
        hand comes at it from the arm (as it is held); the grasp facing the arm if not held."""
        held = state.held_object(obj)
        if held is None:
            return reach_tool(focus, approach, obj, state)
        turn = approach - approach_of(invert(held.tool_to_object))
        return multiply((tuple(focus), yaw_quat(turn)), invert(held.tool_to_object))  # type: ignore[arg-type]

    def location_box(obj: str) -> Box:
        return instance.axis_box(obj, instance.surface(instance.obj(obj).surface).box, EDGE)

    def spare_boxes(obj: str) -> list[Box]:
        """The other tables (not sinks or stoves, which would clean or cook), nearest first."""
        own = instance.surface(instance.obj(obj).surface)
        others = [s for s in instance.surfaces if s.name != own.name and s.kind == "table"]
        others.sort(key=lambda s: math.hypot(s.center[0] - own.center[0], s.center[1] - own.center[1]))
        return [instance.axis_box(obj, s.box, EDGE) for s in others]

    places: dict[str, Box] = {
        goal_ref(name): instance.place_box(where) for name, where in instance.goal.placed_in_regions
    }
    places |= {clean_ref(name): instance.kitchen_surface("sink").box for name in instance.to_clean}
    places |= {cook_ref(name): instance.kitchen_surface("stove").box for name in instance.goal.cooked}
    boxes = {ref: instance.axis_box(str(reference_object(ref)), box) for ref, box in places.items()}

    def placement_check(obj: str, loc: str, x: float, y: float, yaw: float) -> bool:
        """A put-down's footprint at its yaw within its place's box, or on a surface whole."""
        box = places.get(loc)
        if box is not None:
            return instance.obj(obj).fits(box, x, y, yaw)
        return instance.surface_holding(obj, x, y, yaw) is not None

    starts = {
        goal_ref(name): (instance.obj(name).x, instance.obj(name).y)
        for name, _ in instance.goal.placed_in_regions
        if instance.starts_in_goal(name)
    }
    fixed = {goal_ref(name): (x, y) for name, x, y, _ in instance.goal.poses}
    refs = {name: goal_ref(name) for name, *_ in instance.goal.poses}

    def placement_yaws(obj: str, loc: str) -> Sequence[float]:
        return instance.goal_yaws(obj) if refs.get(obj) == loc else ()

    # every goal place, fixed or drawn in a region: a region's stays where it was drawn until its
    # object is picked up from it again (`PoseSamplers._bound_location`), so what stands there is in
    # the way of the same put-downs and grasps while it stands there
    goal_places = {name: goal_ref(name) for name, _ in instance.goal.placed_in_regions} | refs

    def at_goal(obj: str, pose: Pose) -> bool:
        (x, y, _), q = pose
        return instance.at_goal_place(obj, x, y, upright_yaw(q))

    def pick_facts(
        action: GroundAction, blockers: set[str], state: ManipulationState, data: Any
    ) -> list[Atom]:
        standing = goal_place_grasp_obstructions(goal_places, at_goal, state, blockers, action.args[3])
        return grasp_obstructions(action, blockers, state, data) + standing

    def putdown_facts(state: ManipulationState, blockers: set[str], loc: str) -> list[Atom]:
        standing = goal_place_obstructions(goal_places, at_goal, state, blockers, loc)
        return putdown_obstructions(state, blockers, loc) + standing

    bindings: dict[str, object] = {**starts}
    if instance.goal.config is not None and tuple(instance.goal.config) != tuple(instance.robot_start):
        bindings[BASE_GOAL] = tuple(instance.goal.config)
    goal_objects = (
        frozenset(name for name, _ in instance.goal.placed_in_regions)
        | frozenset(p[0] for p in instance.goal.poses)
        | frozenset(instance.goal.holding)
    )

    def resting_point(obj: str, xy: tuple[float, float]) -> tuple[float, float, float]:
        surface = instance.surface_beneath(obj, xy[0], xy[1])
        return (xy[0], xy[1], surface.height + instance.obj(obj).height / 2 + REST_GAP)

    refiner = PickPlaceRefiner(
        scene,
        motion_planner,
        settings,
        deadline,
        goal_objects=goal_objects,
        base_bounds=room_bounds(instance),
        base_redraws=WALL_REDRAWS,
        location_box=location_box,
        location_boxes=boxes,
        placement_check=placement_check,
        fixed_locations=fixed,
        reserved=tuple(fixed.values()),
        putdown_facts=putdown_facts,
        pick_facts=pick_facts,
        grasp_yaws=grasp_yaws,
        placement_yaws=placement_yaws,
        resting_point=resting_point,
        grasp_setback=grasp_setback,
        grasp_pitch=grasp_pitch,
        reach_tool=reach_tool,
        place_reach=place_reach,
        spare_boxes=spare_boxes,
        sideways_bases=True,
        approach_surface=lambda point: instance.surface_at(*point),
        initial_bindings=bindings,
        grasp_unfit=grasp_unfit,
    )
    return refiner


def room_bounds(instance: TabletopInstance) -> tuple[Vector, Vector]:
    x_min, x_max, y_min, y_max = instance.room
    return (x_min, y_min, -math.pi), (x_max, y_max, math.pi)
