"""PDDL features that a domain needs and a task planner supports (checked before anything runs)."""

from __future__ import annotations

from enum import Enum


class Feature(str, Enum):
    TYPING = "typing"
    NEGATIVE_PRECONDITIONS = "negative preconditions"
    QUANTIFIED_PRECONDITIONS = "quantified preconditions"
    CONDITIONAL_EFFECTS = "conditional effects"
    UNIVERSAL_EFFECTS = "universal effects"
    ACTION_COSTS = "action costs"
    DERIVED_PREDICATES = "derived predicates"


def describe(features: set[Feature] | frozenset[Feature]) -> str:
    return ", ".join(sorted(f.value for f in features))
