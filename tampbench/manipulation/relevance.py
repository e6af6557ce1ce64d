"""The part of a pick-and-place problem that can matter to its goal: what the task planner is given.

An object matters if the goal names it, a gripper holds it, or it obstructs a grasp or a put-down
of an object that matters. No plan needs to touch any other: leaving out a plan's picks and
put-downs of such an object, and joining the moves around them (a move goes from any base pose to
any other), leaves a plan. So the problem without them (their pose references and every fact that
names them) has a plan exactly when the whole problem has one, and each of its plans is a plan of
the whole problem: the interface layer's algorithm is unchanged, its task planner reads a smaller
file. Fast Downward's translator grounds a move for every pair of base poses: 6,561 of them at 40
objects, 121 when five matter.
"""

from __future__ import annotations

from tampbench.manipulation.pose_references import reference_object
from tampbench.taskplan.pddl import Problem

OBSTRUCTIONS = ("obstructs", "pdobstructs")  # (blocker, reference of the object it blocks)


def relevant_objects(problem: Problem) -> frozenset[str]:
    """The goal's objects, the held ones, and those that obstruct them, transitively."""
    things = set(problem.objects_of("obj"))
    relevant = {arg for atom in problem.goal for arg in atom[1:] if arg in things}
    relevant |= {atom[1] for atom in problem.init if atom[0] == "in"}
    blockers: dict[str, set[str]] = {}
    for atom in problem.init:
        if atom[0] in OBSTRUCTIONS:
            blocked = reference_object(atom[2])
            if blocked is not None:
                blockers.setdefault(blocked, set()).add(atom[1])
    frontier = list(relevant)
    while frontier:
        for blocker in blockers.get(frontier.pop(), ()):
            if blocker not in relevant:
                relevant.add(blocker)
                frontier.append(blocker)
    return frozenset(relevant)


def relevant_part(problem: Problem) -> Problem:
    """`problem` without the objects that cannot matter, their references and facts (the base
    pose the robot stands at stays, whoever it was for)."""
    relevant = relevant_objects(problem)
    things = set(problem.objects_of("obj"))
    standing = {atom[1] for atom in problem.init if atom[0] == "robot-at"}

    def kept(name: str) -> bool:
        if name in things:
            return name in relevant
        subject = reference_object(name)
        return subject is None or subject in relevant or name in standing

    objects = {name: kind for name, kind in problem.objects.items() if kept(name)}
    init = frozenset(atom for atom in problem.init if all(arg in objects for arg in atom[1:]))
    return Problem(problem.name, problem.domain, objects, init, problem.goal, problem.extra)
