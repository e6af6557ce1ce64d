"""The dinner layout's stackability and relative-position modules."""

from __future__ import annotations

import math

from tampbench.domains.dinner_layout.geometry_facts import (
    Tableware,
    can_stack,
    refused_stackings,
    side_of,
    stacking_failure,
)

CUP = Tableware("qzx", "cup", 0.07, 0.09)
BOWL = Tableware("kwd", "bowl", 0.14, 0.06)


def test_a_cup_goes_in_a_bowl_but_a_bowl_does_not_go_on_a_cup() -> None:
    assert can_stack(CUP, BOWL) and can_stack(BOWL, BOWL)
    assert not can_stack(BOWL, CUP)
    assert stacking_failure(BOWL, CUP) == (("unstackable", "kwd", "qzx"),)
    assert stacking_failure(CUP, BOWL) == ()


def test_left_and_right_are_the_robots_own() -> None:
    assert side_of((0.0, 0.0, 0.0), (1.0, 0.3)) == "left"
    assert side_of((0.0, 0.0, 0.0), (1.0, -0.3)) == "right"
    # facing -y, a point at +x is on the robot's left
    assert side_of((0.0, 0.0, -math.pi / 2), (0.5, -1.0)) == "left"


def test_a_refusal_answers_for_both_pieces() -> None:
    small_cup = Tableware("abc", "cup", 0.056, 0.09)
    other_bowl = Tableware("xyz", "bowl", 0.12, 0.05)
    facts = refused_stackings([CUP, BOWL, small_cup, other_bowl], "kwd", "qzx")
    # everything wider than the cup cannot stand on it; the bowl cannot stand on the narrower cup either
    assert set(facts) == {
        ("unstackable", "kwd", "qzx"),
        ("unstackable", "xyz", "qzx"),
        ("unstackable", "kwd", "abc"),
        ("unstackable", "kwd", "xyz"),  # the wider bowl on the narrower one
    }
