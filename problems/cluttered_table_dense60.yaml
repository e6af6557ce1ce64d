# Beyond the paper: the density of problems/cluttered_table_dense.yaml (cylinders near the gripper's
# limit, centres at least 10 cm apart) with 60 cylinders on a larger table, target at the centre.
domain: cluttered-table-v0
name: cluttered-table-dense60
table:
  center: [1.2, 0.0]
  size: [1.15, 1.45]
  height: 0.64
objects:
  count: 60
  radius: [0.03, 0.034]
  height: [0.12, 0.16]
  min_spacing: 0.10
  edge_margin: 0.04
target: center
grasps: side
robot_start: [0.15, 0.0, 0.0]
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
