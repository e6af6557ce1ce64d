"""Independent validation of a dinner-layout solution, replayed in a fresh world at fine resolution.

On top of the shared replay (every state collision-free, segments continuous): a piece is taken only
with the fingers on it (a cup's axis, a bowl's rim) and only with nothing standing on it; it is let go
only upright and resting on something: a table, the tray's floor, or a piece it can stand on by the
stackability rule. The tray is taken only with both hands on its front rim, and the pieces standing
on it move with it (found by geometry, not from the refiner). The goal: every piece rests at its
place setting on the dining table and the symbolic plan reaches the goal.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from tampbench.domains.dinner_layout.scene import (
    TRAY,
    build_scene,
    pieces_on_tray,
    tray_handles,
    within_tray,
)
from tampbench.domains.dinner_layout.spec import BOWL, DinnerInstance, Piece
from tampbench.domains.dinner_layout.stack_height import BOWL_WALL, MAX_STACK_HEIGHT, stacked_base
from tampbench.domains.dinner_layout.stackability import can_stack
from tampbench.interface.trajectory import BOTH, Segment
from tampbench.manipulation.replay import ReplayError, ValidationReport
from tampbench.manipulation.replay import validate as validate_replay
from tampbench.manipulation.table import REST_GAP
from tampbench.taskplan.pddl import GroundAction
from tampbench.world.collision import Attachment
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import Pose, invert, multiply

FINGER_TOLERANCE = 0.015  # metres between the tool point and where the fingers must close
STACK_TOLERANCE = 1e-4  # m: how far a replayed piece's top may stand above the planned one
REST_TOLERANCE = 0.01
SETTING_TOLERANCE = 0.02
GRIP_SLIP = 0.01  # how far the right hand may move on the tray's rim while both carry it


def validate(
    instance: DinnerInstance, plan: Sequence[GroundAction], segments: Sequence[Segment]
) -> ValidationReport:
    from tampbench.domains.dinner_layout.problem import initial_problem

    watch = TrayWatch()

    def hooks(scene: Any) -> TrayWatch:
        watch.scene = scene
        return watch

    return validate_replay(
        instance,  # type: ignore[arg-type]
        plan,
        segments,
        problem_of=initial_problem,
        scene_of=build_scene,
        articulation_of=hooks,
        goal_check=lambda poses, held: goal_problem(instance, poses, held),
        take=watch.take,
        let_go=watch.let_go,
    )


def replay_hooks(scene: Any) -> dict[str, Any]:
    """The dinner layout's checks of taking and letting go, and of the carried tray, for `replay`."""
    watch = TrayWatch()
    watch.scene = scene
    return {"articulation": watch, "take": watch.take, "let_go": watch.let_go}


class TrayWatch:
    """Taking and letting go, and at every state of the replay: while the tray is carried, the right
    hand must stay where it took the rim (the tray follows the left hand)."""

    names: frozenset[str] = frozenset()  # grips nothing by name itself

    def __init__(self) -> None:
        self.scene: Any = None
        self.right_on_tray: Pose | None = None  # the right tool in the tray's frame, while carried
        self.left_to_tray: Pose | None = None

    def grip(self, name: str, arm: str, conf: RobotConf, taking: bool) -> str | None:
        return f"nothing is gripped by name here ({name})"

    def follow(self, conf: RobotConf, poses: dict[str, Pose]) -> None:
        if self.right_on_tray is None or self.left_to_tray is None:
            return
        robot = self.scene.robot
        robot.set_conf(conf)
        tray = multiply(robot.tool_pose("left"), self.left_to_tray)
        now = multiply(invert(tray), robot.tool_pose("right"))
        slip = math.dist(now[0], self.right_on_tray[0])
        if slip > GRIP_SLIP:
            raise ReplayError(f"the right hand slips {slip * 100:.1f} cm along the tray's rim")

    def take(
        self,
        scene: Any,
        instance: DinnerInstance,
        conf: RobotConf,
        part: str,
        obj: str,
        poses: dict[str, Pose],
        held: dict[str, Attachment],
    ) -> str | None:
        problem = take(scene, instance, conf, part, obj, poses, held)
        if problem is None and obj == TRAY:
            self.left_to_tray = held[TRAY].tool_to_object
            self.right_on_tray = multiply(invert(poses[TRAY]), scene.robot.tool_pose("right"))
        return problem

    def let_go(
        self,
        scene: Any,
        instance: DinnerInstance,
        conf: RobotConf,
        part: str,
        obj: str,
        poses: dict[str, Pose],
        held: dict[str, Attachment],
    ) -> str | None:
        problem = let_go(scene, instance, conf, part, obj, poses, held)
        if problem is None and obj == TRAY:
            self.right_on_tray = self.left_to_tray = None
        return problem


