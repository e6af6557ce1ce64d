"""The base's way out of a tight place (`manipulation/base_way_out.py`), on a corridor drawn as a
validity function: the base's centre fits it only with its yaw held near 0."""

from __future__ import annotations

import math

from tampbench.manipulation.base_way_out import TURN, is_tight, way_out
from tampbench.motion.query import SpaceKind, first_invalid

LOWER, UPPER = (-3.0, -3.0, -math.pi), (3.0, 3.0, math.pi)


def corridor(state: tuple[float, ...]) -> bool:
    """A corridor along y (|x| <= 1 cm, y from -0.5 to 1.1, yaw within 0.02 rad of 0) that turns
    into a passage along x at y 1.0-1.1 (x up to 0.6), which opens on a room at x >= 0.5."""
    x, y, yaw = state
    held = abs(yaw) <= 0.02
    in_corridor = abs(x) <= 0.01 and -0.5 <= y <= 1.1 and held
    in_passage = 1.0 <= y <= 1.1 and -0.01 <= x <= 0.6 and held
    in_room = x >= 0.5 and 0.9 <= y <= 2.0
    return in_corridor or in_passage or in_room


def test_a_pose_in_the_corridor_is_tight_and_one_in_the_room_is_not() -> None:
    assert is_tight((0.0, 0.0, 0.0), corridor)
    assert not is_tight((1.0, 1.5, 0.0), corridor)
    assert corridor((1.0, 1.5, TURN)) and corridor((1.0, 1.5, -TURN))


def test_the_way_out_drives_along_the_corridor_then_sideways_with_the_yaw_held() -> None:
    drive = way_out((0.0, 0.0, 0.0), corridor, 0.005, LOWER, UPPER)
    assert drive is not None
    assert drive[0] == (0.0, 0.0, 0.0)
    assert len(drive) == 3  # one corner: up the corridor, then along the passage
    assert all(state[2] == 0.0 for state in drive)
    assert first_invalid(SpaceKind.SE2, drive, corridor, 0.005) is None
    assert not is_tight(drive[-1], corridor)
    assert math.isclose(drive[-1][0], 0.5) and 1.0 <= drive[-1][1] <= 1.1


def test_the_way_out_turns_with_the_pose_yaw() -> None:
    """The same corridor turned by 90 degrees (and the base with it): the same drive, turned."""

    def turned(state: tuple[float, ...]) -> bool:
        x, y, yaw = state
        return corridor((y, -x, yaw - math.pi / 2))

    drive = way_out((0.0, 0.0, math.pi / 2), turned, 0.005, LOWER, UPPER)
    assert drive is not None and len(drive) == 3
    assert math.isclose(drive[-1][1], 0.5, abs_tol=1e-9) and -1.1 <= drive[-1][0] <= -1.0


def test_no_way_out_of_a_closed_corridor_or_past_the_bounds() -> None:
    def closed(state: tuple[float, ...]) -> bool:
        return corridor(state) and state[0] < 0.4

    assert way_out((0.0, 0.0, 0.0), closed, 0.005, LOWER, UPPER) is None
    assert way_out((0.0, 0.0, 0.0), corridor, 0.005, LOWER, (0.45, 3.0, math.pi)) is None
