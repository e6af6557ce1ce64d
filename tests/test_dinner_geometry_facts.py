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


def test_a_refusal_answers_for_every_pair_refused_by_diameter() -> None:
    small_cup = Tableware("abc", "cup", 0.056, 0.09)
    other_bowl = Tableware("xyz", "bowl", 0.12, 0.05)
    facts = refused_stackings([CUP, BOWL, small_cup, other_bowl])
    # whatever is wider than a piece (beyond the tolerance) cannot stand on it
    assert sorted(facts) == sorted(
        [
            ("unstackable", "kwd", "qzx"),
            ("unstackable", "kwd", "abc"),
            ("unstackable", "kwd", "xyz"),  # the wider bowl on the narrower one
            ("unstackable", "xyz", "qzx"),
            ("unstackable", "xyz", "abc"),
            ("unstackable", "qzx", "abc"),  # 7 cm on 5.6 cm
        ]
    )


def test_sinking_into_a_bowl_is_a_property_of_the_pair() -> None:
    from tampbench.domains.dinner_layout.refiner import FINGER_REACH, sinks
    from tampbench.domains.dinner_layout.scene import BOWL_FLOOR
    from tampbench.domains.dinner_layout.spec import Piece

    def piece(name: str, kind: str, diameter: float, height: float) -> Piece:
        return Piece(name, kind, diameter, height, 0.0, 0.0, (0.0, 0.0), 0)

    bowl = piece("b", "bowl", 0.12, 0.06)
    short_cup = piece("s", "cup", 0.06, 0.06 - BOWL_FLOOR + FINGER_REACH - 0.001)  # stands out too little
    tall_cup = piece("t", "cup", 0.06, 0.09)
    assert sinks(short_cup, bowl) and not sinks(tall_cup, bowl)
    assert not sinks(bowl, bowl) and not sinks(short_cup, tall_cup)  # no nesting, no sinking
