"""Motion planning: OMPL planners behind one interface, and straight-line segment checks."""
