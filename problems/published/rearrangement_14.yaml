# rearrangement_14: converted from caelan/pybullet-planning, problems/json/rearrangement_14.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: rearrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/rearrangement_14.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 8a91559761f236950b102785bb74d33b7bb85681094361f0885ab019377d64a2
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.48, 1.12], height: 0.7}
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
      - [0.24, 0.56, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block1-6: {box: [0.06, 0.02, 0.04], at: [-0.00617, 0.03257, 0.30788], surface: table}
  block1-2: {box: [0.06, 0.02, 0.04], at: [-0.14994, -0.42046, -0.98218], surface: table}
  block0-5: {box: [0.06, 0.02, 0.04], at: [-0.10438, -0.26699, -0.73074], surface: table}
  block1-0: {box: [0.06, 0.02, 0.04], at: [0.17061, 0.03477, -0.87178], surface: table}
  block1-4: {box: [0.06, 0.02, 0.04], at: [0.0369, -0.14841, 1.44639], surface: table}
  block1-3: {box: [0.06, 0.02, 0.04], at: [0.02542, 0.24262, 2.76151], surface: table}
  block0-0: {box: [0.06, 0.02, 0.04], at: [-0.12508, 0.10769, 1.78952], surface: table}
  block1-1: {box: [0.06, 0.02, 0.04], at: [0.10078, 0.40721, -0.55847], surface: table}
  block0-2: {box: [0.06, 0.02, 0.04], at: [-0.09979, 0.36202, 1.81292], surface: table}
  block1-5: {box: [0.06, 0.02, 0.04], at: [0.18367, 0.27399, -1.74968], surface: table}
  block0-4: {box: [0.06, 0.02, 0.04], at: [-0.04239, -0.07138, -0.04992], surface: table}
  block0-6: {box: [0.06, 0.02, 0.04], at: [-0.00513, 0.48186, -2.68107], surface: table}
  block0-3: {box: [0.06, 0.02, 0.04], at: [0.02793, 0.35319, 2.33359], surface: table}
  block0-1: {box: [0.06, 0.02, 0.04], at: [-0.11257, 0.21506, -1.05533], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.12, -0.48, 0.0]
    block0-1: [-0.12, -0.32, 0.0]
    block0-2: [-0.12, -0.16, 0.0]
    block0-3: [-0.12, 0.0, 0.0]
    block0-4: [-0.12, 0.16, 0.0]
    block0-5: [-0.12, 0.32, 0.0]
    block0-6: [-0.12, 0.48, 0.0]
    block1-0: [0.12, -0.48, 0.0]
    block1-1: [0.12, -0.32, 0.0]
    block1-2: [0.12, -0.16, 0.0]
    block1-3: [0.12, 0.0, 0.0]
    block1-4: [0.12, 0.16, 0.0]
    block1-5: [0.12, 0.32, 0.0]
    block1-6: [0.12, 0.48, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
