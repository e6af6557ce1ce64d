# real_regrasp: converted from caelan/pybullet-planning, problems/json/real_regrasp.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - names lowercased (and other characters made `_`) for PDDL
domain: tabletop-v0
name: real_regrasp  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/real_regrasp.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 2b70c6eff4e4fb30dcc2aae6f43515e8e6d8016ceb0040e2a29313dfc312fc15
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "names lowercased (and other characters made `_`) for PDDL"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  bottom_table: {center: [0.0, -1.5], size: [0.5, 0.5], height: 0.75}
  left_table: {center: [-1.6875, 0.0], size: [0.125, 0.5], height: 0.75}
  right_table: {center: [1.625, 0.0], size: [0.25, 0.375], height: 0.75}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  goal: {surface: left_table, box: [-1.75, -1.625, -0.25, 0.25]}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  wall0:
    boxes:
      - [1.9375, 0.0625, 0.1, 0.0, -1.875, 0.1, 0.0]
  wall1:
    boxes:
      - [1.9375, 0.0625, 0.1, 0.0, 1.875, 0.1, 0.0]
  wall2:
    boxes:
      - [0.0625, 1.9375, 0.1, -1.875, 0.0, 0.1, 0.0]
  wall3:
    boxes:
      - [0.0625, 1.9375, 0.1, 1.875, 0.0, 0.1, 0.0]
  bottom_table:
    boxes:
      - [0.25, 0.25, 0.375, 0.0, -1.5, 0.375, 0.0]
  left_table:
    boxes:
      - [0.0625, 0.25, 0.375, -1.6875, 0.0, 0.375, 0.0]
  right_table:
    boxes:
      - [0.125, 0.1875, 0.375, 1.625, 0.0, 0.375, 0.0]
  obst4:
    boxes:
      - [0.025, 0.025, 0.125, -1.6875, 0.1875, 0.875, 0.0]
  obst3:
    boxes:
      - [0.025, 0.025, 0.125, -1.6875, -0.1875, 0.875, 0.0]
  obst2:
    boxes:
      - [0.1, 0.025, 0.125, 1.625, 0.125, 0.875, 0.0]
  obst1:
    boxes:
      - [0.1, 0.025, 0.125, 1.625, -0.125, 0.875, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  objtarget: {box: [0.1, 0.025, 0.05], at: [1.625, 0.0, 0.0], surface: right_table}
goal:
  regions:
    objtarget: goal
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
