# expect: planner_seeds: give `planner_seed` (one) or `planner_seeds` (a list), not both
problem: ../blocked_table.yaml
planner_seed: 1
planner_seeds: [0, 1]