def goal_problem(instance: DinnerInstance, poses: dict[str, Pose], held: dict[str, Attachment]) -> str | None:
    if held:
        return f"still held at the end: {sorted(held)}"
    for piece in instance.pieces:
        (x, y, z), _ = poses[piece.name]
        off = math.hypot(x - piece.setting[0], y - piece.setting[1])
        if off > SETTING_TOLERANCE:
            return f"`{piece.name}` rests {off * 100:.1f} cm from its place setting"
        if abs(z - piece.height / 2 - instance.dining.height) > REST_GAP + REST_TOLERANCE:
            return f"`{piece.name}` is not standing on the dining table"
    return None


def _tilt(pose: Pose) -> float:
    x, y, _, _ = pose[1]
    return math.acos(max(-1.0, min(1.0, 1 - 2 * (x * x + y * y))))


def _standing_on(
    instance: DinnerInstance, poses: dict[str, Pose], held: dict[str, Attachment], piece: Piece
) -> list[str]:
    """Pieces resting on `piece` (their axis within its outline, their underside at its top or floor)."""
    (x, y, z), _ = poses[piece.name]
    found = []
    for other in instance.pieces:
        if other.name == piece.name or other.name in held:
            continue
        (ox, oy, oz), _ = poses[other.name]
        base = z - piece.height / 2 + stacked_base(other, piece)
        if (
            math.hypot(ox - x, oy - y) < piece.radius
            and abs(oz - other.height / 2 - base) < REST_GAP + REST_TOLERANCE
        ):
            found.append(other.name)
    return found


def take(
    scene: Any,
    instance: DinnerInstance,
    conf: RobotConf,
    part: str,
    obj: str,
    poses: dict[str, Pose],
    held: dict[str, Attachment],
) -> str | None:
    if part not in ("left", "right"):
        return f"the {part} cannot take `{obj}`"
    scene.robot.set_conf(conf)
    busy = {a.arm for a in held.values()} | {h for a in held.values() for h in (a.hands or ())}
    if obj in held or part in busy:
        return f"cannot take `{obj}`: it or the {part} gripper is already busy"
    if obj == TRAY:
        if busy:
            return "the tray needs both hands free"
        for arm, handle in zip(("left", "right"), tray_handles(instance.tray, poses[TRAY]), strict=True):
            gap = math.dist(scene.robot.tool_pose(arm)[0], handle[0])
            if gap > FINGER_TOLERANCE:
                return f"the {arm} hand is {gap * 100:.1f} cm from its place on the tray's rim"
        left = scene.robot.tool_pose("left")
        for name in (TRAY, *pieces_on_tray(instance, poses, held)):
            hands = ("left", "right") if name == TRAY else ()
            held[name] = Attachment("left", name, multiply(invert(left), poses[name]), hands=hands)
        return None
    piece = instance.piece(obj)
    tool = scene.robot.tool_pose(part)[0]
    (x, y, z), _ = poses[obj]
    off_axis = math.hypot(tool[0] - x, tool[1] - y)
    want = piece.radius - BOWL_WALL / 2 if piece.kind == BOWL else 0.0
    if abs(off_axis - want) > FINGER_TOLERANCE:
        where = "rim" if piece.kind == BOWL else "axis"
        return f"the {part} gripper's fingers are {abs(off_axis - want) * 100:.1f} cm from `{obj}`'s {where}"
    top = z + piece.height / 2
    if not top - 0.04 <= tool[2] <= top:
        return f"the {part} gripper's fingers are not on `{obj}`'s top"
    on_it = _standing_on(instance, poses, held, piece)
    if on_it:
        return f"`{obj}` is taken with {on_it} standing on it"
    held[obj] = Attachment(part, obj, multiply(invert(scene.robot.tool_pose(part)), poses[obj]))
    return None


