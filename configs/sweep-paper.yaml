# Paper-sized: the cluttered table with 5 to 40 objects, three task planners, two motion planners,
# ten seeds each (240 runs; hours on 2 cores: use --executor dask on a cluster).
sweep: sweep-paper
problems:
  - file: ../problems/cluttered_table.yaml
    overrides: {target: center}
    parameters:
      objects.count: [5, 10, 20, 40]
task_planners: [fd-lama-first, fd-ff-ehc, lapkt-bfws]
motion_planners: [ompl-rrtconnect, ompl-bitstar]
instance_seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
planner_seeds: [0]
limits: {time_s: 60, task_planner_time_s: 20}
