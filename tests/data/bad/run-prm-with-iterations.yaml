# expect: limits -> motion_planner_iterations
problem: ../blocked_table.yaml
motion_planner: ompl-prm
limits: {motion_planner_iterations: 100}
