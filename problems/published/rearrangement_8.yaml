# rearrangement_8: converted from caelan/pybullet-planning, problems/json/rearrangement_8.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: rearrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/rearrangement_8.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: f503092603cad9f0cab248c1d4b060e0e1a61de29e7473579f125003b0015688
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.48, 0.64], height: 0.7}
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
      - [0.24, 0.32, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block1-3: {box: [0.06, 0.02, 0.04], at: [0.15821, 0.23895, -1.04313], surface: table}
  block0-1: {box: [0.06, 0.02, 0.04], at: [0.06616, 0.05678, -1.12328], surface: table}
  block0-2: {box: [0.06, 0.02, 0.04], at: [-0.17255, -0.19788, 1.15258], surface: table}
  block0-0: {box: [0.06, 0.02, 0.04], at: [-0.1178, 0.23926, -1.77159], surface: table}
  block1-2: {box: [0.06, 0.02, 0.04], at: [-0.19819, 0.11468, 1.42378], surface: table}
  block1-1: {box: [0.06, 0.02, 0.04], at: [0.0002, -0.01268, 2.87335], surface: table}
  block1-0: {box: [0.06, 0.02, 0.04], at: [-0.02212, 0.23448, -1.82413], surface: table}
  block0-3: {box: [0.06, 0.02, 0.04], at: [0.10821, -0.25373, 1.96163], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.12, -0.24, 0.0]
    block0-1: [-0.12, -0.08, 0.0]
    block0-2: [-0.12, 0.08, 0.0]
    block0-3: [-0.12, 0.24, 0.0]
    block1-0: [0.12, -0.24, 0.0]
    block1-1: [0.12, -0.08, 0.0]
    block1-2: [0.12, 0.08, 0.0]
    block1-3: [0.12, 0.24, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
