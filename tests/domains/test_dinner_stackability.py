"""The dinner layout's stackability module and its relative-position facts."""

from __future__ import annotations

import math

from tampbench.domains.dinner_layout.geometry_facts import side_of
from tampbench.domains.dinner_layout.spec import Piece
from tampbench.domains.dinner_layout.stack_height import BOWL_FLOOR
from tampbench.domains.dinner_layout.stackability import (
    FINGER_REACH,
    can_stack,
    refusal_reason,
    refused_stackings,
    sinks,
)


def piece(name: str, kind: str, diameter: float, height: float) -> Piece:
    return Piece(name, kind, diameter, height, 0.0, 0.0, (0.0, 0.0), 0)


CUP = piece("qzx", "cup", 0.07, 0.09)
BOWL = piece("kwd", "bowl", 0.14, 0.06)


def test_a_cup_goes_in_a_bowl_but_a_bowl_does_not_go_on_a_cup() -> None:
    assert can_stack(CUP, BOWL) and can_stack(BOWL, BOWL)
    assert not can_stack(BOWL, CUP)
    assert refusal_reason(BOWL, CUP) == "cannot stand on" and refusal_reason(CUP, BOWL) is None


def test_left_and_right_are_the_robots_own() -> None:
    assert side_of((0.0, 0.0, 0.0), (1.0, 0.3)) == "left"
    assert side_of((0.0, 0.0, 0.0), (1.0, -0.3)) == "right"
    # facing -y, a point at +x is on the robot's left
    assert side_of((0.0, 0.0, -math.pi / 2), (0.5, -1.0)) == "left"


def test_a_refusal_answers_for_every_pair_the_module_refuses() -> None:
    small_cup = piece("abc", "cup", 0.056, 0.09)
    other_bowl = piece("xyz", "bowl", 0.12, 0.05)
    short_cup = piece("low", "cup", 0.06, 0.05 - BOWL_FLOOR + FINGER_REACH - 0.002)
    facts = refused_stackings([CUP, BOWL, small_cup, other_bowl, short_cup])
    # whatever is wider than a piece (beyond the tolerance) cannot stand on it
    by_diameter = [
        ("unstackable", "kwd", "qzx"),
        ("unstackable", "kwd", "abc"),
        ("unstackable", "kwd", "xyz"),  # the wider bowl on the narrower one
        ("unstackable", "xyz", "qzx"),
        ("unstackable", "xyz", "abc"),
        ("unstackable", "qzx", "abc"),  # 7 cm on 5.6 cm
        ("unstackable", "kwd", "low"),
        ("unstackable", "xyz", "low"),
        ("unstackable", "qzx", "low"),  # 7 cm on 6 cm
    ]
    # too little would stand out of a bowl for the fingers: the short cup in either bowl, and the
    # narrower bowl, which nests in the wider one
    by_depth = [("unstackable", "low", "xyz"), ("unstackable", "low", "kwd"), ("unstackable", "xyz", "kwd")]
    assert sorted(facts) == sorted(by_diameter + by_depth)


def test_sinking_into_a_bowl_is_a_property_of_the_pair() -> None:
    bowl = piece("b", "bowl", 0.12, 0.06)
    short_cup = piece("s", "cup", 0.06, 0.06 - BOWL_FLOOR + FINGER_REACH - 0.001)  # stands out too little
    tall_cup = piece("t", "cup", 0.06, 0.09)
    assert sinks(short_cup, bowl) and not sinks(tall_cup, bowl)
    assert not sinks(bowl, bowl) and not sinks(short_cup, tall_cup)  # no nesting, no sinking
    assert refusal_reason(short_cup, bowl) == "would sink below the fingers' reach into"
