# The cluttered table of Srivastava et al. (2014), section V.B: pick a target object from a table
# crowded with cylinders, side grasps only, no designated free space (put-down poses are sampled on
# the same table). An instance is a pure function of this spec and a seed.
domain: cluttered-table-v0
name: cluttered-table
table:
  center: [1.05, 0.0]     # x, y of the table's centre (m); the robot starts at the origin
  size: [0.8, 1.2]        # extent along x and y (m)
  height: 0.64            # height of the top surface (m)
objects:
  count: 10               # a number, or [min, max] drawn per seed
  radius: [0.02, 0.026]   # cylinder radius range (m); the gripper opens to 8 cm
  height: [0.12, 0.16]    # cylinder height range (m)
  min_spacing: 0.09       # minimum centre-to-centre distance (m)
  edge_margin: 0.05       # keep objects this far from the table's edge (m)
target: random            # random | center (nearest the table centre) | farthest (from the robot)
grasps: side              # the paper restricts this domain to side grasps
robot_start: [0.15, 0.0, 0.0]  # base x, y, yaw
seeds: [0, 1, 2, 3, 4]
