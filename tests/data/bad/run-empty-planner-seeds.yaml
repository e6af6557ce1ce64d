# expect: planner_seeds: expected a non-empty list of non-negative integers
problem: ../blocked_table.yaml
planner_seeds: []