def _tables_under(
    instance: DinnerInstance, x: float, y: float, half: tuple[float, float] = (0.0, 0.0)
) -> list[tuple[float, str]]:
    """The tables (height, name) whose top holds a footprint of half extents `half` centred at (x, y)."""
    return [
        (table.height, name)
        for name, table in (("the kitchen table", instance.kitchen), ("the dining table", instance.dining))
        if abs(x - table.center[0]) <= table.size[0] / 2 - half[0]
        and abs(y - table.center[1]) <= table.size[1] / 2 - half[1]
    ]


def _supports(
    instance: DinnerInstance,
    poses: dict[str, Pose],
    held: dict[str, Attachment],
    piece: Piece,
    x: float,
    y: float,
) -> list[tuple[float, str]]:
    """Heights a piece standing at (x, y) could rest on, with what each is."""
    found = _tables_under(instance, x, y)
    if TRAY not in held and within_tray(instance.tray, poses[TRAY], (x, y, poses[TRAY][0][2] + 0.01)):
        found.append((poses[TRAY][0][2] + instance.tray.floor, "the tray"))
    for other in instance.pieces:
        if other.name in (piece.name, *held):
            continue
        (ox, oy, oz), _ = poses[other.name]
        if math.hypot(ox - x, oy - y) < other.radius and can_stack(piece, other):
            found.append((oz - other.height / 2 + stacked_base(piece, other), f"`{other.name}`"))
    return found


def let_go(
    scene: Any,
    instance: DinnerInstance,
    conf: RobotConf,
    part: str,
    obj: str,
    poses: dict[str, Pose],
    held: dict[str, Attachment],
) -> str | None:
    attachment = held.get(obj)
    if attachment is None or (part != BOTH and attachment.arm != part):
        return f"the {part} gripper does not hold `{obj}`"
    scene.robot.set_conf(conf)
    carried = [a for a in held.values() if a.arm == attachment.arm] if obj == TRAY else [attachment]
    placed = {a.obj: multiply(scene.robot.tool_pose(a.arm), a.tool_to_object) for a in carried}
    if _tilt(placed[obj]) > 0.05:
        return f"`{obj}` let go tilted by {_tilt(placed[obj]):.2f} rad"
    (x, y, z), _ = placed[obj]
    if obj == TRAY:
        if part != BOTH:
            return "the tray is set down by both hands together"
        bottom = z
        supports = _tables_under(instance, x, y, (instance.tray.size[0] / 2, instance.tray.size[1] / 2))
    else:
        piece = instance.piece(obj)
        bottom = z - piece.height / 2
        supports = _supports(instance, poses, held, piece, x, y)
    if not any(-1e-4 <= bottom - height <= REST_GAP + REST_TOLERANCE for height, _ in supports):
        return (
            f"`{obj}` let go {'' if supports else 'over nothing, '}resting on none of "
            f"{[n for _, n in supports] or 'no support'}"
        )
    if obj != TRAY and TRAY not in held and within_tray(instance.tray, poses[TRAY], (x, y, z)):
        tall = z + instance.piece(obj).height / 2 - (poses[TRAY][0][2] + instance.tray.floor)
        if tall > MAX_STACK_HEIGHT + STACK_TOLERANCE:
            return f"`{obj}` tops a stack {tall:.3f} m tall on the tray (at most {MAX_STACK_HEIGHT} m)"
    for a in carried:
        del held[a.obj]
        poses[a.obj] = placed[a.obj]
    return None
