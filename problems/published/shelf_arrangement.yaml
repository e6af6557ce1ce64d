# shelf_arrangement: converted from caelan/pybullet-planning, problems/json/shelf_arrangement.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: shelf_arrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/shelf_arrangement.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 92478446f23038a000c6abdca2b80b650bfd5cc50fb210e362e736a2805c962c
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [1.75, 0.0], size: [0.44, 0.88], height: 0.7}
regions: {}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  floorwalls:
    boxes:
      - [2.5, 0.01, 0.2, 0.0, -2.5, 0.2, 0.0]
      - [2.5, 0.01, 0.2, 0.0, 2.5, 0.2, 0.0]
      - [0.01, 2.5, 0.2, 2.5, 0.0, 0.2, 0.0]
      - [0.01, 2.5, 0.2, -2.5, 0.0, 0.2, 0.0]
  table:
    boxes:
      - [0.22, 0.44, 0.35, 1.75, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block1-0: {box: [0.035, 0.035, 0.1], at: [1.60285, -0.04156, -1.56084], surface: table}
  block1-3: {box: [0.035, 0.035, 0.1], at: [1.59284, -0.17287, -0.09666], surface: table}
  block0-0: {box: [0.035, 0.035, 0.1], at: [1.86943, 0.0715, -1.03803], surface: table}
  block1-1: {box: [0.035, 0.035, 0.1], at: [1.85281, 0.38079, 2.79828], surface: table}
  block0-2: {box: [0.035, 0.035, 0.1], at: [1.60464, -0.29964, 0.1741], surface: table}
  block0-1: {box: [0.035, 0.035, 0.1], at: [1.77902, -0.15582, 1.16543], surface: table}
  block1-2: {box: [0.035, 0.035, 0.1], at: [1.79567, 0.27378, 2.8256], surface: table}
  block0-3: {box: [0.035, 0.035, 0.1], at: [1.68765, -0.24643, 0.15647], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [1.64, -0.33, 0.0]
    block0-1: [1.64, -0.11, 0.0]
    block0-2: [1.64, 0.11, 0.0]
    block0-3: [1.64, 0.33, 0.0]
    block1-0: [1.86, -0.33, 0.0]
    block1-1: [1.86, -0.11, 0.0]
    block1-2: [1.86, 0.11, 0.0]
    block1-3: [1.86, 0.33, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
