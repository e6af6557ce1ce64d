experiment: blocked
problem: blocked_table.yaml
instance_seeds: [0]
task_planner: fd-lama-first
motion_planner: ompl-rrtconnect
limits: {time_s: 60, task_planner_time_s: 10, motion_planner_time_s: 1.0}
