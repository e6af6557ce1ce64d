# dantam: converted from caelan/pybullet-planning, problems/json/dantam.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: dantam  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/dantam.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 12879e929fb080f168273465e83ad75e383f348a451b0c43d9e5e1dc74a34a83
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.42, 0.42], height: 0.7}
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
      - [0.21, 0.21, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block0-0: {box: [0.035, 0.035, 0.05], at: [0.0, 0.14, 0.0], surface: table}
  block0-1: {box: [0.035, 0.035, 0.05], at: [0.0, -0.14, 0.0], surface: table}
  block0-2: {box: [0.035, 0.035, 0.05], at: [-0.14, 0.0, 0.0], surface: table}
  block1-0: {box: [0.035, 0.035, 0.05], at: [-0.14, -0.14, 0.0], surface: table}
  block1-1: {box: [0.035, 0.035, 0.05], at: [-0.14, 0.14, 0.0], surface: table}
  block1-2: {box: [0.035, 0.035, 0.05], at: [0.14, 0.14, 0.0], surface: table}
  block2-0: {box: [0.035, 0.035, 0.05], at: [0.14, -0.14, 0.0], surface: table}
  block2-1: {box: [0.035, 0.035, 0.05], at: [0.0, 0.0, 0.0], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.14, -0.14, 0.0]
    block0-1: [-0.14, 0.0, 0.0]
    block0-2: [-0.14, 0.14, 0.0]
    block1-0: [0.0, -0.14, 0.0]
    block1-1: [0.0, 0.0, 0.0]
    block1-2: [0.0, 0.14, 0.0]
    block2-0: [0.14, -0.14, 0.0]
    block2-1: [0.14, 0.0, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
