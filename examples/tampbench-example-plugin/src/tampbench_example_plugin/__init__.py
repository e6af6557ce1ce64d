"""An example tampbench plugin: a task planner wrapper and a tiny domain, found by entry points."""
