"""The tray's stack heights in the dinner layout's task model: rounded up, so that every stack the
model allows stands within the tray's limit in the geometry."""

from __future__ import annotations

import itertools

from tampbench.config.problem import load_problem
from tampbench.domains.dinner_layout.spec import BOWL, CUP, Piece
from tampbench.domains.dinner_layout.stack_height import (
    HEIGHT_STEP,
    LIMIT_STEPS,
    MAX_STACK_HEIGHT,
    base_top,
    height_facts,
    height_name,
    most_on_tray,
    rise,
    steps_up,
)
from tests.paths import ROOT

PROBLEM = ROOT / "problems" / "dinner_layout.yaml"


def piece(name: str, kind: str, diameter: float, height: float) -> Piece:
    return Piece(name, kind, diameter, height, 0.0, 0.0, (0.0, 0.0), 0)


def test_lengths_are_rounded_up_but_not_past_a_whole_step() -> None:
    whole = 16 * HEIGHT_STEP
    assert steps_up(whole) == 16 and steps_up(whole + 1e-4) == 17 and steps_up(0.0) == 0
    for length in (0.0123, 0.05, 0.0899999, 0.25):
        assert length - 1e-12 <= steps_up(length) * HEIGHT_STEP < length + HEIGHT_STEP


def test_a_cup_nested_in_a_bowl_rises_less_than_on_a_cup() -> None:
    cup, other, bowl = (
        piece("c", CUP, 0.06, 0.085),
        piece("d", CUP, 0.06, 0.08),
        piece("b", BOWL, 0.12, 0.055),
    )
    assert rise(cup, bowl) < rise(cup, other) and rise(cup, other) > cup.height
    facts = height_facts([cup, other, bowl])
    assert ("base-top", "c", height_name(steps_up(base_top(cup)))) in facts and base_top(cup) > 0.085
    floor, up = steps_up(base_top(bowl)), steps_up(rise(cup, bowl))
    assert ("rise", "c", "b", height_name(floor), height_name(floor + up)) in facts  # the bowl on the tray
    # only from heights the bowl's top reaches in a stack of distinct pieces: not from 1 step
    assert not any(f[:4] == ("rise", "c", "b", height_name(1)) for f in facts)
    tops = {int(f[4][1:]) for f in facts if f[0] == "rise"}
    assert max(tops) <= LIMIT_STEPS


def test_every_stack_the_model_allows_fits_the_tray_in_the_geometry() -> None:
    problem = load_problem(PROBLEM, {"pairs": 4})
    for seed in range(5):
        pieces = problem.domain.generate(problem.spec, seed).pieces
        facts = height_facts(pieces)
        for depth in range(1, 5):
            for chain in itertools.permutations(pieces, depth):
                nominal = steps_up(base_top(chain[0])) + sum(
                    steps_up(rise(top, bottom)) for bottom, top in itertools.pairwise(chain)
                )
                true = base_top(chain[0]) + sum(
                    rise(top, bottom) for bottom, top in itertools.pairwise(chain)
                )
                if nominal <= LIMIT_STEPS:
                    assert true <= MAX_STACK_HEIGHT + 1e-9, (seed, [p.name for p in chain])
                    top = chain[-1].name
                    assert depth == 1 or any(
                        f[0] == "rise" and f[1] == top and f[4] == height_name(nominal) for f in facts
                    )


def test_the_tray_carries_what_fits_in_its_stacks() -> None:
    # 9 cm cups: two stand on each other (18.4 cm), a third would not fit under 25 cm
    cups = [piece(f"c{i}", CUP, 0.06, 0.09) for i in range(5)]
    assert [most_on_tray(cups, slots, lambda top, bottom: True) for slots in (1, 2, 3)] == [2, 4, 5]
    assert most_on_tray(cups, 2, lambda top, bottom: False) == 2  # nothing on anything: the floor only


def test_five_pairs_need_a_second_trip_with_the_problem_file_tray() -> None:
    from tampbench.domains.dinner_layout.stackability import refusal_reason

    for pairs, fits in ((4, True), (5, False)):
        problem = load_problem(PROBLEM, {"pairs": pairs})
        instance = problem.domain.generate(problem.spec, 0)
        most = most_on_tray(instance.pieces, instance.tray.slots, lambda t, b: refusal_reason(t, b) is None)
        assert (most == 2 * pairs) is fits, (pairs, most)
