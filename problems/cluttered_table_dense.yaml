# The cluttered table at the paper's density (Srivastava et al. 2014, Fig. 4, middle): 40 cylinders
# almost as wide as the gripper opens, their centres at least 10 cm apart on a 0.95 x 1.2 m table,
# side grasps only, no free space, and the target the object nearest the table's centre, so that
# several others stand in the way of every grasp of it.
#   tampbench render problems/cluttered_table_dense.yaml --seed 0 --out pictures/
# The same density on a larger table, beyond the paper: problems/cluttered_table_dense60.yaml.
domain: cluttered-table-v0
name: cluttered-table-dense
table:
  center: [1.1, 0.0]      # x, y of the table's centre (m); the robot starts at the origin
  size: [0.95, 1.2]       # extent along x and y (m)
  height: 0.64            # height of the top surface (m)
objects:
  count: 40
  radius: [0.03, 0.034]   # near the gripper's limit (8 cm opening, 1 cm to spare)
  height: [0.12, 0.16]
  min_spacing: 0.10       # centre to centre (m)
  edge_margin: 0.04
target: center            # the object nearest the table's centre
grasps: side
robot_start: [0.15, 0.0, 0.0]
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
