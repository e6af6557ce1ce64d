# rearrangement_16: converted from caelan/pybullet-planning, problems/json/rearrangement_16.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: rearrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/rearrangement_16.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 25fc66b963161b2c6e4c51909408985673201cc9d2939d21d7d4cb1b8dcd8913
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.48, 1.28], height: 0.7}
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
      - [0.24, 0.64, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block0-0: {box: [0.06, 0.02, 0.04], at: [-0.11923, -0.10951, -0.87395], surface: table}
  block1-6: {box: [0.06, 0.02, 0.04], at: [-0.04818, 0.52108, 0.5635], surface: table}
  block1-0: {box: [0.06, 0.02, 0.04], at: [-0.0869, -0.38311, -3.1078], surface: table}
  block1-7: {box: [0.06, 0.02, 0.04], at: [0.18146, 0.35361, -2.12637], surface: table}
  block1-3: {box: [0.06, 0.02, 0.04], at: [-0.04859, 0.36929, 0.94764], surface: table}
  block0-5: {box: [0.06, 0.02, 0.04], at: [0.05672, -0.22032, -2.73751], surface: table}
  block0-4: {box: [0.06, 0.02, 0.04], at: [0.10704, -0.32119, -1.96774], surface: table}
  block0-1: {box: [0.06, 0.02, 0.04], at: [-0.16655, -0.48485, -2.79394], surface: table}
  block1-4: {box: [0.06, 0.02, 0.04], at: [-0.07606, 0.26783, -2.6647], surface: table}
  block0-6: {box: [0.06, 0.02, 0.04], at: [0.03686, 0.1823, 0.1619], surface: table}
  block1-5: {box: [0.06, 0.02, 0.04], at: [-0.11793, 0.01389, 1.91284], surface: table}
  block0-2: {box: [0.06, 0.02, 0.04], at: [0.07269, -0.12166, -2.94592], surface: table}
  block1-2: {box: [0.06, 0.02, 0.04], at: [-0.06736, -0.30917, 0.27964], surface: table}
  block0-3: {box: [0.06, 0.02, 0.04], at: [0.1743, -0.40127, 0.16379], surface: table}
  block1-1: {box: [0.06, 0.02, 0.04], at: [-0.0547, -0.50352, 0.73555], surface: table}
  block0-7: {box: [0.06, 0.02, 0.04], at: [-0.14044, -0.18697, -0.61469], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.12, -0.56, 0.0]
    block0-1: [-0.12, -0.4, 0.0]
    block0-2: [-0.12, -0.24, 0.0]
    block0-3: [-0.12, -0.08, 0.0]
    block0-4: [-0.12, 0.08, 0.0]
    block0-5: [-0.12, 0.24, 0.0]
    block0-6: [-0.12, 0.4, 0.0]
    block0-7: [-0.12, 0.56, 0.0]
    block1-0: [0.12, -0.56, 0.0]
    block1-1: [0.12, -0.4, 0.0]
    block1-2: [0.12, -0.24, 0.0]
    block1-3: [0.12, -0.08, 0.0]
    block1-4: [0.12, 0.08, 0.0]
    block1-5: [0.12, 0.24, 0.0]
    block1-6: [0.12, 0.4, 0.0]
    block1-7: [0.12, 0.56, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
