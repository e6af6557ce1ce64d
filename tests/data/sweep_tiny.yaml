# Four quick runs: the open table (no obstruction) with two task planners and two planner seeds.
sweep: tiny
problems:
  - file: open_table.yaml
task_planners: [fd-lama-first, lapkt-bfws]
motion_planners: [ompl-rrtconnect]
instance_seeds: [0]
planner_seeds: [0, 1]
limits: {time_s: 30}
