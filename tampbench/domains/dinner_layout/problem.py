"""The dinner layout's task-planning problem of an instance: the task model (`model`) with the
geometric facts of where each piece and its setting lie."""

from __future__ import annotations

from tampbench.domains.dinner_layout import model, spec
from tampbench.domains.dinner_layout.geometry_facts import side_of
from tampbench.domains.dinner_layout.stack_height import height_facts, most_on_tray
from tampbench.domains.dinner_layout.tray_load import count_loads
from tampbench.taskplan.pddl import Problem

FAR_REACH = 0.70  # a hand reaches across to a point within this distance of its shoulder (spec.reach)


def initial_problem(instance: spec.DinnerInstance) -> Problem:
    """The task model with its geometric facts: OnLeft / OnRight of each piece and of its setting
    from the room's nominal stance, no reaching across where the other hand cannot get, and how
    high each piece stands on the tray and over each other piece (`stack_height`); where the tray
    cannot carry every piece at once, its load counted (`tray_load`)."""
    sides: dict[str, str] = {}
    setting_sides: dict[str, str] = {}
    out_of_reach: list[tuple[str, str, str]] = []
    for piece in instance.pieces:
        start, dining = instance.stance(model.KITCHEN), instance.stance(model.DINING)
        sides[piece.name] = side_of(start, (piece.x, piece.y))
        setting_sides[piece.name] = side_of(dining, piece.setting)
        for fact, side, point in (
            ("far", sides[piece.name], (piece.x - start[0], piece.y - start[1])),
            (
                "setting-far",
                setting_sides[piece.name],
                (piece.setting[0] - dining[0], piece.setting[1] - dining[1]),
            ),
        ):
            other = "right" if side == "left" else "left"
            if spec.reach(point, other) > FAR_REACH:
                out_of_reach.append((fact, piece.name, other))
    problem = model.initial_problem(
        f"{instance.problem}-{instance.seed}",
        instance.object_names,
        sides,
        setting_sides,
        instance.tray.slots,
        heights=height_facts(instance.pieces),
        move_cost=instance.move_cost,
        out_of_reach=out_of_reach,
    )
    capacity = most_on_tray(instance.pieces, instance.tray.slots)  # every stacking allowed
    return count_loads(problem, capacity) if capacity < len(instance.pieces) else problem
