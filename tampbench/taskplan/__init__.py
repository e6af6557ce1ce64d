"""Task planning: PDDL models, off-the-shelf planners behind one interface, plan parsing."""
