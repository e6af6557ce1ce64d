# A small sweep: two table sizes x two task planners x three seeds (12 runs, a few minutes on 2 cores).
#   tampbench sweep configs/sweep-small.yaml && tampbench report results/sweep-small
sweep: sweep-small
problems:
  - file: ../problems/cluttered_table.yaml
    overrides: {target: center}
    parameters:
      objects.count: [5, 10]
task_planners: [fd-lama-first, lapkt-bfws]
motion_planners: [ompl-rrtconnect]
instance_seeds: [0, 1, 2]
planner_seeds: [0]
limits: {time_s: 30, task_planner_time_s: 10}
