# move_several_4: converted from caelan/pybullet-planning, problems/json/move_several_4.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_4.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 43cc75136fa6360cd7f46b982120f5e51da6420f7083c160db84ffeae7d3de88
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.38013, 0.38013], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.38013, 0.38013], height: 0.7}
regions: {}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  floorwalls:
    boxes:
      - [2.5, 0.01, 0.2, 0.0, -2.5, 0.2, 0.0]
      - [2.5, 0.01, 0.2, 0.0, 2.5, 0.2, 0.0]
      - [0.01, 2.5, 0.2, 2.5, 0.0, 0.2, 0.0]
      - [0.01, 2.5, 0.2, -2.5, 0.0, 0.2, 0.0]
  table1:
    boxes:
      - [0.19007, 0.19007, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.19007, 0.19007, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.01024, -0.14172, -0.00206], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [0.07539, 0.10266, 0.70031], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [-0.10235, 0.11097, 1.38251], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [-0.12534, -0.10624, -2.44315], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
