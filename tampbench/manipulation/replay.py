"""Independent validation of a manipulation solution by replaying it (shared by every domain).

The whole trajectory is replayed in a freshly built world at fine resolution with no safety margin:
every state must be collision-free, every segment must start where the last one ended, an object is
taken only when it sits between the open fingers, and is let go only resting upright on the table.
Held objects follow the gripper by the transform measured at the moment of grasping (the refiner's
own numbers are not trusted). Finally the domain's goal check holds of the end state and the
symbolic plan reaches the goal from the initial state. A domain passes its problem, its scene, its
moving parts, its goal check and, where its objects are no upright cylinders on a table, its own
checks of taking and letting go.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from tampbench.interface.trajectory import BASE, Segment
from tampbench.manipulation.table import REST_GAP
from tampbench.motion.query import CHECK_RESOLUTION, SpaceKind, interpolate
from tampbench.taskplan.pddl import GroundAction, Problem, reaches_goal
from tampbench.world.collision import Attachment
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import Pose, invert, multiply

GRASP_TOLERANCE = 0.015  # metres between the tool point and the object's axis
FINGER_HALF_HEIGHT = 0.01  # the finger pads reach this far above and below the tool point
CONTINUITY_TOLERANCE = 1e-6


@dataclass(frozen=True)
class ValidationReport:
    valid: bool
    reason: str
    states_checked: int


def validate(
    instance: Any,
    plan: Sequence[GroundAction],
    segments: Sequence[Segment],
    resolution: float = CHECK_RESOLUTION,
    *,
    problem_of: Callable[[Any], Problem],
    scene_of: Callable[..., Any],
    goal_check: Callable[[dict[str, Pose], dict[str, Attachment]], str | None],
    articulation_of: Callable[[Any], Articulation] | None = None,
    take: Grip | None = None,
    let_go: Grip | None = None,
    robot_check: Callable[[RobotConf], str | None] | None = None,
) -> ValidationReport:
    """Validate a solution of `instance` (which has `table`, `objects` and `robot_start`): the
    domain's `problem_of(instance)`, `scene_of(instance, margin=...)`, moving parts, and final
    geometric goal check (poses and held objects at the end -> what is wrong, or None; and, with
    `robot_check`, the robot's configuration at the end)."""
    if not reaches_goal(problem_of(instance), plan):
        return ValidationReport(False, "the symbolic plan does not reach the goal", 0)
    scene = scene_of(instance, margin=0.0)
    try:
        articulation = articulation_of(scene) if articulation_of else None
        return _replay(
            scene, instance, segments, resolution, articulation, goal_check, take, let_go, robot_check
        )
    finally:
        scene.close()


def holds(target: str) -> Callable[[dict[str, Pose], dict[str, Attachment]], str | None]:
    """The goal check of a pick-the-target problem: `target` is in a hand at the end."""

    def check(poses: dict[str, Pose], held: dict[str, Attachment]) -> str | None:
        return None if target in held else f"the target `{target}` is not held at the end"

    return check


def target_validator(
    problem_of: Callable[[Any], Problem], scene_of: Callable[..., Any]
) -> Callable[..., ValidationReport]:
    """`validate(instance, plan, segments, resolution)` of a pick-the-target problem: the replay
    with the domain's problem and scene, then the instance's `target` in a hand."""

    def validate_target(
        instance: Any,
        plan: Sequence[GroundAction],
        segments: Sequence[Segment],
        resolution: float = CHECK_RESOLUTION,
    ) -> ValidationReport:
        return validate(
            instance,
            plan,
            segments,
            resolution,
            problem_of=problem_of,
            scene_of=scene_of,
            goal_check=holds(instance.target),
        )

    return validate_target


class ReplayError(Exception):
    """The trajectory cannot be replayed: a jump, a bad grasp or a bad release."""


@dataclass
class ReplayState:
    """Where everything is at one state of the replay (the scene is loaded accordingly)."""

    segment: int
    conf: RobotConf
    poses: dict[str, Pose]
    held: dict[str, Attachment]


# (scene, instance, conf, part, object, poses, held) -> what is wrong, or None; updates poses and held
Grip = Callable[[Any, Any, RobotConf, str, str, dict[str, Pose], dict[str, Attachment]], str | None]


class Articulation(Protocol):
    """Moving parts a gripper can take hold of (a drawer's handle): taken and let go by name."""

    names: frozenset[str]

    def grip(self, name: str, arm: str, conf: RobotConf, taking: bool) -> str | None: ...

    def follow(self, conf: RobotConf, poses: dict[str, Pose]) -> None: ...


def replay(  # type: ignore[no-untyped-def]
    scene,
    instance: Any,
    segments: Sequence[Segment],
    resolution: float,
    articulation: Articulation | None = None,
    take: Grip | None = None,
    let_go: Grip | None = None,
) -> Iterator[ReplayState]:
    """Every state of the trajectory at `resolution`, with objects taken and let go as they are.

    Held objects follow the gripper by the transform measured when they were taken; the scene is
    loaded (robot, attachments, resting objects) before each state is yielded. Names in
    `articulation.names` are gripped through it instead, and it moves them with each state. `take`
    and `let_go` replace the checks of taking and letting go of an object (upright cylinders on a table).
    """
    take, let_go = take or _attach, let_go or _detach
    checker = scene.checker
    conf = RobotConf.tucked(tuple(instance.robot_start))  # type: ignore[arg-type]
    poses = scene.initial_object_poses()
    held: dict[str, Attachment] = {}

    def load() -> None:
        checker.set_attachments(held.values())
        checker.set_scene(poses)

    def moved(state: RobotConf) -> None:
        if articulation is not None:
            articulation.follow(state, poses)
            checker.set_scene(poses)

    load()
    moved(conf)
    yield ReplayState(-1, conf, poses, held)
    for number, segment in enumerate(segments):
        where = f"segment {number} ({segment.label} of {segment.action})"
        kind = SpaceKind.SE2 if segment.part == BASE else SpaceKind.JOINTS
        current = conf.part(segment.part)
        if (
            not segment.path
            or max(abs(a - b) for a, b in zip(segment.path[0], current, strict=False)) > CONTINUITY_TOLERANCE
        ):
            raise ReplayError(f"{where} does not start where the robot is")
        for a, b in zip(segment.path, segment.path[1:], strict=False):
            for state in interpolate(kind, a, b, resolution)[1:]:
                now = conf.with_part(segment.part, state)
                moved(now)
                yield ReplayState(number, now, poses, held)
        end = segment.path[-1]
        conf = conf.with_part(segment.part, end)
        for obj, change in ((segment.attach, take), (segment.detach, None)):
            if not obj:
                continue
            if articulation is not None and obj in articulation.names:
                problem = articulation.grip(obj, segment.part, conf, change is not None)
            elif change is not None:
                problem = take(scene, instance, conf, segment.part, obj, poses, held)
            else:
                problem = let_go(scene, instance, conf, segment.part, obj, poses, held)
            if problem:
                raise ReplayError(f"{where}: {problem}")
            load()


def _replay(  # type: ignore[no-untyped-def]
    scene,
    instance: Any,
    segments: Sequence[Segment],
    resolution: float,
    articulation: Articulation | None,
    goal_check: Callable[[dict[str, Pose], dict[str, Attachment]], str | None],
    take: Grip | None = None,
    let_go: Grip | None = None,
    robot_check: Callable[[RobotConf], str | None] | None = None,
) -> ValidationReport:
    checked = 0
    conf: RobotConf | None = None
    held: dict[str, Attachment] = {}
    poses: dict[str, Pose] = {}
    try:
        for state in replay(scene, instance, segments, resolution, articulation, take, let_go):
            checked += 1
            held, poses, conf = state.held, state.poses, state.conf
            hits = scene.checker.colliding(state.conf, stop_at_first=False)
            if hits:
                where = (
                    "the start"
                    if state.segment < 0
                    else (
                        f"segment {state.segment} ({segments[state.segment].label} of "
                        f"{segments[state.segment].action})"
                    )
                )
                return ValidationReport(False, f"{where} collides with {sorted(hits)}", checked)
    except ReplayError as error:
        return ValidationReport(False, str(error), checked)
    problem = goal_check(poses, held)
    if not problem and robot_check is not None and conf is not None:
        problem = robot_check(conf)
    if problem:
        return ValidationReport(False, problem, checked)
    return ValidationReport(True, "every state collision-free and the goal reached", checked)


def tilt_of(quaternion: tuple[float, float, float, float]) -> float:
    """How far (rad) an orientation tips an object's axis away from upright."""
    x, y, _, _ = quaternion
    return math.acos(max(-1.0, min(1.0, 1 - 2 * (x * x + y * y))))


def cannot_take(arm: str, obj: str, held: dict[str, Attachment]) -> str | None:
    """Why `arm` cannot take `obj` whatever the geometry (not a gripper; it or the object busy)."""
    if arm not in ("left", "right"):
        return f"the base cannot take `{obj}`"
    if obj in held or any(a.arm == arm for a in held.values()):
        return f"cannot take `{obj}`: it or the {arm} gripper is already busy"
    return None


def _attach(scene, instance, conf: RobotConf, arm: str, obj: str, poses, held) -> str | None:  # type: ignore[no-untyped-def]
    busy = cannot_take(arm, obj, held)
    if busy:
        return busy
    scene.robot.set_conf(conf)
    tool = scene.robot.tool_pose(arm)
    (x, y, z), _ = poses[obj]
    off_axis = math.hypot(tool[0][0] - x, tool[0][1] - y)
    if off_axis > GRASP_TOLERANCE:
        return f"`{obj}` is {off_axis * 100:.1f} cm from the {arm} gripper's fingers"
    reach = instance.obj(obj).height / 2 - FINGER_HALF_HEIGHT
    if abs(tool[0][2] - z) > reach:
        return (
            f"the {arm} gripper's fingers are {abs(tool[0][2] - z) * 100:.1f} cm from `{obj}`'s middle "
            f"(at most {reach * 100:.1f} cm keeps them on it)"
        )
    held[obj] = Attachment(arm, obj, multiply(invert(tool), poses[obj]))
    return None


def _detach(
    scene,
    instance: Any,
    conf: RobotConf,
    arm: str,
    obj: str,  # type: ignore[no-untyped-def]
    poses,
    held,
) -> str | None:
    attachment = held.get(obj)
    if attachment is None or attachment.arm != arm:
        return f"the {arm} gripper does not hold `{obj}`"
    scene.robot.set_conf(conf)
    placed = multiply(scene.robot.tool_pose(arm), attachment.tool_to_object)
    cylinder = instance.obj(obj)
    bottom = placed[0][2] - cylinder.height / 2
    table = instance.table
    if not (table.height - 1e-4 <= bottom <= table.height + REST_GAP + 0.01):
        return f"`{obj}` let go {100 * (bottom - table.height):.1f} cm above the table"
    tilt = tilt_of(placed[1])
    if tilt > 0.05:
        return f"`{obj}` let go tilted by {tilt:.2f} rad"
    if (
        abs(placed[0][0] - table.center[0]) > table.size[0] / 2 - cylinder.radius
        or abs(placed[0][1] - table.center[1]) > table.size[1] / 2 - cylinder.radius
    ):
        return f"`{obj}` let go off the table"
    del held[obj]
    poses[obj] = placed
    return None
