# The dense cluttered table as a family (issue 24): the paper's density (40 cylinders near the
# gripper's limit, centres >= 10 cm apart, 0.95 x 1.2 m, side grasps, no free space) on the tables
# users bring. Axes: table height 0.64 / 0.80 m, cylinder height 0.12-0.16 / 0.20 m, table centre
# near (x 1.1) / far (x 1.375) from the robot's start, radius 0.030-0.034 / 0.025-0.030 m, and the
# target at the centre, at random, or deepest (farthest from every edge). Every value of every axis
# appears with the hard values of the others (0.80 m, 0.20 m, far). Each member is named.
#   tampbench sweep configs/sweep-dense-family.yaml --workers 2
#   python benchmarks/clutter_families.py            # one row per member, the worst named
sweep: dense-family
problems:
  - file: ../problems/cluttered_table_dense.yaml   # the tuned spec itself
    overrides: {name: dense-base}
  - file: ../problems/cluttered_table_dense.yaml
    overrides: {name: dense-high, table: {height: 0.80}}
  - file: ../problems/cluttered_table_dense.yaml
    overrides: {name: dense-tall, objects: {height: [0.20, 0.20]}}
  - file: ../problems/cluttered_table_dense.yaml
    overrides: {name: dense-far, table: {center: [1.375, 0.0]}}
  - file: ../problems/cluttered_table_dense.yaml
    overrides: {name: dense-high-tall-far, table: {height: 0.80, center: [1.375, 0.0]}, objects: {height: [0.20, 0.20]}}
  - file: ../problems/cluttered_table_dense.yaml
    overrides: {name: dense-high-tall-far-thin, table: {height: 0.80, center: [1.375, 0.0]}, objects: {height: [0.20, 0.20], radius: [0.025, 0.030]}}
  - file: ../problems/cluttered_table_dense.yaml
    overrides: {name: dense-high-tall-far-random, target: random, table: {height: 0.80, center: [1.375, 0.0]}, objects: {height: [0.20, 0.20]}}
  - file: ../problems/cluttered_table_dense.yaml
    overrides: {name: dense-high-tall-far-deepest, target: deepest, table: {height: 0.80, center: [1.375, 0.0]}, objects: {height: [0.20, 0.20]}}
task_planners: [fd-lama-first]
motion_planners: [ompl-rrtconnect]
instance_seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
planner_seeds: [0]
limits: {time_s: 60, task_planner_time_s: 10}
