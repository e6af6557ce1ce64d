# rearrangement_12: converted from caelan/pybullet-planning, problems/json/rearrangement_12.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: rearrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/rearrangement_12.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 52cdd337c29ef6457243bad6482aae9cb379b8734a1600d6fcb19f6a99d7b099
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.48, 0.96], height: 0.7}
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
      - [0.24, 0.48, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block1-5: {box: [0.06, 0.02, 0.04], at: [-0.18154, 0.09021, 1.75444], surface: table}
  block0-3: {box: [0.06, 0.02, 0.04], at: [-0.10997, -0.28326, -0.26238], surface: table}
  block0-0: {box: [0.06, 0.02, 0.04], at: [0.13731, 0.15741, 1.66405], surface: table}
  block1-0: {box: [0.06, 0.02, 0.04], at: [0.18065, -0.22291, 2.38461], surface: table}
  block0-4: {box: [0.06, 0.02, 0.04], at: [0.13037, 0.37233, 1.15418], surface: table}
  block0-2: {box: [0.06, 0.02, 0.04], at: [-0.05276, -0.35443, -0.47909], surface: table}
  block1-3: {box: [0.06, 0.02, 0.04], at: [0.03221, 0.29155, 0.88374], surface: table}
  block0-1: {box: [0.06, 0.02, 0.04], at: [-0.0692, 0.00661, 1.10884], surface: table}
  block1-4: {box: [0.06, 0.02, 0.04], at: [-0.15037, 0.41179, -1.15927], surface: table}
  block1-2: {box: [0.06, 0.02, 0.04], at: [-0.08245, -0.2077, 0.60808], surface: table}
  block0-5: {box: [0.06, 0.02, 0.04], at: [-0.03467, 0.13887, -1.36045], surface: table}
  block1-1: {box: [0.06, 0.02, 0.04], at: [0.15882, -0.02542, 1.20198], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.12, -0.4, 0.0]
    block0-1: [-0.12, -0.24, 0.0]
    block0-2: [-0.12, -0.08, 0.0]
    block0-3: [-0.12, 0.08, 0.0]
    block0-4: [-0.12, 0.24, 0.0]
    block0-5: [-0.12, 0.4, 0.0]
    block1-0: [0.12, -0.4, 0.0]
    block1-1: [0.12, -0.24, 0.0]
    block1-2: [0.12, -0.08, 0.0]
    block1-3: [0.12, 0.08, 0.0]
    block1-4: [0.12, 0.24, 0.0]
    block1-5: [0.12, 0.4, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
